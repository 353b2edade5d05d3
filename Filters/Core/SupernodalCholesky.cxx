// SPDX-License-Identifier: GPL-3.0-or-later
#include "SupernodalCholesky.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>

namespace omtparam
{

namespace
{
/// Relaxed supernodes (SupernodalCholesky::Analyze) below this many unknowns,
/// of at most RelaxedSupernodeColumns columns and RelaxedSupernodeZeros
/// explicit zeros. On small systems the factorization's bookkeeping per
/// supernode outweighs its arithmetic: colon_splenic's refinement (1,118 and
/// 1,198 unknowns, 454 and 511 supernodes of 2.5 columns on average) spent
/// 61 % of its numeric factorization outside the dense kernels. Measured
/// 2026-12-22 (medians of 41 runs, three times, three rounds interleaved):
/// colon_splenic 22.8 -> 21.9 ms end to end; 4, 6, 16 and 32 columns or 20-50
/// % zeros were no better. Relaxed at every size, face_disk took 4 % longer
/// (0.61 -> 0.64 s) and amoeba_annulus 1.5 % (their refinement halves have
/// 7,000-17,000 unknowns), as triangulated grids did before (15 % more
/// entries, the numeric factorization 3-7 % and the solves 20-30 % slower).
constexpr int RelaxedSupernodeUnknowns = 5000;
constexpr int RelaxedSupernodeColumns = 8;
constexpr double RelaxedSupernodeZeros = 0.3;

/// Panels and updates of at most this many columns use the plain loops below
/// instead of Eigen's blocked products, Cholesky and triangular solve, whose
/// set-up (blocking, packing) outweighs their arithmetic at these sizes.
constexpr Eigen::Index SmallPanelColumns = 16;

/// out[i] += sign * sum over m < count of P_m[i] P_m[w], for i in [begin, end),
/// P_m = columns + m ld (column m of a column-major panel, leading dimension
/// ld): the inner loop of SmallPanelUpdate and SmallPanelCholesky. Four
/// columns per sweep of out: a quarter of the loads and stores of one sweep
/// per column.
void AddColumnProducts(double* out, const double* columns, Eigen::Index ld, Eigen::Index count,
  Eigen::Index w, Eigen::Index begin, Eigen::Index end, double sign)
{
  const Eigen::Index count4 = count - count % 4;
  const double* column = columns;
  for (Eigen::Index m = 0; m < count4; m += 4, column += 4 * ld)
  {
    const double* c0 = column;
    const double* c1 = column + ld;
    const double* c2 = column + 2 * ld;
    const double* c3 = column + 3 * ld;
    const double w0 = sign * c0[w], w1 = sign * c1[w], w2 = sign * c2[w], w3 = sign * c3[w];
    for (Eigen::Index i = begin; i < end; ++i)
    {
      out[i] += c0[i] * w0 + c1[i] * w1 + c2[i] * w2 + c3[i] * w3;
    }
  }
  for (Eigen::Index m = count4; m < count; ++m, column += ld)
  {
    const double weight = sign * column[w];
    for (Eigen::Index i = begin; i < end; ++i)
    {
      out[i] += column[i] * weight;
    }
  }
}

/// The lower trapezoid of P(p1:, :) P(p1:p1+columns, :)^T for a column-major
/// panel P with leading dimension ld and width k.
///   update  output, updated by columns (column-major), rows above the
///           diagonal of each column left unset
void SmallPanelUpdate(const double* panel, Eigen::Index ld, Eigen::Index k, Eigen::Index p1,
  Eigen::Index updated, Eigen::Index columns, double* update)
{
  for (Eigen::Index c = 0; c < columns; ++c)
  {
    double* u = update + c * updated;
    std::fill(u + c, u + updated, 0.0);
    AddColumnProducts(u, panel + p1, ld, k, c, c, updated, 1.0);
  }
}

/// In-place Cholesky of a column-major panel (rows by k, leading dimension
/// rows, k <= rows): its top k by k block becomes L, the rows below it that
/// block times L^-T (left-looking, column by column).
///   returns the smallest pivot L(j,j)^2, or the first pivot that is not
///   positive (possibly not a number), where it stops
double SmallPanelCholesky(double* panel, Eigen::Index rows, Eigen::Index k)
{
  double smallest = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < k; ++j)
  {
    double* column = panel + j * rows;
    AddColumnProducts(column, panel, rows, j, j, j, rows, -1.0);
    const double pivot = column[j];
    if (!(pivot > 0.0))
    {
      return pivot;
    }
    smallest = std::min(smallest, pivot);
    const double diagonal = std::sqrt(pivot), inverse = 1.0 / diagonal;
    column[j] = diagonal;
    for (Eigen::Index i = j + 1; i < rows; ++i)
    {
      column[i] *= inverse;
    }
  }
  return smallest;
}

/// Lower pattern of P A P^T by columns, strictly below the diagonal, and its
/// transpose (the strictly upper pattern by columns, i.e. the rows of the
/// lower triangle): what the elimination tree and the column counts read.
///   lower  n by n lower triangle, position  n (unknown -> position)
///   upperStart, upper  output: column k holds the rows i < k with (k, i) != 0
void PermutedUpperPattern(const Eigen::SparseMatrix<double>& lower,
  const std::vector<int>& position, std::vector<int>& upperStart, std::vector<int>& upper)
{
  const int n = static_cast<int>(lower.rows());
  upperStart.assign(static_cast<std::size_t>(n) + 1, 0);
  const int* outer = lower.outerIndexPtr();
  const int* inner = lower.innerIndexPtr();
  for (int j = 0; j < n; ++j)
  {
    for (int p = outer[j]; p < outer[j + 1]; ++p)
    {
      const int a = position[static_cast<std::size_t>(inner[p])];
      const int b = position[static_cast<std::size_t>(j)];
      if (a != b)
      {
        ++upperStart[static_cast<std::size_t>(std::max(a, b)) + 1];
      }
    }
  }
  for (int k = 0; k < n; ++k)
  {
    upperStart[static_cast<std::size_t>(k) + 1] += upperStart[static_cast<std::size_t>(k)];
  }
  upper.resize(static_cast<std::size_t>(upperStart[static_cast<std::size_t>(n)]));
  std::vector<int> next(upperStart.begin(), upperStart.end() - 1);
  for (int j = 0; j < n; ++j)
  {
    for (int p = outer[j]; p < outer[j + 1]; ++p)
    {
      const int a = position[static_cast<std::size_t>(inner[p])];
      const int b = position[static_cast<std::size_t>(j)];
      if (a != b)
      {
        upper[static_cast<std::size_t>(next[static_cast<std::size_t>(std::max(a, b))]++)] =
          std::min(a, b);
      }
    }
  }
}

/// Elimination tree (Liu's algorithm with path compression).
///   returns n parents (-1 at a root)
std::vector<int> EliminationTree(
  int n, const std::vector<int>& upperStart, const std::vector<int>& upper)
{
  std::vector<int> parent(static_cast<std::size_t>(n), -1);
  std::vector<int> ancestor(static_cast<std::size_t>(n), -1);
  for (int k = 0; k < n; ++k)
  {
    for (int p = upperStart[static_cast<std::size_t>(k)];
         p < upperStart[static_cast<std::size_t>(k) + 1]; ++p)
    {
      for (int i = upper[static_cast<std::size_t>(p)]; i != -1 && i < k;)
      {
        const int next = ancestor[static_cast<std::size_t>(i)];
        ancestor[static_cast<std::size_t>(i)] = k;
        if (next == -1)
        {
          parent[static_cast<std::size_t>(i)] = k;
        }
        i = next;
      }
    }
  }
  return parent;
}

/// Postorder of a forest, children in increasing order.
///   returns n: postorder[k] is the k-th node visited
std::vector<int> Postorder(const std::vector<int>& parent)
{
  const int n = static_cast<int>(parent.size());
  std::vector<int> head(static_cast<std::size_t>(n), -1), next(static_cast<std::size_t>(n), -1);
  for (int j = n - 1; j >= 0; --j) // pushed in reverse, so the lists run in increasing order
  {
    const int p = parent[static_cast<std::size_t>(j)];
    if (p != -1)
    {
      next[static_cast<std::size_t>(j)] = head[static_cast<std::size_t>(p)];
      head[static_cast<std::size_t>(p)] = j;
    }
  }
  std::vector<int> postorder;
  postorder.reserve(static_cast<std::size_t>(n));
  std::vector<int> stack;
  for (int root = 0; root < n; ++root)
  {
    if (parent[static_cast<std::size_t>(root)] != -1)
    {
      continue;
    }
    stack.push_back(root);
    while (!stack.empty())
    {
      const int top = stack.back();
      const int child = head[static_cast<std::size_t>(top)];
      if (child == -1)
      {
        stack.pop_back();
        postorder.push_back(top);
      }
      else
      {
        head[static_cast<std::size_t>(top)] = next[static_cast<std::size_t>(child)];
        stack.push_back(child);
      }
    }
  }
  return postorder;
}

} // namespace

