// SPDX-License-Identifier: GPL-3.0-or-later
// Behaviour of the two VTK filters that does not depend on the solvers:
// validation, empty output and status on bad input, the input left
// untouched, polygons triangulated, boundary labels, properties.
#include "MeshFileIO.h"
#include "SyntheticMeshes.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkOMTAreaPreserving.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRicciFlowCircleDomain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
namespace syn = omtparam::synthetic;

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

/// A checksum of the points and connectivity, to prove the input is not modified.
double Checksum(vtkPolyData* surface)
{
  double sum = 0.0;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    for (int k = 0; k < 3; ++k)
    {
      // NaN (a defect under test) must compare equal to itself.
      sum += (i + 1) * (k + 1) * (std::isfinite(p[k]) ? p[k] : 12345.0);
    }
  }
  auto it = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  vtkIdType c = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      sum += (c + 1) * (k + 1) * ids[k];
    }
  }
  return sum;
}

template <typename Filter>
void ExpectRejected(vtkPolyData* input, int expectedStatus, const char* mustMention)
{
  const double before = Checksum(input);
  const vtkMTimeType mtime = input->GetMTime();
  vtkNew<Filter> filter;
  vtkNew<MessageCounter> messages;
  filter->AddObserver(vtkCommand::ErrorEvent, messages);
  filter->AddObserver(vtkCommand::WarningEvent, messages);
  filter->SetInputData(input);
  filter->Update();
  EXPECT_EQ(filter->GetStatus(), expectedStatus) << filter->GetStatusMessage();
  EXPECT_TRUE(filter->GetStatusIsInputDefect());
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
  ASSERT_EQ(messages->Errors.size(), 1u);
  const std::string message = filter->GetStatusMessage();
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_NE(message.find(mustMention), std::string::npos) << message;
  EXPECT_EQ(Checksum(input), before);
  EXPECT_EQ(input->GetMTime(), mtime);
}

TEST(ParameterizationFilters, RejectBadInputWithOneLineAndEmptyOutput)
{
  using F = vtkParameterizationFilter;
  struct Case
  {
    omtparam::TriangleMesh Mesh;
    int Status;
    const char* Mentions;
  };
  omtparam::TriangleMesh flipped = syn::MakeDisk(8);
  syn::FlipFaces(flipped, { 3 });
  const std::vector<Case> cases = {
    { syn::MakeIcosphere(2), F::StatusNoBoundary, "closed" },
    { syn::MakeTorus(2.0, 0.5, 24, 12), F::StatusNoBoundary, "genus 1" },
    { syn::MakeTwoDisjointDisks(5), F::StatusMultipleComponents, "vtkConnectivityFilter" },
    { syn::MakeNonManifoldFan(), F::StatusNonManifoldEdges, "1 " },
    { syn::MakePinchedDisks(5), F::StatusNonManifoldVertices, "1 " },
    { flipped, F::StatusInconsistentOrientation, "vtkPolyDataNormals" },
  };
  for (const Case& c : cases)
  {
    auto input = omtparam_io::ToPolyData(c.Mesh);
    ExpectRejected<vtkRicciFlowCircleDomain>(input, c.Status, c.Mentions);
    ExpectRejected<vtkOMTAreaPreserving>(input, c.Status, c.Mentions);
  }
}

TEST(ParameterizationFilters, RejectEmptyAndNonFiniteInput)
{
  vtkNew<vtkPolyData> empty;
  ExpectRejected<vtkRicciFlowCircleDomain>(
    empty, vtkParameterizationFilter::StatusEmptyInput, "no triangles");

  auto nan = omtparam_io::ToPolyData(syn::MakeDisk(6));
  nan->GetPoints()->SetPoint(4, std::nan(""), 0.0, 0.0);
  ExpectRejected<vtkRicciFlowCircleDomain>(
    nan, vtkParameterizationFilter::StatusNonFiniteCoordinates, "1 ");
}

