// SPDX-License-Identifier: GPL-3.0-or-later
//
// Centroid bias. On an irregular mesh the centroid of a power cell is not where
// the continuous transport sends its site: even for a flat circle domain with
// uniform density (exact answer: the identity) the plain centroid rule moves
// every vertex by ~0.07 h (h = edge length) in a direction set by the local
// mesh irregularity, which gives a per-face area-ratio std of ~0.10 that does
// NOT shrink under refinement (measured: 0.105 at 39k and at 157k faces). We
// therefore solve a second, reference OMT problem on the same sites whose
// masses are the conformal image's own 2-D barycentric areas (answer: the
// identity), take its placement P0 minus the conformal positions y as the
// bias of this mesh, and subtract it mapped by the local Jacobian J_k of the
// map P0 -> P (least squares over the 1-ring): x_k = P_k - J_k (P0_k - y_k).
// Boundary vertices are then snapped back to the unit circle / their hole cell.
// This is exact for the identity problem and cut the std on a paraboloid over
// the disk from 0.105 to 0.009 (39k faces), at the price of one more OMT solve
// (it starts from Voronoi and takes a few Newton steps). Followed by the
// face-area refinement below, the plain centroids end as good or better on
// the real meshes, so the filter corrects the bias only when it does not
// refine (Documentation/AlgorithmNotes-OMT.md).
//
// Per-face areas and inverted faces. Measured on the real meshes (face scans,
// cortex, colon; conformal map by vertex scaling), the bias-corrected centroid
// rule still leaves a per-face area-ratio std of 0.07-0.25 (max 3-8) and tens
// to hundreds of inverted faces. Two causes, both at the scale of single
// faces, which a placement of vertices at cell centroids cannot resolve: (1)
// faces much smaller in 3-D than their neighbours (3 % of the mean area next
// to average ones): their corners sit at centroids of cells sized by the
// neighbouring big faces, so they come out 4-6 times too large; (2) regions
// the conformal map compresses 10^4-fold (nose tips, fingers): a cell there
// spans many site spacings and its centroid ignores the orientation of the
// tiny conformal triangles, which inverts them. Iterating the OMT (the map as
// the new sites, bias correction kept) made both worse (std 0.068 -> 0.21,
// inverted 3 -> 92 on face_alex_3holes: the centroid -> barycentric-area
// response overshoots at the mesh frequency), so it was dropped. Instead the
// OMT placement is refined per face (RefineFaceAreas): a few
// Levenberg-Marquardt steps on the relative face-area residuals with every
// step rejected that would add a non-positive face. The OMT map fixes the
// global, low-frequency part of the transport; the refinement only corrects
// face areas locally, starting from it. Because the targets are positive and
// no step may create a non-positive face, inverted faces are removed, not
// patched: measured 0 inverted faces and std 0.005-0.03 on every real mesh
// on which the OMT converges (Documentation/AlgorithmNotes-OMT.md).
//
// Untangling. Where the placement itself inverts faces (a few on the colon
// segments and the amoeba, where the conformal map compresses a region so
// much that neighbouring sites share one cell's worth of area), the refinement
// cannot turn them, because no step may pass through a zero-area face. Those
// are untangled first (UntangleInvertedFaces: each free vertex of an inverted
// face moves into the kernel of its 1-ring, the region growing ring by ring
// where that kernel is empty), and the refinement then restores the face
// areas around them without inverting anything again. Faces that untangling
// cannot turn, because a whole cluster must move at once, go to the
// foldover-free energy of Garanzha et al. (UntangleFoldoverFree) over the
// rings around them: colon_rectosigmoid's 16 (its rim). On that mesh the
// Gauss-Newton passes then stall short of the quality targets (faces
// collapsed to 1e-8 of their targets near the open end, faces stretched
// 80-fold along the rim); a map that misses a target gets projected Newton
// steps on a barrier energy of the face areas (MinimizeFaceAreaEnergyInHalves,
// FaceAreaNewton.h), which keep the second-order term the Gauss-Newton model
// drops.
//
// Two cores. The refinement's two main passes run in two halves of the disk
// at once, each with the other half frozen, then over a seam band between
// them (RefineFaceAreasInHalves): stage 2 1.35-1.71x faster on the nine
// real meshes that split both passes, the std within -0.004 to +0.0034 of
// the whole-mesh passes.
#include "AreaPreservingMap.h"

#include "Distortion.h"
#include "FaceAreaNewton.h"
#include "FoldoverFreeUntangling.h"
#include "MeshTopology.h"
#include "SparseSolver.h"
#include "Threads.h"

#include <Eigen/SparseCore>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <thread>
#include <utility>

namespace omtparam
{

namespace
{
std::string Format(double value)
{
  std::ostringstream stream;
  stream.precision(4);
  stream << value;
  return stream.str();
}

/// The paper's placement: cell centroids; exterior-loop vertices at the midpoint
/// of their cell's arc of the unit circle; inner-loop vertices at the midpoint
/// of the edge their cell shares with their hole's cell.
///   returns #V by 2
Eigen::MatrixXd PlaceOnCells(const DiskPowerDiagram& diagram, int nv,
  const std::vector<int>& exteriorLoop, const std::vector<int>& holeOfVertex)
{
  Eigen::MatrixXd UV = diagram.CellCentroids.topRows(nv);
  for (int k : exteriorLoop)
  {
    if (diagram.ArcAngles(k) > 0.0)
    {
      UV.row(k) = diagram.ArcMidpoints.row(k);
    }
    else
    {
      UV.row(k) /= UV.row(k).norm();
    }
  }
  for (Eigen::Index e = 0; e < diagram.Edges.rows(); ++e)
  {
    const int i = diagram.Edges(e, 0), j = diagram.Edges(e, 1); // i < j: j may be a hole
    if (i < nv && j >= nv && holeOfVertex[i] == j - nv)
    {
      UV(i, 0) = 0.5 * (diagram.EdgeEndpoints(e, 0) + diagram.EdgeEndpoints(e, 2));
      UV(i, 1) = 0.5 * (diagram.EdgeEndpoints(e, 1) + diagram.EdgeEndpoints(e, 3));
    }
  }
  return UV;
}

/// Puts exterior-loop vertices on the unit circle (radially) and inner-loop
/// vertices on the nearest point of the boundary of their hole's cell.
void SnapBoundary(const DiskPowerDiagram& diagram, int nv, const std::vector<int>& exteriorLoop,
  const std::vector<int>& holeOfVertex, Eigen::MatrixXd& UV)
{
  for (int k : exteriorLoop)
  {
    UV.row(k) /= UV.row(k).norm();
  }
  std::vector<std::vector<Eigen::Index>> holeEdges;
  for (Eigen::Index e = 0; e < diagram.Edges.rows(); ++e)
  {
    const int j = diagram.Edges(e, 1);
    if (j >= nv)
    {
      holeEdges.resize(std::max<std::size_t>(holeEdges.size(), j - nv + 1));
      holeEdges[j - nv].push_back(e);
    }
  }
  for (int k = 0; k < nv; ++k)
  {
    const int h = holeOfVertex[k];
    if (h < 0 || h >= static_cast<int>(holeEdges.size()))
    {
      continue;
    }
    const Eigen::Vector2d p = UV.row(k).transpose();
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector2d nearest = p;
    for (Eigen::Index e : holeEdges[h])
    {
      const Eigen::Vector2d a(diagram.EdgeEndpoints(e, 0), diagram.EdgeEndpoints(e, 1));
      const Eigen::Vector2d b(diagram.EdgeEndpoints(e, 2), diagram.EdgeEndpoints(e, 3));
      const Eigen::Vector2d ab = b - a;
      const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
      const Eigen::Vector2d q = a + t * ab;
      if ((q - p).squaredNorm() < best)
      {
        best = (q - p).squaredNorm();
        nearest = q;
      }
    }
    UV.row(k) = nearest.transpose();
  }
}

/// Neighbours of every vertex in the mesh (each once).
std::vector<std::vector<int>> VertexRings(int nv, const Eigen::MatrixXi& F)
{
  std::vector<std::vector<int>> rings(static_cast<std::size_t>(nv));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      rings[F(f, c)].push_back(F(f, (c + 1) % 3));
      rings[F(f, c)].push_back(F(f, (c + 2) % 3));
    }
  }
  for (auto& ring : rings)
  {
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  }
  return rings;
}

/// The vertices of some faces and of the rings of vertices around them.
///   F  #F by 3, faces  indices into F, vertexRings  VertexRings(#V, F)
///   rings  rings of neighbours added around the faces' vertices
///   returns #V flags
std::vector<bool> FaceNeighbourhood(const Eigen::MatrixXi& F, const std::vector<int>& faces,
  const std::vector<std::vector<int>>& vertexRings, int rings)
{
  std::vector<bool> inside(vertexRings.size(), false);
  std::vector<int> front;
  for (int f : faces)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (!inside[F(f, c)])
      {
        inside[F(f, c)] = true;
        front.push_back(F(f, c));
      }
    }
  }
  for (int ring = 0; ring < rings; ++ring)
  {
    std::vector<int> next;
    for (int v : front)
    {
      for (int w : vertexRings[v])
      {
        if (!inside[w])
        {
          inside[w] = true;
          next.push_back(w);
        }
      }
    }
    front.swap(next);
  }
  return inside;
}

/// Whether a point is a finite point of the closed unit disk (up to rounding).
bool InsideDisk(const Eigen::RowVector2d& p)
{
  const double r = p.norm();
  return std::isfinite(r) && r <= 1.0 + 1e-9;
}

/// Number of rows of UV that are not finite points of the closed unit disk.
int CountOutsideDisk(const Eigen::MatrixXd& UV)
{
  int count = 0;
  for (Eigen::Index v = 0; v < UV.rows(); ++v)
  {
    count += InsideDisk(UV.row(v)) ? 0 : 1;
  }
  return count;
}

/// Rings around the faces still far from their targets that the extra
/// refinement passes move (ComputeAreaPreservingMap).
constexpr int ExtraPassRings = 4;

