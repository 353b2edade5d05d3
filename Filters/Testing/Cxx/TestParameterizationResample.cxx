// SPDX-License-Identifier: GPL-3.0-or-later
// vtkParameterizationResample: the image geometry, every input point array
// resampled (types, components, linear functions reproduced exactly), the
// mask, region, position and cell arrays, the masked share of the disk, the
// pixel -> surface -> pixel round trip, independence of the SMP backend, and
// one-line errors with an empty image on bad input.
#include "MeshFileIO.h"
#include "SyntheticMeshes.h"

#include "vtkCellArray.h"
#include "vtkCharArray.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkParameterizationResample.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
namespace syn = omtparam::synthetic;
using omtparam::Pi;

/// Counts the warnings and errors a filter reports (and keeps them off the console).
class MessageCounter : public vtkCommand
{
public:
  static MessageCounter* New() { return new MessageCounter; }
  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings)
      .push_back(callData ? static_cast<const char*>(callData) : "");
  }
  std::vector<std::string> Errors, Warnings;
};

vtkSmartPointer<vtkDoubleArray> PointArray(const char* name, const Eigen::MatrixXd& values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(static_cast<int>(values.cols()));
  array->SetNumberOfTuples(values.rows());
  for (Eigen::Index i = 0; i < values.rows(); ++i)
  {
    for (Eigen::Index c = 0; c < values.cols(); ++c)
    {
      array->SetComponent(i, static_cast<int>(c), values(i, c));
    }
  }
  return array;
}

/// Runs the filter and returns its output, with the messages it reported.
vtkSmartPointer<vtkImageData> Resample(
  vtkParameterizationResample* filter, vtkPolyData* input, MessageCounter* messages)
{
  filter->AddObserver(vtkCommand::ErrorEvent, messages);
  filter->AddObserver(vtkCommand::WarningEvent, messages);
  filter->SetInputData(input);
  filter->Update();
  return filter->GetOutput();
}

/// The cylinder of radius 1 and height 2 mapped onto the annulus 0.35 <= r <= 1
/// (r linear in z), as a 2-component point array.
Eigen::MatrixXd CylinderMap(const omtparam::TriangleMesh& cylinder)
{
  Eigen::MatrixXd uv(cylinder.V.rows(), 2);
  for (int v = 0; v < cylinder.NumberOfVertices(); ++v)
  {
    const double angle = std::atan2(cylinder.V(v, 1), cylinder.V(v, 0));
    const double r = 0.35 + 0.325 * cylinder.V(v, 2);
    uv.row(v) << r * std::cos(angle), r * std::sin(angle);
  }
  return uv;
}

