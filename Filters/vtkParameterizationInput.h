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

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <functional>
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

/// Attaches a parameterization to `output` (a copy of prepared.Triangles):
/// the TCoords point array (made active), the per-face AreaDistortion and
/// AngleDistortion cell arrays and, when `flatten`, the points (u, v, 0).
/// Points used by no triangle get (0, 0).
///   UV  #V by 2 map of prepared.Mesh's vertices
void AttachParameterization(const vtkParameterizationInput& prepared, const Eigen::MatrixXd& UV,
  const char* tcoordsName, const char* areaDistortionName, const char* angleDistortionName,
  bool flatten, vtkPolyData* output);

/// A point array of the mesh vertices' values, scattered back to the input
/// points (unused points get `fill`).
///   values  #V by k
vtkSmartPointer<vtkDataArray> ScatterToInputPoints(const vtkParameterizationInput& prepared,
  const Eigen::MatrixXd& values, const char* name, double fill = 0.0);

/// A core progress callback that reports `begin + fraction (end - begin)`
/// through the algorithm's UpdateProgress and returns false (abort the
/// solver) once the pipeline asked the algorithm to abort.
std::function<bool(double)> MakeProgressCallback(vtkAlgorithm* algorithm, double begin, double end);

/// Adds a one-value field array (solver statistics).
void AddFieldValue(vtkPolyData* output, const char* name, double value);

/// Converts `input` into `prepared` and validates it. Polygons and strips are
/// triangulated, vertex and line cells ignored; both with a warning.
///   exteriorBoundary  index into the topology's loops, -1 = longest in 3-D
omtparam::Status PrepareParameterizationInput(
  vtkPolyData* input, int exteriorBoundary, vtkParameterizationInput* prepared);

#endif
