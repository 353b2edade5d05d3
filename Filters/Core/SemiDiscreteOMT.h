// SPDX-License-Identifier: GPL-3.0-or-later
// Semi-discrete optimal mass transport from the unit disk with uniform density
// onto Dirac masses (paper §2.2, §3.2; DESIGN.md "Stage 2").
//
// Unknown: the height vector h; the cell of site i is
//   W_i(h) = { x in D : <x, y_i> + h_i >= <x, y_j> + h_j for all j },
// the power cell of y_i for the weight w_i = |y_i|^2 + 2 h_i (PowerDiagramDisk.h).
// Energy E(h) = int_D max_i(<x, y_i> + h_i) dx - sum_i nu_i h_i (eq. 12) is
// convex; its gradient is |W_i(h)| - nu_i (eq. 13) and its Hessian the
// Laplacian with off-diagonal entries -|e_ij| / |y_i - y_j| where e_ij is the
// shared power edge clipped by the disk (eq. 14), diagonal = minus the sum of
// the off-diagonal entries of its row.
//
// Algorithm: start from the Voronoi diagram (h_i = -|y_i|^2 / 2, paper step 1),
// damped Newton of Kitagawa, Mérigot and Thibert (JEMS 2019, Algorithm 1):
//   eps0 = min(min_i nu_i, min_i |W_i(h0)|) / 2;
//   solve H d = nu - A(h) with the gauge fixed by pinning the largest target
//   (sparse LDL^T, symbolic analysis reused while the pattern is unchanged);
//   take the step t d with the largest t in {1, 1/2, 1/4, ...} such that every
//   cell keeps area >= eps0 and ||A(h + t d) - nu||_2 <= (1 - t/2) ||A(h) - nu||_2.
// This keeps every cell non-empty and converges globally (linearly at first,
// then quadratically). Stop when max_i |A_i - nu_i| / nu_i < Tolerance.
// While some cell has less than 5 % of its target (a compressed conformal
// map), the cells below their targets aim at sqrt(A_i nu_i) instead, with the
// test relaxed to half the decrease that right-hand side predicts; where that
// finds no step, the plain one above is taken (SemiDiscreteOMT.cxx,
// NewtonRightHandSide).
#ifndef OMTParam_Core_SemiDiscreteOMT_h
#define OMTParam_Core_SemiDiscreteOMT_h

#include "OMTStatus.h"
#include "PowerDiagramDisk.h"
#include "SparseSolver.h"

#include <Eigen/Core>

#include <functional>

namespace omtparam
{

struct OMTOptions
{
  /// Stop when max_i |A_i - nu_i| / nu_i is below this (A_i = cell area, nu_i = target).
  double Tolerance = 1e-8;
  /// Newton steps before giving up with StatusCode::NotConverged.
  int MaximumIterations = 100;
  /// Threads for the power-diagram geometry (0 = hardware concurrency); 1
  /// also runs the damped line search's trial steps one at a time instead of
  /// two at once, and the face-area refinement's two halves one after the
  /// other (SplitRefinement) instead of on two threads. The results are the
  /// same bits either way.
  int NumberOfThreads = 0;
  /// Fill-reducing ordering of the face-area refinement's factorizations
  /// (ComputeAreaPreservingMap): one pattern factorized 10 times or more per
  /// pass, where nested dissection pays for its dearer analysis. The
  /// transport's own Newton systems keep AMD: their pattern follows the power
  /// diagram and changes nearly every step. A speed choice only, the maps
  /// agree to rounding (the benchmark's --ordering-comparison measures both).
  SparseOrdering RefinementOrdering = SparseOrdering::NestedDissection;
  /// Whether the face-area refinement's two main passes run in two halves of
  /// the disk at once, then a pass over the seam between them (passes of
  /// 4,000 movable vertices or more; ComputeAreaPreservingMap). A speed
  /// choice: stage 2 runs 1.35-1.71x faster on the real meshes that split,
  /// and the maps differ a little from the whole-mesh passes' (the std of the
  /// area ratio by -0.004 to +0.0034). With NumberOfThreads 1 the halves run
  /// one after the other and give the same result.
  bool SplitRefinement = true;
  /// Called before every Newton step with the estimated fraction done in [0, 1]
  /// (log-scale progress of the error towards the tolerance); returning false
  /// aborts the solver with StatusCode::Aborted.
  std::function<bool(double fraction)> Progress;
};

struct OMTResult
{
  /// Heights h_i, normalised so that sum_i nu_i h_i = 0 (the paper's constraint).
  ///   #S
  Eigen::VectorXd Heights;
  /// Areas of the final cells (equal to the targets within the tolerance).
  ///   #S
  Eigen::VectorXd CellAreas;
  /// Centroids of the final cells.
  ///   #S by 2
  Eigen::MatrixXd CellCentroids;
  /// The final clipped power diagram (edges, arcs, ...).
  DiskPowerDiagram Diagram;
  /// Newton steps taken (0 if the initial Voronoi diagram already fits).
  int Iterations = 0;
  /// Rejected line-search trials (power diagrams) over all Newton steps (0 = pure Newton).
  int StepHalvings = 0;
  /// Final max_i |A_i - nu_i| / nu_i.
  double MaxRelativeAreaError = 0.0;
  /// Wall-clock seconds of the solve.
  double Seconds = 0.0;
};

/// Solves the semi-discrete OMT problem from the uniform unit disk onto Dirac masses.
///   sites        #S by 2 Dirac positions y_i, distinct, in the closed unit disk
///   targetAreas  #S masses nu_i > 0 with sum_i nu_i = pi (to 1e-9 relatively)
///   options      tolerance, iteration limit, threads, progress callback
///   result       filled on Ok; on NotConverged / Aborted it holds the last iterate
/// Returns Ok, InvalidParameter (shapes, non-finite values, sites outside the
/// disk, non-positive targets, wrong total, coincident sites), NotConverged
/// (message states the residual and the iteration count), NumericalFailure
/// (factorization or line search broke down) or Aborted.
Status SolveSemiDiscreteOMTOnDisk(const Eigen::MatrixXd& sites, const Eigen::VectorXd& targetAreas,
  const OMTOptions& options, OMTResult* result);

} // namespace omtparam

#endif
