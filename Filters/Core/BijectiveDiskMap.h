// SPDX-License-Identifier: GPL-3.0-or-later
// A bijective map of a poly-annulus into the unit disk, for the OMT stage to
// start from when the conformal map of stage 1 collapses faces (a long tube
// closed at one end shrinks exponentially towards its tip, below double
// precision; RicciFlowResult::CollapsedFaces).
//
// Algorithm (Tutte 1963; Floater 1997, 2003)
//  - Every inner loop is closed by a virtual centre vertex (a fan of
//    triangles over its edges, the centre at the loop's 3-D centroid), so the
//    surface becomes a disk whose boundary is the exterior loop.
//  - The exterior loop is fixed on the unit circle (at the given positions,
//    or spaced by 3-D arc length); every other vertex, the virtual centres
//    included, is a convex combination of its neighbours with positive
//    weights: Floater's mean-value weights tan(a/2) + tan(b/2) over |e| (the
//    half-angles at both ends in both triangles of the edge, i.e. the
//    mean-value weights symmetrised so that the system is symmetric positive
//    definite and one sparse Cholesky factorization solves it).
//  - Floater's theorem (convex boundary, positive weights) makes the result an
//    embedding of the closed disk: no face inverted, each hole a star-shaped
//    polygon around its virtual centre (returned as the hole centres), every
//    non-exterior vertex strictly inside the unit circle.
//  - Area reweighting (optional, on by default). A harmonic-like embedding of
//    a long tube closed at one end shrinks exponentially along the tube much
//    as the conformal map does. Each pass multiplies the weights of every face
//    by its area ratio (2-D area share over 3-D area share, clamped), so that
//    faces too small in 2-D get weaker springs and expand, in the
//    spirit of Yoshizawa, Belyaev and Seidel's stretch reweighting (2004), and
//    solves again; every pass is still a Tutte embedding with positive
//    weights, hence bijective. The passes stop after three without progress
//    (fewer collapsed faces, or a 1 % smaller spread of the log area ratio);
//    the best embedding is returned.
//  - Precision: the positions are refined against the residual of the
//    convex-combination equations (iterative refinement).
#ifndef OMTParam_Core_BijectiveDiskMap_h
#define OMTParam_Core_BijectiveDiskMap_h

#include "OMTStatus.h"
#include "TriangleMesh.h"

#include <Eigen/Core>

#include <vector>

namespace omtparam
{

struct BijectiveDiskMapOptions
{
  /// Area reweighting passes after the mean-value embedding (0: Floater's map only).
  int ReweightingIterations = 30;
  /// Largest factor by which one pass changes a face's weights.
  double ReweightingClamp = 100.0;
};

struct BijectiveDiskMapStatistics
{
  /// Reweighting passes done, and the pass whose embedding was returned.
  int Iterations = 0;
  int BestIteration = 0;
  /// Of the returned map: faces with non-positive signed area, faces inverted
  /// or too small to resolve (CountCollapsedFaces), and the standard
  /// deviation of the area ratio (2-D area / total 2-D area) / (3-D area /
  /// total 3-D area) over the faces.
  int InvertedFaces = 0;
  int CollapsedFaces = 0;
  double AreaRatioStd = 0.0;
  /// The same figures for the plain mean-value embedding (pass 0).
  int InitialCollapsedFaces = 0;
  double InitialAreaRatioStd = 0.0;
  double Seconds = 0.0;
};

/// Bijective map into the unit disk with the exterior loop on the unit circle.
///   mesh  #V by 3 positions, #F by 3 counter-clockwise faces; a validated
///         poly-annulus (ValidatePolyAnnulus), every vertex referenced
///   loops  boundary loops with the surface on their left, the exterior first
///   exteriorUV  positions of the exterior loop's vertices on (or near) the
///         unit circle, counter-clockwise: loops[0].size() rows in loop order
///         or #V rows (only the exterior loop's rows read); they are projected
///         onto the unit circle. Empty: spaced by 3-D arc length from (1, 0).
///   UV  output #V by 2 positions
///   holeCenters  output, one per inner loop in input order: the position of
///         its virtual centre (the hole is star-shaped around it)
///   options, statistics  optional
///   returns Ok, InvalidParameter (loops or exteriorUV do not fit the mesh),
///   NumericalFailure (the linear solve failed)
Status ComputeBijectiveDiskMap(const TriangleMesh& mesh, const std::vector<std::vector<int>>& loops,
  const Eigen::MatrixXd& exteriorUV, Eigen::MatrixXd* UV, std::vector<Eigen::Vector2d>* holeCenters,
  const BijectiveDiskMapOptions& options = BijectiveDiskMapOptions(),
  BijectiveDiskMapStatistics* statistics = nullptr);

/// Standard deviation over the faces of (2-D area / total 2-D area) /
/// (3-D area / total 3-D area), with signed 2-D areas.
///   V  #V by 3, UV  #V by 2, F  #F by 3
double AreaRatioStandardDeviation(
  const Eigen::MatrixXd& V, const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F);

} // namespace omtparam

#endif