/// The sliding refinement pass (the second) moves only the vertices within
/// LocalPassRings rings of the faces more than SlidingPassResidual off their
/// targets (relative) and of the faces on a boundary loop; the rest stays
/// where the first pass left it, and the factorizations shrink with the
/// unknowns. Measured against the whole-mesh pass (nested-dissection
/// ordering), one run each: hand_disk 19.9 -> 16.4 s (std 0.0164 -> 0.0167;
/// about three quarters of its vertices move), aphrodite_disk 16.5 -> 13.8 s
/// (0.0036 -> 0.0038). It first applied from 50,000 faces on only, because
/// below that the std ends higher where the second pass lowers many small
/// residuals; measured again (2026-12-18, A B B A, total seconds and std):
/// face_alex_3holes 1.88 -> 1.40 s (0.0010 -> 0.0017), lion_face_5holes 2.93
/// -> 2.19 s (0.0014 -> 0.0023), face_disk 2.95 -> 2.44 s (0.0070 ->
/// 0.0074), colon_caecum 0.63 -> 0.48 s (0.0173 -> 0.0184), brain 1.64 ->
/// 1.51 s (0.0224 both). Every std stays below the goal of 0.02 (target
/// 0.04) and the time is short of its target, so the pass is local on every
/// mesh (Documentation/AlgorithmNotes-OMT.md).
constexpr double SlidingPassResidual = 0.01;
constexpr int LocalPassRings = 3;

/// Weight of the inner-loop smoothness residuals of the refinement (see
/// RefineFaceAreas). The inner-loop vertices move freely, and a loop vertex
/// whose move changes no face area much (one face on the hole, or a motion
/// along its opposite edge) drifted into spikes: before, 27-33 % of the hole
/// vertices of lion_face_5holes and amoeba_annulus turned by more than 90
/// degrees (up to 179), 0.8 % with 0.1. Measured std (before -> 0.1):
/// lion_face_5holes 0.0011 -> 0.0014, face_alex_3holes 0.0009 -> 0.0010,
/// amoeba_annulus 0.0257 -> 0.0246, colon_caecum 0.0082 -> 0.0173; 0.3
/// smoothed more and cost more (caecum 0.0193, lion 0.0024), and the normal
/// component alone left the vertices that double back along the outline.
constexpr double LoopSmoothnessWeight = 0.1;

/// A refinement pass stops after StalledSteps accepted steps in a row that
/// each lowered sum r^2 by less than the fraction StalledStepDecrease and
/// removed no non-positive face: such a pass no longer moves, and its
/// remaining steps are factorizations for nothing. Measured 2026-12-21
/// (factorizations of the refinement, before -> after): colon_caecum's
/// fixed pass lowered sum r^2 by 0.2 % and less per step (30 -> 13, std
/// 0.0153 -> 0.0083: its sliding pass, starting 7 steps earlier, moves
/// 9,517 unknowns instead of 3,389),
/// colon_rectosigmoid's second pass by 0.0 % (58 -> 30, with the dropped
/// second fixed pass); no pass of the other real meshes stalls (of those,
/// amoeba_annulus and colon_descending changed by the dropped pass alone).
constexpr int StalledSteps = 2;
constexpr double StalledStepDecrease = 5e-3;

/// Refinement passes with at least this many movable vertices run in two
/// halves and a seam pass (RefineFaceAreasInHalves). Measured 2026-12-21
/// against the whole-mesh passes (BenchmarkParameterization
/// --split-comparison; AlgorithmNotes-OMT.md, "The refinement in two
/// halves"). Below it the factorizations are cheap and the seam a larger
/// share of the mesh.
constexpr int SplitRefinementVertices = 4000;
/// Nor are passes from a map with more than this fraction of its faces
/// non-positive: the seam, frozen in both halves, then runs through tangles
/// wider than the seam pass reaches. colon_rectosigmoid, whose placement
/// turns 26 % of its faces over, ended with 142 inverted faces instead of 104
/// with its first pass split (its sliding pass, from an embedding but for
/// those faces, splits with no such loss); colon_descending's placement turns
/// 1 % over and splits with none.
constexpr double SplitRefinementTangledFaces = 0.05;

/// Issue 4's quality targets of the per-face area ratio: the Newton phase
/// (below) runs only while a map misses one of them.
constexpr double TargetAreaRatioStd = 0.04;
constexpr double TargetAreaRatioMax = 2.0;
constexpr double TargetFractionWithin10Percent = 0.95;

/// The Newton phase after the extra passes, on an embedding that still misses
/// a target: projected Newton steps on the face areas (MinimizeFaceAreaEnergy,
/// FaceAreaNewton.h), in chunks of NewtonChunkSteps steps on the two halves
/// of the disk at once and NewtonSeamSteps on their seam, the split axis
/// alternating, at most NewtonMaximumChunks chunks, until the map meets the
/// targets with the margin NewtonTargetMargin (std and max at most that
/// fraction of theirs, the share within +-10 % half a percent over: the
/// report takes its ratios against the 3-D areas, the refinement against
/// targets scaled to the exterior polygon). Only colon_rectosigmoid gets
/// there: every other real mesh meets the targets before. Measured on it
/// (CLI, 2026-12-24): the Gauss-Newton polishing passes this replaces ended
/// at std 0.063, max 2.63, 92.1 % within +-10 % in 8.6 s; whole-mesh Newton
/// steps reached the targets after 60 steps (99 ms each, 13.7 s); in halves
/// (chunks 15 + 3) after 5 chunks, 8.7 s (AlgorithmNotes-OMT.md,
/// "Projected Newton").
constexpr int NewtonChunkSteps = 15;
constexpr int NewtonSeamSteps = 3;
constexpr int NewtonMaximumChunks = 8;
constexpr double NewtonTargetMargin = 0.975;

/// What a refinement pass allocates that the next pass can reuse: its
/// factorization (the factor's panels keep their capacity across patterns)
/// and its Gauss-Newton triplets. A new solver and triplet list per pass
/// touched fresh memory each time, and on the development machine a first
/// touch costs ~9 us per 4 KiB page: on amoeba_annulus the factor's panels
/// alone took 4-6 ms of each 7k-unknown analysis, against ~3 ms per numeric
/// factorization. One workspace per thread (RefineFaceAreasInHalves).
struct RefinementWorkspace
{
  SparseCholeskySolver Solver;
  std::vector<Eigen::Triplet<double>> Triplets;
};

/// Flags of the vertices a local refinement pass holds: all but those within
/// `rings` rings of the faces f with moves(f).
///   F  #F by 3, vertexRings  VertexRings(#V, F)
///   returns #V flags (true: frozen)
template <typename FaceTest>
std::vector<bool> FrozenOutsideFaces(const Eigen::MatrixXi& F,
  const std::vector<std::vector<int>>& vertexRings, int rings, const FaceTest& moves)
{
  std::vector<int> faces;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    if (moves(f))
    {
      faces.push_back(static_cast<int>(f));
    }
  }
  std::vector<bool> frozen = FaceNeighbourhood(F, faces, vertexRings, rings);
  frozen.flip();
  return frozen;
}

