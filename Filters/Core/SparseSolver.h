// SPDX-License-Identifier: GPL-3.0-or-later
// Sparse Cholesky solver for the symmetric positive definite systems of the
// Newton methods (Ricci-flow Hessian, OMT Hessian, layout Laplacian,
// face-area refinement). The symbolic analysis (fill-reducing ordering,
// elimination tree, supernodes) is done once and reused for every numeric
// refactorization with the same sparsity pattern; it is redone only when the
// pattern changes. A gauge (kernel such as the constant vector) is fixed by
// pinning unknowns to zero. The fill-reducing ordering is AMD, or METIS
// nested dissection on request (SparseOrdering); the factorization is
// Eigen's simplicial LDL^T or a supernodal L L^T (SupernodalCholesky.h),
// chosen by SparseFactorization.
#ifndef OMTParam_Core_SparseSolver_h
#define OMTParam_Core_SparseSolver_h

#include "OMTStatus.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>
#include <vector>

namespace omtparam
{

/// Fill-reducing ordering of the factorization.
enum class SparseOrdering
{
  /// Approximate minimum degree (AMD; the default): the cheapest analysis,
  /// for patterns that change between factorizations (the OMT Hessian
  /// follows the power diagram's adjacency).
  MinimumDegree,
  /// Nested dissection (METIS) where it is built in and the graph has at
  /// least 50,000 nodes, AMD otherwise: less fill for a large pattern
  /// factorized many times (the face-area refinement), at several times
  /// AMD's analysis cost. Such patterns are factorized supernodally at any
  /// size (SparseFactorization::Automatic).
  NestedDissection
};

/// Kind of numeric factorization.
enum class SparseFactorization
{
  /// Supernodal for nested-dissection patterns (factorized many times) and
  /// for patterns of at least 30,000 unknowns, simplicial otherwise (the
  /// default): the supernodal analysis costs more, its numeric factorization
  /// 1.5-3x less from 5,000 unknowns on (Documentation/AlgorithmNotes-OMT.md,
  /// "A supernodal factorization").
  Automatic,
  /// Eigen's simplicial (column by column) LDL^T.
  Simplicial,
  /// Supernodal L L^T in dense blocks (SupernodalCholesky).
  Supernodal
};

class SparseCholeskySolver
{
public:
  SparseCholeskySolver();
  ~SparseCholeskySolver();
  SparseCholeskySolver(const SparseCholeskySolver&) = delete;
  SparseCholeskySolver& operator=(const SparseCholeskySolver&) = delete;

  /// Unknowns held at zero (their rows and columns are removed from the
  /// system). Pinning one vertex fixes the additive gauge of a Laplacian.
  ///   pinned  indices in [0, n); changing them forces a new analysis
  void SetPinned(const std::vector<int>& pinned);

  /// The fill-reducing ordering (default MinimumDegree); changing it forces a new analysis.
  void SetOrdering(SparseOrdering ordering);

  /// The kind of factorization (default Automatic); changing it forces a new analysis.
  void SetFactorization(SparseFactorization factorization);

  /// Whether the current analysis is supernodal (false before any).
  bool IsSupernodal() const;

  /// Whether this build has METIS, i.e. NestedDissection is more than AMD.
  static bool HasNestedDissection();

  /// Factorizes A restricted to the unpinned unknowns.
  ///   A  n by n symmetric matrix; only its lower triangle (row >= column) is read
  ///   shift  added to every diagonal entry of the reduced matrix (0: none)
  ///   returns Ok, or NumericalFailure when the factorization breaks down or
  ///   the matrix is not positive definite (a non-positive pivot)
  Status Factorize(const Eigen::SparseMatrix<double>& A, double shift = 0.0);

  /// Solves A x = b after a successful Factorize.
  ///   b  n right-hand side (or n by k columns); rows of pinned unknowns are ignored
  ///   returns n (by k) solution with zeros at the pinned unknowns
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const;

  /// Number of symbolic analyses and of numeric factorizations done so far.
  int NumberOfAnalyses() const;
  int NumberOfFactorizations() const;

  /// Entries of the factor L of the last successful factorization (its fill), 0 before.
  Eigen::Index FactorNonZeros() const;

  /// Smallest pivot of the last factorization (> 0 for a positive definite matrix).
  double MinimumPivot() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace omtparam

#endif
