// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkParameterizationInput.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkTriangleFilter.h"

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