/// Face-area refinement (see the .cxx header comment): Levenberg-Marquardt on
/// the relative face-area residuals r_f = (A_f(x) - T_f) / T_f, starting from
/// the OMT placement. Exterior-loop vertices stay fixed, or, with
/// slideExteriorLoop, slide along the unit circle (one tangential unknown
/// each, a limited step, then an exact projection); all other vertices,
/// inner-loop ones included, move freely. A step is accepted only if
/// it lowers sum r_f^2 and leaves no more non-positive faces than before, so an
/// embedding stays an embedding and inverted faces can only be removed.
/// Each hole keeps its area as one more residual, weighted as the faces it
/// would hold: w_h (H_h(x) - T_h) / T_h with w_h^2 = T_h / (mean face
/// target). Its gradient couples all vertices of its loop, so it enters the
/// Gauss-Newton matrix as a rank-one term, solved by the Woodbury identity
/// on the sparse factorization of the face part.
///   F  #F by 3, targets  #F positive target areas
///   exteriorLoop  vertices on the unit circle
///   slideExteriorLoop  whether they may move along it
///   holes  inner loops (clockwise), holeTargets  their positive target areas
///   innerLoops  every inner loop, held or free: its outline is kept smooth
///         (LoopSmoothnessWeight)
///   maximumSteps  accepted steps at most
///   ordering  of the sparse factorizations (OMTOptions::RefinementOrdering)
///   workspace  the solver and triplets, reused from the last pass
///   UV  #V by 2, refined in place
///   frozen  #V flags of vertices that must not move, or empty (none)
///   returns the number of accepted steps
int RefineFaceAreas(const Eigen::MatrixXi& F, const Eigen::VectorXd& targets,
  const std::vector<int>& exteriorLoop, bool slideExteriorLoop,
  const std::vector<std::vector<int>>& holes, const std::vector<double>& holeTargets,
  const std::vector<std::vector<int>>& innerLoops, int maximumSteps, SparseOrdering ordering,
  RefinementWorkspace& workspace, Eigen::MatrixXd& UV, const std::vector<bool>& frozen = {})
{
  const int nv = static_cast<int>(UV.rows());
  const Eigen::Index m = F.rows();
  const double meanTarget = targets.mean();
  auto holeWeight = [&](std::size_t h) { return std::sqrt(holeTargets[h] / meanTarget); };
  // w_h r_h; inner loops run clockwise, so the hole's area is minus the loop's.
  auto holeResidual = [&](const Eigen::MatrixXd& X, std::size_t h)
  { return holeWeight(h) * (-LoopSignedArea2D(X, holes[h]) - holeTargets[h]) / holeTargets[h]; };
  // Smoothness of the inner loops: LoopSmoothnessWeight / h times the offset
  // of each loop vertex from the midpoint of its two loop neighbours, h the
  // loop's mean edge length at the start of the pass (so the residuals are
  // linear in the positions).
  std::vector<double> loopWeights;
  for (const std::vector<int>& loop : innerLoops)
  {
    double length = 0.0;
    for (std::size_t t = 0; t < loop.size(); ++t)
    {
      length += (UV.row(loop[(t + 1) % loop.size()]) - UV.row(loop[t])).norm();
    }
    const double h = length / static_cast<double>(std::max<std::size_t>(1, loop.size()));
    loopWeights.push_back(h > 0.0 ? LoopSmoothnessWeight / h : 0.0);
  }
  auto energy = [&](const Eigen::MatrixXd& X, int* nonPositive)
  {
    const Eigen::VectorXd areas = SignedFaceAreas2D(X, F);
    *nonPositive = static_cast<int>((areas.array() <= 0.0).count());
    double sum = ((areas - targets).array() / targets.array()).square().sum();
    for (std::size_t h = 0; h < holes.size(); ++h)
    {
      sum += holeResidual(X, h) * holeResidual(X, h);
    }
    for (std::size_t l = 0; l < innerLoops.size(); ++l)
    {
      const std::vector<int>& loop = innerLoops[l];
      for (std::size_t t = 0; t < loop.size(); ++t)
      {
        const Eigen::RowVector2d midpoint = 0.5 *
          (X.row(loop[(t + loop.size() - 1) % loop.size()]) + X.row(loop[(t + 1) % loop.size()]));
        sum += (loopWeights[l] * (X.row(loop[t]) - midpoint)).squaredNorm();
      }
    }
    return sum;
  };
  SparseCholeskySolver& solver = workspace.Solver;
  solver.SetOrdering(ordering);
  int nonPositive = 0;
  double current = energy(UV, &nonPositive);
  // A step may not move a vertex out of the disk either.
  int outside = CountOutsideDisk(UV);
  // Unknowns: two per free vertex, one per exterior-loop vertex (its motion
  // along the tangent of the unit circle, then projected back). A stiff
  // radial penalty instead would put entries ~1e6 times the largest Hessian
  // entry into the matrix, and the tangential pivot, a difference of such
  // numbers, lost its precision: measured on colon_caecum, an exterior ear
  // face (three vertices on the circle, 94x its area) did not move in 10 steps.
  std::vector<int> column(static_cast<std::size_t>(nv), -1);
  std::vector<bool> onCircle(static_cast<std::size_t>(nv), false);
  for (int k : exteriorLoop)
  {
    onCircle[k] = true;
  }
  // Vertices without unknowns: the exterior loop unless it slides, and the frozen ones.
  std::vector<bool> fixed(static_cast<std::size_t>(nv), false);
  int unknowns = 0;
  for (int k = 0; k < nv; ++k)
  {
    fixed[k] = (onCircle[k] && !slideExteriorLoop) || (!frozen.empty() && frozen[k]);
    column[k] = unknowns;
    unknowns += fixed[k] ? 0 : (onCircle[k] ? 1 : 2);
  }
  if (unknowns == 0)
  {
    return 0; // nothing may move (a half of a split pass can be all frozen)
  }
  double lambda = 1e-3;
  int accepted = 0;
  std::vector<Eigen::Triplet<double>>& triplets = workspace.Triplets;
  // The Gauss-Newton matrix has the same pattern at every step of the pass
  // (every face pair enters, zero or not), so the first step's triplets fix
  // it and where each entry goes; later steps add their products straight
  // into those places, in the triplets' order (the sums setFromTriplets
  // would form, bit for bit), instead of listing and sorting ~15 triplets
  // per face again. The diagonal, rewritten per damping attempt, is the first
  // entry of each column of the lower triangle.
  Eigen::SparseMatrix<double> H;
  std::vector<int> slots;                // off-diagonal triplet k -> its entry in H's values
  std::vector<double> offDiagonalValues; // H's values without the diagonal terms
  bool patternKnown = false;
  std::size_t entry = 0; // the next triplet's number in this step
  // Accepted steps in a row that lowered sum r^2 by less than StalledStepDecrease.
  int stalledSteps = 0;
  for (int step = 0; step < maximumSteps && current > 0.0 && stalledSteps < StalledSteps; ++step)
  {
    // Gauss-Newton system J^T J dx = -J^T r, lower triangle.
    const Eigen::VectorXd areas = SignedFaceAreas2D(UV, F);
    Eigen::MatrixXd tangent = Eigen::MatrixXd::Zero(nv, 2);
    for (int k : exteriorLoop)
    {
      tangent.row(k) << -UV(k, 1), UV(k, 0);
      tangent.row(k).normalize();
    }
    triplets.clear();
    if (!patternKnown)
    {
      triplets.reserve(static_cast<std::size_t>(m) * 21 + static_cast<std::size_t>(unknowns));
    }
    else
    {
      std::fill(offDiagonalValues.begin(), offDiagonalValues.end(), 0.0);
    }
    entry = 0;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(unknowns);
    Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(unknowns);
    // One residual row g (on the unknowns index) into J^T J (lower triangle) and -J^T r.
    auto addRow = [&](const double* g, const int* index, int count, double residual)
    {
      for (int a = 0; a < count; ++a)
      {
        rhs(index[a]) -= g[a] * residual;
        diagonal(index[a]) += g[a] * g[a];
        for (int b = 0; b < count; ++b)
        {
          if (index[a] > index[b])
          {
            if (patternKnown)
            {
              if (entry < slots.size())
              {
                offDiagonalValues[static_cast<std::size_t>(slots[entry])] += g[a] * g[b];
              }
              ++entry;
            }
            else
            {
              triplets.emplace_back(index[a], index[b], g[a] * g[b]);
            }
          }
        }
      }
    };
    for (Eigen::Index f = 0; f < m; ++f)
    {
      const double residual = (areas(f) - targets(f)) / targets(f);
      double g[6];
      int index[6];
      int count = 0;
      for (int c = 0; c < 3; ++c)
      {
        const int v = F(f, c), next = F(f, (c + 1) % 3), previous = F(f, (c + 2) % 3);
        const double gx = 0.5 * (UV(next, 1) - UV(previous, 1)) / targets(f);
        const double gy = 0.5 * (UV(previous, 0) - UV(next, 0)) / targets(f);
        if (fixed[v])
        {
          continue;
        }
        if (onCircle[v])
        {
          g[count] = gx * tangent(v, 0) + gy * tangent(v, 1);
          index[count++] = column[v];
        }
        else
        {
          g[count] = gx;
          index[count++] = column[v];
          g[count] = gy;
          index[count++] = column[v] + 1;
        }
      }
      addRow(g, index, count, residual);
    }
    // Inner-loop smoothness rows, x and y apart: coefficients w, -w/2, -w/2
    // on the vertex and its two loop neighbours.
    for (std::size_t l = 0; l < innerLoops.size(); ++l)
    {
      const std::vector<int>& loop = innerLoops[l];
      const double w = loopWeights[l];
      for (std::size_t t = 0; t < loop.size(); ++t)
      {
        const int vertices[3] = { loop[t], loop[(t + loop.size() - 1) % loop.size()],
          loop[(t + 1) % loop.size()] };
        const double coefficients[3] = { w, -0.5 * w, -0.5 * w };
        for (int d = 0; d < 2; ++d)
        {
          double residual = 0.0;
          double g[3];
          int index[3];
          int count = 0;
          for (int c = 0; c < 3; ++c)
          {
            const int v = vertices[c];
            residual += coefficients[c] * UV(v, d);
            if (!fixed[v] && !onCircle[v])
            {
              g[count] = coefficients[c];
              index[count++] = column[v] + d;
            }
          }
          addRow(g, index, count, residual);
        }
      }
    }
    // Hole rows g_h (one column each): d(w_h r_h)/d(unknowns). Their G G^T
    // stays out of the sparse matrix (Woodbury below), but not out of the damping.
    Eigen::VectorXd holeDiagonal = Eigen::VectorXd::Zero(unknowns);
    Eigen::MatrixXd holeGradients =
      Eigen::MatrixXd::Zero(unknowns, static_cast<Eigen::Index>(holes.size()));
    for (std::size_t h = 0; h < holes.size(); ++h)
    {
      const std::vector<int>& loop = holes[h];
      const double w = holeWeight(h) / holeTargets[h];
      const double residual = holeResidual(UV, h);
      for (std::size_t t = 0; t < loop.size(); ++t)
      {
        const int v = loop[t];
        const int next = loop[(t + 1) % loop.size()];
        const int previous = loop[(t + loop.size() - 1) % loop.size()];
        if (onCircle[v] || fixed[v])
        {
          continue; // no unknowns, or on the unit circle (no inner loop is; kept safe)
        }
        // d(-A)/dx_v and d(-A)/dy_v of the shoelace area A.
        const double gx = -0.5 * (UV(next, 1) - UV(previous, 1)) * w;
        const double gy = -0.5 * (UV(previous, 0) - UV(next, 0)) * w;
        holeGradients(column[v], static_cast<Eigen::Index>(h)) += gx;
        holeGradients(column[v] + 1, static_cast<Eigen::Index>(h)) += gy;
      }
      rhs -= holeGradients.col(static_cast<Eigen::Index>(h)) * residual;
      holeDiagonal += holeGradients.col(static_cast<Eigen::Index>(h)).cwiseAbs2();
    }
    const double scale = (diagonal + holeDiagonal).maxCoeff();
    // A circle vertex moves at most a quarter of the way to its nearer loop
    // neighbour per step: unlimited, the first Gauss-Newton steps slid the
    // exterior loop far and the refinement ended in a worse state (measured
    // std 0.030 -> 0.143 on brain_fsaverage5; with the limit 0.029).
    Eigen::VectorXd gaps = Eigen::VectorXd::Zero(nv);
    for (std::size_t i = 0; slideExteriorLoop && i < exteriorLoop.size(); ++i)
    {
      const int k = exteriorLoop[i];
      const int before = exteriorLoop[(i + exteriorLoop.size() - 1) % exteriorLoop.size()];
      const int after = exteriorLoop[(i + 1) % exteriorLoop.size()];
      gaps(k) = std::min((UV.row(k) - UV.row(before)).norm(), (UV.row(k) - UV.row(after)).norm());
    }
    if (!patternKnown)
    {
      // The pattern: the off-diagonal triplets and the diagonal.
      const std::size_t offDiagonal = triplets.size();
      for (int i = 0; i < unknowns; ++i)
      {
        triplets.emplace_back(i, i, 0.0);
      }
      H.resize(unknowns, unknowns);
      H.setFromTriplets(triplets.begin(), triplets.end());
      H.makeCompressed();
      // Each triplet's place in H's values, column by column through a map
      // from row to place (a binary search per triplet was ~1 % of
      // colon_splenic's run): the triplets bucketed by column first.
      std::vector<int> bucketStart(static_cast<std::size_t>(unknowns) + 1, 0);
      for (std::size_t k = 0; k < offDiagonal; ++k)
      {
        ++bucketStart[static_cast<std::size_t>(triplets[k].col()) + 1];
      }
      std::partial_sum(bucketStart.begin(), bucketStart.end(), bucketStart.begin());
      std::vector<int> byColumn(offDiagonal);
      {
        std::vector<int> next(bucketStart.begin(), bucketStart.end() - 1);
        for (std::size_t k = 0; k < offDiagonal; ++k)
        {
          byColumn[static_cast<std::size_t>(next[static_cast<std::size_t>(triplets[k].col())]++)] =
            static_cast<int>(k);
        }
      }
      slots.resize(offDiagonal);
      std::vector<int> place(static_cast<std::size_t>(unknowns));
      for (int c = 0; c < unknowns; ++c)
      {
        for (int p = H.outerIndexPtr()[c]; p < H.outerIndexPtr()[c + 1]; ++p)
        {
          place[static_cast<std::size_t>(H.innerIndexPtr()[p])] = p;
        }
        for (int b = bucketStart[static_cast<std::size_t>(c)];
             b < bucketStart[static_cast<std::size_t>(c) + 1]; ++b)
        {
          const std::size_t k = static_cast<std::size_t>(byColumn[static_cast<std::size_t>(b)]);
          slots[k] = place[static_cast<std::size_t>(triplets[k].row())];
        }
      }
      offDiagonalValues.assign(static_cast<std::size_t>(H.nonZeros()), 0.0);
      for (std::size_t k = 0; k < offDiagonal; ++k)
      {
        offDiagonalValues[static_cast<std::size_t>(slots[k])] += triplets[k].value();
      }
      patternKnown = true;
      entry = offDiagonal;
    }
    if (entry != slots.size())
    {
      break; // cannot happen (the pattern is fixed for the pass); end it rather than misassemble
    }
    std::vector<double> hold(static_cast<std::size_t>(nv), 1.0);
    // Folds are held back only on an embedding: with inverted faces the held
    // steps untangle less (amoeba_annulus ended with 2 inverted faces instead
    // of 0). Vertices leaving the disk are held back always: unheld, one such
    // vertex refused every fraction of a step that lowered sum r^2 by half
    // (colon_descending, whose placement inverts 350 faces: 21
    // factorizations for 10 steps), and holding them took
    // colon_rectosigmoid from 1,359 inverted faces to 104
    // (AlgorithmNotes-OMT.md).
    const bool holdFolds = nonPositive == 0;
    bool improved = false;
    for (int attempt = 0; attempt < 12 && !improved; ++attempt)
    {
      std::copy(offDiagonalValues.begin(), offDiagonalValues.end(), H.valuePtr());
      for (int i = 0; i < unknowns; ++i)
      {
        H.valuePtr()[H.outerIndexPtr()[i]] =
          diagonal(i) + lambda * (diagonal(i) + holeDiagonal(i)) + 1e-12 * scale;
      }
      if (!solver.Factorize(H).Ok())
      {
        lambda *= 4.0;
        continue;
      }
      // (M + G G^T)^-1 b = z - U (I + G^T U)^-1 G^T z with M z = b, M U = G.
      const Eigen::Index k = holeGradients.cols();
      Eigen::MatrixXd columns(unknowns, 1 + k);
      columns.col(0) = rhs;
      columns.rightCols(k) = holeGradients;
      const Eigen::MatrixXd solved = solver.Solve(columns);
      Eigen::VectorXd dx = solved.col(0);
      if (k > 0)
      {
        const Eigen::MatrixXd U = solved.rightCols(k);
        const Eigen::MatrixXd capacitance =
          Eigen::MatrixXd::Identity(k, k) + holeGradients.transpose() * U;
        dx -= U * capacitance.ldlt().solve(holeGradients.transpose() * dx);
      }
      // The step, then down to 1/32 of it on the same factorization, before
      // the damping is raised (a new factorization): a rejected full step is
      // mostly one that folds a face or overshoots, which a shorter one on
      // the same direction avoids. Raising the damping instead turned the
      // direction towards steepest descent, and the refinement stalled in
      // front of near-folds: measured with the halvings, amoeba_annulus std
      // 0.090 -> 0.026 (max 7.1 -> 1.5), colon_descending 29 -> 0 inverted
      // faces (std 0.69 -> 0.054), and stage 2 25-60 % faster (fewer
      // factorizations) on the other real meshes at equal or lower std.
      for (int halving = 0; halving < 6 && !improved; ++halving)
      {
        const double fraction = std::ldexp(1.0, -halving);
        // Vertices whose move would fold a face (or leave the disk) are held
        // back, each by its own factor, while the rest of the step goes on:
        // one near-fold used to block the whole step at every length and
        // damping (colon_descending: sum r^2 106 -> 65 refused for one face).
        std::fill(hold.begin(), hold.end(), 1.0);
        Eigen::MatrixXd trial;
        for (int pass = 0; pass < 8; ++pass)
        {
          trial = UV;
          for (int k = 0; k < nv; ++k)
          {
            const double factor = fraction * hold[static_cast<std::size_t>(k)];
            if (fixed[k])
            {
              continue;
            }
            if (onCircle[k])
            {
              const double limit = 0.25 * gaps(k);
              trial.row(k) += std::clamp(factor * dx(column[k]), -limit, limit) * tangent.row(k);
              trial.row(k) /= trial.row(k).norm();
            }
            else
            {
              trial(k, 0) += factor * dx(column[k]);
              trial(k, 1) += factor * dx(column[k] + 1);
            }
          }
          const Eigen::VectorXd trialAreas = SignedFaceAreas2D(trial, F);
          bool held = false;
          for (Eigen::Index f = 0; holdFolds && f < m; ++f)
          {
            if (trialAreas(f) <= 0.0 && areas(f) > 0.0)
            {
              for (int c = 0; c < 3; ++c)
              {
                hold[static_cast<std::size_t>(F(f, c))] *= 0.25;
              }
              held = true;
            }
          }
          for (int k = 0; k < nv; ++k)
          {
            if (!InsideDisk(trial.row(k)) && InsideDisk(UV.row(k)))
            {
              hold[static_cast<std::size_t>(k)] *= 0.25;
              held = true;
            }
          }
          if (!held)
          {
            break;
          }
        }
        int trialNonPositive = 0;
        const double trialEnergy = energy(trial, &trialNonPositive);
        const int trialOutside = CountOutsideDisk(trial);
        if (trialEnergy < current && trialNonPositive <= nonPositive && trialOutside <= outside)
        {
          improved = true;
          UV.swap(trial);
          stalledSteps = trialEnergy > (1.0 - StalledStepDecrease) * current &&
              trialNonPositive == nonPositive && trialOutside == outside
            ? stalledSteps + 1
            : 0;
          current = trialEnergy;
          nonPositive = trialNonPositive;
          outside = trialOutside;
          if (halving == 0)
          {
            lambda = std::max(1e-6, lambda / 3.0);
          }
          ++accepted;
        }
      }
      if (!improved)
      {
        lambda *= 4.0;
      }
    }
    if (!improved)
    {
      break;
    }
  }
  return accepted;
}

