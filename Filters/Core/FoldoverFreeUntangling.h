// SPDX-License-Identifier: GPL-3.0-or-later
// Untangling of a planar triangle map by the foldover-free energy of Garanzha,
// Kaporin, Kudryavtseva, Protais, Ray and Sokolov ("Foldover-free maps in 50
// lines of code", ACM TOG 40(4), 2021). Every face f has a positive reference
// triangle R_f; with J_f the Jacobian of the map from R_f to the face's current
// triangle and D_f = det J_f,
//   E = sum_f |R_f| ((1 - theta) |J_f|^2 + theta (D_f^2 + 1)) / chi(D_f, eps),
//   chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2,
// which is finite for every map (chi > 0) and tends to a barrier on inverted
// faces as eps -> 0. The paper's schedule lowers eps after each minimization
// from how far the last one moved and how negative the worst face still is;
// once every face is positive the minimizer stays in the embeddings. Unlike a
// vertex-by-vertex untangler it moves a whole region at once, so it also
// removes folds whose single-vertex kernels are empty.
#ifndef OMTParam_Core_FoldoverFreeUntangling_h
#define OMTParam_Core_FoldoverFreeUntangling_h

#include <Eigen/Core>

#include <vector>

namespace omtparam
{

struct FoldoverFreeOptions
{
  /// Weight of the area term against the shape term (0: shape only, 1: area only).
  double AreaWeight = 0.5;
  /// Minimizations (values of eps) at most.
  int MaximumOuterIterations = 60;
  /// L-BFGS iterations at most per minimization.
  int MaximumInnerIterations = 300;
  /// Return every movable vertex that ends outside the closed unit disk to the
  /// unit circle (an embedding with the exterior loop on it never does).
  bool KeepInsideUnitDisk = true;
};

/// Foldover-free untangling (see the header comment) of the movable vertices.
///   F  #F by 3 counter-clockwise faces
///   referenceEdges  #F by 4 reference triangles, per face the edge vectors
///         (p1 - p0, p2 - p0) of a counter-clockwise triangle: e1x e1y e2x e2y
///   movable  #V flags of the vertices that may move
///   options  see FoldoverFreeOptions
///   UV  #V by 2 map, changed in place only where the result has fewer
///         non-positive faces than the input
/// Returns the number of faces with non-positive signed area afterwards.
int UntangleFoldoverFree(const Eigen::MatrixXi& F, const Eigen::MatrixXd& referenceEdges,
  const std::vector<bool>& movable, const FoldoverFreeOptions& options, Eigen::MatrixXd& UV);

} // namespace omtparam

#endif
