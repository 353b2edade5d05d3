// SPDX-License-Identifier: GPL-3.0-or-later
#include "MeshTopology.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>

namespace omtparam
{

namespace
{

// Disjoint sets with path halving and union by size: near-linear component and
// fan labelling without per-vertex containers.
class UnionFind
{
public:
  explicit UnionFind(int n)
    : Parent(n)
    , Size(n, 1)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }

  int Find(int x)
  {
    while (this->Parent[x] != x)
    {
      this->Parent[x] = this->Parent[this->Parent[x]];
      x = this->Parent[x];
    }
    return x;
  }

  void Union(int a, int b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a == b)
    {
      return;
    }
    if (this->Size[a] < this->Size[b])
    {
      std::swap(a, b);
    }
    this->Parent[b] = a;
    this->Size[a] += this->Size[b];
  }

private:
  std::vector<int> Parent;
  std::vector<int> Size;
};

// A half-edge h = 3 f + k is the side of face f opposite corner k, traversed
// from corner (k+1)%3 to corner (k+2)%3 (the face's own orientation).
inline int HalfEdgeFrom(const Eigen::MatrixXi& F, int h)
{
  return F(h / 3, (h % 3 + 1) % 3);
}
inline int HalfEdgeTo(const Eigen::MatrixXi& F, int h)
{
  return F(h / 3, (h % 3 + 2) % 3);
}

// Corner index (0..2 within the face, encoded as 3 f + corner) of vertex v on half-edge h.
inline int CornerOfVertex(const Eigen::MatrixXi& F, int h, int v)
{
  const int f = h / 3;
  const int k = h % 3;
  const int c = (F(f, (k + 1) % 3) == v) ? (k + 1) % 3 : (k + 2) % 3;
  return 3 * f + c;
}

inline std::uint64_t EdgeKey(int a, int b)
{
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

} // namespace

MeshTopology::MeshTopology(int numberOfVertices, const Eigen::MatrixXi& F)
  : NumVertices(numberOfVertices)
{
  if (F.cols() != 3 && F.rows() > 0)
  {
    throw std::invalid_argument("MeshTopology: F must have 3 columns");
  }
  const int numFaces = static_cast<int>(F.rows());
  for (int f = 0; f < numFaces; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (F(f, k) < 0 || F(f, k) >= numberOfVertices)
      {
        throw std::invalid_argument(
          "MeshTopology: face " + std::to_string(f) + " has a vertex index out of range");
      }
    }
  }

  // Sort the half-edges by undirected key; runs of equal keys are the edges.
  const int numHalfEdges = 3 * numFaces;
  std::vector<std::pair<std::uint64_t, int>> sorted(numHalfEdges);
  for (int h = 0; h < numHalfEdges; ++h)
  {
    sorted[h] = { EdgeKey(HalfEdgeFrom(F, h), HalfEdgeTo(F, h)), h };
  }
  std::sort(sorted.begin(), sorted.end());

  int numEdges = 0;
  for (int i = 0; i < numHalfEdges; ++i)
  {
    if (i == 0 || sorted[i].first != sorted[i - 1].first)
    {
      ++numEdges;
    }
  }

  this->EdgeVertices.resize(numEdges, 2);
  this->EdgeFaceCount.resize(numEdges);
  this->EdgeFaceIds.setConstant(numEdges, 2, -1);
  this->FaceEdgeIds.resize(numFaces, 3);
  this->IsBoundaryVertex.assign(numberOfVertices, false);

  // Corners joined across shared edges: each resulting set is one fan of faces
  // around its vertex.
  UnionFind fans(numHalfEdges);
  std::vector<int> boundaryHalfEdges;
  for (int begin = 0, e = 0; begin < numHalfEdges; ++e)
  {
    int end = begin + 1;
    while (end < numHalfEdges && sorted[end].first == sorted[begin].first)
    {
      ++end;
    }
    const std::uint64_t key = sorted[begin].first;
    const int lo = static_cast<int>(key >> 32);
    const int hi = static_cast<int>(key & 0xffffffffu);
    this->EdgeVertices(e, 0) = lo;
    this->EdgeVertices(e, 1) = hi;
    const int count = end - begin;
    this->EdgeFaceCount(e) = count;
    for (int i = begin; i < end; ++i)
    {
      const int h = sorted[i].second;
      this->FaceEdgeIds(h / 3, h % 3) = e;
      if (i - begin < 2)
      {
        this->EdgeFaceIds(e, i - begin) = h / 3;
      }
      if (i > begin)
      {
        const int h0 = sorted[begin].second;
        fans.Union(CornerOfVertex(F, h0, lo), CornerOfVertex(F, h, lo));
        fans.Union(CornerOfVertex(F, h0, hi), CornerOfVertex(F, h, hi));
      }
    }
    if (count == 1)
    {
      boundaryHalfEdges.push_back(sorted[begin].second);
      this->IsBoundaryVertex[lo] = true;
      this->IsBoundaryVertex[hi] = true;
    }
    else if (count == 2)
    {
      const int h0 = sorted[begin].second;
      const int h1 = sorted[begin + 1].second;
      if (HalfEdgeFrom(F, h0) == HalfEdgeFrom(F, h1))
      {
        ++this->NumInconsistentEdges;
      }
    }
    else
    {
      ++this->NumNonManifoldEdges;
    }
    begin = end;
  }
  sorted.clear();
  sorted.shrink_to_fit();

  // Fans per vertex = corners that represent their set; unreferenced = no corner.
  std::vector<int> fanCount(numberOfVertices, 0);
  for (int c = 0; c < numHalfEdges; ++c)
  {
    if (fans.Find(c) == c)
    {
      ++fanCount[F(c / 3, c % 3)];
    }
  }
  int numReferenced = 0;
  for (int v = 0; v < numberOfVertices; ++v)
  {
    if (fanCount[v] == 0)
    {
      ++this->NumUnreferenced;
    }
    else
    {
      ++numReferenced;
      if (fanCount[v] > 1)
      {
        ++this->NumNonManifoldVertices;
      }
    }
  }

  // Components through shared vertices.
  UnionFind vertexSets(numberOfVertices);
  for (int f = 0; f < numFaces; ++f)
  {
    vertexSets.Union(F(f, 0), F(f, 1));
    vertexSets.Union(F(f, 0), F(f, 2));
  }
  this->FaceComponent.resize(numFaces);
  std::vector<int> componentOfRoot(numberOfVertices, -1);
  for (int f = 0; f < numFaces; ++f)
  {
    const int root = vertexSets.Find(F(f, 0));
    if (componentOfRoot[root] < 0)
    {
      componentOfRoot[root] = this->NumComponents++;
    }
    this->FaceComponent(f) = componentOfRoot[root];
  }

  // Boundary loops: outgoing boundary half-edges per vertex in CSR form, then
  // follow them head to tail.
  const int numBoundary = static_cast<int>(boundaryHalfEdges.size());
  std::vector<int> outgoingOffsets(numberOfVertices + 1, 0);
  for (int h : boundaryHalfEdges)
  {
    ++outgoingOffsets[HalfEdgeFrom(F, h) + 1];
  }
  std::partial_sum(outgoingOffsets.begin(), outgoingOffsets.end(), outgoingOffsets.begin());
  std::vector<int> outgoing(numBoundary);
  {
    std::vector<int> fill(outgoingOffsets.begin(), outgoingOffsets.end() - 1);
    for (int b = 0; b < numBoundary; ++b)
    {
      outgoing[fill[HalfEdgeFrom(F, boundaryHalfEdges[b])]++] = b;
    }
  }
  std::vector<bool> used(numBoundary, false);
  for (int b0 = 0; b0 < numBoundary; ++b0)
  {
    if (used[b0])
    {
      continue;
    }
    std::vector<int> loop;
    const int start = HalfEdgeFrom(F, boundaryHalfEdges[b0]);
    int b = b0;
    while (true)
    {
      used[b] = true;
      loop.push_back(HalfEdgeFrom(F, boundaryHalfEdges[b]));
      const int next = HalfEdgeTo(F, boundaryHalfEdges[b]);
      if (next == start)
      {
        break;
      }
      b = -1;
      for (int i = outgoingOffsets[next]; i < outgoingOffsets[next + 1]; ++i)
      {
        if (!used[outgoing[i]])
        {
          b = outgoing[i];
          break;
        }
      }
      if (b < 0)
      {
        // Open chain (inconsistent orientation): keep its last vertex too.
        loop.push_back(next);
        break;
      }
    }
    std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
    this->Loops.push_back(std::move(loop));
  }
  std::sort(this->Loops.begin(), this->Loops.end(),
    [](const std::vector<int>& a, const std::vector<int>& b) { return a.front() < b.front(); });
  this->VertexLoop.setConstant(numberOfVertices, -1);
  for (int l = 0; l < static_cast<int>(this->Loops.size()); ++l)
  {
    for (int v : this->Loops[l])
    {
      this->VertexLoop(v) = l;
    }
  }

  this->Chi = numReferenced - numEdges + numFaces;
  this->GenusValue =
    (2 * this->NumComponents - static_cast<int>(this->Loops.size()) - this->Chi) / 2;
}