void SupernodalCholesky::Analyze(
  const Eigen::SparseMatrix<double>& lower, const std::vector<int>& order)
{
  const int n = static_cast<int>(lower.rows());
  this->Size = n;
  this->Order = order;
  this->Position.assign(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < n; ++k)
  {
    this->Position[static_cast<std::size_t>(this->Order[static_cast<std::size_t>(k)])] = k;
  }
  std::vector<int> upperStart, upper;
  PermutedUpperPattern(lower, this->Position, upperStart, upper);
  std::vector<int> parent = EliminationTree(n, upperStart, upper);
  // Renumber by a postorder of the tree (the same fill): every subtree is
  // then a contiguous range of columns, which the supernodes need.
  const std::vector<int> postorder = Postorder(parent);
  bool renumber = false;
  for (int k = 0; k < n && !renumber; ++k)
  {
    renumber = postorder[static_cast<std::size_t>(k)] != k;
  }
  if (renumber)
  {
    std::vector<int> order2(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k)
    {
      order2[static_cast<std::size_t>(k)] =
        this->Order[static_cast<std::size_t>(postorder[static_cast<std::size_t>(k)])];
    }
    this->Order.swap(order2);
    for (int k = 0; k < n; ++k)
    {
      this->Position[static_cast<std::size_t>(this->Order[static_cast<std::size_t>(k)])] = k;
    }
    PermutedUpperPattern(lower, this->Position, upperStart, upper);
    // The tree itself is only relabelled: node postorder[k] becomes k.
    std::vector<int> label(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k)
    {
      label[static_cast<std::size_t>(postorder[static_cast<std::size_t>(k)])] = k;
    }
    std::vector<int> relabelled(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k)
    {
      const int p = parent[static_cast<std::size_t>(postorder[static_cast<std::size_t>(k)])];
      relabelled[static_cast<std::size_t>(k)] = p == -1 ? -1 : label[static_cast<std::size_t>(p)];
    }
    parent.swap(relabelled);
  }
  // Column counts of L (diagonal included) from the row subtrees: row k of L
  // holds the nodes on the tree paths from the entries of row k of A up to k.
  std::vector<int> counts(static_cast<std::size_t>(n), 1);
  {
    std::vector<int> mark(static_cast<std::size_t>(n), -1);
    for (int k = 0; k < n; ++k)
    {
      mark[static_cast<std::size_t>(k)] = k;
      for (int p = upperStart[static_cast<std::size_t>(k)];
           p < upperStart[static_cast<std::size_t>(k) + 1]; ++p)
      {
        for (int i = upper[static_cast<std::size_t>(p)]; mark[static_cast<std::size_t>(i)] != k;
             i = parent[static_cast<std::size_t>(i)])
        {
          mark[static_cast<std::size_t>(i)] = k;
          ++counts[static_cast<std::size_t>(i)];
        }
      }
    }
  }
  // Supernodes: column j joins the one of j - 1 when j is j - 1's parent and
  // L's column j - 1 has the structure of column j plus j itself, so the panel
  // holds no explicit zeros. Below RelaxedSupernodeUnknowns unknowns a chain
  // also joins across small differences in structure (relaxed supernodes, as
  // CHOLMOD's): while the supernode has at most RelaxedSupernodeColumns
  // columns and at most RelaxedSupernodeZeros of its panel's entries are
  // explicit zeros. Along a chain of the elimination tree each column's
  // structure lies in the next one's plus that column, so the last column's
  // structure is the panel's and the zeros stay exactly zero.
  this->FirstColumn.clear();
  this->SupernodeOf.assign(static_cast<std::size_t>(n), 0);
  const bool relax = n < RelaxedSupernodeUnknowns;
  double entries = 0.0; // of L in the current supernode's columns
  for (int j = 0; j < n; ++j)
  {
    const bool chain = j > 0 && parent[static_cast<std::size_t>(j) - 1] == j;
    bool join =
      chain && counts[static_cast<std::size_t>(j) - 1] == counts[static_cast<std::size_t>(j)] + 1;
    if (chain && !join && relax)
    {
      const double k = j - this->FirstColumn.back() + 1;
      const double rows = k + counts[static_cast<std::size_t>(j)] - 1;
      const double panel = k * rows - k * (k - 1) / 2; // the lower trapezoid
      join = k <= RelaxedSupernodeColumns &&
        1.0 - (entries + counts[static_cast<std::size_t>(j)]) / panel <= RelaxedSupernodeZeros;
    }
    if (!join)
    {
      this->FirstColumn.push_back(j);
      entries = 0.0;
    }
    entries += counts[static_cast<std::size_t>(j)];
    this->SupernodeOf[static_cast<std::size_t>(j)] = static_cast<int>(this->FirstColumn.size()) - 1;
  }
  const int supernodes = static_cast<int>(this->FirstColumn.size());
  this->FirstColumn.push_back(n);
  // Row structures, in supernode order (children come first in a postorder):
  // the supernode's columns, then the rows below them of its columns in A and
  // of its children's structures.
  std::vector<int> childHead(static_cast<std::size_t>(supernodes), -1),
    childNext(static_cast<std::size_t>(supernodes), -1);
  for (int s = supernodes - 1; s >= 0; --s)
  {
    const int last = this->FirstColumn[static_cast<std::size_t>(s) + 1] - 1;
    const int p = parent[static_cast<std::size_t>(last)];
    if (p != -1)
    {
      const int t = this->SupernodeOf[static_cast<std::size_t>(p)];
      childNext[static_cast<std::size_t>(s)] = childHead[static_cast<std::size_t>(t)];
      childHead[static_cast<std::size_t>(t)] = s;
    }
  }
  // The strictly lower pattern of P A P^T by columns (from the upper one by rows).
  std::vector<int> lowerStart(static_cast<std::size_t>(n) + 1, 0);
  for (int p : upper)
  {
    ++lowerStart[static_cast<std::size_t>(p) + 1];
  }
  for (int k = 0; k < n; ++k)
  {
    lowerStart[static_cast<std::size_t>(k) + 1] += lowerStart[static_cast<std::size_t>(k)];
  }
  std::vector<int> lowerRows(upper.size());
  {
    std::vector<int> next(lowerStart.begin(), lowerStart.end() - 1);
    for (int k = 0; k < n; ++k)
    {
      for (int p = upperStart[static_cast<std::size_t>(k)];
           p < upperStart[static_cast<std::size_t>(k) + 1]; ++p)
      {
        lowerRows[static_cast<std::size_t>(next[static_cast<std::size_t>(upper[p])]++)] = k;
      }
    }
  }
  // Supernode s has its k columns and the counts[l] - 1 rows below its last
  // column l (the structure of L's column l).
  this->RowStart.assign(static_cast<std::size_t>(supernodes) + 1, 0);
  this->ValueStart.assign(static_cast<std::size_t>(supernodes) + 1, 0);
  for (int s = 0; s < supernodes; ++s)
  {
    const int f = this->FirstColumn[static_cast<std::size_t>(s)];
    const int l = this->FirstColumn[static_cast<std::size_t>(s) + 1] - 1;
    const int rows = l - f + counts[static_cast<std::size_t>(l)];
    this->RowStart[static_cast<std::size_t>(s) + 1] =
      this->RowStart[static_cast<std::size_t>(s)] + rows;
    this->ValueStart[static_cast<std::size_t>(s) + 1] =
      this->ValueStart[static_cast<std::size_t>(s)] + static_cast<Eigen::Index>(rows) * (l - f + 1);
  }
  this->Rows.resize(static_cast<std::size_t>(this->RowStart.back()));
  std::vector<int> mark(static_cast<std::size_t>(n), -1);
  for (int s = 0; s < supernodes; ++s)
  {
    const int f = this->FirstColumn[static_cast<std::size_t>(s)];
    const int l = this->FirstColumn[static_cast<std::size_t>(s) + 1] - 1;
    int* rows = this->Rows.data() + this->RowStart[static_cast<std::size_t>(s)];
    int filled = 0;
    for (int j = f; j <= l; ++j)
    {
      rows[filled++] = j;
    }
    auto add = [&](int row)
    {
      if (row > l && mark[static_cast<std::size_t>(row)] != s)
      {
        mark[static_cast<std::size_t>(row)] = s;
        rows[filled++] = row;
      }
    };
    for (int j = f; j <= l; ++j)
    {
      for (int p = lowerStart[static_cast<std::size_t>(j)];
           p < lowerStart[static_cast<std::size_t>(j) + 1]; ++p)
      {
        add(lowerRows[static_cast<std::size_t>(p)]);
      }
    }
    for (int c = childHead[static_cast<std::size_t>(s)]; c != -1;
         c = childNext[static_cast<std::size_t>(c)])
    {
      for (int p = this->RowStart[static_cast<std::size_t>(c)];
           p < this->RowStart[static_cast<std::size_t>(c) + 1]; ++p)
      {
        add(this->Rows[static_cast<std::size_t>(p)]);
      }
    }
    std::sort(rows + (l - f + 1), rows + filled);
  }
  // Where each stored entry of A goes: the panel of its (permuted) column's
  // supernode, at its row's place in the supernode's structure; listed by
  // supernode, so that a panel is assembled, updated and factorized while it
  // is in cache.
  const int* outer = lower.outerIndexPtr();
  const int* inner = lower.innerIndexPtr();
  this->EntryStart.assign(static_cast<std::size_t>(supernodes) + 1, 0);
  for (int j = 0; j < n; ++j)
  {
    for (int q = outer[j]; q < outer[j + 1]; ++q)
    {
      const int column = std::min(this->Position[static_cast<std::size_t>(inner[q])],
        this->Position[static_cast<std::size_t>(j)]);
      ++this->EntryStart[static_cast<std::size_t>(
                           this->SupernodeOf[static_cast<std::size_t>(column)]) +
        1];
    }
  }
  for (int s = 0; s < supernodes; ++s)
  {
    this->EntryStart[static_cast<std::size_t>(s) + 1] +=
      this->EntryStart[static_cast<std::size_t>(s)];
  }
  this->EntrySource.resize(static_cast<std::size_t>(lower.nonZeros()));
  this->EntryTarget.resize(static_cast<std::size_t>(lower.nonZeros()));
  {
    // Bucketed by supernode first (the row in EntryTarget for now), then
    // placed supernode by supernode through a map from row to place: a
    // binary search per entry took 40 % of the analysis (colon_splenic).
    std::vector<int> next(this->EntryStart.begin(), this->EntryStart.end() - 1);
    std::vector<int> entryColumn(static_cast<std::size_t>(lower.nonZeros()));
    for (int j = 0; j < n; ++j)
    {
      for (int q = outer[j]; q < outer[j + 1]; ++q)
      {
        const int a = this->Position[static_cast<std::size_t>(inner[q])];
        const int b = this->Position[static_cast<std::size_t>(j)];
        const int column = std::min(a, b);
        const std::size_t e = static_cast<std::size_t>(
          next[static_cast<std::size_t>(this->SupernodeOf[static_cast<std::size_t>(column)])]++);
        this->EntrySource[e] = q;
        this->EntryTarget[e] = std::max(a, b);
        entryColumn[e] = column;
      }
    }
    std::vector<int> place(static_cast<std::size_t>(n));
    for (int s = 0; s < supernodes; ++s)
    {
      const SupernodeView view = this->Supernode(s);
      for (int t = 0; t < view.RowCount; ++t)
      {
        place[static_cast<std::size_t>(view.Rows[t])] = t;
      }
      for (int e = this->EntryStart[static_cast<std::size_t>(s)];
           e < this->EntryStart[static_cast<std::size_t>(s) + 1]; ++e)
      {
        Eigen::Index& target = this->EntryTarget[static_cast<std::size_t>(e)];
        target = static_cast<Eigen::Index>(entryColumn[static_cast<std::size_t>(e)] - view.First) *
            view.RowCount +
          place[static_cast<std::size_t>(target)];
      }
    }
  }
  // Factorize zeroes each panel before assembling it. A factor reused for a
  // larger pattern drops its old values rather than copying them over.
  const std::size_t values = static_cast<std::size_t>(this->ValueStart.back());
  if (values > this->Values.capacity())
  {
    std::vector<double>().swap(this->Values);
  }
  this->Values.resize(values);
  this->RelativeRow.assign(static_cast<std::size_t>(n), 0);
  this->SmallestPivot = 0.0;
}

