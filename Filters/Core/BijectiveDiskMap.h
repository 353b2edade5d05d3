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

/// Start for the transport from a disk map that shrinks exponentially towards
/// the origin (the tip-centred conformal map of a long tube closed at one end,
/// RicciFlowResult::CentreVertex): every point keeps its angle and goes to the
/// radius F(|z|), F^2 being the share of the 3-D area (VertexAreas) inside
/// |z|, every point's area spread evenly over a window of log |z| of width
/// (range of log |z|) / bins round its own value. The sites then get
/// cells of about their target size: from the conformal sites themselves
/// (radii down to 1e-20 on colon_rectosigmoid) the transport cannot start.
/// The exterior loop stays on the unit circle and F is increasing, so the
/// points keep their order along every ray, but faces may turn over: an
/// area-preserving map of a long tube makes its rings annuli thinner than the
/// sagitta of a face's chord (colon_rectosigmoid: 7k of 86k faces). Only the
/// points are used, as sites.
///   mesh  #V by 3, #F by 3; one boundary loop, `exteriorLoop`
///   UV  #V by 2 positions in the closed unit disk, exteriorLoop on the circle
///   startUV  output #V by 2
///   bins  0: the square root of the number of interior points
///   returns Ok, or InvalidParameter (sizes do not match, a point outside the disk)
Status ComputeRadialAreaStart(const TriangleMesh& mesh, const std::vector<int>& exteriorLoop,
  const Eigen::MatrixXd& UV, Eigen::MatrixXd* startUV, int bins = 0);

/// Respaces the angles near the rim of a disk map: the exterior loop's
/// vertices get angles spaced by the 3-D lengths of its edges (the rotation
/// that keeps their mean angle), and every point at a radius r > innerRadius
/// is turned by w(r) times the same monotone, periodic, piecewise-linear map
/// of angles, w rising smoothly from 0 at innerRadius to 1 on the circle.
/// Radii are kept. For the radial area start of a long closed tube: the
/// transport, a gradient map, keeps the sites' angular order, so the final
/// map spaces the open end as the conformal map does (colon_rectosigmoid:
/// gaps 0.005-0.22 rad for 3-D edges within a factor 7.8), and the rings
/// there are thinner than a wide gap's chord sags
/// (Documentation/AlgorithmNotes-OMT.md, "The rim respaced").
///   mesh  #V by 3; exteriorLoop  its vertices in order, running once round
///         the origin in UV
///   innerRadius  in [0, 1)
///   UV  #V by 2 in the closed unit disk, changed in place
///   returns Ok, or InvalidParameter (sizes, innerRadius, a zero-length loop
///   edge, or loop angles that do not turn once round the origin
///   monotonically: UV unchanged)
Status RespaceRimAngles(const TriangleMesh& mesh, const std::vector<int>& exteriorLoop,
  double innerRadius, Eigen::MatrixXd& UV);

/// Where the transport's sites come from.
enum class TransportStartKind
{
  /// The conformal map itself (the paper's sites).
  ConformalMap,
  /// ComputeRadialAreaStart of the conformal map, its rim then respaced
  /// (RespaceRimAngles from radius 0.9): a disk (one loop) whose conformal
  /// map has faces below 1e-24 of their area share (the tip-centred map of a
  /// long closed tube); the measured floor of a map the transport starts
  /// from is 8e-19 (amoeba_annulus).
  RadialAreaStart,
  /// ComputeBijectiveDiskMap with the conformal exterior: the conformal map
  /// collapses faces (CountCollapsedFaces), or has faces below 1e-24 of their
  /// area share and more than one loop.
  BijectiveDiskMap
};

/// "ConformalMap", "RadialAreaStart" or "BijectiveDiskMap".
const char* TransportStartName(TransportStartKind kind);

/// The sites of the transport and the circles of the holes.
struct TransportStart
{
  TransportStartKind Kind = TransportStartKind::ConformalMap;
  /// #V by 2 site positions.
  Eigen::MatrixXd UV;
  /// One per inner loop in input order (the exterior skipped): circles fitted
  /// to the loops (conformal and radial starts) or the virtual centres and the
  /// radii of circles of the holes' polygon areas (bijective start).
  std::vector<Eigen::Vector2d> HoleCenters;
  std::vector<double> HoleRadii;
  /// Of the conformal map: CountCollapsedFaces, and the smallest per-face
  /// area ratio (AreaRatioStatistics::Min, Distortion.h); below 1e-24 the
  /// transport cannot start from these sites.
  int CollapsedFaces = 0;
  double SmallestAreaRatio = 0.0;
};

/// Chooses and computes the sites for the transport from a conformal map
/// (see TransportStartKind), as vtkOMTAreaPreserving and the benchmark do.
///   mesh  validated poly-annulus, loops  boundary loops, exterior  index into loops
///   conformalUV  #V by 2 circle-domain positions
///   returns Ok, or the status of the bijective map
Status ComputeTransportStart(const TriangleMesh& mesh, const std::vector<std::vector<int>>& loops,
  int exterior, const Eigen::MatrixXd& conformalUV, TransportStart* start);

/// Standard deviation over the faces of (2-D area / total 2-D area) /
/// (3-D area / total 3-D area), with signed 2-D areas.
///   V  #V by 3, UV  #V by 2, F  #F by 3
double AreaRatioStandardDeviation(
  const Eigen::MatrixXd& V, const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F);

} // namespace omtparam

#endif