TEST(ParameterizationFilters, RicciFlowMapsAnnulusToItselfAndLabelsLoops)
{
  // A planar annulus is its own circle domain: the outer circle (longer) is
  // the exterior loop 0 on the unit circle, the inner one loop 1 at radius 0.4.
  auto input = omtparam_io::ToPolyData(syn::MakeAnnulus(0.4, 1.0, 6, 48));
  vtkNew<vtkRicciFlowCircleDomain> filter;
  filter->SetInputData(input);
  filter->Update();
  ASSERT_EQ(filter->GetStatus(), vtkParameterizationFilter::StatusOk) << filter->GetStatusMessage();
  vtkPolyData* output = filter->GetOutput();
  ASSERT_EQ(output->GetNumberOfPoints(), input->GetNumberOfPoints());
  EXPECT_EQ(output->GetNumberOfCells(), input->GetNumberOfCells());
  auto* labels = vtkIntArray::SafeDownCast(output->GetPointData()->GetArray("BoundaryLoop"));
  ASSERT_TRUE(labels);
  vtkDataArray* tcoords = output->GetPointData()->GetTCoords();
  ASSERT_TRUE(tcoords);
  EXPECT_STREQ(tcoords->GetName(), "TCoords");
  ASSERT_TRUE(output->GetPointData()->GetArray("ConformalFactor"));
  ASSERT_TRUE(output->GetCellData()->GetArray("AreaDistortion"));
  ASSERT_TRUE(output->GetCellData()->GetArray("AngleDistortion"));
  int counts[3] = { 0, 0, 0 }; // interior, exterior, inner
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    double p[3];
    output->GetPoint(i, p);
    const double r3 = std::hypot(p[0], p[1]);
    const double* uv = tcoords->GetTuple2(i);
    const double r2 = std::hypot(uv[0], uv[1]);
    const int label = labels->GetValue(i);
    ASSERT_GE(label, -1);
    ASSERT_LE(label, 1);
    counts[label + 1]++;
    EXPECT_LE(r2, 1.0 + 1e-12);
    if (label == 0)
    {
      EXPECT_NEAR(r3, 1.0, 1e-12); // the input's outer circle
      EXPECT_NEAR(r2, 1.0, 1e-12);
    }
    if (label == 1)
    {
      EXPECT_NEAR(r3, 0.4, 1e-12);
      EXPECT_NEAR(r2, 0.4, 1e-3);
    }
  }
  EXPECT_EQ(counts[1], 48);
  EXPECT_EQ(counts[2], 48);
  // The circle domain in the field data: one hole of radius 0.4 at the centre.
  auto* radii = vtkDataArray::SafeDownCast(output->GetFieldData()->GetAbstractArray("HoleRadii"));
  auto* centers =
    vtkDataArray::SafeDownCast(output->GetFieldData()->GetAbstractArray("HoleCenters"));
  ASSERT_TRUE(radii && centers);
  ASSERT_EQ(radii->GetNumberOfTuples(), 1);
  EXPECT_NEAR(radii->GetTuple1(0), 0.4, 1e-3);
  EXPECT_NEAR(std::hypot(centers->GetComponent(0, 0), centers->GetComponent(0, 1)), 0.0, 1e-3);
  // The angle distortion of a map of a planar mesh onto itself is ~1.
  double range[2];
  output->GetCellData()->GetArray("AngleDistortion")->GetRange(range);
  EXPECT_LT(range[1], 1.01);
  EXPECT_GE(range[0], 1.0 - 1e-12);

  // OutputFlattened: the points become (u, v, 0), same connectivity.
  filter->OutputFlattenedOn();
  filter->Update();
  vtkPolyData* flat = filter->GetOutput();
  ASSERT_EQ(flat->GetNumberOfPoints(), input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < flat->GetNumberOfPoints(); ++i)
  {
    double p[3];
    flat->GetPoint(i, p);
    const double* uv = flat->GetPointData()->GetTCoords()->GetTuple2(i);
    EXPECT_DOUBLE_EQ(p[0], uv[0]);
    EXPECT_DOUBLE_EQ(p[1], uv[1]);
    EXPECT_DOUBLE_EQ(p[2], 0.0);
  }
}

TEST(ParameterizationFilters, TriangulatesPolygonsWithAWarning)
{
  // A 3 x 3 grid of quads (a disk): 9 quads become 18 triangles.
  vtkNew<vtkPoints> points;
  for (int j = 0; j <= 3; ++j)
  {
    for (int i = 0; i <= 3; ++i)
    {
      points->InsertNextPoint(i, j, 0.0);
    }
  }
  vtkNew<vtkCellArray> quads;
  for (int j = 0; j < 3; ++j)
  {
    for (int i = 0; i < 3; ++i)
    {
      const vtkIdType a = 4 * j + i;
      const vtkIdType ids[4] = { a, a + 1, a + 5, a + 4 };
      quads->InsertNextCell(4, ids);
    }
  }
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetPolys(quads);
  vtkNew<vtkRicciFlowCircleDomain> filter;
  vtkNew<MessageCounter> messages;
  filter->AddObserver(vtkCommand::WarningEvent, messages);
  filter->SetInputData(input);
  filter->Update();
  ASSERT_EQ(filter->GetStatus(), vtkParameterizationFilter::StatusOk) << filter->GetStatusMessage();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPolys(), 18);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 16);
  bool warned = false;
  for (const auto& w : messages->Warnings)
  {
    warned = warned || w.find("9 polygons") != std::string::npos;
  }
  EXPECT_TRUE(warned);
  EXPECT_EQ(input->GetNumberOfPolys(), 9); // the input keeps its quads
}

