// SPDX-License-Identifier: GPL-3.0-or-later
// Private to the OMTParam VTK module (never wrapped, never installed): the
// bridge between a vtkPolyData and the core's TriangleMesh, shared by both
// filters and the command-line tool.
#ifndef vtkParameterizationInput_h
#define vtkParameterizationInput_h

#include "MeshTopology.h"
#include "MeshValidation.h"
#include "OMTStatus.h"
#include "TriangleMesh.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

struct vtkParameterizationInput
{
  /// The triangles the solvers see, over the points some triangle uses
  /// (unreferenced input points are left out and mapped back as "unused").
  omtparam::TriangleMesh Mesh;
  /// For each Mesh vertex, its input point id.   #V ids
  std::vector<vtkIdType> MeshToInputPoint;
  /// For each input point, its Mesh vertex or -1.   #points ids
  std::vector<int> InputToMeshPoint;
  /// The input itself, or its triangulated copy (same points, same order).
  vtkSmartPointer<vtkPolyData> Triangles;
  /// Topology of Mesh (valid once validation passed).
  std::unique_ptr<omtparam::MeshTopology> Topology;
  /// Boundary loops in Mesh vertex ids, exterior first, then the inner loops
  /// in the order of MeshTopology::BoundaryLoops().
  std::vector<std::vector<int>> Loops;
  /// Index of the exterior loop in MeshTopology::BoundaryLoops().
  int ExteriorLoop = -1;
  omtparam::ValidationReport Report;
  std::vector<std::string> Warnings;
};

/// Converts `input` into `prepared` and validates it. Polygons and strips are
/// triangulated, vertex and line cells ignored; both with a warning.
///   exteriorBoundary  index into the topology's loops, -1 = longest in 3-D
omtparam::Status PrepareParameterizationInput(
  vtkPolyData* input, int exteriorBoundary, vtkParameterizationInput* prepared);

#endif