TEST(ParameterizationResample, ResamplesEveryArrayOfAPlanarCircleDomain)
{
  const std::vector<syn::Circle> holes = { { 0.3, 0.2, 0.2 }, { -0.4, -0.3, 0.15 } };
  const omtparam::TriangleMesh domain = syn::MakeCircleDomain(holes, 0.04);
  auto input = omtparam_io::ToPolyData(domain);
  const Eigen::Index nv = domain.V.rows();
  // The map is the identity: TCoords = (x, y).
  auto tcoords = PointArray("TCoords", domain.V.leftCols(2));
  input->GetPointData()->SetTCoords(tcoords);
  Eigen::MatrixXd linear = 3.0 * domain.V.col(0) - 2.0 * domain.V.col(1);
  linear.array() += 0.5;
  input->GetPointData()->SetScalars(PointArray("Linear", linear));
  vtkNew<vtkFloatArray> vectors;
  vectors->SetName("Vec");
  vectors->SetNumberOfComponents(3);
  vectors->SetComponentName(2, "Sum");
  vtkNew<vtkIntArray> labels;
  labels->SetName("Label");
  vtkNew<vtkUnsignedCharArray> bytes;
  bytes->SetName("Bytes");
  bytes->SetNumberOfComponents(2);
  vtkNew<vtkStringArray> strings;
  strings->SetName("Names");
  for (Eigen::Index i = 0; i < nv; ++i)
  {
    const float x = static_cast<float>(domain.V(i, 0)), y = static_cast<float>(domain.V(i, 1));
    vectors->InsertNextTuple3(x, y, x + y);
    labels->InsertNextValue(7);
    bytes->InsertNextTuple2(200, 10);
    strings->InsertNextValue("p");
  }
  input->GetPointData()->AddArray(vectors);
  input->GetPointData()->AddArray(labels);
  input->GetPointData()->AddArray(bytes);
  input->GetPointData()->AddArray(strings);

  const int n = 256;
  vtkNew<vtkParameterizationResample> filter;
  filter->SetResolution(n);
  vtkNew<MessageCounter> messages;
  vtkSmartPointer<vtkImageData> image = Resample(filter, input, messages);
  ASSERT_EQ(filter->GetStatus(), vtkParameterizationResample::StatusOk)
    << filter->GetStatusMessage();
  EXPECT_TRUE(messages->Errors.empty());
  // One warning: the string array is not resampled.
  ASSERT_EQ(messages->Warnings.size(), 1u);
  EXPECT_NE(messages->Warnings[0].find("Names"), std::string::npos);

  // Geometry: N x N pixels, spacing 2/N, centres inside [-1, 1]^2.
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], n);
  EXPECT_EQ(dims[1], n);
  EXPECT_EQ(dims[2], 1);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[0], 2.0 / n);
  EXPECT_DOUBLE_EQ(image->GetOrigin()[0], -1.0 + 1.0 / n);
  EXPECT_DOUBLE_EQ(image->GetOrigin()[1], -1.0 + 1.0 / n);

  vtkPointData* pd = image->GetPointData();
  auto* out = vtkDoubleArray::SafeDownCast(pd->GetArray("Linear"));
  auto* outVec = vtkFloatArray::SafeDownCast(pd->GetArray("Vec"));
  auto* outLabel = vtkDoubleArray::SafeDownCast(pd->GetArray("Label"));
  auto* outBytes = vtkDoubleArray::SafeDownCast(pd->GetArray("Bytes"));
  auto* outUV = vtkDoubleArray::SafeDownCast(pd->GetArray("TCoords"));
  auto* mask = vtkCharArray::SafeDownCast(pd->GetArray("vtkValidPointMask"));
  auto* region = vtkIntArray::SafeDownCast(pd->GetArray("PixelRegion"));
  auto* position = vtkDoubleArray::SafeDownCast(pd->GetArray("SurfacePosition"));
  auto* cells = vtkIdTypeArray::SafeDownCast(pd->GetArray("TriangleId"));
  ASSERT_TRUE(
    out && outVec && outLabel && outBytes && outUV && mask && region && position && cells);
  EXPECT_EQ(pd->GetAbstractArray("Names"), nullptr);
  EXPECT_EQ(outVec->GetNumberOfComponents(), 3);
  EXPECT_STREQ(outVec->GetComponentName(2), "Sum");
  EXPECT_EQ(outBytes->GetNumberOfComponents(), 2);
  EXPECT_EQ(position->GetNumberOfComponents(), 3);
  EXPECT_EQ(pd->GetScalars(), out);

  const double scale = linear.cwiseAbs().maxCoeff();
  double worst = 0.0;
  vtkIdType counted[3] = { 0, 0, 0 };
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double centre[3];
    image->GetPoint(p, centre);
    const int r = region->GetValue(p);
    ASSERT_GE(r, 0);
    ASSERT_LE(r, 2);
    ++counted[r];
    const bool surface = r == 1;
    ASSERT_EQ(mask->GetValue(p), surface ? 1 : 0);
    ASSERT_EQ(cells->GetValue(p) >= 0, surface);
    if (!surface)
    {
      // Masked pixels: every array 0, no NaN.
      ASSERT_EQ(r == 0, centre[0] * centre[0] + centre[1] * centre[1] > 1.0);
      for (vtkDataArray* array :
        { static_cast<vtkDataArray*>(out), static_cast<vtkDataArray*>(outVec),
          static_cast<vtkDataArray*>(outLabel), static_cast<vtkDataArray*>(outBytes),
          static_cast<vtkDataArray*>(outUV), static_cast<vtkDataArray*>(position) })
      {
        for (int c = 0; c < array->GetNumberOfComponents(); ++c)
        {
          ASSERT_EQ(array->GetComponent(p, c), 0.0) << array->GetName();
        }
      }
      continue;
    }
    worst = std::max(
      worst, std::abs(out->GetValue(p) - (3.0 * centre[0] - 2.0 * centre[1] + 0.5)) / scale);
    ASSERT_NEAR(outUV->GetComponent(p, 0), centre[0], 1e-14);
    ASSERT_NEAR(outUV->GetComponent(p, 1), centre[1], 1e-14);
    ASSERT_NEAR(position->GetComponent(p, 0), centre[0], 1e-14);
    ASSERT_NEAR(position->GetComponent(p, 1), centre[1], 1e-14);
    ASSERT_EQ(position->GetComponent(p, 2), 0.0);
    ASSERT_NEAR(outVec->GetComponent(p, 2), centre[0] + centre[1], 1e-6);
    ASSERT_NEAR(outLabel->GetValue(p), 7.0, 1e-13);
    ASSERT_NEAR(outBytes->GetComponent(p, 0), 200.0, 1e-12);
    ASSERT_NEAR(outBytes->GetComponent(p, 1), 10.0, 1e-13);
  }
  std::cout << "  max relative error of the linear function " << worst << "\n";
  EXPECT_LE(worst, 1e-12);
  EXPECT_GT(counted[0], 0);
  EXPECT_GT(counted[2], 0);
  EXPECT_EQ(image->GetFieldData()->GetArray("SurfacePixels")->GetComponent(0, 0), counted[1]);
  EXPECT_EQ(image->GetFieldData()->GetArray("UncoveredPixels")->GetComponent(0, 0), counted[2]);
  EXPECT_EQ(image->GetFieldData()->GetArray("OverlappingPixels")->GetComponent(0, 0), 0.0);

  // Masked share of the disk vs the holes' share: bounded by the pixels the
  // boundary curves cross (box perimeters: unit circle 8, each circle 8 r).
  const double h = 2.0 / n;
  const double boxes = 8.0 + 8.0 + 8.0 * (holes[0].Radius + holes[1].Radius);
  const double bound = (boxes / h + 4.0 * 4) * h * h;
  double holeArea = 0.0;
  for (const syn::Circle& hole : holes)
  {
    holeArea += Pi * hole.Radius * hole.Radius;
  }
  const double mapArea = omtparam::FaceAreas(domain.V, domain.F).sum();
  const double maskedShare = static_cast<double>(counted[2]) / (counted[1] + counted[2]);
  std::cout << "  masked share " << maskedShare << ", hole share " << holeArea / Pi << ", bound "
            << (bound + std::abs(Pi - mapArea - holeArea)) / (Pi - bound) << "\n";
  EXPECT_NEAR(
    maskedShare, holeArea / Pi, (bound + std::abs(Pi - mapArea - holeArea)) / (Pi - bound));
}