int MeshTopology::FindEdge(int i, int j) const
{
  const int lo = std::min(i, j);
  const int hi = std::max(i, j);
  int first = 0;
  int last = this->NumberOfEdges();
  while (first < last)
  {
    const int mid = first + (last - first) / 2;
    const int a = this->EdgeVertices(mid, 0);
    const int b = this->EdgeVertices(mid, 1);
    if (a < lo || (a == lo && b < hi))
    {
      first = mid + 1;
    }
    else
    {
      last = mid;
    }
  }
  if (first < this->NumberOfEdges() && this->EdgeVertices(first, 0) == lo &&
    this->EdgeVertices(first, 1) == hi)
  {
    return first;
  }
  return -1;
}

double BoundaryLoopLength(const Eigen::MatrixXd& V, const std::vector<int>& loop)
{
  return BoundaryLoopArcLengths(V, loop).back();
}

std::vector<double> BoundaryLoopArcLengths(const Eigen::MatrixXd& V, const std::vector<int>& loop)
{
  const size_t n = loop.size();
  std::vector<double> lengths(n + 1, 0.0);
  for (size_t t = 0; t < n; ++t)
  {
    lengths[t + 1] = lengths[t] + (V.row(loop[(t + 1) % n]) - V.row(loop[t])).norm();
  }
  return lengths;
}

std::vector<bool> LoopVertexFlags(int numberOfVertices, const std::vector<std::vector<int>>& loops)
{
  std::vector<bool> flags(static_cast<size_t>(numberOfVertices), false);
  for (const std::vector<int>& loop : loops)
  {
    for (int v : loop)
    {
      flags[static_cast<size_t>(v)] = true;
    }
  }
  return flags;
}

int LongestBoundaryLoop(const Eigen::MatrixXd& V, const std::vector<std::vector<int>>& loops)
{
  int longest = -1;
  double longestLength = -1.0;
  for (int l = 0; l < static_cast<int>(loops.size()); ++l)
  {
    const double length = BoundaryLoopLength(V, loops[l]);
    if (length > longestLength)
    {
      longest = l;
      longestLength = length;
    }
  }
  return longest;
}

} // namespace omtparam
