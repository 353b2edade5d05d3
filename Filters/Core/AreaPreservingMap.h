// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 2 of the method as a mesh map (paper §3.2; DESIGN.md "Stage 2"): the
// circle-domain image of a poly-annulus is turned into an area-preserving
// parameterization by semi-discrete optimal mass transport on the unit disk.
//
// Targets. One Dirac mass per vertex k at its conformal position phi(v_k) with
// mass a * mu_k * importance_k (mu_k = a third of the 3-D area of the faces
// around v_k), one per hole i at its centre p_i with mass b * nu_i * scale_i
// (nu_i = pi r_i^2). Default constants: b = 1, i.e. every hole keeps the share
// of the disk it has in the circle domain (times its scale), and a
// normalises the total to pi. The holes are not part of the surface, so no
// 3-D area can tell their size; the circle domain is the only intrinsic
// reference, and keeping it leaves the hole sizes exactly where the user sets
// them with the scales (scale 2 = twice the conformal hole area). One floor:
// nu_i is at least HoleAreaFloor * (vertices of the loop) * pi / #V, a tenth
// of the disk share of as many average vertices as the loop has. The
// conformal map of a long open tube shrinks its far end far below that
// (colon_descending: 1.4e-8 of it), and a hole that small cannot be enclosed
// by the faces round it without overlaps (it ended with negative area); the
// smallest hole of the other real meshes is 0.27 of it (lion_face_5holes),
// so the floor changes nothing there (AreaPreservingResult::EnlargedHoles).
//
// Map. Interior vertices go to the centroids of their cells (paper). Exterior
// boundary vertices go to the midpoint of the arc of the unit circle that
// their cell owns (radial projection of the centroid if the cell misses the
// circle), so they lie exactly on the unit circle; inner boundary vertices go
// to the midpoint of the power edge their cell shares with the hole's cell,
// so the hole's cell becomes the hole. See the .cxx for the treatment of
// inverted faces.
#ifndef OMTParam_Core_AreaPreservingMap_h
#define OMTParam_Core_AreaPreservingMap_h

#include "OMTStatus.h"
#include "SemiDiscreteOMT.h"
#include "TriangleMesh.h"

#include <Eigen/Core>

#include <vector>