TEST(ParameterizationResample, SurfacePositionsOfACylinderRoundTrip)
{
  // A cylinder with a known map onto an annulus, in a named (not active)
  // array, plus a vertex cell so that triangle cell ids are offset by one.
  const int around = 48, along = 16;
  const omtparam::TriangleMesh cylinder = syn::MakeCylinder(1.0, 2.0, around, along);
  auto input = omtparam_io::ToPolyData(cylinder);
  const Eigen::MatrixXd uv = CylinderMap(cylinder);
  input->GetPointData()->AddArray(PointArray("AnnulusMap", uv));
  Eigen::MatrixXd g = 1.5 * cylinder.V.col(0) - 0.25 * cylinder.V.col(1) + 4.0 * cylinder.V.col(2);
  g.array() -= 2.0;
  input->GetPointData()->AddArray(PointArray("G", g));
  vtkNew<vtkCellArray> verts;
  verts->InsertNextCell({ 0 });
  input->SetVerts(verts);

  const int n = 300;
  vtkNew<vtkParameterizationResample> filter;
  filter->SetResolution(n);
  filter->SetTCoordsArrayName("AnnulusMap");
  filter->SetPositionArrayName("XYZ");
  vtkNew<MessageCounter> messages;
  vtkSmartPointer<vtkImageData> image = Resample(filter, input, messages);
  ASSERT_EQ(filter->GetStatus(), vtkParameterizationResample::StatusOk)
    << filter->GetStatusMessage();
  ASSERT_EQ(messages->Warnings.size(), 1u); // the vertex cell is ignored
  EXPECT_NE(messages->Warnings[0].find("vertex and line cells"), std::string::npos);

  vtkPointData* pd = image->GetPointData();
  vtkDataArray* position = pd->GetArray("XYZ");
  vtkDataArray* outG = pd->GetArray("G");
  vtkDataArray* cells = pd->GetArray("TriangleId");
  ASSERT_TRUE(position && outG && cells);
  const double scale = g.cwiseAbs().maxCoeff();
  const double chord = std::cos(Pi / around);
  double worst = 0.0;
  vtkIdType surface = 0;
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    const vtkIdType cell = cells->GetComponent(p, 0);
    if (cell < 0)
    {
      continue;
    }
    ++surface;
    ASSERT_GE(cell, 1);
    const int t = static_cast<int>(cell - 1);
    ASSERT_LT(t, cylinder.NumberOfFaces());
    double x[3];
    position->GetTuple(p, x);
    // On the triangle: radius between the chord and 1, height within [0, 2].
    const double radius = std::hypot(x[0], x[1]);
    ASSERT_GE(radius, chord - 1e-12);
    ASSERT_LE(radius, 1.0 + 1e-12);
    worst = std::max(worst,
      std::abs(outG->GetComponent(p, 0) - (1.5 * x[0] - 0.25 * x[1] + 4.0 * x[2] - 2.0)) / scale);
    // Pixel -> 3-D point -> barycentric in its triangle -> map point -> same pixel.
    const Eigen::Vector3d a = cylinder.V.row(cylinder.F(t, 0)).transpose();
    const Eigen::Vector3d b = cylinder.V.row(cylinder.F(t, 1)).transpose();
    const Eigen::Vector3d c = cylinder.V.row(cylinder.F(t, 2)).transpose();
    Eigen::Matrix<double, 3, 2> edges;
    edges << b - a, c - a;
    const Eigen::Vector2d st =
      (edges.transpose() * edges)
        .ldlt()
        .solve(edges.transpose() * (Eigen::Vector3d(x[0], x[1], x[2]) - a));
    const Eigen::Vector2d point = (1.0 - st.sum()) * uv.row(cylinder.F(t, 0)).transpose() +
      st(0) * uv.row(cylinder.F(t, 1)).transpose() + st(1) * uv.row(cylinder.F(t, 2)).transpose();
    double centre[3];
    image->GetPoint(p, centre);
    ASSERT_NEAR(point.x(), centre[0], 1e-12);
    ASSERT_NEAR(point.y(), centre[1], 1e-12);
    double query[3] = { point.x(), point.y(), 0.0 };
    ASSERT_EQ(image->FindPoint(query), p);
  }
  std::cout << "  " << surface << " surface pixels, max relative error of g " << worst << "\n";
  EXPECT_LE(worst, 1e-12);
  // The annulus covers pi (1 - 0.35^2) of the 4 (N/2)^2 pixels' area, up to the polygons.
  EXPECT_NEAR(surface * (2.0 / n) * (2.0 / n), Pi * (1.0 - 0.35 * 0.35), 0.02);
}

