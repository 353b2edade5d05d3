// SPDX-License-Identifier: GPL-3.0-or-later
// SparseCholeskySolver: analysis reuse, the gauge pin, the fill-reducing
// orderings (nested dissection against AMD) on mesh-like graphs, and the
// supernodal factorization against the simplicial one.
#include "SparseSolver.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <random>
#include <vector>

using namespace omtparam;

namespace
{

/// Lower triangle of L + shift I for the graph Laplacian L of a triangulated
/// k by k grid (each quad split by one diagonal, valence 6 inside, as on a
/// mesh), with each node expanded to a `block` by `block` block coupled by
/// [2 1; 1 2] (block 2: the x and y unknowns of the face-area refinement).
Eigen::SparseMatrix<double> GridMatrix(int k, int block, double shift)
{
  const int nodes = k * k;
  std::vector<Eigen::Triplet<double>> t;
  auto couple = [&](int a, int b, double w)
  {
    for (int p = 0; p < block; ++p)
    {
      for (int q = 0; q < block; ++q)
      {
        const double c = w * (p == q ? 2.0 : 1.0);
        const int row = a * block + p, column = b * block + q;
        if (row >= column)
        {
          t.emplace_back(row, column, c);
        }
      }
    }
  };
  auto edge = [&](int a, int b)
  {
    couple(std::max(a, b), std::min(a, b), -1.0);
    couple(a, a, 1.0);
    couple(b, b, 1.0);
  };
  for (int i = 0; i < k; ++i)
  {
    for (int j = 0; j < k; ++j)
    {
      const int v = i * k + j;
      if (j + 1 < k)
      {
        edge(v, v + 1);
      }
      if (i + 1 < k)
      {
        edge(v, v + k);
      }
      if (i + 1 < k && j + 1 < k)
      {
        edge(v, v + k + 1);
      }
      couple(v, v, shift);
    }
  }
  Eigen::SparseMatrix<double> A(nodes * block, nodes * block);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

/// Lower triangle of a random sparse symmetric positive definite matrix:
/// each unknown coupled to its successor and to three random others, with
/// weights in [-1, 1], and a diagonal just above the sum of their magnitudes
/// (an irregular pattern, unlike a mesh's).
Eigen::SparseMatrix<double> RandomMatrix(int n, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> other(0, n - 1);
  std::uniform_real_distribution<double> weight(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd diagonal = Eigen::VectorXd::Constant(n, 1e-2);
  auto couple = [&](int a, int b)
  {
    if (a == b)
    {
      return;
    }
    const double w = weight(random);
    t.emplace_back(std::max(a, b), std::min(a, b), w);
    diagonal(a) += std::abs(w);
    diagonal(b) += std::abs(w);
  };
  for (int i = 0; i < n; ++i)
  {
    if (i + 1 < n)
    {
      couple(i, i + 1);
    }
    for (int e = 0; e < 3; ++e)
    {
      couple(i, other(random));
    }
  }
  for (int i = 0; i < n; ++i)
  {
    t.emplace_back(i, i, diagonal(i));
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end()); // repeated pairs are summed
  return A;
}

/// Solves A x = A x0 with the ordering and factorization; returns x (and the factor's fill).
Eigen::VectorXd SolveWith(const Eigen::SparseMatrix<double>& lower, SparseOrdering ordering,
  const Eigen::VectorXd& x0, Eigen::Index* fill,
  SparseFactorization factorization = SparseFactorization::Automatic)
{
  SparseCholeskySolver solver;
  solver.SetOrdering(ordering);
  solver.SetFactorization(factorization);
  EXPECT_TRUE(solver.Factorize(lower).Ok());
  *fill = solver.FactorNonZeros();
  const Eigen::SparseMatrix<double> full(lower.selfadjointView<Eigen::Lower>());
  return solver.Solve(full * x0).col(0);
}

} // namespace

// The solver analyses a pattern once and reuses it; a gauge pin makes a
// Laplacian solvable.
TEST(SparseCholeskySolver, ReusesAnalysisAndFixesGauge)
{
  const int n = 50;
  auto laplacian = [n](double w, bool extra)
  {
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i + 1 < n; ++i)
    {
      t.emplace_back(i + 1, i, -w);
      t.emplace_back(i, i, w);
      t.emplace_back(i + 1, i + 1, w);
    }
    if (extra)
    {
      t.emplace_back(n - 1, 1, -w);
      t.emplace_back(1, 1, w);
      t.emplace_back(n - 1, n - 1, w);
    }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    return A;
  };
  SparseCholeskySolver solver;
  solver.SetPinned({ 0 });
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, 0.0, 1.0);
  x = x.array().square();
  for (double w : { 1.0, 2.5 })
  {
    const Eigen::SparseMatrix<double> A = laplacian(w, false);
    ASSERT_TRUE(solver.Factorize(A).Ok());
    Eigen::SparseMatrix<double> full = A;
    full = Eigen::SparseMatrix<double>(A.selfadjointView<Eigen::Lower>());
    const Eigen::VectorXd b = full * x;
    const Eigen::VectorXd y = solver.Solve(b).col(0);
    EXPECT_LT((y - x).cwiseAbs().maxCoeff(), 1e-10);
  }
  EXPECT_EQ(solver.NumberOfAnalyses(), 1);
  EXPECT_EQ(solver.NumberOfFactorizations(), 2);
  ASSERT_TRUE(solver.Factorize(laplacian(1.0, true)).Ok());
  EXPECT_EQ(solver.NumberOfAnalyses(), 2);
  // Without a pin the Laplacian is singular.
  SparseCholeskySolver unpinned;
  EXPECT_FALSE(unpinned.Factorize(laplacian(1.0, false)).Ok());
  // A new ordering is a new analysis.
  solver.SetOrdering(SparseOrdering::NestedDissection);
  ASSERT_TRUE(solver.Factorize(laplacian(1.0, true)).Ok());
  EXPECT_EQ(solver.NumberOfAnalyses(), 3);
}

