// SPDX-License-Identifier: GPL-3.0-or-later
// The input check every filter runs before a solver: is this triangle mesh a
// "poly-annulus" (one connected, consistently oriented, manifold, genus-0
// surface with at least one boundary loop)? Each defect gets its own
// StatusCode and a one-line message with the count and the remedy in VTK terms.
#ifndef OMTParam_Core_MeshValidation_h
#define OMTParam_Core_MeshValidation_h

#include "OMTStatus.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace omtparam
{

/// What the validator learnt about the mesh, filled as far as the checks got.
struct ValidationReport
{
  int NumberOfVertices = 0;             // #V, including unreferenced points
  int NumberOfFaces = 0;                // #F
  bool HasTopology = false;             // true once the topology below was computed
  int NumberOfEdges = 0;                //
  int NumberOfBoundaryLoops = 0;        //
  int NumberOfComponents = 0;           //
  int EulerCharacteristic = 0;          // V - E + F over referenced vertices
  int Genus = 0;                        // see MeshTopology::Genus
  int NumberOfUnreferencedVertices = 0; //
  int NumberOfZeroAreaFaces = 0;        //
  int NumberOfCoincidentVertices = 0;   // points at the same position as an earlier point
  std::vector<std::string> Warnings;    // one line each; defects the solvers tolerate
};

/// Checks that a triangle mesh can be mapped to a circle domain. The checks run
/// in this order and the first failure is returned: empty input, vertex index
/// out of range, non-finite coordinates, faces repeating a vertex, duplicate
/// faces, several connected components, non-manifold edges, non-manifold
/// (pinched) vertices, inconsistent orientation, no boundary, non-zero genus.
/// Unreferenced points, coincident points and zero-area faces are warnings.
///   V  #V by 3 (or 2) vertex positions
///   F  #F by 3 vertex indices
///   report  optional; receives the topology summary and the warnings
///   returns Ok or the first defect with a single-line message
Status ValidatePolyAnnulus(
  const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, ValidationReport* report = nullptr);

} // namespace omtparam

#endif