/// The two halves of a split pass and its seam (RefineFaceAreasInHalves).
struct DiskHalves
{
  /// Per half, #V flags of the vertices it holds: the other half's, the
  /// seam's and those the whole pass holds.
  std::vector<bool> FrozenInHalf[2];
  /// #V flags of the vertices the seam pass holds: all but the movable ones
  /// within LocalPassRings rings of the seam.
  std::vector<bool> FrozenOutsideSeam;
};

/// Splits the movable vertices at the median of their coordinate `axis`;
/// each inner loop goes wholly into the half of its centroid. The seam is
/// every vertex of the lower half with a neighbour in the upper one, so no
/// face has movable vertices in both halves.
///   F  #F by 3, UV  #V by 2, axis  0 or 1
///   movable  v -> whether v may move in the whole pass
///   innerLoops  every inner loop, vertexRings  VertexRings(#V, F)
DiskHalves SplitDiskInHalves(const Eigen::MatrixXi& F, const Eigen::MatrixXd& UV, int axis,
  const std::function<bool(int)>& movable, const std::vector<std::vector<int>>& innerLoops,
  const std::vector<std::vector<int>>& vertexRings)
{
  const int nv = static_cast<int>(UV.rows());
  DiskHalves halves;
  std::vector<double> coordinates;
  for (int v = 0; v < nv; ++v)
  {
    if (movable(v))
    {
      coordinates.push_back(UV(v, axis));
    }
  }
  const auto middle = coordinates.begin() + static_cast<std::ptrdiff_t>(coordinates.size() / 2);
  std::nth_element(coordinates.begin(), middle, coordinates.end());
  const double median = *middle;
  std::vector<int> half(static_cast<std::size_t>(nv));
  for (int v = 0; v < nv; ++v)
  {
    half[static_cast<std::size_t>(v)] = UV(v, axis) < median ? 0 : 1;
  }
  for (const std::vector<int>& loop : innerLoops)
  {
    double sum = 0.0;
    for (int v : loop)
    {
      sum += UV(v, axis);
    }
    const int loopHalf = sum < median * static_cast<double>(loop.size()) ? 0 : 1;
    for (int v : loop)
    {
      half[static_cast<std::size_t>(v)] = loopHalf;
    }
  }
  std::vector<bool> seam(static_cast<std::size_t>(nv), false);
  for (int v = 0; v < nv; ++v)
  {
    if (half[static_cast<std::size_t>(v)] != 0)
    {
      continue;
    }
    for (int u : vertexRings[static_cast<std::size_t>(v)])
    {
      seam[static_cast<std::size_t>(v)] =
        seam[static_cast<std::size_t>(v)] || half[static_cast<std::size_t>(u)] == 1;
    }
  }
  for (int h = 0; h < 2; ++h)
  {
    halves.FrozenInHalf[h].resize(static_cast<std::size_t>(nv));
    for (int v = 0; v < nv; ++v)
    {
      halves.FrozenInHalf[h][static_cast<std::size_t>(v)] =
        !movable(v) || half[static_cast<std::size_t>(v)] != h || seam[static_cast<std::size_t>(v)];
    }
  }
  halves.FrozenOutsideSeam = FrozenOutsideFaces(F, vertexRings, LocalPassRings,
    [&](Eigen::Index f)
    {
      return seam[static_cast<std::size_t>(F(f, 0))] || seam[static_cast<std::size_t>(F(f, 1))] ||
        seam[static_cast<std::size_t>(F(f, 2))];
    });
  for (int v = 0; v < nv; ++v)
  {
    halves.FrozenOutsideSeam[static_cast<std::size_t>(v)] =
      halves.FrozenOutsideSeam[static_cast<std::size_t>(v)] || !movable(v);
  }
  return halves;
}

