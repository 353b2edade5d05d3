// SPDX-License-Identifier: GPL-3.0-or-later
// Supernodal sparse Cholesky factorization L L^T of a symmetric positive
// definite matrix, left-looking (the scheme of CHOLMOD's supernodal
// factorization, Chen, Davis, Hager and Rajamanickam 2008): columns with
// nested structure are grouped into supernodes, each stored as one dense
// column-major panel, so the arithmetic runs in dense blocks (Eigen's
// products and triangular solves) instead of one scattered column at a time.
// SparseCholeskySolver (SparseSolver.h) is its user; it chooses the ordering.
#ifndef OMTParam_Core_SupernodalCholesky_h
#define OMTParam_Core_SupernodalCholesky_h

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace omtparam
{

class SupernodalCholesky
{
public:
  /// Symbolic analysis: elimination tree, postorder, column counts,
  /// supernodes (chains of columns with nested structure), their row
  /// structures and where each entry of the matrix goes in them.
  ///   lower  n by n, compressed, its lower triangle (row >= column) holding
  ///          the pattern of every later Factorize
  ///   order  n fill-reducing order: order[k] is the unknown eliminated k-th
  ///          (a permutation of 0..n-1); refined here by a postorder
  void Analyze(const Eigen::SparseMatrix<double>& lower, const std::vector<int>& order);

  /// Numeric factorization of a matrix with the analysed pattern.
  ///   lower  as in Analyze, the same pattern (same outer and inner indices)
  ///   returns false where a pivot is not positive (not positive definite)
  bool Factorize(const Eigen::SparseMatrix<double>& lower);

  /// Solves A X = B in place after a successful Factorize.
  ///   B  n by k, in the original numbering of the unknowns
  void Solve(Eigen::MatrixXd& B) const;

  /// Entries of L stored (the supernodal panels, diagonal included).
  Eigen::Index FactorNonZeros() const;

  /// Smallest pivot d_j = L(j,j)^2 of the last factorization (<= 0 where it failed).
  double MinimumPivot() const { return this->SmallestPivot; }

  /// Number of supernodes of the analysis.
  int NumberOfSupernodes() const { return static_cast<int>(this->FirstColumn.size()) - 1; }

private:
  /// Supernode s: its first column, its numbers of columns and rows, its
  /// rows (sorted, its own columns first) and where its panel starts in Values.
  struct SupernodeView
  {
    int First;
    int Columns;
    int RowCount;
    const int* Rows;
    Eigen::Index Offset;
  };
  SupernodeView Supernode(int s) const;

  int Size = 0;
  // Position in the elimination order of each unknown, and its inverse.
  std::vector<int> Position;
  std::vector<int> Order;
  // Supernode s holds the columns [FirstColumn[s], FirstColumn[s + 1]); its
  // rows (sorted, its own columns first) are Rows[RowStart[s], RowStart[s + 1]),
  // its panel (rows by columns, column-major) Values[ValueStart[s], ...).
  std::vector<int> FirstColumn;
  std::vector<int> RowStart;
  std::vector<int> Rows;
  std::vector<Eigen::Index> ValueStart;
  // Supernode of each (permuted) column.
  std::vector<int> SupernodeOf;
  // The entries of the analysed matrix by supernode: supernode s gets those
  // in [EntryStart[s], EntryStart[s + 1]), entry e the stored value
  // EntrySource[e] of the matrix at offset EntryTarget[e] of its panel.
  std::vector<int> EntryStart;
  std::vector<int> EntrySource;
  std::vector<Eigen::Index> EntryTarget;
  std::vector<double> Values;
  // Workspace of Factorize (kept to avoid reallocations).
  std::vector<int> RelativeRow;
  std::vector<double> Update;
  double SmallestPivot = 0.0;
};

} // namespace omtparam

#endif
