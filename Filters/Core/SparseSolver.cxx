// SPDX-License-Identifier: GPL-3.0-or-later
#include "SparseSolver.h"

#include "SupernodalCholesky.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>

#ifdef OMTPARAM_HAS_METIS
#include <metis.h>
#endif

#include <algorithm>
#include <mutex>
#include <string>

namespace omtparam
{

namespace
{

/// From this many unknowns on, patterns that change between factorizations
/// (MinimumDegree: the Ricci flow's and the transport's) are factorized
/// supernodally. On triangulated grids (AMD, analysis and one numeric
/// factorization) the two break even near 7,000 unknowns and the supernodal
/// one is 1.5x faster at 28,900 (AlgorithmNotes-OMT.md, "A supernodal
/// factorization"), but on the real meshes a threshold of 6,000 was mixed
/// (amoeba_annulus and lion_face_5holes 4-7 % slower end to end, brain and
/// colon_descending 3-4 % faster): their stage-1 and transport matrices gain
/// less than the grids'.
constexpr int SupernodalThreshold = 30000;

/// Approximate minimum degree for Eigen's simplicial Cholesky (its Ordering
/// concept), given both triangles of a symmetric pattern, as the simplicial
/// analysis and FillReducingOrder pass it. Eigen's AMDOrdering first forms
/// the pattern of A + A^T, which for a symmetric A is A again (a transpose,
/// then a sum): 0.28 ms of the 3.0 ms analysis of amoeba_annulus' 7,343
/// transport unknowns, AMD itself 2.0 ms. One transpose (0.09 ms) gives that
/// pattern with the same sorted columns, so the order is the same.
struct SymmetricMinimumDegreeOrdering
{
  using PermutationType = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

  /// An order to return instead of computing one (OrderReuseDrift), set by
  /// SparseCholeskySolver around an analysis: Eigen's simplicial Cholesky
  /// constructs its ordering object itself, so the order cannot be handed to
  /// it otherwise. Per thread, since solvers on other threads analyse at once.
  static thread_local const PermutationType* Preset;

  ///   A  n by n, both triangles of a structurally symmetric matrix
  ///   permutation  output: position in the new order -> original unknown
  template <typename MatrixType>
  void operator()(const MatrixType& A, PermutationType& permutation)
  {
    if (Preset != nullptr && Preset->size() == A.cols())
    {
      permutation = *Preset;
      return;
    }
    Eigen::SparseMatrix<typename MatrixType::Scalar, Eigen::ColMajor, int> symmetric =
      A.transpose();
    Eigen::internal::minimum_degree_ordering(symmetric, permutation);
  }
};
thread_local const SymmetricMinimumDegreeOrdering::PermutationType*
  SymmetricMinimumDegreeOrdering::Preset = nullptr;

/// Below OrderReuseUnknowns unknowns, a changed pattern keeps the
/// minimum-degree order of the last analysis while the entries added and
/// removed since that order was computed stay within OrderReuseDrift of the
/// new pattern's entries, and the fill per entry of the matrix stays within
/// OrderReuseFillGrowth of that of the last order computed afresh (else it is
/// computed afresh after all). On small systems Eigen's AMD costs more than a
/// numeric factorization: 0.16-0.40 ms for the 639 unknowns of colon_splenic's
/// transport and stage 1, ~0.1 ms for the factorization. The transport's
/// Hessians (the power diagrams' adjacency) change by a few edges per Newton
/// step once the cells settle, and stage 1's by its Delaunay flips. Measured
/// 2026-12-22 (medians of 41 runs, three times): colon_splenic 23.8 -> 22.8
/// ms end to end. Above the limit the fill costs more than the orders save:
/// brain_fsaverage5_left_disk (9,300 transport unknowns) 0.393 -> 0.405 s,
/// lion_face_5holes and face_disk (16-17k) 3-5 % slower; amoeba_annulus (7,300)
/// gained 4 % and colon_caecum (4,800) nothing measurable
/// (AlgorithmNotes-OMT.md).
constexpr double OrderReuseDrift = 0.2;
constexpr double OrderReuseFillGrowth = 0.2;
constexpr int OrderReuseUnknowns = 5000;

/// Fill-reducing ordering for Eigen's simplicial Cholesky (its Ordering
/// concept): METIS nested dissection, or AMD without METIS and below
/// NestedDissectionThreshold graph nodes. Nested dissection leaves 14-15 %
/// less fill than AMD on the real meshes at 100k faces; since the refinement
/// runs in halves, supernodally, that no longer buys time below the
/// threshold (Documentation/AlgorithmNotes-OMT.md). Consecutive unknowns whose
/// columns have the same pattern (the x and y of one vertex) become one graph
/// node, so METIS, or AMD, orders a graph half the size and keeps each pair
/// together. AMD on the refinement's graph of unknowns took 0.68-0.80 ms per
/// pass of colon_splenic (1,118-1,198 unknowns), about three of its
/// factorizations; on the graph of vertices it takes a quarter of that.
struct NestedDissectionOrdering
{
  using PermutationType = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

