// SPDX-License-Identifier: GPL-3.0-or-later
// Face areas of a planar embedding taken towards their targets by projected
// Newton steps on a barrier energy. With a_f = A_f / T_f the area ratio of face f,
//   E = sum_f e(a_f),  e(a) = a + 1/a - 2 + w max(0, a - a_cap)^3,
// is zero where every face has its target and infinite where one collapses,
// so a line search that keeps E finite keeps the embedding. Each face's term
// of the Hessian, e''(a) g g^T / T^2 + e'(a) K / T (g the gradient of its area,
// K the area's constant, indefinite Hessian), is made positive semi-definite
// in closed form before assembly (projected Newton). The cubic term above
// a_cap puts the largest ratios first, which a sum of squares leaves to last.
//
// Why not the Gauss-Newton steps of the refinement: they drop e'(a) K, and
// on a map whose faces are stretched 80-fold (colon_rectosigmoid's rim) they
// stall at std 0.055-0.063 however long they run (steps lower sum r^2 by
// under 0.5 %); a vertex-by-vertex Newton relaxation stalls likewise (std
// 0.052 after 1,000 sweeps). With the K term, projected, 30 steps take it
// to 0.046 (Documentation/AlgorithmNotes-OMT.md, "Projected Newton").
#ifndef OMTParam_Core_FaceAreaNewton_h
#define OMTParam_Core_FaceAreaNewton_h

#include "SparseSolver.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace omtparam
{

struct FaceAreaNewtonOptions
{
  /// Newton steps at most.
  int MaximumIterations = 50;
  /// Stop once a step lowers E by less than this fraction.
  double RelativeDecrease = 1e-6;
  /// Doublings of an accepted full step while E still falls.
  int StepDoublings = 4;
  /// a_cap and w of the header comment (w = 0: no cubic term).
  double CapRatio = 1.8;
  double CapWeight = 5.0;
  /// First relative shift mu of the diagonal (H_kk (1 + mu)), raised 100-fold
  /// while the factorization fails.
  double InitialShift = 1e-8;
  /// Fill-reducing ordering of the factorizations.
  SparseOrdering Ordering = SparseOrdering::NestedDissection;
};

struct FaceAreaNewtonResult
{
  int Iterations = 0;
  int Factorizations = 0;
  /// E (header comment) before and after; infinite when the input is no embedding.
  double InitialEnergy = 0.0;
  double FinalEnergy = 0.0;
};

/// Minimizes E (see the header comment) over the movable vertices.
///   F  #F by 3 counter-clockwise faces
///   targets  #F positive target areas
///   movable  #V flags of the vertices that may move
///   onCircle  #V flags of the vertices on the unit circle: they move along it
///   options  see FaceAreaNewtonOptions
///   UV  #V by 2 embedding, changed in place; left as it is when a face is not positive
///   done  called after each step with the map: true ends the minimization (may be empty)
FaceAreaNewtonResult MinimizeFaceAreaEnergy(const Eigen::MatrixXi& F,
  const Eigen::VectorXd& targets, const std::vector<bool>& movable,
  const std::vector<bool>& onCircle, const FaceAreaNewtonOptions& options, Eigen::MatrixXd& UV,
  const std::function<bool(const Eigen::MatrixXd&)>& done = {});

} // namespace omtparam

#endif
