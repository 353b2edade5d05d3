// SPDX-License-Identifier: GPL-3.0-or-later
#include "IntrinsicTriangulation.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace omtparam
{

IntrinsicTriangulation::IntrinsicTriangulation(int numberOfVertices, const Eigen::MatrixXi& F)
  : NumVertices(numberOfVertices)
{
  const int nf = static_cast<int>(F.rows());
  const int nh = 3 * nf;
  this->Tail.resize(static_cast<size_t>(nh));
  this->TwinOf.assign(static_cast<size_t>(nh), -1);
  this->EdgeOf.assign(static_cast<size_t>(nh), -1);
  for (int f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Tail[static_cast<size_t>(3 * f + k)] = F(f, k);
    }
  }
  // Pair half-edges through sorted (min, max, h) keys.
  std::vector<std::pair<std::uint64_t, int>> keys(static_cast<size_t>(nh));
  for (int h = 0; h < nh; ++h)
  {
    const std::uint64_t a = static_cast<std::uint64_t>(this->TailVertex(h));
    const std::uint64_t b = static_cast<std::uint64_t>(this->TipVertex(h));
    keys[static_cast<size_t>(h)] = { (std::min(a, b) << 32) | std::max(a, b), h };
  }
  std::sort(keys.begin(), keys.end());
  for (size_t s = 0; s < keys.size();)
  {
    size_t t = s + 1;
    while (t < keys.size() && keys[t].first == keys[s].first)
    {
      ++t;
    }
    if (t - s > 2)
    {
      throw std::invalid_argument("IntrinsicTriangulation: non-manifold edge");
    }
    const int e = static_cast<int>(this->EdgeHalfedge.size());
    const int h0 = keys[s].second;
    this->EdgeHalfedge.push_back(h0);
    this->EdgeOf[static_cast<size_t>(h0)] = e;
    if (t - s == 2)
    {
      const int h1 = keys[s + 1].second;
      this->EdgeOf[static_cast<size_t>(h1)] = e;
      this->TwinOf[static_cast<size_t>(h0)] = h1;
      this->TwinOf[static_cast<size_t>(h1)] = h0;
    }
    s = t;
  }
}

bool IntrinsicTriangulation::Flip(int e)
{
  const int h = this->EdgeHalfedgeOf(e);
  const int t = this->Twin(h);
  if (t < 0)
  {
    return false;
  }
  // Face f0 = (i, j, k) with h = i->j, h1 = j->k, h2 = k->i;
  // face f1 = (j, i, l) with t = j->i, t1 = i->l, t2 = l->j.
  const int h1 = Next(h), h2 = Prev(h);
  const int t1 = Next(t), t2 = Prev(t);
  const int i = this->TailVertex(h), j = this->TailVertex(h1), k = this->TailVertex(h2);
  const int l = this->TailVertex(t2);
  if (k == l)
  {
    return false;
  }
  // Outside neighbours and edge ids of the four quad sides.
  const int oh1 = this->TwinOf[static_cast<size_t>(h1)],
            eh1 = this->EdgeOf[static_cast<size_t>(h1)];
  const int oh2 = this->TwinOf[static_cast<size_t>(h2)],
            eh2 = this->EdgeOf[static_cast<size_t>(h2)];
  const int ot1 = this->TwinOf[static_cast<size_t>(t1)],
            et1 = this->EdgeOf[static_cast<size_t>(t1)];
  const int ot2 = this->TwinOf[static_cast<size_t>(t2)],
            et2 = this->EdgeOf[static_cast<size_t>(t2)];
  const int f0 = 3 * Face(h), f1 = 3 * Face(t);
  // New f0 = (k, l, j): slots k->l (edge e), l->j (old t2), j->k (old h1).
  // New f1 = (l, k, i): slots l->k (edge e), k->i (old h2), i->l (old t1).
  auto set = [this](int slot, int tail, int edge, int twin)
  {
    this->Tail[static_cast<size_t>(slot)] = tail;
    this->EdgeOf[static_cast<size_t>(slot)] = edge;
    this->TwinOf[static_cast<size_t>(slot)] = twin;
    if (twin >= 0)
    {
      this->TwinOf[static_cast<size_t>(twin)] = slot;
    }
    this->EdgeHalfedge[static_cast<size_t>(edge)] = twin >= 0 && twin < slot ? twin : slot;
  };
  set(f0 + 0, k, e, f1 + 0);
  set(f0 + 1, l, et2, ot2);
  set(f0 + 2, j, eh1, oh1);
  set(f1 + 0, l, e, f0 + 0);
  set(f1 + 1, k, eh2, oh2);
  set(f1 + 2, i, et1, ot1);
  return true;
}

Eigen::MatrixXi IntrinsicTriangulation::Faces() const
{
  const int nf = this->NumberOfFaces();
  Eigen::MatrixXi F(nf, 3);
  for (int f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      F(f, k) = this->Tail[static_cast<size_t>(3 * f + k)];
    }
  }
  return F;
}

} // namespace omtparam