/// A refinement pass (RefineFaceAreas) in three parts: the two halves of the
/// disk on either side of the median of coordinate `axis`, concurrently on
/// two threads, each with the other half and the seam between them frozen,
/// then one pass over the vertices within LocalPassRings rings of the seam.
/// No face has movable vertices in both halves (the seam is every vertex of
/// the lower half with a neighbour in the upper one), so the two results
/// merge exactly: each face keeps the area its half gave it, and a face its
/// half did not fold is not folded in the merged map either. Each half
/// factorizes about a third of the flops of the whole pass (nested dissection
/// of a planar graph grows as n^1.5), and both run at once. Each inner loop
/// goes wholly into the half of its centroid, since its hole-area residual
/// couples all of its vertices. Passes with fewer than
/// SplitRefinementVertices movable vertices, or from a map with more than
/// SplitRefinementTangledFaces of its faces non-positive, are one whole pass
/// (see there).
///   axis  0 or 1: the coordinate whose median divides the halves (the
///         sliding pass splits along the other axis than the fixed one, so the
///         first seam lies inside a half of the second)
///   options  RefinementOrdering; SplitRefinement (false: one whole pass);
///         NumberOfThreads (1: the halves one after the other, with the same
///         result)
///   vertexRings  VertexRings(#V, F)
///   workspaces  one per half (the first also for the seam or whole pass)
///   other arguments as RefineFaceAreas
///   returns the accepted steps of the longer half plus those of the seam pass
int RefineFaceAreasInHalves(const Eigen::MatrixXi& F, const Eigen::VectorXd& targets,
  const std::vector<int>& exteriorLoop, bool slideExteriorLoop,
  const std::vector<std::vector<int>>& holes, const std::vector<double>& holeTargets,
  const std::vector<std::vector<int>>& innerLoops, int maximumSteps, const OMTOptions& options,
  const std::vector<std::vector<int>>& vertexRings, int axis,
  std::array<RefinementWorkspace, 2>& workspaces, Eigen::MatrixXd& UV,
  const std::vector<bool>& frozen = {})
{
  const SparseOrdering ordering = options.RefinementOrdering;
  const int nv = static_cast<int>(UV.rows());
  auto movable = [&](int v) { return frozen.empty() || !frozen[static_cast<std::size_t>(v)]; };
  const int movableVertices =
    frozen.empty() ? nv : static_cast<int>(std::count(frozen.begin(), frozen.end(), false));
  // The face areas are counted only for a pass that could split.
  if (!options.SplitRefinement || movableVertices < SplitRefinementVertices ||
    static_cast<double>((SignedFaceAreas2D(UV, F).array() <= 0.0).count()) >
      SplitRefinementTangledFaces * static_cast<double>(F.rows()))
  {
    return RefineFaceAreas(F, targets, exteriorLoop, slideExteriorLoop, holes, holeTargets,
      innerLoops, maximumSteps, ordering, workspaces[0], UV, frozen);
  }
  const DiskHalves halves = SplitDiskInHalves(F, UV, axis, movable, innerLoops, vertexRings);
  Eigen::MatrixXd halfUV[2] = { UV, UV };
  int steps[2] = { 0, 0 };
  auto refineHalf = [&](int h)
  {
    steps[h] = RefineFaceAreas(F, targets, exteriorLoop, slideExteriorLoop, holes, holeTargets,
      innerLoops, maximumSteps, ordering, workspaces[static_cast<std::size_t>(h)], halfUV[h],
      halves.FrozenInHalf[h]);
  };
  RunPair(
    options.NumberOfThreads != 1 && HardwareThreads() > 1, [&]() { refineHalf(0); },
    [&]() { refineHalf(1); });
  for (int v = 0; v < nv; ++v)
  {
    for (int h = 0; h < 2; ++h)
    {
      if (!halves.FrozenInHalf[h][static_cast<std::size_t>(v)])
      {
        UV.row(v) = halfUV[h].row(v);
      }
    }
  }
  return std::max(steps[0], steps[1]) +
    RefineFaceAreas(F, targets, exteriorLoop, slideExteriorLoop, holes, holeTargets, innerLoops,
      maximumSteps, ordering, workspaces[0], UV, halves.FrozenOutsideSeam);
}

/// Whether a map meets the area targets (TargetAreaRatioStd and the others)
/// with a margin: std and max at most `margin` of theirs, the share within
/// +-10 % (1 - margin) / 5 over; the ratios taken against `targets`.
bool MeetsAreaTargets(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F,
  const Eigen::VectorXd& targets, double margin)
{
  AreaRatioStatistics ratios;
  ratios.AreaRatio = (SignedFaceAreas2D(UV, F).array() / targets.array()).matrix();
  SummarizeAreaRatios(&ratios);
  return ratios.Min > 0.0 && ratios.Std <= margin * TargetAreaRatioStd &&
    ratios.Max <= margin * TargetAreaRatioMax &&
    ratios.FractionWithin10Percent >= TargetFractionWithin10Percent + 0.2 * (1.0 - margin);
}

/// The Newton phase (NewtonChunkSteps): projected Newton on the face areas of
/// an embedding that misses the area targets, in chunks of the two halves at
/// once (SplitDiskInHalves, the axis alternating) and their seam. Each half
/// factorizes a third of the flops of the whole (as in
/// RefineFaceAreasInHalves); measured on colon_rectosigmoid, the halves
/// reach the targets in 3.1 s where whole-mesh steps took 5.9 s.
///   F  #F by 3, targets  #F, movable and onCircle  #V flags (MinimizeFaceAreaEnergy)
///   innerLoops  every inner loop, vertexRings  VertexRings(#V, F)
///   options  NumberOfThreads (1: the halves one after the other, same result)
///   UV  #V by 2 embedding, refined in place
///   returns the Newton steps (the longer half's plus the seam's, per chunk)
int MinimizeFaceAreaEnergyInHalves(const Eigen::MatrixXi& F, const Eigen::VectorXd& targets,
  const std::vector<bool>& movable, const std::vector<bool>& onCircle,
  const std::vector<std::vector<int>>& innerLoops, const std::vector<std::vector<int>>& vertexRings,
  const OMTOptions& options, Eigen::MatrixXd& UV)
{
  const int nv = static_cast<int>(UV.rows());
  auto done = [&](const Eigen::MatrixXd& X)
  { return MeetsAreaTargets(X, F, targets, NewtonTargetMargin); };
  if ((SignedFaceAreas2D(UV, F).array() <= 0.0).any() || done(UV))
  {
    return 0;
  }
  FaceAreaNewtonOptions halfOptions;
  halfOptions.MaximumIterations = NewtonChunkSteps;
  FaceAreaNewtonOptions seamOptions = halfOptions;
  seamOptions.MaximumIterations = NewtonSeamSteps;
  int steps = 0;
  for (int chunk = 0; chunk < NewtonMaximumChunks; ++chunk)
  {
    const DiskHalves halves = SplitDiskInHalves(
      F, UV, chunk % 2,
      [&](int v) { return static_cast<bool>(movable[static_cast<std::size_t>(v)]); }, innerLoops,
      vertexRings);
    Eigen::MatrixXd halfUV[2] = { UV, UV };
    FaceAreaNewtonResult halfResults[2];
    auto minimizeHalf = [&](int h)
    {
      std::vector<bool> halfMovable(halves.FrozenInHalf[h]);
      halfMovable.flip();
      halfResults[h] =
        MinimizeFaceAreaEnergy(F, targets, halfMovable, onCircle, halfOptions, halfUV[h]);
    };
    RunPair(
      options.NumberOfThreads != 1 && HardwareThreads() > 1, [&]() { minimizeHalf(0); },
      [&]() { minimizeHalf(1); });
    // No face has movable vertices in both halves: each keeps its half's area.
    for (int v = 0; v < nv; ++v)
    {
      for (int h = 0; h < 2; ++h)
      {
        if (!halves.FrozenInHalf[h][static_cast<std::size_t>(v)])
        {
          UV.row(v) = halfUV[h].row(v);
        }
      }
    }
    std::vector<bool> seamMovable(halves.FrozenOutsideSeam);
    seamMovable.flip();
    const FaceAreaNewtonResult seam =
      MinimizeFaceAreaEnergy(F, targets, seamMovable, onCircle, seamOptions, UV, done);
    steps += std::max(halfResults[0].Iterations, halfResults[1].Iterations) + seam.Iterations;
    // Met, or stalled: a chunk that lowers E by less than 0.1 % ends it.
    if (done(UV) || !(seam.FinalEnergy < 0.999 * halfResults[0].InitialEnergy))
    {
      break;
    }
  }
  return steps;
}

/// The untangling (UntangleInvertedFaces) stops once its moving region has
/// grown this many rings since the last sweep that removed a face. Without
/// it, colon_rectosigmoid's untangling, stuck at 104 faces from sweep 10 on,
/// ran all 100 sweeps, the region growing to the whole mesh (42,929
/// vertices): 8 of its 17 s end to end. Measured 2026-12-22: 17.3 -> 7.0 s,
/// the same 104 inverted faces (std of the area ratio 5.727 -> 5.730); 4
/// rings gave 6.8 s (std 5.732). No other real mesh's untangling stalls (one
/// sweep each where it runs at all), so their maps are unchanged.
constexpr int UntangleStalledRings = 8;

/// Lowest distance of x to the lines of the edges opposite a vertex in its
/// faces, signed positive on the side that makes the face counter-clockwise
/// (the largest value is the Chebyshev centre of the kernel of the 1-ring).
///   lines  one row (n_x, n_y, c) per face: distance = n . x - c
double LowestEdgeDistance(const std::vector<Eigen::Vector3d>& lines, const Eigen::Vector2d& x)
{
  double lowest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& line : lines)
  {
    lowest = std::min(lowest, line.x() * x.x() + line.y() * x.y() - line.z());
  }
  return lowest;
}

