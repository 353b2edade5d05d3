// SPDX-License-Identifier: GPL-3.0-or-later
#include "SparseSolver.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <string>

namespace omtparam
{

struct SparseCholeskySolver::Internals
{
  std::vector<int> Pinned;
  // Full index -> reduced index (-1 for pinned), and its inverse.
  std::vector<int> Reduced;
  std::vector<int> Full;
  Eigen::Index Size = -1;
  // Pattern of the last analysed reduced matrix.
  std::vector<int> OuterIndex;
  std::vector<int> InnerIndex;
  bool Analysed = false;
  bool Factorized = false;
  int Analyses = 0;
  int Factorizations = 0;
  double MinimumPivot = 0.0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> LDLT;

  void BuildMaps(Eigen::Index n)
  {
    this->Size = n;
    this->Reduced.assign(static_cast<size_t>(n), 0);
    for (int p : this->Pinned)
    {
      if (p >= 0 && p < n)
      {
        this->Reduced[static_cast<size_t>(p)] = -1;
      }
    }
    this->Full.clear();
    for (Eigen::Index i = 0; i < n; ++i)
    {
      if (this->Reduced[static_cast<size_t>(i)] >= 0)
      {
        this->Reduced[static_cast<size_t>(i)] = static_cast<int>(this->Full.size());
        this->Full.push_back(static_cast<int>(i));
      }
    }
    this->Analysed = false;
  }
};

SparseCholeskySolver::SparseCholeskySolver()
  : Impl(new Internals)
{
}

SparseCholeskySolver::~SparseCholeskySolver() = default;

void SparseCholeskySolver::SetPinned(const std::vector<int>& pinned)
{
  this->Impl->Pinned = pinned;
  this->Impl->Size = -1;
  this->Impl->Analysed = false;
  this->Impl->Factorized = false;
}

Status SparseCholeskySolver::Factorize(const Eigen::SparseMatrix<double>& A, double shift)
{
  Internals& d = *this->Impl;
  d.Factorized = false;
  if (A.rows() != A.cols())
  {
    return Status(StatusCode::InvalidParameter, "SparseCholeskySolver: matrix is not square");
  }
  if (A.rows() != d.Size)
  {
    d.BuildMaps(A.rows());
  }
  const int m = static_cast<int>(d.Full.size());
  // Lower triangle of the reduced matrix, column-major, built column by column
  // (rows sorted because A's inner indices are sorted).
  Eigen::SparseMatrix<double> R(m, m);
  {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<size_t>(A.nonZeros() / 2 + m));
    for (Eigen::Index c = 0; c < A.outerSize(); ++c)
    {
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it)
      {
        const int r = d.Reduced[static_cast<size_t>(it.row())];
        const int cc = d.Reduced[static_cast<size_t>(it.col())];
        if (r < 0 || cc < 0 || r < cc)
        {
          continue;
        }
        entries.emplace_back(r, cc, it.value());
      }
    }
    if (shift != 0.0)
    {
      for (int i = 0; i < m; ++i)
      {
        entries.emplace_back(i, i, shift);
      }
    }
    R.setFromTriplets(entries.begin(), entries.end());
  }
  R.makeCompressed();
  const bool samePattern = d.Analysed &&
    static_cast<Eigen::Index>(d.InnerIndex.size()) == R.nonZeros() &&
    std::equal(d.OuterIndex.begin(), d.OuterIndex.end(), R.outerIndexPtr()) &&
    std::equal(d.InnerIndex.begin(), d.InnerIndex.end(), R.innerIndexPtr());
  if (!samePattern)
  {
    d.LDLT.analyzePattern(R);
    d.OuterIndex.assign(R.outerIndexPtr(), R.outerIndexPtr() + m + 1);
    d.InnerIndex.assign(R.innerIndexPtr(), R.innerIndexPtr() + R.nonZeros());
    d.Analysed = true;
    ++d.Analyses;
  }
  d.LDLT.factorize(R);
  ++d.Factorizations;
  if (d.LDLT.info() != Eigen::Success)
  {
    return Status(StatusCode::NumericalFailure, "sparse Cholesky factorization failed");
  }
  d.MinimumPivot = m > 0 ? d.LDLT.vectorD().minCoeff() : 1.0;
  if (!(d.MinimumPivot > 0.0))
  {
    return Status(StatusCode::NumericalFailure,
      "sparse Cholesky: matrix is not positive definite (pivot " + std::to_string(d.MinimumPivot) +
        ")");
  }
  d.Factorized = true;
  return Status::Success();
}

Eigen::MatrixXd SparseCholeskySolver::Solve(const Eigen::MatrixXd& b) const
{
  const Internals& d = *this->Impl;
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(b.rows(), b.cols());
  if (!d.Factorized || b.rows() != d.Size)
  {
    return x;
  }
  const Eigen::Index m = static_cast<Eigen::Index>(d.Full.size());
  Eigen::MatrixXd rb(m, b.cols());
  for (Eigen::Index i = 0; i < m; ++i)
  {
    rb.row(i) = b.row(d.Full[static_cast<size_t>(i)]);
  }
  const Eigen::MatrixXd rx = d.LDLT.solve(rb);
  for (Eigen::Index i = 0; i < m; ++i)
  {
    x.row(d.Full[static_cast<size_t>(i)]) = rx.row(i);
  }
  return x;
}

int SparseCholeskySolver::NumberOfAnalyses() const
{
  return this->Impl->Analyses;
}

int SparseCholeskySolver::NumberOfFactorizations() const
{
  return this->Impl->Factorizations;
}

double SparseCholeskySolver::MinimumPivot() const
{
  return this->Impl->MinimumPivot;
}

} // namespace omtparam