  /// Below this many graph nodes AMD is used. METIS took 8-14 ms for the
  /// ~3,500-node halves of amoeba_annulus' refinement passes (AMD ~1 ms),
  /// one at a time (its lock below), and the factorizations it saved did not
  /// pay for it up to the 27k-node halves of hand_disk; at the 106k-node
  /// halves of hand_disk subdivided once (423k faces) AMD's refinement was
  /// still 0.5 s faster (8.2 s against 8.7 s) but needed 10 % more memory
  /// (1,055 MiB peak against 958). Measured 2026-12-22, end to end:
  /// lion_face_5holes 1.20 -> 1.14 s, face_alex_3holes 0.77 -> 0.72 s,
  /// colon_descending 1.80 -> 1.71 s, hand_disk 5.77 -> 5.55-5.58 s.
  static constexpr int NestedDissectionThreshold = 50000;

  /// The graph of supervariables of a symmetric pattern: column j + 1 joins
  /// j's node when both hold the same rows.
  struct NodeGraph
  {
    std::vector<int> First;     // first column of each node, and n at the end
    std::vector<int> Offsets;   // node c's neighbours: Adjacency[Offsets[c], Offsets[c + 1])
    std::vector<int> Adjacency; // without self loops

    int Nodes() const { return static_cast<int>(this->First.size()) - 1; }
  };

  template <typename MatrixType>
  static NodeGraph Supervariables(const MatrixType& A)
  {
    const int n = static_cast<int>(A.cols());
    NodeGraph graph;
    std::vector<int> node(static_cast<std::size_t>(n), 0);
    for (int j = 0; j < n; ++j)
    {
      const bool same = j > 0 && graph.First.back() == j - 1 &&
        A.outerIndexPtr()[j + 1] - A.outerIndexPtr()[j] ==
          A.outerIndexPtr()[j] - A.outerIndexPtr()[j - 1] &&
        std::equal(A.innerIndexPtr() + A.outerIndexPtr()[j],
          A.innerIndexPtr() + A.outerIndexPtr()[j + 1],
          A.innerIndexPtr() + A.outerIndexPtr()[j - 1]);
      if (!same)
      {
        graph.First.push_back(j);
      }
      node[static_cast<std::size_t>(j)] = static_cast<int>(graph.First.size()) - 1;
    }
    const int nodes = static_cast<int>(graph.First.size());
    graph.First.push_back(n);
    graph.Offsets.assign(static_cast<std::size_t>(nodes) + 1, 0);
    graph.Adjacency.reserve(static_cast<std::size_t>(A.nonZeros()));
    std::vector<int> mark(static_cast<std::size_t>(nodes), -1);
    for (int c = 0; c < nodes; ++c)
    {
      mark[static_cast<std::size_t>(c)] = c;
      for (int j = graph.First[static_cast<std::size_t>(c)];
           j < graph.First[static_cast<std::size_t>(c) + 1]; ++j)
      {
        for (int p = A.outerIndexPtr()[j]; p < A.outerIndexPtr()[j + 1]; ++p)
        {
          const int other = node[static_cast<std::size_t>(A.innerIndexPtr()[p])];
          if (mark[static_cast<std::size_t>(other)] != c)
          {
            mark[static_cast<std::size_t>(other)] = c;
            graph.Adjacency.push_back(other);
          }
        }
      }
      graph.Offsets[static_cast<std::size_t>(c) + 1] = static_cast<int>(graph.Adjacency.size());
    }
    return graph;
  }