TEST(ParameterizationFilters, ExteriorBoundaryOutOfRangeIsAnError)
{
  auto input = omtparam_io::ToPolyData(syn::MakeAnnulus(0.4, 1.0, 4, 32));
  vtkNew<vtkRicciFlowCircleDomain> filter;
  vtkNew<MessageCounter> messages;
  filter->AddObserver(vtkCommand::ErrorEvent, messages);
  filter->SetInputData(input);
  filter->SetExteriorBoundary(5);
  filter->Update();
  EXPECT_EQ(filter->GetStatus(), vtkParameterizationFilter::StatusInvalidParameter);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);

  // Each loop can be chosen as the exterior one: one choice labels the outer
  // circle 0, the other the inner circle.
  std::vector<double> exteriorRadii;
  for (int choice = 0; choice < 2; ++choice)
  {
    filter->SetExteriorBoundary(choice);
    filter->Update();
    ASSERT_EQ(filter->GetStatus(), vtkParameterizationFilter::StatusOk);
    vtkPolyData* output = filter->GetOutput();
    auto* labels = vtkIntArray::SafeDownCast(output->GetPointData()->GetArray("BoundaryLoop"));
    ASSERT_TRUE(labels);
    double radius = -1.0;
    for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
    {
      double p[3];
      output->GetPoint(i, p);
      if (labels->GetValue(i) == 0)
      {
        if (radius < 0)
        {
          radius = std::hypot(p[0], p[1]);
        }
        EXPECT_NEAR(std::hypot(p[0], p[1]), radius, 1e-12);
      }
    }
    exteriorRadii.push_back(radius);
  }
  std::sort(exteriorRadii.begin(), exteriorRadii.end());
  EXPECT_NEAR(exteriorRadii[0], 0.4, 1e-12);
  EXPECT_NEAR(exteriorRadii[1], 1.0, 1e-12);
}

TEST(ParameterizationFilters, HarmonicInteriorIsReportedAndCanBeSwitchedOff)
{
  // A paraboloid over a circle domain with two holes: the harmonic interior
  // lowers vertex scaling's angle error there (TestRicciFlow.cxx), so it is
  // kept by default; switched off, the flow's own points come out.
  omtparam::TriangleMesh mesh =
    syn::MakeCircleDomain({ { 0.35, 0.1, 0.2 }, { -0.3, -0.3, 0.15 } }, 0.04);
  const Eigen::VectorXd height = mesh.V.leftCols(2).rowwise().squaredNorm();
  mesh.V.conservativeResize(Eigen::NoChange, 3);
  mesh.V.col(2) = height;
  auto input = omtparam_io::ToPolyData(mesh);
  vtkNew<vtkRicciFlowCircleDomain> filter;
  filter->SetInputData(input);
  double meanAngleDistortion[2] = { 0.0, 0.0 };
  for (int harmonic : { 1, 0 })
  {
    SCOPED_TRACE(harmonic ? "harmonic interior" : "flow only");
    filter->SetHarmonicInterior(harmonic);
    filter->Update();
    ASSERT_EQ(filter->GetStatus(), vtkParameterizationFilter::StatusOk)
      << filter->GetStatusMessage();
    vtkPolyData* output = filter->GetOutput();
    vtkDataArray* used = output->GetFieldData()->GetArray("RicciFlowHarmonicInterior");
    ASSERT_TRUE(used);
    EXPECT_EQ(used->GetTuple1(0), harmonic);
    EXPECT_EQ(output->GetFieldData()->GetArray("RicciFlowInvertedFaces")->GetTuple1(0), 0.0);
    vtkDataArray* angle = output->GetCellData()->GetArray("AngleDistortion");
    ASSERT_TRUE(angle);
    for (vtkIdType c = 0; c < angle->GetNumberOfTuples(); ++c)
    {
      meanAngleDistortion[harmonic] += angle->GetTuple1(c) / angle->GetNumberOfTuples();
    }
  }
  // sigma_max / sigma_min closer to 1 with the harmonic interior.
  EXPECT_LT(meanAngleDistortion[1] - 1.0, meanAngleDistortion[0] - 1.0);
}