TEST(ParameterizationResample, OutputDoesNotDependOnTheSMPBackend)
{
  omtparam::synthetic::ColonTubeParameters parameters;
  parameters.Around = 40;
  parameters.Along = 50;
  const omtparam::TriangleMesh tube = syn::MakeColonTube(parameters);
  Eigen::MatrixXd uv(tube.V.rows(), 2);
  for (int i = 0; i <= parameters.Along; ++i)
  {
    for (int j = 0; j < parameters.Around; ++j)
    {
      const double r = 0.2 + 0.8 * i / parameters.Along, angle = 2.0 * Pi * j / parameters.Around;
      uv.row(i * parameters.Around + j) << r * std::cos(angle), r * std::sin(angle);
    }
  }
  auto input = omtparam_io::ToPolyData(tube);
  input->GetPointData()->SetTCoords(PointArray("Map", uv));
  input->GetPointData()->AddArray(PointArray("Z", tube.V.col(2)));
  const std::string before = vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "";
  std::vector<vtkSmartPointer<vtkImageData>> images;
  for (const char* backend : { "Sequential", "STDThread" })
  {
    vtkSMPTools::SetBackend(backend);
    vtkNew<vtkParameterizationResample> filter;
    filter->SetResolution(257);
    vtkNew<MessageCounter> messages;
    images.push_back(Resample(filter, input, messages));
    EXPECT_TRUE(messages->Errors.empty());
  }
  vtkSMPTools::SetBackend(before.c_str());
  for (const char* name : { "TriangleId", "PixelRegion", "SurfacePosition", "Z", "Map" })
  {
    vtkDataArray* a = images[0]->GetPointData()->GetArray(name);
    vtkDataArray* b = images[1]->GetPointData()->GetArray(name);
    ASSERT_TRUE(a && b) << name;
    ASSERT_EQ(a->GetNumberOfValues(), b->GetNumberOfValues());
    for (vtkIdType v = 0; v < a->GetNumberOfValues(); ++v)
    {
      ASSERT_EQ(a->GetVariantValue(v).ToDouble(), b->GetVariantValue(v).ToDouble()) << name;
    }
  }
}