// A pattern that changes by a few entries per factorization (as the
// transport's Hessians do from one Newton step to the next) keeps the last
// minimum-degree order: the solutions are those of a fresh solver to
// rounding, and some factor differs from a fresh solver's (the order was
// kept). The fill per entry stays within 1 + OrderReuseFillGrowth (0.2) of
// that of the last order computed afresh; against a fresh order on each new
// pattern that allowed up to 1.29 times the fill here, hence the bound of 1.3.
// A pattern that changes by more than OrderReuseDrift (a fifth of its
// entries) gets a fresh order: its fill is a fresh solver's exactly.
TEST(SparseCholeskySolver, NearbyPatternsKeepTheOrder)
{
  const int k = 24, n = k * k; // below OrderReuseUnknowns (5,000)
  std::mt19937 random(7);
  std::uniform_int_distribution<int> node(0, n - 1);
  std::vector<std::pair<int, int>> extra;
  auto laplacian = [&]()
  {
    std::vector<Eigen::Triplet<double>> t;
    Eigen::VectorXd diagonal = Eigen::VectorXd::Constant(n, 1e-3);
    auto couple = [&](int a, int b, double w)
    {
      t.emplace_back(std::max(a, b), std::min(a, b), -w);
      diagonal(a) += w;
      diagonal(b) += w;
    };
    for (int i = 0; i < k; ++i)
    {
      for (int j = 0; j < k; ++j)
      {
        const int v = i * k + j;
        if (j + 1 < k)
        {
          couple(v, v + 1, 1.0);
        }
        if (i + 1 < k)
        {
          couple(v, v + k, 1.0 + 0.01 * j);
        }
      }
    }
    for (const auto& e : extra)
    {
      couple(e.first, e.second, 0.5);
    }
    for (int v = 0; v < n; ++v)
    {
      t.emplace_back(v, v, diagonal(v));
    }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    return A;
  };
  SparseCholeskySolver kept;
  kept.SetPinned({ 0 });
  const Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0).array().cos();
  bool keptDiffers = false;
  for (int step = 0; step < 12; ++step)
  {
    // Steps 1-10 add 3 edges near the diagonal (about 0.2 % of the entries
    // each); step 11 adds 1,000 random edges (far above the drift).
    const int added = step == 11 ? 1000 : (step == 0 ? 0 : 3);
    for (int e = 0; e < added; ++e)
    {
      const int a = node(random);
      const int b = step == 11 ? node(random) : std::min(n - 1, a + k + 1);
      if (a != b)
      {
        extra.emplace_back(a, b);
      }
    }
    const Eigen::SparseMatrix<double> A = laplacian();
    SparseCholeskySolver fresh;
    fresh.SetPinned({ 0 });
    ASSERT_TRUE(kept.Factorize(A).Ok());
    ASSERT_TRUE(fresh.Factorize(A).Ok());
    const Eigen::SparseMatrix<double> full(A.selfadjointView<Eigen::Lower>());
    Eigen::VectorXd x = x0;
    x(0) = 0.0; // the pinned unknown
    const Eigen::VectorXd b = full * x;
    const Eigen::VectorXd fromKept = kept.Solve(b).col(0);
    const Eigen::VectorXd fromFresh = fresh.Solve(b).col(0);
    EXPECT_LT((fromKept - fromFresh).cwiseAbs().maxCoeff(), 1e-9) << "step " << step;
    EXPECT_LE(
      static_cast<double>(kept.FactorNonZeros()), 1.3 * static_cast<double>(fresh.FactorNonZeros()))
      << "step " << step;
    if (step == 0 || step == 11)
    {
      EXPECT_EQ(kept.FactorNonZeros(), fresh.FactorNonZeros()) << "step " << step;
    }
    keptDiffers = keptDiffers || kept.FactorNonZeros() != fresh.FactorNonZeros();
  }
  EXPECT_TRUE(keptDiffers);
  EXPECT_EQ(kept.NumberOfAnalyses(), 12);
}