bool SupernodalCholesky::Factorize(const Eigen::SparseMatrix<double>& lower)
{
  using Panel = Eigen::Map<Eigen::MatrixXd>;
  const double* a = lower.valuePtr();
  const int supernodes = this->NumberOfSupernodes();
  // Left-looking: supernode d, once factorized, is linked to the supernode of
  // its first row not yet used for an update (at NextRow[d]); when that one
  // is factorized it applies d's update and passes d on to its next row's.
  std::vector<int> head(static_cast<std::size_t>(supernodes), -1),
    link(static_cast<std::size_t>(supernodes), -1),
    nextRow(static_cast<std::size_t>(supernodes), 0);
  this->SmallestPivot = std::numeric_limits<double>::infinity();
  for (int s = 0; s < supernodes; ++s)
  {
    const SupernodeView view = this->Supernode(s);
    const int f = view.First;
    const Eigen::Index k = view.Columns, nr = view.RowCount;
    const int* rows = view.Rows;
    Panel panel(this->Values.data() + view.Offset, nr, k);
    panel.setZero();
    for (int e = this->EntryStart[static_cast<std::size_t>(s)];
         e < this->EntryStart[static_cast<std::size_t>(s) + 1]; ++e)
    {
      panel.data()[this->EntryTarget[static_cast<std::size_t>(e)]] +=
        a[this->EntrySource[static_cast<std::size_t>(e)]];
    }
    for (Eigen::Index t = 0; t < nr; ++t)
    {
      this->RelativeRow[static_cast<std::size_t>(rows[t])] = static_cast<int>(t);
    }
    const int l = f + static_cast<int>(k) - 1;
    for (int d = head[static_cast<std::size_t>(s)]; d != -1;)
    {
      const int following = link[static_cast<std::size_t>(d)];
      const SupernodeView descendant = this->Supernode(d);
      const int* dRows = descendant.Rows;
      const Eigen::Index dnr = descendant.RowCount, dk = descendant.Columns;
      const Eigen::Index p1 = nextRow[static_cast<std::size_t>(d)];
      Eigen::Index p2 = p1;
      while (p2 < dnr && dRows[p2] <= l)
      {
        ++p2;
      }
      const Eigen::Index columns = p2 - p1, updated = dnr - p1;
      const Panel dPanel(this->Values.data() + descendant.Offset, dnr, dk);
      if (this->Update.size() < static_cast<std::size_t>(updated * columns))
      {
        this->Update.resize(static_cast<std::size_t>(updated * columns));
      }
      Panel update(this->Update.data(), updated, columns);
      if (dk <= SmallPanelColumns && columns <= SmallPanelColumns)
      {
        SmallPanelUpdate(dPanel.data(), dnr, dk, p1, updated, columns, update.data());
      }
      else
      {
        update.noalias() =
          dPanel.middleRows(p1, updated) * dPanel.middleRows(p1, columns).transpose();
      }
      for (Eigen::Index c = 0; c < columns; ++c)
      {
        const Eigen::Index column = dRows[p1 + c] - f;
        double* target = panel.col(column).data();
        const double* source = update.col(c).data();
        for (Eigen::Index r = c; r < updated; ++r)
        {
          target[this->RelativeRow[static_cast<std::size_t>(dRows[p1 + r])]] -= source[r];
        }
      }
      nextRow[static_cast<std::size_t>(d)] = static_cast<int>(p2);
      if (p2 < dnr)
      {
        const int t = this->SupernodeOf[static_cast<std::size_t>(dRows[p2])];
        link[static_cast<std::size_t>(d)] = head[static_cast<std::size_t>(t)];
        head[static_cast<std::size_t>(t)] = d;
      }
      d = following;
    }
    if (k <= SmallPanelColumns)
    {
      const double smallest = SmallPanelCholesky(panel.data(), nr, k);
      if (!(smallest > 0.0))
      {
        this->SmallestPivot = 0.0;
        return false;
      }
      this->SmallestPivot = std::min(this->SmallestPivot, smallest);
    }
    else
    {
      Eigen::Ref<Eigen::MatrixXd> diagonal = panel.topRows(k);
      Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(diagonal);
      if (llt.info() != Eigen::Success)
      {
        this->SmallestPivot = 0.0;
        return false;
      }
      this->SmallestPivot =
        std::min(this->SmallestPivot, diagonal.diagonal().cwiseAbs2().minCoeff());
      if (nr > k)
      {
        diagonal.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(
          panel.bottomRows(nr - k));
      }
    }
    if (nr > k)
    {
      nextRow[static_cast<std::size_t>(s)] = static_cast<int>(k);
      const int t = this->SupernodeOf[static_cast<std::size_t>(rows[k])];
      link[static_cast<std::size_t>(s)] = head[static_cast<std::size_t>(t)];
      head[static_cast<std::size_t>(t)] = s;
    }
  }
  if (supernodes == 0)
  {
    this->SmallestPivot = 1.0;
  }
  return true;
}