/// Faces the vertex-by-vertex untangling leaves inverted are untangled by
/// the foldover-free energy (FoldoverFreeUntangling.h) over the vertices
/// within FoldoverFreeRings rings of them, the region doubled up to
/// FoldoverFreeLargestRings while some remain. Measured on
/// colon_rectosigmoid, the only real mesh that needs it (16 faces left, 13
/// of them with every corner beyond radius 0.99): with area weight 0.5, 4
/// rings left all 16 and 8 or 16 rings none; at 8 rings, area weight 0.9
/// ended with std 0.164 (max 17.5) against 0.204 (max 23.8) with 0.5, and
/// 0.1 left 5 faces (AlgorithmNotes-OMT.md, "The foldover-free untangling").
constexpr int FoldoverFreeRings = 8;
constexpr int FoldoverFreeLargestRings = 32;
constexpr double FoldoverFreeAreaWeight = 0.9;

/// Reference triangles of the foldover-free untangling (#F by 4, see
/// UntangleFoldoverFree): each face's current triangle, mirrored across its
/// first edge where it is inverted and raised to a twentieth of its target
/// area where flatter, then scaled to its target area. The untangling then
/// keeps the shapes the transport and the refinement gave the faces (on a
/// long tube's rim they are stretched along the circle a hundredfold, which
/// 3-D reference shapes fight) and moves the areas towards their targets.
///   UV  #V by 2, F  #F by 3, targets  #F positive target areas
Eigen::MatrixXd UntanglingReferenceTriangles(
  const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F, const Eigen::VectorXd& targets)
{
  constexpr double flattest = 0.05;
  Eigen::MatrixXd reference(F.rows(), 4);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    const Eigen::Vector2d e1 = (UV.row(F(f, 1)) - UV.row(F(f, 0))).transpose();
    Eigen::Vector2d e2 = (UV.row(F(f, 2)) - UV.row(F(f, 0))).transpose();
    const double length = e1.norm();
    const Eigen::Vector2d along =
      length > 0.0 ? Eigen::Vector2d(e1 / length) : Eigen::Vector2d(1.0, 0.0);
    const Eigen::Vector2d normal(-along.y(), along.x());
    double area = 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
    if (area < 0.0)
    {
      e2 = 2.0 * along.dot(e2) * along - e2;
      area = -area;
    }
    Eigen::Vector2d base = e1;
    if (length == 0.0)
    {
      base = std::sqrt(targets(f)) * along; // a collapsed first edge: any base will do
    }
    if (area < flattest * targets(f))
    {
      area = flattest * targets(f);
      e2 = along.dot(e2) * along + (2.0 * area / base.norm()) * normal;
    }
    const double scale = std::sqrt(targets(f) / area);
    reference.row(f) << scale * base.x(), scale * base.y(), scale * e2.x(), scale * e2.y();
  }
  return reference;
}

} // namespace

int UntangleInvertedFaces(
  const Eigen::MatrixXi& F, const std::vector<bool>& fixed, int maximumSweeps, Eigen::MatrixXd& UV)
{
  const int nv = static_cast<int>(UV.rows());
  std::vector<std::vector<int>> vertexFaces(static_cast<std::size_t>(nv));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      vertexFaces[F(f, c)].push_back(static_cast<int>(f));
    }
  }
  const std::vector<std::vector<int>> rings = VertexRings(nv, F);
  auto nonPositiveFaces = [&]()
  {
    const Eigen::VectorXd areas = SignedFaceAreas2D(UV, F);
    std::vector<int> faces;
    for (Eigen::Index f = 0; f < areas.size(); ++f)
    {
      if (!(areas(f) > 0.0))
      {
        faces.push_back(static_cast<int>(f));
      }
    }
    return faces;
  };
  auto relocate = [&](int v)
  {
    std::vector<Eigen::Vector3d> lines;
    Eigen::Vector2d ringMean = Eigen::Vector2d::Zero();
    for (int f : vertexFaces[v])
    {
      int c = 0;
      while (F(f, c) != v)
      {
        ++c;
      }
      const Eigen::Vector2d a = UV.row(F(f, (c + 1) % 3)).transpose();
      const Eigen::Vector2d b = UV.row(F(f, (c + 2) % 3)).transpose();
      const Eigen::Vector2d edge = b - a;
      const double length = edge.norm();
      ringMean += 0.5 * (a + b);
      if (length > 0.0)
      {
        const Eigen::Vector2d n(-edge.y() / length, edge.x() / length);
        lines.emplace_back(n.x(), n.y(), n.dot(a));
      }
    }
    if (lines.empty())
    {
      return;
    }
    ringMean /= static_cast<double>(vertexFaces[v].size());
    // Where the kernel is empty, maximising the lowest distance alone would
    // turn faces that are fine: first fewer folded faces, then the distance.
    auto folded = [&lines](const Eigen::Vector2d& x)
    {
      int count = 0;
      for (const Eigen::Vector3d& line : lines)
      {
        count += line.x() * x.x() + line.y() * x.y() - line.z() > 0.0 ? 0 : 1;
      }
      return count;
    };
    Eigen::Vector2d best = UV.row(v).transpose();
    double bestValue = LowestEdgeDistance(lines, best);
    int bestFolded = folded(best);
    auto consider = [&](const Eigen::Vector2d& x)
    {
      if (x.allFinite() && x.norm() <= 1.0)
      {
        const double value = LowestEdgeDistance(lines, x);
        const int count = folded(x);
        if (count < bestFolded || (count == bestFolded && value > bestValue))
        {
          bestValue = value;
          bestFolded = count;
          best = x;
        }
      }
    };
    consider(ringMean);
    const std::size_t n = lines.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      for (std::size_t j = i + 1; j < n; ++j)
      {
        for (std::size_t k = j + 1; k < n; ++k)
        {
          // n_l . x - t = c_l for l = i, j, k.
          Eigen::Matrix3d system;
          Eigen::Vector3d rhs;
          const std::size_t rows[3] = { i, j, k };
          for (int r = 0; r < 3; ++r)
          {
            system.row(r) << lines[rows[r]].x(), lines[rows[r]].y(), -1.0;
            rhs(r) = lines[rows[r]].z();
          }
          const Eigen::FullPivLU<Eigen::Matrix3d> lu(system);
          if (lu.isInvertible())
          {
            consider(lu.solve(rhs).head<2>());
          }
        }
      }
    }
    // Move no farther than needed: the distance function is concave, so on
    // the segment to the optimum it stays above a quarter of the optimum
    // from some point t0 on; take the first such point (bisection). That
    // keeps the neighbouring faces' areas close to what the refinement made.
    const Eigen::Vector2d start = UV.row(v).transpose();
    Eigen::Vector2d chosen = best;
    if (bestValue > 0.0)
    {
      const double wanted = 0.25 * bestValue;
      double low = 0.0, high = 1.0;
      for (int iteration = 0; iteration < 40; ++iteration)
      {
        const double middle = 0.5 * (low + high);
        (LowestEdgeDistance(lines, start + middle * (best - start)) >= wanted ? high : low) =
          middle;
      }
      chosen = start + high * (best - start);
    }
    UV.row(v) = chosen.transpose();
  };

  std::vector<int> faces = nonPositiveFaces();
  const Eigen::MatrixXd original = UV;
  const std::size_t originalCount = faces.size();
  int radius = 0;
  // The radius at the last sweep that removed a face.
  int radiusAtProgress = 0;
  for (int sweep = 0;
       sweep < maximumSweeps && !faces.empty() && radius - radiusAtProgress < UntangleStalledRings;
       ++sweep)
  {
    const std::vector<bool> moving = FaceNeighbourhood(F, faces, rings, radius);
    for (int v = 0; v < nv; ++v)
    {
      if (moving[v] && !fixed[v])
      {
        relocate(v);
      }
    }
    const std::vector<int> remaining = nonPositiveFaces();
    if (remaining.size() < faces.size())
    {
      radiusAtProgress = radius;
    }
    else
    {
      ++radius;
    }
    faces = remaining;
  }
  // Where a kernel is empty a move can turn another face; never end worse.
  if (faces.size() > originalCount)
  {
    UV = original;
    return static_cast<int>(originalCount);
  }
  return static_cast<int>(faces.size());
}

void ComputeAreaRatioStatistics(const Eigen::MatrixXd& V, const Eigen::MatrixXd& UV,
  const Eigen::MatrixXi& F, AreaPreservingResult* result)
{
  AreaRatioStatistics statistics;
  ComputeAreaRatioStatistics(V, UV, F, &statistics);
  result->AreaRatio = std::move(statistics.AreaRatio);
  result->AreaRatioMin = statistics.Min;
  result->AreaRatioMax = statistics.Max;
  result->AreaRatioMean = statistics.Mean;
  result->AreaRatioStd = statistics.Std;
  result->FractionWithin10Percent = statistics.FractionWithin10Percent;
  result->InvertedFaces = statistics.InvertedFaces;
}