TEST(ParameterizationResample, BadInputGivesOneLineErrorAndEmptyImage)
{
  using R = vtkParameterizationResample;
  const omtparam::TriangleMesh disk = syn::MakeDisk(4);
  auto withTCoords = [&](vtkPolyData* surface)
  { surface->GetPointData()->SetTCoords(PointArray("TCoords", disk.V.leftCols(2))); };
  struct Case
  {
    vtkSmartPointer<vtkPolyData> Input;
    const char* TCoordsName;
    int Status;
    const char* Mentions;
  };
  std::vector<Case> cases;
  // No texture coordinates.
  cases.push_back(
    { omtparam_io::ToPolyData(disk), nullptr, R::StatusNoTCoords, "texture coordinates" });
  // A named array that does not exist.
  {
    auto surface = omtparam_io::ToPolyData(disk);
    withTCoords(surface);
    cases.push_back({ surface, "Missing", R::StatusNoTCoords, "Missing" });
  }
  // One component only.
  {
    auto surface = omtparam_io::ToPolyData(disk);
    surface->GetPointData()->AddArray(PointArray("U", disk.V.col(0)));
    cases.push_back({ surface, "U", R::StatusNoTCoords, "1 component" });
  }
  // A quad among the triangles.
  {
    auto surface = omtparam_io::ToPolyData(disk);
    withTCoords(surface);
    surface->GetPolys()->InsertNextCell({ 1, 2, 3, 4 });
    cases.push_back({ surface, nullptr, R::StatusNonTriangles, "vtkTriangleFilter" });
  }
  // A triangle strip.
  {
    auto surface = omtparam_io::ToPolyData(disk);
    withTCoords(surface);
    vtkNew<vtkCellArray> strips;
    strips->InsertNextCell({ 1, 2, 3, 4 });
    surface->SetStrips(strips);
    cases.push_back({ surface, nullptr, R::StatusNonTriangles, "strips" });
  }
  // NaN texture coordinates.
  {
    auto surface = omtparam_io::ToPolyData(disk);
    withTCoords(surface);
    surface->GetPointData()->GetTCoords()->SetComponent(5, 1, std::nan(""));
    cases.push_back({ surface, nullptr, R::StatusNonFiniteTCoords, "NaN" });
  }
  // NaN points.
  {
    auto surface = omtparam_io::ToPolyData(disk);
    withTCoords(surface);
    surface->GetPoints()->SetPoint(3, std::nan(""), 0.0, 0.0);
    cases.push_back({ surface, nullptr, R::StatusNonFinitePoints, "NaN" });
  }
  // No triangles.
  {
    auto surface = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    surface->SetPoints(points);
    cases.push_back({ surface, nullptr, R::StatusEmptyInput, "no triangles" });
  }
  for (const Case& c : cases)
  {
    vtkNew<R> filter;
    filter->SetResolution(32);
    filter->SetTCoordsArrayName(c.TCoordsName);
    vtkNew<MessageCounter> messages;
    vtkSmartPointer<vtkImageData> image = Resample(filter, c.Input, messages);
    const std::string message = filter->GetStatusMessage();
    EXPECT_EQ(filter->GetStatus(), c.Status) << message;
    EXPECT_EQ(image->GetNumberOfPoints(), 0) << message;
    EXPECT_EQ(image->GetPointData()->GetNumberOfArrays(), 0) << message;
    ASSERT_EQ(messages->Errors.size(), 1u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
    EXPECT_NE(message.find(c.Mentions), std::string::npos) << message;
  }
  // A good input afterwards clears the status.
  auto good = omtparam_io::ToPolyData(disk);
  withTCoords(good);
  vtkNew<R> filter;
  filter->SetResolution(32);
  filter->SetInputData(cases[5].Input);
  vtkNew<MessageCounter> messages;
  filter->AddObserver(vtkCommand::ErrorEvent, messages);
  filter->Update();
  EXPECT_EQ(filter->GetStatus(), R::StatusNonFiniteTCoords);
  filter->SetInputData(good);
  filter->Update();
  EXPECT_EQ(filter->GetStatus(), R::StatusOk);
  EXPECT_STREQ(filter->GetStatusMessage(), "");
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 32 * 32);
}

