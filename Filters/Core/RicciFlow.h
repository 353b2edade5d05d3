// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1 of the method (paper §2.1, §3.1; DESIGN.md "Stage 1"): a discrete
// surface Ricci flow maps a genus-0 mesh with one or more boundary loops
// conformally onto a circle domain (the unit disk with round holes).
//
// Algorithm
//  - Metric. CirclePacking (the paper's scheme, eq. 6): vertex circles of
//    radius gamma_i = e^{u_i} meeting at fixed inversive distances eta_ij,
//    l_ij^2 = gamma_i^2 + gamma_j^2 + 2 gamma_i gamma_j eta_ij; the initial radii
//    are the smallest circumradius of the incident faces and eta comes from
//    the input lengths (§3.1 step 1). VertexScaling: discrete conformal
//    equivalence l_ij = e^{(u_i + u_j)/2} l0_ij (Springborn, Schröder, Pinkall
//    2008) on an intrinsic Delaunay triangulation whose flips update l0 by
//    Ptolemy's relation (Gillespie, Springborn, Crane 2021).
//  - Curvature. Angle deficit 2 pi - sum(theta) inside, turning angle
//    pi - sum(theta) on the boundary (eq. 5). Targets: 0 inside; on each loop
//    the turning angles of a polygon with the current boundary edge lengths
//    inscribed in a circle: at a boundary vertex half the sum of the central
//    angles 2 asin(l / 2R) of its two boundary edges, R chosen per loop so
//    that the central angles total 2 pi. They total +2 pi on the exterior loop
//    and -2 pi on each inner loop (Gauss-Bonnet holds), and their fixed point
//    is a loop that is exactly a polygon inscribed in a circle (the paper's
//    length-proportional rule, step 4, is round only up to discretisation).
//  - Ears. An ear is a boundary vertex whose only face is one triangle (two
//    of its sides boundary edges). On an inner loop the ear cannot have all
//    three vertices on the hole's circle and stay positive (the loop turns
//    clockwise round the hole), so there the rule treats the ear's two
//    boundary edges as one chord (its interior edge, never flipped): the
//    circle passes through the other loop vertices, the apex gets the turning
//    angle pi - (its 3-D corner angle) and lies off the circle, inside the
//    hole, and the ear's two other corners are taken off their vertices'
//    targets. Roundness, hole centres and radii are measured without the ear
//    apexes (RicciFlowResult::EarVertices). Ears on the exterior loop stay on
//    the unit circle (counter-clockwise there, so positive).
//  - Newton (eq. 7, 8): Hessian dK/du assembled per triangle by the chain
//    rule through the edge lengths (for the circle packing this is the
//    power-dual-edge weight |e*| / |e| of eq. 7, for vertex scaling the
//    cotangent Laplacian), the additive gauge fixed by pinning vertex 0, sparse
//    LDL^T (SparseCholeskySolver) with the symbolic analysis reused while the
//    triangulation does not change, and the numeric factorization reused while
//    it still cuts the residual a hundredfold per step. Backtracking line
//    search on the residual ||K - Kbar||^2, so every accepted step decreases it.
//    Where the circle packing energy is not convex (obtuse or nested vertex
//    circles make the exact Hessian indefinite) the per-triangle Hessians are
//    projected onto the positive semi-definite cone and the line search asks
//    the energy (integrated by Simpson's rule along the step) to decrease.
//  - Flips. VertexScaling keeps the triangulation Delaunay at every trial
//    point (Ptolemy flips are exact changes of coordinates there).
//    CirclePacking flips an edge to power-Delaunay (new inversive distance
//    from the current length and radii, so the metric is unchanged) when a
//    step would break a triangle inequality.
//  - Outer iterations (§3.1 steps 4-5): once Newton has converged for the
//    current targets, the rule above gives new ones; this fixed-point
//    iteration is accelerated by Anderson mixing (the plain iteration is slow
//    and oscillates in the mode that moves a hole), until each loop, developed
//    from its edge lengths and turning angles, is round to the tolerance.
//  - Layout. Every intrinsic face gets its rotation by a breadth-first walk
//    over the faces, then all positions come from one global least-squares
//    solve of the edge vectors (no error build-up along the walk).
//  - Harmonic interior (RicciFlowOptions::HarmonicInterior). The interior
//    points are then replaced by the harmonic map of the 3-D mesh (cotangent
//    weights) with every boundary point held where the layout put it. For a
//    fixed boundary that is the least-squares conformal map, so the circle
//    domain is kept and the map gets closer to conformal on the original
//    faces: the flow is conformal on its intrinsic (flipped) triangulation,
//    not on the input's. Kept only where it inverts no more faces and lowers
//    the mean corner-angle error (it does on 6 of the 11 real meshes with
//    vertex scaling, e.g. face_alex_3holes 1.38 -> 1.20 degrees). It
//    reproduces linear maps, so a planar input still maps to itself up to a
//    Möbius map.
//  - Normalisation. The exterior loop's fitted circle becomes the unit circle
//    centred at the origin; then the disk automorphism z -> (z - a)/(1 - conj(a) z)
//    that puts the centroid of the vertex images, weighted by the vertices'
//    3-D areas (VertexAreas), at the origin; then the rotation that puts the
//    first vertex of the exterior loop on the positive x axis; finally the
//    exterior vertices are put exactly on the unit circle (a move no larger
//    than the roundness).
//
//  - Tip-centred layout. A long tube closed at one end shrinks exponentially
//    towards its tip (the conformal modulus); once the conformal factor spans
//    more than about 35, faces near the tip are below what a layout off the
//    origin resolves in double precision (CountCollapsedFaces > 0), and no
//    disk automorphism helps (the rings of the tube are nested round the tip:
//    one that enlarges the tip's rings shrinks the open end's). On a disk
//    (one loop) the flow then cuts out the star of the most shrunk vertex, flattens
//    the annulus left into a cylinder (curvature 0 inside and on both loops),
//    lays it out as a strip of period P and maps it by exp(2 pi zeta / P): the
//    tip goes to the origin, the exterior loop to the unit circle, and every
//    position keeps its relative precision however small
//    (RicciFlowResult::CentreVertex; colon_rectosigmoid, radii down to 1e-20:
//    22,485 inverted faces before, none now). The Möbius map is then fixed by
//    the tip instead of the area centroid. Where faces still collapse (several
//    loops), ComputeBijectiveDiskMap (BijectiveDiskMap.h) is the start for
//    the OMT stage.
#ifndef OMTParam_Core_RicciFlow_h
#define OMTParam_Core_RicciFlow_h