Status ComputeAreaPreservingMap(const TriangleMesh& mesh3d, const Eigen::MatrixXd& conformalUV,
  const std::vector<std::vector<int>>& loops, int exteriorLoop,
  const std::vector<Eigen::Vector2d>& holeCenters, const std::vector<double>& holeRadii,
  const Eigen::VectorXd& vertexImportance, const std::vector<double>& holeScales,
  const OMTOptions& options, AreaPreservingResult* result, bool correctCentroidBias,
  int faceAreaRefinementSteps)
{
  const auto start = std::chrono::steady_clock::now();
  if (result == nullptr)
  {
    return Status(StatusCode::InvalidParameter, "ComputeAreaPreservingMap: null result");
  }
  const int nv = mesh3d.NumberOfVertices();
  const int numberOfLoops = static_cast<int>(loops.size());
  const int numberOfHoles = numberOfLoops - 1;
  if (nv == 0 || mesh3d.NumberOfFaces() == 0 || conformalUV.rows() != nv || conformalUV.cols() != 2)
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: expected a non-empty mesh and #V by 2 conformal positions");
  }
  if (exteriorLoop < 0 || exteriorLoop >= numberOfLoops)
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: the exterior loop index is not one of the " +
        std::to_string(numberOfLoops) + " boundary loops");
  }
  if (static_cast<int>(holeCenters.size()) != numberOfHoles ||
    static_cast<int>(holeRadii.size()) != numberOfHoles)
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: expected one hole centre and radius per inner loop (" +
        std::to_string(numberOfHoles) + ")");
  }
  if (vertexImportance.size() != 0 &&
    (vertexImportance.size() != nv || !(vertexImportance.array() > 0.0).all() ||
      !vertexImportance.allFinite()))
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: the importance must be empty or #V positive finite values");
  }
  if (!holeScales.empty() &&
    (static_cast<int>(holeScales.size()) != numberOfHoles ||
      std::any_of(holeScales.begin(), holeScales.end(),
        [](double s) { return !(s > 0.0) || !std::isfinite(s); })))
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: the hole scales must be empty or one positive value per inner loop");
  }
  for (const auto& loop : loops)
  {
    for (int v : loop)
    {
      if (v < 0 || v >= nv)
      {
        return Status(StatusCode::InvalidParameter,
          "Area-preserving map: a boundary loop refers to a vertex that does not exist");
      }
    }
  }

  // Target measure.
  Eigen::VectorXd mu = VertexAreas(mesh3d.V, mesh3d.F);
  if (vertexImportance.size() == nv)
  {
    mu.array() *= vertexImportance.array();
  }
  const Eigen::Index unreferenced = (mu.array() <= 0.0).count();
  if (unreferenced > 0)
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: " + std::to_string(unreferenced) +
        " vertices have no 3-D area (unreferenced or only in zero-area faces); remove them first");
  }
  double holeTotal = 0.0;
  std::vector<double> nu(static_cast<std::size_t>(numberOfHoles));
  std::vector<std::size_t> holeLoopSize;
  for (int l = 0; l < numberOfLoops; ++l)
  {
    if (l != exteriorLoop)
    {
      holeLoopSize.push_back(loops[l].size());
    }
  }
  result->EnlargedHoles = 0;
  for (int h = 0; h < numberOfHoles; ++h)
  {
    if (!(holeRadii[h] > 0.0) || !std::isfinite(holeRadii[h]))
    {
      return Status(StatusCode::InvalidParameter,
        "Area-preserving map: hole " + std::to_string(h) + " has no positive radius");
    }
    const double floor = HoleAreaFloor * static_cast<double>(holeLoopSize[h]) * Pi / nv;
    nu[h] = Pi * holeRadii[h] * holeRadii[h];
    if (nu[h] < floor)
    {
      nu[h] = floor;
      ++result->EnlargedHoles;
    }
    nu[h] *= holeScales.empty() ? 1.0 : holeScales[h];
    holeTotal += nu[h];
  }
  const double b = 1.0;
  if (b * holeTotal >= 0.95 * Pi)
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: the scaled holes would cover " + Format(100.0 * holeTotal / Pi) +
        " % of the disk; lower the hole scales");
  }
  const double a = (Pi - b * holeTotal) / mu.sum();

  const int ns = nv + numberOfHoles;
  Eigen::MatrixXd sites(ns, 2);
  Eigen::VectorXd targets(ns);
  for (int k = 0; k < nv; ++k)
  {
    Eigen::Vector2d p = conformalUV.row(k).transpose();
    const double r = p.norm();
    if (r > 1.0)
    {
      p /= r; // rounding of the circle-domain normalisation
    }
    sites.row(k) = p.transpose();
    targets(k) = a * mu(k);
  }
  for (int h = 0; h < numberOfHoles; ++h)
  {
    sites.row(nv + h) = holeCenters[h].transpose();
    targets(nv + h) = b * nu[h];
  }
  // Exact total pi despite rounding.
  targets *= Pi / targets.sum();

  std::vector<int> holeOfVertex(static_cast<std::size_t>(nv), -1);
  for (int l = 0, h = 0; l < numberOfLoops; ++l)
  {
    for (int k : loops[l])
    {
      holeOfVertex[k] = l == exteriorLoop ? -1 : h;
    }
    h += l == exteriorLoop ? 0 : 1;
  }
  const std::vector<std::vector<int>> rings = VertexRings(nv, mesh3d.F);
  const std::vector<bool> onBoundary = LoopVertexFlags(nv, loops);

  result->Iterations = 0;
  result->ReferenceIterations = 0;
  result->SolverSeconds = 0.0;
  result->VertexMassScale = a;
  result->HoleMassScale = b;
  result->TargetAreas = targets;
  const Eigen::MatrixXd& current = sites;
  Eigen::MatrixXd plainUV; // the placement without bias correction (fallback)
  bool correctBias = correctCentroidBias;
  result->BiasCorrectionSkipped = false;
  {
    // Reference problem: the current sites with their own 2-D barycentric
    // areas (holes at their current size). Its continuous answer is the
    // identity, so its placement minus the sites is the discretisation bias
    // of the centroid rule on this very mesh (see the .cxx header comment).
    Eigen::VectorXd referenceTargets(ns);
    referenceTargets.head(nv) = VertexAreas(current.topRows(nv), mesh3d.F);
    for (int h = 0; h < numberOfHoles; ++h)
    {
      referenceTargets(nv + h) = Pi * holeRadii[h] * holeRadii[h];
    }
    if (!(referenceTargets.array() > 0.0).all())
    {
      return Status(StatusCode::InvalidParameter,
        "Area-preserving map: the conformal map has vertices with no 2-D area (degenerate faces)");
    }
    referenceTargets *= Pi / referenceTargets.sum();

    OMTOptions stageOptions = options;
    if (options.Progress)
    {
      stageOptions.Progress = [&options](double fraction)
      { return options.Progress(0.2 * fraction); };
    }
    OMTResult reference;
    // The reference solve only estimates a bias: where it converges it does so
    // in a few steps (4-11 on the real meshes), so a stalled one is cut short:
    // at 30 steps the three real meshes where it stalls spent up to 75 % of
    // their OMT time on it.
    OMTOptions referenceOptions = stageOptions;
    referenceOptions.MaximumIterations = std::min(options.MaximumIterations, 15);
    Status status = correctBias
      ? SolveSemiDiscreteOMTOnDisk(current, referenceTargets, referenceOptions, &reference)
      : Status::Success();
    if (status.Code == StatusCode::Aborted)
    {
      return status;
    }
    if (!status.Ok())
    {
      // The reference problem only estimates the bias; where the conformal
      // map is too compressed for it to converge, go on without it.
      result->ReferenceIterations = reference.Iterations;
      result->SolverSeconds += reference.Seconds;
      result->BiasCorrectionSkipped = true;
      correctBias = false;
    }
    if (options.Progress)
    {
      stageOptions.Progress = [&options](double fraction)
      { return options.Progress(0.2 + 0.7 * fraction); };
    }
    OMTResult omt;
    status = SolveSemiDiscreteOMTOnDisk(current, targets, stageOptions, &omt);
    result->Iterations = omt.Iterations;
    result->ReferenceIterations = correctBias ? reference.Iterations : result->ReferenceIterations;
    result->MaxRelativeAreaError = omt.MaxRelativeAreaError;
    result->SolverSeconds += omt.Seconds + (correctBias ? reference.Seconds : 0.0);
    if (!status.Ok())
    {
      return status;
    }

    const Eigen::MatrixXd plain = PlaceOnCells(omt.Diagram, nv, loops[exteriorLoop], holeOfVertex);
    const Eigen::MatrixXd biased =
      correctBias ? PlaceOnCells(reference.Diagram, nv, loops[exteriorLoop], holeOfVertex) : plain;
    Eigen::MatrixXd UV(nv, 2);
    for (int k = 0; k < nv; ++k)
    {
      // J maps reference placements to actual ones around k (least squares on the 1-ring).
      Eigen::Matrix2d cross = Eigen::Matrix2d::Zero(), gram = Eigen::Matrix2d::Zero();
      for (int j : rings[k])
      {
        const Eigen::Vector2d dp = (plain.row(j) - plain.row(k)).transpose();
        const Eigen::Vector2d dq = (biased.row(j) - biased.row(k)).transpose();
        cross += dp * dq.transpose();
        gram += dq * dq.transpose();
      }
      const Eigen::Vector2d bias = (biased.row(k) - current.row(k)).transpose();
      Eigen::Vector2d corrected = plain.row(k).transpose();
      if (correctBias && std::abs(gram.determinant()) > 1e-12 * gram.squaredNorm())
      {
        corrected -= cross * gram.inverse() * bias;
      }
      UV.row(k) = corrected.transpose();
    }
    SnapBoundary(omt.Diagram, nv, loops[exteriorLoop], holeOfVertex, UV);
    result->UV = UV;
    if (correctBias)
    {
      plainUV = plain;
      SnapBoundary(omt.Diagram, nv, loops[exteriorLoop], holeOfVertex, plainUV);
      // A correction that pushes vertices out of the disk where the plain
      // centroids do not is a bad estimate (the reference placement differs
      // from the actual one by more than the 1-ring Jacobian can carry):
      // measured, its refinement also ends outside the disk (hand_disk 535
      // vertices -> 266, colon_rectosigmoid 2612 -> 207) and the plain map
      // refined next was kept, so refining it first wasted 55-60 % of stage 2.
      if (CountOutsideDisk(UV) > CountOutsideDisk(plainUV))
      {
        result->UV = plainUV;
        result->BiasCorrectionSkipped = true;
        plainUV.resize(0, 0);
      }
    }
  }
  result->RefinementSteps = 0;
  std::array<RefinementWorkspace, 2> refinementWorkspaces;
  auto refine = [&](Eigen::MatrixXd& uv)
  {
    // Face targets: 3-D areas times the importance of the face (mean of its
    // vertices'), scaled to the 2-D area the OMT map gives the surface.
    Eigen::VectorXd faceTargets = FaceAreas(mesh3d.V, mesh3d.F);
    if (vertexImportance.size() == nv)
    {
      for (Eigen::Index f = 0; f < mesh3d.F.rows(); ++f)
      {
        faceTargets(f) *= (vertexImportance(mesh3d.F(f, 0)) + vertexImportance(mesh3d.F(f, 1)) +
                            vertexImportance(mesh3d.F(f, 2))) /
          3.0;
      }
    }
    // A face without 3-D area (validation only warns about it) would get a
    // zero target and an infinite relative residual, which stops every step
    // of the refinement; it gets a millionth of the mean face instead.
    const double floorTarget = 1e-6 * faceTargets.mean();
    faceTargets = faceTargets.array().max(floorTarget).matrix();
    const std::vector<int>& circle = loops[exteriorLoop];
    // The holes get the areas of their transport targets, scaled like the
    // faces to the polygon of the exterior loop (inscribed in the circle, so
    // a little less than pi): unheld, they drifted by up to 1 %
    // (face_alex_3holes, colon_caecum); held at the polygons the centroid
    // placement gives them, they kept the placement's bias (a hole scale of
    // 2 gave 1.978 times the area without the bias correction). A hole
    // smaller than a mean face is left free: its relative residual would
    // dominate the system (colon_descending's hole, 3e-6 of a face, then took
    // the std from 0.054 to 2.1); it and the faces share the rest.
    const double exteriorArea = LoopSignedArea2D(uv, circle);
    const double inscribed = exteriorArea / Pi;
    const double meanFace = (exteriorArea - inscribed * targets.tail(numberOfHoles).sum()) /
      static_cast<double>(mesh3d.F.rows());
    std::vector<std::vector<int>> holes, innerLoops;
    std::vector<double> holeTargets;
    double freeArea = exteriorArea;
    for (int l = 0, h = 0; l < numberOfLoops; ++l)
    {
      if (l == exteriorLoop)
      {
        continue;
      }
      innerLoops.push_back(loops[l]);
      const double target = inscribed * targets(nv + h++);
      if (target >= meanFace)
      {
        holes.push_back(loops[l]);
        holeTargets.push_back(target);
        freeArea -= target;
      }
      else
      {
        freeArea += LoopSignedArea2D(uv, loops[l]); // minus the free hole's current area
      }
    }
    faceTargets *= freeArea / faceTargets.sum();
    int steps = RefineFaceAreasInHalves(mesh3d.F, faceTargets, circle, false, holes, holeTargets,
      innerLoops, faceAreaRefinementSteps, options, rings, 0, refinementWorkspaces, uv);
    if ((SignedFaceAreas2D(uv, mesh3d.F).array() <= 0.0).any())
    {
      // Faces the refinement could not turn: untangle them; the sliding pass
      // below then restores the areas around them (it cannot invert a face,
      // and the untangled faces are far off their targets, so they move in
      // it). A second fixed pass here first did that, but it lowered sum r^2
      // by only 8 % (colon_descending) before the sliding pass took it 4x
      // lower: dropped, measured 2026-12-21 (AlgorithmNotes-OMT.md,
      // "Fewer refinement factorizations").
      UntangleInvertedFaces(mesh3d.F, onBoundary, 100, uv);
      std::vector<int> inverted;
      for (int radius = FoldoverFreeRings; radius <= FoldoverFreeLargestRings; radius *= 2)
      {
        inverted.clear();
        const Eigen::VectorXd areas = SignedFaceAreas2D(uv, mesh3d.F);
        for (Eigen::Index f = 0; f < areas.size(); ++f)
        {
          if (!(areas(f) > 0.0))
          {
            inverted.push_back(static_cast<int>(f));
          }
        }
        if (inverted.empty())
        {
          break;
        }
        std::vector<bool> movable = FaceNeighbourhood(mesh3d.F, inverted, rings, radius);
        for (int v = 0; v < nv; ++v)
        {
          movable[v] = movable[v] && !onBoundary[v];
        }
        FoldoverFreeOptions untangling;
        untangling.AreaWeight = FoldoverFreeAreaWeight;
        UntangleFoldoverFree(mesh3d.F, UntanglingReferenceTriangles(uv, mesh3d.F, faceTargets),
          movable, untangling, uv);
      }
    }
    // Then the same with the exterior loop sliding along the circle: the
    // OMT sizes a circle vertex's arc by its cell, not by its faces, and an
    // ear (a face with three vertices on the circle) can shrink no other way.
    // Sliding from the start instead ended worse on some meshes (the first
    // steps slide the loop far): measured std with the fixed-then-sliding
    // passes colon_caecum 0.95 -> 0.0038, colon_splenic 0.042 -> 0.0019,
    // hand_disk 0.027 -> 0.021, the other meshes equal or lower.
    // Only the vertices within LocalPassRings rings of the faces still more
    // than SlidingPassResidual off their targets, or on a boundary loop, move
    // in it (see the constants).
    const Eigen::ArrayXd residual =
      SignedFaceAreas2D(uv, mesh3d.F).array() / faceTargets.array() - 1.0;
    const std::vector<bool> slidingFrozen = FrozenOutsideFaces(mesh3d.F, rings, LocalPassRings,
      [&](Eigen::Index f)
      {
        return std::abs(residual(f)) > SlidingPassResidual || onBoundary[mesh3d.F(f, 0)] ||
          onBoundary[mesh3d.F(f, 1)] || onBoundary[mesh3d.F(f, 2)];
      });
    steps +=
      RefineFaceAreasInHalves(mesh3d.F, faceTargets, circle, true, holes, holeTargets, innerLoops,
        faceAreaRefinementSteps, options, rings, 1, refinementWorkspaces, uv, slidingFrozen);
    // More passes while some face is still over 1.7 times its target, none
    // is inverted (then more passes do not help: colon_rectosigmoid) and the
    // passes still move: measured (10 steps per pass) max area ratio
    // colon_descending 2.32 -> 1.39, amoeba_annulus 2.38 -> 1.45. The
    // trigger was 1.8 until the sliding pass became local on every mesh;
    // colon_caecum then ended at 1.79, and 1.7 takes it to 1.27 (std 0.0184
    // -> 0.0153) in the same time. The other real meshes are below 1.6 by
    // then (hand_disk 1.59), so they pay nothing (at 1.5, with whole-mesh
    // extra passes, hand_disk took one more pass: 121 -> 241 s). Only the
    // vertices within ExtraPassRings rings of a face over 1.5 times its
    // target move, the rest is frozen: a pass over the whole mesh cost 150 s
    // at 298k faces for a few faces over 1.8.
    for (int extra = 0; extra < 4 && faceAreaRefinementSteps > 0; ++extra)
    {
      const Eigen::ArrayXd ratio = SignedFaceAreas2D(uv, mesh3d.F).array() / faceTargets.array();
      if (!(ratio.minCoeff() > 0.0 && ratio.maxCoeff() > 1.7))
      {
        break;
      }
      const std::vector<bool> frozen = FrozenOutsideFaces(
        mesh3d.F, rings, ExtraPassRings, [&](Eigen::Index f) { return ratio(f) > 1.5; });
      const int more =
        RefineFaceAreas(mesh3d.F, faceTargets, circle, true, holes, holeTargets, innerLoops,
          faceAreaRefinementSteps, options.RefinementOrdering, refinementWorkspaces[0], uv, frozen);
      steps += more;
      if (more == 0)
      {
        break;
      }
    }
    if (faceAreaRefinementSteps > 0)
    {
      std::vector<bool> movable(static_cast<std::size_t>(nv)),
        onCircle(static_cast<std::size_t>(nv), false);
      for (int k : circle)
      {
        onCircle[static_cast<std::size_t>(k)] = true;
      }
      // Inner loops stay where they are, and with them the holes' areas.
      for (int v = 0; v < nv; ++v)
      {
        movable[static_cast<std::size_t>(v)] =
          !onBoundary[v] || onCircle[static_cast<std::size_t>(v)];
      }
      steps += MinimizeFaceAreaEnergyInHalves(
        mesh3d.F, faceTargets, movable, onCircle, innerLoops, rings, options, uv);
    }
    return steps;
  };
  result->RefinementSteps = refine(result->UV);
  ComputeAreaRatioStatistics(mesh3d.V, result->UV, mesh3d.F, result);
  const int outside = CountOutsideDisk(result->UV);
  if ((result->InvertedFaces > 0 || outside > 0) && plainUV.rows() == nv)
  {
    // The bias correction is only an estimate (from the reference solve);
    // where its placement ends outside the disk or with inverted faces, the
    // plain centroids are tried too and the better map kept: fewer vertices
    // outside, then fewer inverted faces, then lower std.
    AreaPreservingResult alternative = *result;
    alternative.UV = plainUV;
    alternative.RefinementSteps = refine(alternative.UV);
    ComputeAreaRatioStatistics(mesh3d.V, alternative.UV, mesh3d.F, &alternative);
    const int alternativeOutside = CountOutsideDisk(alternative.UV);
    if (alternativeOutside < outside ||
      (alternativeOutside == outside &&
        (alternative.InvertedFaces < result->InvertedFaces ||
          (alternative.InvertedFaces == result->InvertedFaces &&
            alternative.AreaRatioStd < result->AreaRatioStd))))
    {
      *result = alternative;
      result->BiasCorrectionSkipped = true;
    }
  }
  result->HoleAreas.clear();
  result->HoleOutlineLargestTurn = 0.0;
  result->HoleOutlineSharpTurnFraction = 0.0;
  std::size_t innerVertices = 0;
  for (int l = 0; l < numberOfLoops; ++l)
  {
    if (l != exteriorLoop)
    {
      // Inner loops run clockwise (surface on their left): negate.
      result->HoleAreas.push_back(-LoopSignedArea2D(result->UV, loops[l]));
      const Eigen::VectorXd turns = LoopTurningAngles(result->UV, loops[l]);
      if (turns.size() > 0)
      {
        result->HoleOutlineLargestTurn = std::max(result->HoleOutlineLargestTurn, turns.maxCoeff());
      }
      result->HoleOutlineSharpTurnFraction += static_cast<double>((turns.array() > 90.0).count());
      innerVertices += loops[l].size();
    }
  }
  if (innerVertices > 0)
  {
    result->HoleOutlineSharpTurnFraction /= static_cast<double>(innerVertices);
  }
  result->Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Never a silently wrong map: every vertex must be a finite point of the closed disk.
  if (const int remaining = CountOutsideDisk(result->UV); remaining > 0)
  {
    return Status(StatusCode::NumericalFailure,
      "Area-preserving map: " + std::to_string(remaining) +
        (remaining == 1 ? " vertex lies" : " vertices lie") +
        " outside the unit disk after the placement (set FaceAreaRefinementSteps to 0 or report "
        "the mesh)");
  }
  return Status::Success();
}

} // namespace omtparam
