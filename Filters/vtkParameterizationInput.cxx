// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkParameterizationInput.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkTriangleFilter.h"

#include "Distortion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace
{
std::string Plural(vtkIdType n, const char* one, const char* many)
{
  std::ostringstream s;
  s << n << ' ' << (n == 1 ? one : many);
  return s.str();
}

/// Counts the polygons that are not triangles.
vtkIdType CountNonTrianglePolygons(vtkCellArray* polys)
{
  vtkIdType count = 0;
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    it->GetCurrentCell(npts, pts);
    count += npts != 3 ? 1 : 0;
  }
  return count;
}
} // namespace

omtparam::Status PrepareParameterizationInput(
  vtkPolyData* input, int exteriorBoundary, vtkParameterizationInput* prepared)
{
  using omtparam::Status;
  using omtparam::StatusCode;
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    return Status(StatusCode::EmptyInput,
      "input has no triangles: give a triangle surface with at least one boundary loop");
  }

  // Triangulate polygons and strips (vtkTriangleFilter keeps the points and their order).
  const vtkIdType nonTriangles = CountNonTrianglePolygons(input->GetPolys());
  const vtkIdType strips = input->GetNumberOfStrips();
  const vtkIdType verts = input->GetNumberOfVerts();
  const vtkIdType lines = input->GetNumberOfLines();
  if (nonTriangles > 0 || strips > 0)
  {
    vtkNew<vtkPolyData> shallow;
    shallow->ShallowCopy(input);
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(shallow);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    prepared->Triangles = triangulate->GetOutput();
    prepared->Warnings.push_back(Plural(nonTriangles, "polygon", "polygons") + " and " +
      Plural(strips, "triangle strip", "triangle strips") + " were triangulated");
  }
  else if (verts > 0 || lines > 0)
  {
    // Keep only the triangles; the points stay as they are.
    prepared->Triangles = vtkSmartPointer<vtkPolyData>::New();
    prepared->Triangles->SetPoints(input->GetPoints());
    prepared->Triangles->SetPolys(input->GetPolys());
    prepared->Triangles->GetPointData()->PassData(input->GetPointData());
  }
  else
  {
    prepared->Triangles = input;
  }
  if (verts > 0 || lines > 0)
  {
    prepared->Warnings.push_back(Plural(verts, "vertex cell", "vertex cells") + " and " +
      Plural(lines, "line cell", "line cells") + " were ignored");
  }

  vtkPolyData* triangles = prepared->Triangles;
  const vtkIdType numberOfPoints = triangles->GetNumberOfPoints();
  vtkCellArray* polys = triangles->GetPolys();
  const vtkIdType numberOfFaces = polys->GetNumberOfCells();
  if (numberOfFaces == 0)
  {
    return Status(StatusCode::EmptyInput,
      "input has no triangles (only vertex or line cells): give a triangle surface");
  }
  if (numberOfPoints > VTK_INT_MAX / 2 || numberOfFaces > VTK_INT_MAX / 4)
  {
    return Status(StatusCode::InvalidParameter, "input is too large (more than 2^30 triangles)");
  }

  Eigen::MatrixXd V(numberOfPoints, 3);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double p[3];
    triangles->GetPoint(i, p);
    V.row(i) << p[0], p[1], p[2];
  }
  Eigen::MatrixXi F(numberOfFaces, 3);
  {
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    vtkIdType f = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++f)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      it->GetCurrentCell(npts, pts);
      for (int k = 0; k < 3; ++k)
      {
        // Out-of-range ids are mapped to -1 so that the validator names them.
        F(f, k) = (pts[k] >= 0 && pts[k] < numberOfPoints) ? static_cast<int>(pts[k]) : -1;
      }
    }
  }

  Status status = omtparam::ValidatePolyAnnulus(V, F, &prepared->Report);
  for (const auto& warning : prepared->Report.Warnings)
  {
    prepared->Warnings.push_back(warning);
  }
  if (!status.Ok())
  {
    return status;
  }

  // Compact to the points some triangle uses (the solvers need every vertex
  // referenced), numbered in input order so results do not depend on face order.
  prepared->InputToMeshPoint.assign(numberOfPoints, -1);
  for (vtkIdType f = 0; f < numberOfFaces; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      prepared->InputToMeshPoint[F(f, k)] = 0;
    }
  }
  prepared->MeshToInputPoint.clear();
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    if (prepared->InputToMeshPoint[i] >= 0)
    {
      prepared->InputToMeshPoint[i] = static_cast<int>(prepared->MeshToInputPoint.size());
      prepared->MeshToInputPoint.push_back(i);
    }
  }
  const int numberOfVertices = static_cast<int>(prepared->MeshToInputPoint.size());
  prepared->Mesh.V.resize(numberOfVertices, 3);
  for (int v = 0; v < numberOfVertices; ++v)
  {
    prepared->Mesh.V.row(v) = V.row(prepared->MeshToInputPoint[v]);
  }
  prepared->Mesh.F.resize(numberOfFaces, 3);
  for (vtkIdType f = 0; f < numberOfFaces; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      prepared->Mesh.F(f, k) = prepared->InputToMeshPoint[F(f, k)];
    }
  }

  prepared->Topology = std::make_unique<omtparam::MeshTopology>(numberOfVertices, prepared->Mesh.F);
  const auto& loops = prepared->Topology->BoundaryLoops();
  if (exteriorBoundary >= static_cast<int>(loops.size()))
  {
    std::ostringstream message;
    message << "ExteriorBoundary is " << exteriorBoundary << " but the surface has "
            << Plural(static_cast<vtkIdType>(loops.size()), "boundary loop", "boundary loops")
            << ": use -1 (longest) or 0.." << loops.size() - 1;
    return Status(StatusCode::InvalidParameter, message.str());
  }
  prepared->ExteriorLoop = exteriorBoundary >= 0
    ? exteriorBoundary
    : omtparam::LongestBoundaryLoop(prepared->Mesh.V, loops);
  prepared->Loops.clear();
  prepared->Loops.push_back(loops[prepared->ExteriorLoop]);
  for (int l = 0; l < static_cast<int>(loops.size()); ++l)
  {
    if (l != prepared->ExteriorLoop)
    {
      prepared->Loops.push_back(loops[l]);
    }
  }
  return Status::Success();
}