TEST(ParameterizationResample, PropertiesAreClampedAndPrinted)
{
  vtkNew<vtkParameterizationResample> filter;
  EXPECT_EQ(filter->GetResolution(), 512);
  EXPECT_EQ(filter->GetTCoordsArrayName(), nullptr);
  EXPECT_STREQ(filter->GetMaskArrayName(), "vtkValidPointMask");
  EXPECT_STREQ(filter->GetRegionArrayName(), "PixelRegion");
  EXPECT_STREQ(filter->GetPositionArrayName(), "SurfacePosition");
  EXPECT_STREQ(filter->GetTriangleIdArrayName(), "TriangleId");
  filter->SetResolution(0);
  EXPECT_EQ(filter->GetResolution(), 1);
  filter->SetResolution(1 << 20);
  EXPECT_EQ(filter->GetResolution(), 8192);
  std::ostringstream printed;
  filter->Print(printed);
  for (const char* member :
    { "Resolution: 8192", "TCoordsArrayName: (active TCoords)", "MaskArrayName: vtkValidPointMask",
      "RegionArrayName: PixelRegion", "PositionArrayName: SurfacePosition",
      "TriangleIdArrayName: TriangleId", "Status: 0", "StatusMessage" })
  {
    EXPECT_NE(printed.str().find(member), std::string::npos) << member;
  }
}

} // namespace