namespace omtparam
{

struct AreaPreservingResult
{
  /// Area-preserving parameterization in the closed unit disk.
  ///   #V by 2
  Eigen::MatrixXd UV;
  /// Per face (2-D area / total 2-D area) / (3-D area / total 3-D area); 1 = preserved.
  ///   #F
  Eigen::VectorXd AreaRatio;
  double AreaRatioMin = 0.0;
  double AreaRatioMax = 0.0;
  double AreaRatioMean = 0.0;
  double AreaRatioStd = 0.0;
  /// Fraction of the faces whose area ratio lies in [0.9, 1.1].
  double FractionWithin10Percent = 0.0;
  /// Faces with non-positive signed 2-D area.
  int InvertedFaces = 0;
  /// The constants of the target measure (see the header comment).
  double VertexMassScale = 0.0; // a
  double HoleMassScale = 1.0;   // b
  /// Target areas of the cells: #V vertex cells then one per hole.
  Eigen::VectorXd TargetAreas;
  /// Holes whose conformal share was raised to the floor (header comment).
  int EnlargedHoles = 0;
  /// Area enclosed by each inner loop in UV, in input order with the exterior loop skipped.
  std::vector<double> HoleAreas;
  /// Smoothness of the hole outlines: the largest turning angle (degrees)
  /// over the inner-loop vertices, and the fraction of them turning by more
  /// than 90 degrees (spikes). 0 without holes.
  double HoleOutlineLargestTurn = 0.0;
  double HoleOutlineSharpTurnFraction = 0.0;
  /// Newton steps, final max relative cell-area error and seconds of the OMT
  /// solve (Iterations: the transport itself; ReferenceIterations: the
  /// reference solve of the bias correction; SolverSeconds: both).
  int Iterations = 0;
  int ReferenceIterations = 0;
  double MaxRelativeAreaError = 0.0;
  double SolverSeconds = 0.0;
  /// Accepted Levenberg-Marquardt steps of the face-area refinement, plus the
  /// projected Newton steps of a map that still misses the area targets
  /// after them (FaceAreaNewton.h; see the .cxx).
  int RefinementSteps = 0;
  /// True when the reference problem of the bias correction did not converge
  /// (extremely compressed conformal maps) and the plain centroids were used.
  bool BiasCorrectionSkipped = false;
  /// Seconds of the whole map (targets, solve, placement, statistics).
  double Seconds = 0.0;
};

/// Smallest hole share, in units of (loop vertices) * pi / #V (header comment).
constexpr double HoleAreaFloor = 0.1;

/// Area-preserving map of a poly-annulus from its circle-domain map.
///   mesh3d  #V by 3 positions, #F by 3 counter-clockwise faces; every vertex referenced
///   conformalUV  #V by 2 circle-domain positions (exterior loop on the unit circle)
///   loops  boundary loops (ordered vertex lists), e.g. MeshTopology::BoundaryLoops()
///   exteriorLoop  index into loops of the loop on the unit circle
///   holeCenters, holeRadii  circles of the inner loops, in loop order with the exterior skipped
///   vertexImportance  #V positive factors of the vertex masses, or empty (all 1)
///   holeScales  one positive factor of the hole mass per inner loop, or empty (all 1)
///   options  OMT tolerance, iteration limit, threads, progress
///   result  output; see AreaPreservingResult
///   correctCentroidBias  true: remove the discretisation bias of the centroid
///         rule measured on a reference problem (see the .cxx); false: the
///         paper's plain centroid rule. Worth its reference solve only
///         without refinement: followed by the face-area refinement, the plain
///         centroids end as good or better on the real meshes (measured in
///         Documentation/AlgorithmNotes-OMT.md), so callers that refine pass false
///   faceAreaRefinementSteps  Levenberg-Marquardt steps at most of the
///         face-area refinement that follows the placement (see the .cxx);
///         0 = none (the placement of the OMT cells alone; the default until
///         the refinement keeps the transport structure, see
///         Documentation/AlgorithmNotes-OMT.md); 10 meets the quality targets
///         on the real meshes. Faces a placement leaves inverted are
///         untangled (1-ring kernel, then the foldover-free energy of
///         FoldoverFreeUntangling.h) whatever this value. With a positive
///         value, a map that still misses the area targets after the
///         refinement gets projected Newton steps (FaceAreaNewton.h).
/// Returns Ok or the failure of the OMT solve (NotConverged states the residual),
/// InvalidParameter for inconsistent arguments (including holes that would
/// cover the whole disk).
Status ComputeAreaPreservingMap(const TriangleMesh& mesh3d, const Eigen::MatrixXd& conformalUV,
  const std::vector<std::vector<int>>& loops, int exteriorLoop,
  const std::vector<Eigen::Vector2d>& holeCenters, const std::vector<double>& holeRadii,
  const Eigen::VectorXd& vertexImportance, const std::vector<double>& holeScales,
  const OMTOptions& options, AreaPreservingResult* result, bool correctCentroidBias = true,
  int faceAreaRefinementSteps = 0);

/// Untangling of inverted faces of a planar map: every free vertex of a
/// non-positive face moves to the point of the unit disk that maximises its
/// lowest distance to the opposite edges of its faces, i.e. into the kernel
/// of its 1-ring when that kernel is not empty. The optimum of this
/// 3-variable linear programme lies where three of the distance constraints
/// are equal, so all triples are tried (valence 20: ~1000 3x3 solves).
/// Gauss-Seidel sweeps; when a sweep removes nothing, the moving region grows
/// by one ring, because a cluster of tangled faces may need its neighbours to
/// make room; after 8 rings grown without a face removed the sweeps stop. A
/// vertex whose kernel is not empty ends inside it; vertices stay in the
/// closed unit disk; a result with more non-positive faces than the input is
/// discarded (UV unchanged).
///   F  #F by 3 counter-clockwise faces
///   fixed  #V flags of vertices that must not move (e.g. the boundary loops)
///   maximumSweeps  sweeps at most
///   UV  #V by 2 map, changed in place
/// Returns the number of faces still with non-positive signed area.
int UntangleInvertedFaces(
  const Eigen::MatrixXi& F, const std::vector<bool>& fixed, int maximumSweeps, Eigen::MatrixXd& UV);

/// Per-face area ratio (2-D area / total 2-D area) / (3-D area / total 3-D area)
/// and its statistics, as reported in AreaPreservingResult (the arithmetic is
/// ComputeAreaRatioStatistics in Distortion.h).
///   V  #V by 2 or 3 reference positions, UV  #V by 2 map, F  #F by 3
void ComputeAreaRatioStatistics(const Eigen::MatrixXd& V, const Eigen::MatrixXd& UV,
  const Eigen::MatrixXi& F, AreaPreservingResult* result);

} // namespace omtparam

#endif