  /// The columns in the order of their nodes (nodeOrder[k]: the node
  /// eliminated k-th), each node's columns in their own order.
  static void ExpandNodeOrder(
    const NodeGraph& graph, const int* nodeOrder, PermutationType& permutation)
  {
    permutation.resize(graph.First.back());
    int position = 0;
    for (int k = 0; k < graph.Nodes(); ++k)
    {
      const std::size_t c = static_cast<std::size_t>(nodeOrder[k]);
      for (int j = graph.First[c]; j < graph.First[c + 1]; ++j)
      {
        permutation.indices()(position++) = j;
      }
    }
  }

  ///   A  n by n, both triangles of a structurally symmetric matrix
  ///   permutation  output: position in the new order -> original unknown
  template <typename MatrixType>
  void operator()(const MatrixType& A, PermutationType& permutation)
  {
    const NodeGraph graph = Supervariables(A);
#ifdef OMTPARAM_HAS_METIS
    if (graph.Nodes() >= NestedDissectionThreshold && NestedDissection(graph, permutation))
    {
      return;
    }
#endif
    // AMD on the node graph (Eigen's wants both triangles and the diagonal).
    const int nodes = graph.Nodes();
    Eigen::SparseMatrix<double, Eigen::ColMajor, int> pattern(nodes, nodes);
    pattern.reserve(static_cast<Eigen::Index>(graph.Adjacency.size()) + nodes);
    std::vector<int> rows;
    for (int c = 0; c < nodes; ++c)
    {
      pattern.startVec(c);
      rows.assign(graph.Adjacency.begin() + graph.Offsets[static_cast<std::size_t>(c)],
        graph.Adjacency.begin() + graph.Offsets[static_cast<std::size_t>(c) + 1]);
      rows.push_back(c); // distinct from the neighbours: no self loops
      std::sort(rows.begin(), rows.end());
      for (int r : rows)
      {
        pattern.insertBack(r, c) = 1.0;
      }
    }
    pattern.finalize();
    PermutationType nodePermutation;
    Eigen::internal::minimum_degree_ordering(pattern, nodePermutation);
    ExpandNodeOrder(graph, nodePermutation.indices().data(), permutation);
  }

#ifdef OMTPARAM_HAS_METIS
  static bool NestedDissection(const NodeGraph& graph, PermutationType& permutation)
  {
    // The node graph has no self loops (METIS wants none).
    idx_t nodes = static_cast<idx_t>(graph.Nodes());
    std::vector<idx_t> offsets(graph.Offsets.begin(), graph.Offsets.end());
    std::vector<idx_t> adjacency(graph.Adjacency.begin(), graph.Adjacency.end());
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_NUMBERING] = 0;
    options[METIS_OPTION_SEED] = 1; // the same ordering, hence the same bits, every run
    std::vector<idx_t> order(static_cast<std::size_t>(nodes)),
      inverse(static_cast<std::size_t>(nodes));
    // One ordering at a time: with two at once (the refinement's halves,
    // AreaPreservingMap.cxx) two runs gave maps 1e-14 apart despite the fixed
    // seed, so METIS's random state is evidently shared by the process.
    static std::mutex metisMutex;
    std::lock_guard<std::mutex> lock(metisMutex);
    if (METIS_NodeND(&nodes, offsets.data(), adjacency.data(), nullptr, options, order.data(),
          inverse.data()) != METIS_OK)
    {
      return false;
    }
    std::vector<int> nodeOrder(order.begin(), order.end());
    ExpandNodeOrder(graph, nodeOrder.data(), permutation);
    return true;
  }
#endif
};

} // namespace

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
  SparseOrdering Ordering = SparseOrdering::MinimumDegree;
  SparseFactorization Factorization = SparseFactorization::Automatic;
  // Whether the current analysis is supernodal (Factor) or simplicial (an LDLT below).
  bool Supernodal = false;
  // The minimum-degree order of the last simplicial analysis, and the
  // entries its patterns have changed by since it was computed afresh.
  SymmetricMinimumDegreeOrdering::PermutationType LastOrder;
  Eigen::Index DriftSinceOrder = 0;
  double FreshOrderFill = 0.0;
  SupernodalCholesky Factor;
  // One simplicial factorization object per ordering (Eigen fixes it at compile time).
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, NestedDissectionOrdering>
    NestedDissectionLDLT;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, SymmetricMinimumDegreeOrdering>
    MinimumDegreeLDLT;

  /// Calls function(factorization) on the one of the current ordering.
  template <typename Function>
  decltype(auto) WithLDLT(Function&& function)
  {
    return this->Ordering == SparseOrdering::MinimumDegree ? function(this->MinimumDegreeLDLT)
                                                           : function(this->NestedDissectionLDLT);
  }
  template <typename Function>
  decltype(auto) WithLDLT(Function&& function) const
  {
    return this->Ordering == SparseOrdering::MinimumDegree ? function(this->MinimumDegreeLDLT)
                                                           : function(this->NestedDissectionLDLT);
  }

  /// Whether a pattern of m unknowns is factorized supernodally.
  bool ChooseSupernodal(int m) const
  {
    switch (this->Factorization)
    {
      case SparseFactorization::Simplicial:
        return false;
      case SparseFactorization::Supernodal:
        return true;
      default:
        return this->Ordering == SparseOrdering::NestedDissection || m >= SupernodalThreshold;
    }
  }

  /// The fill-reducing order of the lower triangle R (order[k]: the unknown
  /// eliminated k-th), as the simplicial factorization computes it.
  std::vector<int> FillReducingOrder(const Eigen::SparseMatrix<double>& R) const
  {
    const Eigen::SparseMatrix<double> full(R.selfadjointView<Eigen::Lower>());
    NestedDissectionOrdering::PermutationType permutation;
    if (this->Ordering == SparseOrdering::MinimumDegree)
    {
      SymmetricMinimumDegreeOrdering()(full, permutation);
    }
    else
    {
      NestedDissectionOrdering()(full, permutation);
    }
    return std::vector<int>(
      permutation.indices().data(), permutation.indices().data() + permutation.size());
  }

  /// Entries in one of the analysed pattern and the pattern of R (both m by
  /// m, sorted compressed columns) but not in the other.
  Eigen::Index PatternDifference(const Eigen::SparseMatrix<double>& R) const
  {
    Eigen::Index different = 0;
    for (Eigen::Index c = 0; c < R.outerSize(); ++c)
    {
      const int* a = this->InnerIndex.data() + this->OuterIndex[static_cast<std::size_t>(c)];
      const int* aEnd = this->InnerIndex.data() + this->OuterIndex[static_cast<std::size_t>(c) + 1];
      const int* b = R.innerIndexPtr() + R.outerIndexPtr()[c];
      const int* bEnd = R.innerIndexPtr() + R.outerIndexPtr()[c + 1];
      while (a != aEnd && b != bEnd)
      {
        if (*a == *b)
        {
          ++a;
          ++b;
        }
        else
        {
          ++different;
          (*a < *b ? a : b)++;
        }
      }
      different += (aEnd - a) + (bEnd - b);
    }
    return different;
  }

  void BuildMaps(Eigen::Index n)
  {
    this->Size = n;
    this->LastOrder.resize(0);
    this->DriftSinceOrder = 0;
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

namespace
{
/// Whether A is compressed and holds only its lower triangle (row >= column in
/// every column; the rows of a compressed column are sorted, so the first
/// decides).
bool IsCompressedLowerTriangle(const Eigen::SparseMatrix<double>& A)
{
  if (!A.isCompressed())
  {
    return false;
  }
  for (Eigen::Index c = 0; c < A.outerSize(); ++c)
  {
    const int first = A.outerIndexPtr()[c];
    if (first < A.outerIndexPtr()[c + 1] && A.innerIndexPtr()[first] < c)
    {
      return false;
    }
  }
  return true;
}
} // namespace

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
  // Lower triangle of the reduced matrix, column by column in one pass: the
  // reduced indices keep the order of the full ones, so A's sorted rows stay
  // sorted (no triplet sort; it took ~0.25 ms of each factorization of 7,344
  // unknowns). The shift joins the diagonal entry, or is one where A has none.
  // A compressed lower triangle with nothing pinned and no shift is that
  // matrix already (the refinement's): it is used as it is, without the copy
  // (~3 % of colon_splenic's run end to end).
  const bool reduced = !d.Pinned.empty() || shift != 0.0 || !IsCompressedLowerTriangle(A);
  Eigen::SparseMatrix<double> copy;
  if (reduced)
  {
    copy.resize(m, m);
    copy.reserve(A.nonZeros() + m);
    for (int cc = 0; cc < m; ++cc)
    {
      copy.startVec(cc);
      bool pastDiagonal = false;
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, d.Full[static_cast<size_t>(cc)]); it;
           ++it)
      {
        const int r = d.Reduced[static_cast<size_t>(it.row())];
        if (r < cc)
        {
          continue; // upper triangle, or a pinned row (-1)
        }
        if (r > cc && !pastDiagonal && shift != 0.0)
        {
          copy.insertBack(cc, cc) = shift;
        }
        pastDiagonal = true;
        copy.insertBack(r, cc) = r == cc ? it.value() + shift : it.value();
      }
      if (!pastDiagonal && shift != 0.0)
      {
        copy.insertBack(cc, cc) = shift;
      }
    }
    copy.finalize();
  }
  const Eigen::SparseMatrix<double>& R = reduced ? copy : A;
  const bool samePattern = d.Analysed &&
    static_cast<Eigen::Index>(d.InnerIndex.size()) == R.nonZeros() &&
    std::equal(d.OuterIndex.begin(), d.OuterIndex.end(), R.outerIndexPtr()) &&
    std::equal(d.InnerIndex.begin(), d.InnerIndex.end(), R.innerIndexPtr());
  if (!samePattern)
  {
    const bool previousSupernodal = d.Supernodal;
    d.Supernodal = d.ChooseSupernodal(m);
    if (d.Supernodal)
    {
      d.Factor.Analyze(R, d.FillReducingOrder(R));
    }
    else
    {
      // A pattern close to the analysed one keeps its minimum-degree order
      // (OrderReuseDrift); the symbolic analysis is redone either way.
      const bool comparable = d.Analysed && !previousSupernodal &&
        d.Ordering == SparseOrdering::MinimumDegree && d.LastOrder.size() == m &&
        m < OrderReuseUnknowns;
      const Eigen::Index drift = comparable ? d.DriftSinceOrder + d.PatternDifference(R) : 0;
      const bool reuseOrder = comparable &&
        static_cast<double>(drift) <= OrderReuseDrift * static_cast<double>(R.nonZeros());
      d.DriftSinceOrder = reuseOrder ? drift : 0;
      SymmetricMinimumDegreeOrdering::Preset = reuseOrder ? &d.LastOrder : nullptr;
      d.WithLDLT([&](auto& ldlt) { ldlt.analyzePattern(R); });
      SymmetricMinimumDegreeOrdering::Preset = nullptr;
      if (d.Ordering == SparseOrdering::MinimumDegree)
      {
        // Entries of L per entry of R, against those of the last fresh order.
        auto fill = [&]()
        {
          return static_cast<double>(d.MinimumDegreeLDLT.matrixL().nestedExpression().nonZeros()) /
            static_cast<double>(std::max<Eigen::Index>(1, R.nonZeros()));
        };
        if (!reuseOrder)
        {
          d.FreshOrderFill = fill();
        }
        else if (fill() > (1.0 + OrderReuseFillGrowth) * d.FreshOrderFill)
        {
          d.DriftSinceOrder = 0;
          d.MinimumDegreeLDLT.analyzePattern(R);
          d.FreshOrderFill = fill();
        }
        d.LastOrder = d.MinimumDegreeLDLT.permutationPinv();
      }
    }
    d.OuterIndex.assign(R.outerIndexPtr(), R.outerIndexPtr() + m + 1);
    d.InnerIndex.assign(R.innerIndexPtr(), R.innerIndexPtr() + R.nonZeros());
    d.Analysed = true;
    ++d.Analyses;
  }
  ++d.Factorizations;
  if (d.Supernodal)
  {
    // L L^T: it stops at the first pivot that is not positive.
    const bool positive = d.Factor.Factorize(R);
    d.MinimumPivot = d.Factor.MinimumPivot();
    if (!positive)
    {
      return Status(StatusCode::NumericalFailure,
        "sparse Cholesky: matrix is not positive definite (a pivot is not positive)");
    }
  }
  else
  {
    const Eigen::ComputationInfo info = d.WithLDLT(
      [&](auto& ldlt)
      {
        ldlt.factorize(R);
        return ldlt.info();
      });
    if (info != Eigen::Success)
    {
      return Status(StatusCode::NumericalFailure, "sparse Cholesky factorization failed");
    }
    d.MinimumPivot =
      m == 0 ? 1.0 : d.WithLDLT([](auto& ldlt) { return ldlt.vectorD().minCoeff(); });
  }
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
  if (d.Supernodal)
  {
    d.Factor.Solve(rb);
  }
  else
  {
    rb = d.WithLDLT([&](const auto& ldlt) { return Eigen::MatrixXd(ldlt.solve(rb)); });
  }
  for (Eigen::Index i = 0; i < m; ++i)
  {
    x.row(d.Full[static_cast<size_t>(i)]) = rb.row(i);
  }
  return x;
}

void SparseCholeskySolver::SetOrdering(SparseOrdering ordering)
{
  if (ordering != this->Impl->Ordering)
  {
    this->Impl->Ordering = ordering;
    this->Impl->Analysed = false;
    this->Impl->Factorized = false;
  }
}

void SparseCholeskySolver::SetFactorization(SparseFactorization factorization)
{
  if (factorization != this->Impl->Factorization)
  {
    this->Impl->Factorization = factorization;
    this->Impl->Analysed = false;
    this->Impl->Factorized = false;
  }
}

bool SparseCholeskySolver::IsSupernodal() const
{
  return this->Impl->Analysed && this->Impl->Supernodal;
}

bool SparseCholeskySolver::HasNestedDissection()
{
#ifdef OMTPARAM_HAS_METIS
  return true;
#else
  return false;
#endif
}

Eigen::Index SparseCholeskySolver::FactorNonZeros() const
{
  const Internals& d = *this->Impl;
  if (!d.Factorized)
  {
    return 0;
  }
  if (d.Supernodal)
  {
    return d.Factor.FactorNonZeros();
  }
  return d.WithLDLT([](const auto& ldlt) { return ldlt.matrixL().nestedExpression().nonZeros(); });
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