TEST(ParameterizationFilters, PropertiesAreClampedAndPrinted)
{
  vtkNew<vtkRicciFlowCircleDomain> ricci;
  ricci->SetScheme(7);
  EXPECT_EQ(ricci->GetScheme(), vtkRicciFlowCircleDomain::VERTEX_SCALING);
  ricci->SetCurvatureTolerance(-1.0);
  EXPECT_DOUBLE_EQ(ricci->GetCurvatureTolerance(), 1e-14);
  ricci->SetExteriorBoundary(-5);
  EXPECT_EQ(ricci->GetExteriorBoundary(), -1);
  std::ostringstream printed;
  ricci->Print(printed);
  for (const char* name :
    { "Scheme", "CurvatureTolerance", "RoundnessTolerance", "MaximumIterations", "HarmonicInterior",
      "ExteriorBoundary", "OutputFlattened", "TCoordsArrayName", "ConformalFactorArrayName",
      "BoundaryLoopArrayName", "AreaDistortionArrayName", "AngleDistortionArrayName" })
  {
    EXPECT_NE(printed.str().find(name), std::string::npos) << name;
  }

  vtkNew<vtkOMTAreaPreserving> omt;
  omt->SetHoleScale(2, 3.0);
  EXPECT_EQ(omt->GetNumberOfHoleScales(), 3);
  EXPECT_DOUBLE_EQ(omt->GetHoleScale(0), 1.0);
  EXPECT_DOUBLE_EQ(omt->GetHoleScale(2), 3.0);
  omt->SetHoleAreaScale(0.0);
  EXPECT_DOUBLE_EQ(omt->GetHoleAreaScale(), 1e-6);
  std::ostringstream printedOmt;
  omt->Print(printedOmt);
  for (const char* name : { "Tolerance", "MaximumIterations", "HoleAreaScale", "HoleScales",
         "UseImportanceArray", "ConformalTCoordsArrayName" })
  {
    EXPECT_NE(printedOmt.str().find(name), std::string::npos) << name;
  }
}
} // namespace

namespace
{
/// Sets AbortExecute, as ParaView does, at the n-th progress event of a filter
/// whose progress has passed a threshold, and counts the events that follow
/// while work goes on (progress below 1).
class AbortAtProgress : public vtkCommand
{
public:
  static AbortAtProgress* New() { return new AbortAtProgress; }
  void Execute(vtkObject* caller, unsigned long, void* callData) override
  {
    const double progress = *static_cast<double*>(callData);
    if (this->Aborted)
    {
      // The end-of-execution notifications report 1; anything below is work.
      this->EventsAfterAbort += progress < 1.0 ? 1 : 0;
    }
    else if (progress > this->Threshold && ++this->Events >= this->AbortAt)
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
      this->Aborted = true;
      this->ProgressAtAbort = progress;
    }
  }
  double Threshold = 0.0;
  int AbortAt = 1;
  int Events = 0;
  bool Aborted = false;
  double ProgressAtAbort = -1.0;
  int EventsAfterAbort = 0;
};

/// Runs the filter with an abort at the given progress, and checks what
/// ParaView relies on: the run stops at once (the solvers poll the flag at
/// every Newton step through the progress callback), the status says
/// aborted, the output is empty, the input is untouched; then a second run
/// without abort succeeds, so an abort leaves nothing behind.
template <typename Filter>
void ExpectAbortStopsAtOnce(vtkPolyData* input, double threshold)
{
  const double before = Checksum(input);
  vtkNew<Filter> filter;
  vtkNew<MessageCounter> messages;
  filter->AddObserver(vtkCommand::ErrorEvent, messages);
  filter->AddObserver(vtkCommand::WarningEvent, messages);
  vtkNew<AbortAtProgress> abort;
  abort->Threshold = threshold;
  abort->AbortAt = 2;
  const unsigned long tag = filter->AddObserver(vtkCommand::ProgressEvent, abort);
  filter->SetInputData(input);
  filter->Update();
  ASSERT_TRUE(abort->Aborted) << "the filter reported no progress past " << threshold;
  std::cout << "[ figures  ] " << filter->GetClassName() << " aborted at progress "
            << abort->ProgressAtAbort << ", " << abort->EventsAfterAbort
            << " progress events of work after\n";
  EXPECT_EQ(abort->EventsAfterAbort, 0);
  EXPECT_EQ(filter->GetStatus(), vtkParameterizationFilter::StatusAborted)
    << filter->GetStatusMessage();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(Checksum(input), before);

  filter->RemoveObserver(tag);
  filter->SetAbortExecute(0);
  filter->Modified();
  filter->Update();
  EXPECT_EQ(filter->GetStatus(), vtkParameterizationFilter::StatusOk) << filter->GetStatusMessage();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), input->GetNumberOfPoints());
}
} // namespace

TEST(ParameterizationFilters, AbortStopsWithinANewtonStepAndLeavesAnEmptyOutput)
{
  syn::ColonTubeParameters tube;
  tube.Along = 40;
  tube.Around = 32;
  tube.Length = 120.0;
  auto input = omtparam_io::ToPolyData(syn::MakeColonTube(tube));
  // Stage 1 in its Newton steps; the OMT filter on a raw mesh both in its
  // stage 1 (first half of its progress) and in the transport (second half).
  ExpectAbortStopsAtOnce<vtkRicciFlowCircleDomain>(input, 0.0);
  ExpectAbortStopsAtOnce<vtkOMTAreaPreserving>(input, 0.0);
  ExpectAbortStopsAtOnce<vtkOMTAreaPreserving>(input, 0.6);
}