#include "OMTStatus.h"
#include "TriangleMesh.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace omtparam
{

enum class ConformalScheme
{
  /// The paper's circle packing metric with fixed inversive distances (eq. 6).
  CirclePacking,
  /// Vertex scaling with intrinsic Delaunay flips (SSP 2008, GSC 2021).
  VertexScaling
};

/// Short stable name of a scheme: "CirclePacking" or "VertexScaling".
const char* ConformalSchemeName(ConformalScheme scheme);

struct RicciFlowOptions
{
  /// Vertex scaling is the default: it converged on every real mesh we have;
  /// the paper's circle packing fails on meshes with badly shaped triangles
  /// (its energy is not convex for obtuse or nested vertex circles).
  ConformalScheme Scheme = ConformalScheme::VertexScaling;
  /// Newton stops when max_i |Kbar_i - K_i| is below this (radians).
  double CurvatureTolerance = 1e-9;
  /// Outer iterations stop when every loop is round to this:
  /// max |distance to the fitted centre - radius| / radius.
  double RoundnessTolerance = 1e-6;
  /// Newton steps in total (over all outer iterations).
  int MaximumNewtonIterations = 200;
  /// Updates of the boundary targets.
  int MaximumOuterIterations = 100;
  /// Index into the boundary loops of the loop that becomes the unit circle;
  /// -1 picks the longest loop in 3-D.
  int ExteriorLoop = -1;
  /// Replace the interior vertices of the layout by the harmonic map of the
  /// 3-D mesh (cotangent weights) with every boundary vertex held where the
  /// flow put it, i.e. the least-squares conformal map for that circle
  /// boundary; kept only if it inverts no more faces and lowers the mean
  /// corner-angle error (RicciFlowResult::HarmonicInterior).
  bool HarmonicInterior = true;
  /// Called with the estimated fraction done in [0, 1] and the phase name;
  /// returning false aborts the solver (StatusCode::Aborted).
  std::function<bool(double fraction, const char* phase)> Progress;
};

struct RicciFlowResult
{
  /// #V by 2 positions in the closed unit disk; the exterior loop lies on the unit circle.
  Eigen::MatrixXd UV;
  /// #V discrete conformal factors u_i of the final metric, scaled so that the
  /// exterior circle has radius 1 before the Möbius normalisation
  /// (CirclePacking: log of the vertex circle radius; VertexScaling:
  /// log of the length scale relative to the input).
  Eigen::VectorXd ConformalFactor;
  /// Index of the exterior loop in the input loops.
  int ExteriorLoop = -1;
  /// Circles fitted to the inner loops, in input order with the exterior loop skipped.
  std::vector<Eigen::Vector2d> HoleCenters;
  std::vector<double> HoleRadii;
  /// Original faces with non-positive signed area in UV (should be 0).
  int InvertedFaces = 0;
  /// Original faces that are inverted or too small for double precision to
  /// resolve their orientation (CountCollapsedFaces): long tubes closed at one
  /// end, see the header comment. InvertedFaces <= CollapsedFaces.
  int CollapsedFaces = 0;
  /// Ear apexes of the inner loops (boundary vertices whose only face is one
  /// triangle with two boundary edges). They lie off their hole's circle, which
  /// passes through the other loop vertices; Roundness, HoleCenters and
  /// HoleRadii are measured on the loops without them.
  std::vector<int> EarVertices;
  /// The vertex put at the origin by the tip-centred layout of a long tube
  /// closed at one end (see the header comment), or -1: the Möbius map is then
  /// fixed by that vertex instead of the area centroid.
  int CentreVertex = -1;
  /// Whether the interior positions are the harmonic ones
  /// (RicciFlowOptions::HarmonicInterior); false: the flow's layout.
  bool HarmonicInterior = false;
  /// Newton steps (linear solves) and numeric factorizations of the Hessian
  /// (a factorization is reused while it still reduces the residual fast).
  int NewtonIterations = 0;
  int Factorizations = 0;
  int OuterIterations = 0;
  int EdgeFlips = 0;
  /// Final max_i |Kbar_i - K_i|.
  double CurvatureError = 0.0;
  /// Largest roundness of a loop in UV (see RicciFlowOptions::RoundnessTolerance).
  double Roundness = 0.0;
  double Seconds = 0.0;
};

/// Conformal map of a poly-annulus onto a circle domain.
///   mesh  #V by 3 positions and #F by 3 counter-clockwise faces; validated
///         (ValidatePolyAnnulus): connected, manifold, oriented, genus 0, every vertex referenced
///   boundaryLoops  the boundary loops with the surface on their left, e.g.
///         MeshTopology::BoundaryLoops(); at least one
///   options  scheme, tolerances, exterior loop, progress callback
///   result  filled on success (its statistics also on NotConverged)
///   returns Ok, InvalidParameter (options or loops do not fit the mesh),
///   NotConverged, NumericalFailure or Aborted
Status ComputeCircleDomainMap(const TriangleMesh& mesh,
  const std::vector<std::vector<int>>& boundaryLoops, const RicciFlowOptions& options,
  RicciFlowResult* result);

/// Least-squares circle through points (algebraic fit refined geometrically).
///   P  #P by 2 points, #P >= 3
///   center, radius  output
void FitCircle(const Eigen::MatrixXd& P, Eigen::Vector2d& center, double& radius);

/// Relative size below which a face counts as collapsed (CountCollapsedFaces).
constexpr double CollapseFactor = 64.0;

/// Faces of a planar map that are inverted or collapsed: twice the signed area
/// at most CollapseFactor * machine epsilon * (largest |position| of its
/// vertices) * (its longest side), i.e. within what rounding of the positions
/// can change. Tiny faces near the origin are resolved, tiny faces far from it
/// are not.
///   UV  #V by 2 positions, F  #F by 3
int CountCollapsedFaces(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F);

/// Roundness of a loop of planar points: max |distance to the fitted centre - radius| / radius.
///   UV  #V by 2 positions, loop  vertex indices
double LoopRoundness(const Eigen::MatrixXd& UV, const std::vector<int>& loop);

} // namespace omtparam

#endif