void SupernodalCholesky::Solve(Eigen::MatrixXd& B) const
{
  // Column by column of B, in plain loops over the panels' columns: the
  // blocks are too small for dense kernels to pay for their set-up.
  const int supernodes = this->NumberOfSupernodes();
  Eigen::VectorXd x(this->Size);
  for (Eigen::Index column = 0; column < B.cols(); ++column)
  {
    for (int k = 0; k < this->Size; ++k)
    {
      x(k) = B(this->Order[static_cast<std::size_t>(k)], column);
    }
    // L y = P b.
    for (int s = 0; s < supernodes; ++s)
    {
      const SupernodeView view = this->Supernode(s);
      const int f = view.First, k = view.Columns, nr = view.RowCount;
      const int* rows = view.Rows;
      const double* panel = this->Values.data() + view.Offset;
      for (int j = 0; j < k; ++j, panel += nr)
      {
        const double value = x(f + j) / panel[j];
        x(f + j) = value;
        for (int i = j + 1; i < nr; ++i)
        {
          x(rows[i]) -= panel[i] * value;
        }
      }
    }
    // L^T z = y.
    for (int s = supernodes - 1; s >= 0; --s)
    {
      const SupernodeView view = this->Supernode(s);
      const int f = view.First, k = view.Columns, nr = view.RowCount;
      const int* rows = view.Rows;
      const double* panel = this->Values.data() + view.Offset;
      for (int j = k - 1; j >= 0; --j)
      {
        const double* l = panel + static_cast<std::ptrdiff_t>(j) * nr;
        double value = x(f + j);
        for (int i = j + 1; i < nr; ++i)
        {
          value -= l[i] * x(rows[i]);
        }
        x(f + j) = value / l[j];
      }
    }
    for (int k = 0; k < this->Size; ++k)
    {
      B(this->Order[static_cast<std::size_t>(k)], column) = x(k);
    }
  }
}

Eigen::Index SupernodalCholesky::FactorNonZeros() const
{
  Eigen::Index entries = 0;
  for (int s = 0; s < this->NumberOfSupernodes(); ++s)
  {
    const SupernodeView view = this->Supernode(s);
    const Eigen::Index k = view.Columns;
    entries += view.RowCount * k - k * (k - 1) / 2;
  }
  return entries;
}

SupernodalCholesky::SupernodeView SupernodalCholesky::Supernode(int s) const
{
  const std::size_t i = static_cast<std::size_t>(s);
  return { this->FirstColumn[i], this->FirstColumn[i + 1] - this->FirstColumn[i],
    this->RowStart[i + 1] - this->RowStart[i], this->Rows.data() + this->RowStart[i],
    this->ValueStart[i] };
}

} // namespace omtparam