// Both orderings solve the same mesh-like systems to rounding, scalar and in
// 2 by 2 blocks (where the pairs are ordered as one graph node); with METIS
// the nested dissection leaves less fill than AMD on this regular 230 x 230
// grid (52,900 graph nodes, above the threshold of 50,000; AMD is near its
// best on regular grids), 15 % on the real meshes at 100k faces
// (Documentation/AlgorithmNotes-OMT.md).
TEST(SparseCholeskySolver, NestedDissectionSolvesWithLessFill)
{
  for (int block : { 1, 2 })
  {
    const Eigen::SparseMatrix<double> A = GridMatrix(230, block, 1e-3);
    const Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0).array().sin();
    Eigen::Index fillAMD = 0, fillNested = 0;
    const Eigen::VectorXd xAMD = SolveWith(A, SparseOrdering::MinimumDegree, x0, &fillAMD);
    const Eigen::VectorXd xNested = SolveWith(A, SparseOrdering::NestedDissection, x0, &fillNested);
    EXPECT_LT((xAMD - x0).cwiseAbs().maxCoeff(), 1e-8) << "block " << block;
    EXPECT_LT((xNested - x0).cwiseAbs().maxCoeff(), 1e-8) << "block " << block;
    if (SparseCholeskySolver::HasNestedDissection())
    {
      EXPECT_LT(static_cast<double>(fillNested), 0.97 * static_cast<double>(fillAMD))
        << "block " << block << ": nested dissection " << fillNested << ", AMD " << fillAMD;
    }
    else
    {
      EXPECT_EQ(fillNested, fillAMD);
    }
  }
}