vtkSmartPointer<vtkDataArray> ScatterToInputPoints(const vtkParameterizationInput& prepared,
  const Eigen::MatrixXd& values, const char* name, double fill)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  const int components = static_cast<int>(values.cols());
  array->SetNumberOfComponents(components);
  const vtkIdType numberOfPoints = static_cast<vtkIdType>(prepared.InputToMeshPoint.size());
  array->SetNumberOfTuples(numberOfPoints);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    const int v = prepared.InputToMeshPoint[i];
    for (int c = 0; c < components; ++c)
    {
      array->SetTypedComponent(i, c, v >= 0 ? values(v, c) : fill);
    }
  }
  return array;
}

void AttachParameterization(const vtkParameterizationInput& prepared, const Eigen::MatrixXd& UV,
  const char* tcoordsName, const char* areaDistortionName, const char* angleDistortionName,
  bool flatten, vtkPolyData* output)
{
  auto tcoords = ScatterToInputPoints(prepared, UV, tcoordsName);
  output->GetPointData()->RemoveArray(tcoordsName);
  output->GetPointData()->SetTCoords(tcoords);

  // Cells of the output are the triangles of prepared.Mesh, in the same order.
  omtparam::DistortionStatistics distortion;
  omtparam::ComputeDistortion(prepared.Mesh.V, UV, prepared.Mesh.F, &distortion);
  const Eigen::VectorXd& area = distortion.Area.AreaRatio;
  const Eigen::VectorXd angle =
    distortion.SigmaMax.array() / distortion.SigmaMin.array().abs().max(1e-300);
  for (const auto& named :
    { std::make_pair(areaDistortionName, &area), std::make_pair(angleDistortionName, &angle) })
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(named.first);
    array->SetNumberOfValues(named.second->size());
    for (Eigen::Index f = 0; f < named.second->size(); ++f)
    {
      // A (nearly) zero-area 3-D face can have an unbounded distortion: it is
      // reported as the largest double, never as Inf or NaN.
      const double value = (*named.second)(f);
      array->SetValue(f, std::isfinite(value) ? value : std::numeric_limits<double>::max());
    }
    output->GetCellData()->RemoveArray(named.first);
    output->GetCellData()->AddArray(array);
  }
  // ParaView colours a new output by its active scalars: show the area distortion.
  output->GetCellData()->SetActiveScalars(areaDistortionName);

  if (flatten)
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(tcoords->GetNumberOfTuples());
    for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
    {
      points->SetPoint(i, tcoords->GetComponent(i, 0), tcoords->GetComponent(i, 1), 0.0);
    }
    output->SetPoints(points);
  }
}

void AddFieldValue(vtkPolyData* output, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  output->GetFieldData()->RemoveArray(name);
  output->GetFieldData()->AddArray(array);
}

std::function<bool(double)> MakeProgressCallback(vtkAlgorithm* algorithm, double begin, double end)
{
  return [algorithm, begin, end](double fraction)
  {
    algorithm->UpdateProgress(begin + (end - begin) * std::min(std::max(fraction, 0.0), 1.0));
    return algorithm->GetAbortExecute() == 0;
  };
}