// Below 50,000 graph nodes NestedDissection is AMD on the graph of nodes
// (the x and y of a vertex one node): on a scalar grid that is AMD itself,
// the same factor and the same bits; in 2 by 2 blocks the same fill here, and
// the same solution to rounding (the order of the unknowns within ties differs).
TEST(SparseCholeskySolver, SmallSystemsKeepMinimumDegree)
{
  for (int block : { 1, 2 })
  {
    const Eigen::SparseMatrix<double> A = GridMatrix(30, block, 1e-3); // 900 nodes
    const Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(A.rows(), 0.0, 1.0);
    for (SparseFactorization factorization :
      { SparseFactorization::Simplicial, SparseFactorization::Supernodal })
    {
      Eigen::Index fillAMD = 0, fillNested = 0;
      const Eigen::VectorXd xAMD =
        SolveWith(A, SparseOrdering::MinimumDegree, x0, &fillAMD, factorization);
      const Eigen::VectorXd xNested =
        SolveWith(A, SparseOrdering::NestedDissection, x0, &fillNested, factorization);
      EXPECT_EQ(fillNested, fillAMD) << "block " << block;
      if (block == 1)
      {
        EXPECT_EQ((xAMD - xNested).cwiseAbs().maxCoeff(), 0.0);
      }
      else
      {
        EXPECT_LT((xAMD - xNested).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT((xNested - x0).cwiseAbs().maxCoeff(), 1e-10);
      }
    }
  }
}

// The supernodal factorization solves what the simplicial one solves, to
// rounding: mesh-like grids (scalar and in 2 by 2 blocks) and irregular random
// patterns, with pinned unknowns and several right-hand sides, through
// refactorizations with new values on the same pattern.
TEST(SparseCholeskySolver, SupernodalMatchesSimplicial)
{
  std::vector<Eigen::SparseMatrix<double>> matrices = { GridMatrix(40, 1, 1e-3),
    GridMatrix(60, 2, 1e-2), RandomMatrix(3000, 7), RandomMatrix(500, 11) };
  for (std::size_t which = 0; which < matrices.size(); ++which)
  {
    const Eigen::SparseMatrix<double>& A = matrices[which];
    const Eigen::Index n = A.rows();
    const Eigen::SparseMatrix<double> full(A.selfadjointView<Eigen::Lower>());
    Eigen::MatrixXd X0(n, 3);
    for (Eigen::Index i = 0; i < n; ++i)
    {
      X0(i, 0) = std::sin(0.37 * static_cast<double>(i));
      X0(i, 1) = std::cos(0.11 * static_cast<double>(i));
      X0(i, 2) = 1.0;
    }
    for (SparseOrdering ordering :
      { SparseOrdering::MinimumDegree, SparseOrdering::NestedDissection })
    {
      SparseCholeskySolver simplicial, supernodal;
      simplicial.SetFactorization(SparseFactorization::Simplicial);
      supernodal.SetFactorization(SparseFactorization::Supernodal);
      for (SparseCholeskySolver* solver : { &simplicial, &supernodal })
      {
        solver->SetOrdering(ordering);
        solver->SetPinned({ 0, static_cast<int>(n / 2) });
      }
      for (double scale : { 1.0, 3.0 })
      {
        const Eigen::SparseMatrix<double> scaled = scale * A;
        ASSERT_TRUE(simplicial.Factorize(scaled).Ok());
        ASSERT_TRUE(supernodal.Factorize(scaled).Ok()) << "matrix " << which;
        EXPECT_FALSE(simplicial.IsSupernodal());
        EXPECT_TRUE(supernodal.IsSupernodal());
        // The right-hand side of X0 with the pinned rows zero (as Solve returns them).
        Eigen::MatrixXd X = X0;
        X.row(0).setZero();
        X.row(n / 2).setZero();
        const Eigen::MatrixXd B = scale * (full * X);
        const Eigen::MatrixXd a = simplicial.Solve(B), b = supernodal.Solve(B);
        // Pinned rows and columns are removed: compare away from them.
        Eigen::MatrixXd difference = a - b;
        EXPECT_LT(difference.cwiseAbs().maxCoeff(), 1e-9 * X.cwiseAbs().maxCoeff())
          << "matrix " << which << " scale " << scale;
        EXPECT_LT((b - X).cwiseAbs().maxCoeff(), 1e-8) << "matrix " << which;
        EXPECT_NEAR(
          supernodal.MinimumPivot(), simplicial.MinimumPivot(), 1e-9 * simplicial.MinimumPivot());
      }
      EXPECT_EQ(supernodal.NumberOfAnalyses(), 1);
      // The same fill (a postorder of the same ordering), the diagonal stored
      // as well (Eigen's LDL^T keeps it in D): no explicit zeros from 5,000
      // unknowns; below, relaxed supernodes store at most 30 % zeros each.
      const Eigen::Index entries = simplicial.FactorNonZeros() + n - 2;
      if (n - 2 >= 5000)
      {
        EXPECT_EQ(supernodal.FactorNonZeros(), entries) << "matrix " << which;
      }
      else
      {
        EXPECT_GT(supernodal.FactorNonZeros(), entries) << "matrix " << which;
        EXPECT_LE(static_cast<double>(supernodal.FactorNonZeros()),
          static_cast<double>(entries) / 0.7)
          << "matrix " << which;
      }
    }
  }
}

// Disconnected patterns (an elimination forest: two grids, isolated
// unknowns, a 1 by 1 system) and dense blocks factorize supernodally as
// simplicially.
TEST(SparseCholeskySolver, SupernodalHandlesForestsAndDenseBlocks)
{
  const Eigen::SparseMatrix<double> a = GridMatrix(12, 1, 1e-2), b = GridMatrix(7, 2, 1e-1);
  const int isolated = 5, dense = 9;
  const int n = static_cast<int>(a.rows() + b.rows()) + isolated + dense;
  std::vector<Eigen::Triplet<double>> t;
  auto copy = [&t](const Eigen::SparseMatrix<double>& block, int offset)
  {
    for (int c = 0; c < block.outerSize(); ++c)
    {
      for (Eigen::SparseMatrix<double>::InnerIterator it(block, c); it; ++it)
      {
        t.emplace_back(offset + static_cast<int>(it.row()), offset + c, it.value());
      }
    }
  };
  copy(a, 0);
  copy(b, static_cast<int>(a.rows()));
  int offset = static_cast<int>(a.rows() + b.rows());
  for (int i = 0; i < isolated; ++i, ++offset)
  {
    t.emplace_back(offset, offset, 2.0 + i);
  }
  for (int i = 0; i < dense; ++i) // a dense block: I + 0.5 (all ones)
  {
    for (int j = 0; j <= i; ++j)
    {
      t.emplace_back(offset + i, offset + j, (i == j ? 1.0 : 0.0) + 0.5);
    }
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SparseMatrix<double> one(1, 1);
  one.insert(0, 0) = 4.0;
  for (const Eigen::SparseMatrix<double>* matrix : { &A, &one })
  {
    const Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(matrix->rows(), 1.0, 2.0).array().cos();
    Eigen::Index fill = 0;
    const Eigen::VectorXd simplicial =
      SolveWith(*matrix, SparseOrdering::MinimumDegree, x0, &fill, SparseFactorization::Simplicial);
    const Eigen::VectorXd supernodal =
      SolveWith(*matrix, SparseOrdering::MinimumDegree, x0, &fill, SparseFactorization::Supernodal);
    EXPECT_LT((supernodal - x0).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((supernodal - simplicial).cwiseAbs().maxCoeff(), 1e-12);
  }
  // Every unknown pinned: nothing to factorize, zeros returned.
  SparseCholeskySolver all;
  all.SetFactorization(SparseFactorization::Supernodal);
  all.SetPinned({ 0 });
  ASSERT_TRUE(all.Factorize(one).Ok());
  EXPECT_EQ(all.Solve(Eigen::VectorXd::Ones(1)).cwiseAbs().maxCoeff(), 0.0);
}

// Automatic: nested-dissection patterns and large ones are supernodal, small
// minimum-degree ones simplicial.
TEST(SparseCholeskySolver, AutomaticChoosesByOrderingAndSize)
{
  const Eigen::SparseMatrix<double> small = GridMatrix(40, 1, 1e-3);  // 1,600 unknowns
  const Eigen::SparseMatrix<double> large = GridMatrix(180, 1, 1e-3); // 32,400 unknowns
  SparseCholeskySolver solver;
  EXPECT_FALSE(solver.IsSupernodal());
  ASSERT_TRUE(solver.Factorize(small).Ok());
  EXPECT_FALSE(solver.IsSupernodal());
  ASSERT_TRUE(solver.Factorize(large).Ok());
  EXPECT_TRUE(solver.IsSupernodal());
  solver.SetOrdering(SparseOrdering::NestedDissection);
  ASSERT_TRUE(solver.Factorize(small).Ok());
  EXPECT_TRUE(solver.IsSupernodal());
}

// A matrix that is not positive definite, or singular, is refused by both
// factorizations (the callers then damp or shift and try again).
TEST(SparseCholeskySolver, SupernodalRefusesIndefiniteMatrices)
{
  for (SparseFactorization factorization :
    { SparseFactorization::Simplicial, SparseFactorization::Supernodal })
  {
    // A grid Laplacian shifted down by more than its smallest eigenvalue.
    Eigen::SparseMatrix<double> A = GridMatrix(30, 1, -0.05);
    SparseCholeskySolver solver;
    solver.SetFactorization(factorization);
    const Status status = solver.Factorize(A);
    EXPECT_FALSE(status.Ok());
    EXPECT_EQ(status.Code, StatusCode::NumericalFailure);
    // The same pattern with a positive shift: the analysis is reused, the factorization succeeds.
    EXPECT_TRUE(solver.Factorize(GridMatrix(30, 1, 0.05)).Ok());
    EXPECT_EQ(solver.NumberOfAnalyses(), 1);
    // The unshifted Laplacian is singular (constants in its kernel).
    SparseCholeskySolver singular;
    singular.SetFactorization(factorization);
    EXPECT_FALSE(singular.Factorize(GridMatrix(30, 1, 0.0)).Ok());
  }
}

// The shift argument: added to every diagonal entry of the reduced matrix,
// also where the matrix stores none, with upper-triangle entries ignored and
// pinned rows dropped; checked against a dense solve of the shifted system.
TEST(SparseCholeskySolver, ShiftAddsToEveryDiagonalEntry)
{
  const int n = 40;
  std::vector<Eigen::Triplet<double>> entries;
  std::mt19937 generator(3);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int i = 0; i < n; ++i)
  {
    if (i % 3 != 0)
    {
      entries.emplace_back(i, i, 0.5 + std::abs(uniform(generator))); // every third stored empty
    }
    for (int j : { i + 1, i + 7 })
    {
      if (j < n)
      {
        const double value = 0.1 * uniform(generator);
        entries.emplace_back(j, i, value); // lower
        entries.emplace_back(i, j, 99.0);  // upper: must be ignored
      }
    }
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  const std::vector<int> pinned = { 5, 17 };
  const double shift = 2.0;
  Eigen::MatrixXd dense =
    Eigen::MatrixXd(Eigen::SparseMatrix<double>(A.triangularView<Eigen::Lower>()))
      .selfadjointView<Eigen::Lower>();
  dense.diagonal().array() += shift;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  std::vector<int> free;
  for (int i = 0; i < n; ++i)
  {
    if (std::find(pinned.begin(), pinned.end(), i) == pinned.end())
    {
      free.push_back(i);
    }
  }
  Eigen::MatrixXd reduced(free.size(), free.size());
  Eigen::VectorXd rb(free.size());
  for (std::size_t a = 0; a < free.size(); ++a)
  {
    rb(a) = b(free[a]);
    for (std::size_t c = 0; c < free.size(); ++c)
    {
      reduced(a, c) = dense(free[a], free[c]);
    }
  }
  const Eigen::VectorXd expected = reduced.ldlt().solve(rb);
  for (SparseFactorization factorization :
    { SparseFactorization::Simplicial, SparseFactorization::Supernodal })
  {
    SparseCholeskySolver solver;
    solver.SetFactorization(factorization);
    solver.SetPinned(pinned);
    ASSERT_TRUE(solver.Factorize(A, shift).Ok());
    const Eigen::VectorXd x = solver.Solve(b).col(0);
    for (int p : pinned)
    {
      EXPECT_EQ(x(p), 0.0);
    }
    for (std::size_t a = 0; a < free.size(); ++a)
    {
      EXPECT_NEAR(x(free[a]), expected(a), 1e-12);
    }
    // Without the shift the matrix with its empty diagonal entries is not positive definite.
    EXPECT_FALSE(solver.Factorize(A).Ok());
  }
}
