// SPDX-License-Identifier: GPL-3.0-or-later
#include "PowerDiagramDisk.h"
#include "Threads.h"
#include "TriangleMesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <thread>
#include <utility>
#include <vector>

namespace omtparam
{

namespace
{
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

/// Sign of the power test of t against the power circle of p, q, r
/// ({x, y, weight} each), evaluated in double with a forward error bound:
/// +1 or -1 where that sign is certain, 0 where it is not (then the exact
/// predicate decides). The determinant and the lifted coordinate are those of
/// CGAL's power_side_of_oriented_power_circleC2: rows (dx, dy, dz) of p, q, r
/// translated by t, dz = dx^2 + dy^2 - (w - w_t).
int CertainPowerSide(const double* p, const double* q, const double* r, const double* t)
{
  double dx[3], dy[3], dz[3], m[3]; // m bounds |dz| and scales its rounding error
  const double* rows[3] = { p, q, r };
  for (int k = 0; k < 3; ++k)
  {
    dx[k] = rows[k][0] - t[0];
    dy[k] = rows[k][1] - t[1];
    const double squared = dx[k] * dx[k] + dy[k] * dy[k];
    const double dw = rows[k][2] - t[2];
    dz[k] = squared - dw;
    m[k] = squared + std::abs(dw);
  }
  const double det = dx[0] * (dy[1] * dz[2] - dy[2] * dz[1]) -
    dy[0] * (dx[1] * dz[2] - dx[2] * dz[1]) + dz[0] * (dx[1] * dy[2] - dx[2] * dy[1]);
  // The permanent of |entries| (m for |dz|) bounds the error: the entries'
  // own rounding moves the determinant by at most 7 units in the last place
  // (u) of it (2 for dx, dy, 5 for dz), the products and sums by 5 more;
  // 1e-14 is ~45 u. The bound is relative, so it is used only away from
  // underflow and overflow (entries below 1e30, permanent above 1e-200: an
  // underflowed product then errs by < 1e-260); non-finite values fail every
  // comparison.
  const double ax[3] = { std::abs(dx[0]), std::abs(dx[1]), std::abs(dx[2]) };
  const double ay[3] = { std::abs(dy[0]), std::abs(dy[1]), std::abs(dy[2]) };
  const double largest = std::max({ ax[0], ax[1], ax[2], ay[0], ay[1], ay[2], m[0], m[1], m[2] });
  const double permanent = ax[0] * (ay[1] * m[2] + ay[2] * m[1]) +
    ay[0] * (ax[1] * m[2] + ax[2] * m[1]) + m[0] * (ax[1] * ay[2] + ax[2] * ay[1]);
  if (!(largest < 1e30 && permanent > 1e-200))
  {
    return 0;
  }
  const double bound = 1e-14 * permanent;
  return det > bound ? 1 : (det < -bound ? -1 : 0);
}

/// Epick with CertainPowerSide in front of the power test of four weighted
/// points, which Epick evaluates in interval arithmetic (it has no static
/// filter for it, unlike the unweighted in-circle test): that test was ~10 %
/// of the CPU time at 100k faces (perf, aphrodite_disk). The signs are exact
/// either way, so the triangulation is the one Epick builds.
struct EpickWithFilteredPowerTest : public Epick
{
  struct Power_side_of_oriented_power_circle_2
  {
    using result_type = CGAL::Oriented_side;
    using WeightedPoint = Epick::Weighted_point_2;

    CGAL::Oriented_side operator()(const WeightedPoint& p, const WeightedPoint& q,
      const WeightedPoint& r, const WeightedPoint& t) const
    {
      const double values[4][3] = { { p.x(), p.y(), p.weight() }, { q.x(), q.y(), q.weight() },
        { r.x(), r.y(), r.weight() }, { t.x(), t.y(), t.weight() } };
      const int sign = CertainPowerSide(values[0], values[1], values[2], values[3]);
      if (sign != 0)
      {
        return sign > 0 ? CGAL::ON_POSITIVE_SIDE : CGAL::ON_NEGATIVE_SIDE;
      }
      return Epick().power_side_of_oriented_power_circle_2_object()(p, q, r, t);
    }

    // The degenerate forms (collinear points, one dimension) are rare: Epick's.
    CGAL::Oriented_side operator()(
      const WeightedPoint& p, const WeightedPoint& q, const WeightedPoint& t) const
    {
      return Epick().power_side_of_oriented_power_circle_2_object()(p, q, t);
    }

    CGAL::Oriented_side operator()(const WeightedPoint& p, const WeightedPoint& t) const
    {
      return Epick().power_side_of_oriented_power_circle_2_object()(p, t);
    }
  };

  Power_side_of_oriented_power_circle_2 power_side_of_oriented_power_circle_2_object() const
  {
    return Power_side_of_oriented_power_circle_2();
  }
};

using Kernel = EpickWithFilteredPowerTest;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel,
  CGAL::Regular_triangulation_vertex_base_2<Kernel>>;
using FaceBase = CGAL::Triangulation_face_base_with_info_2<int, Kernel,
  CGAL::Regular_triangulation_face_base_2<Kernel>>;
using DataStructure = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using RegularTriangulation = CGAL::Regular_triangulation_2<Kernel, DataStructure>;
using WeightedPoint = RegularTriangulation::Weighted_point;
using BarePoint = Epick::Point_2;

constexpr double TwoPi = 2.0 * Pi;
constexpr double Infinity = std::numeric_limits<double>::infinity();

/// Runs body(begin, end) over [0, n) split into contiguous chunks, one per thread.
template <class Body>
void ParallelFor(std::size_t n, int numberOfThreads, const Body& body)
{
  std::size_t threads = numberOfThreads > 0 ? static_cast<std::size_t>(numberOfThreads)
                                            : static_cast<std::size_t>(HardwareThreads());
  // Small jobs are not worth a thread.
  threads = std::min<std::size_t>(threads, std::max<std::size_t>(1, n / 20000));
  if (threads <= 1)
  {
    body(std::size_t(0), n);
    return;
  }
  std::vector<std::thread> pool;
  const std::size_t chunk = (n + threads - 1) / threads;
  for (std::size_t t = 0; t < threads; ++t)
  {
    const std::size_t begin = t * chunk;
    const std::size_t end = std::min(n, begin + chunk);
    if (begin < end)
    {
      pool.emplace_back([&body, begin, end]() { body(begin, end); });
    }
  }
  for (auto& thread : pool)
  {
    thread.join();
  }
}

/// A power edge between cells A and B: the part of the line
/// { x : n.x = C } (n the unit vector from y_A to y_B; cell A is n.x <= C)
/// between the power centres of its two faces, clipped by the disk. Along the
/// direction d = perp(n) (counter-clockwise around A) the line is x = C n + t d.
struct PowerEdge
{
  int A = -1;
  int B = -1;
  int LeftFace = -1;  // face on the d side (t upper bound), -1 = infinite
  int RightFace = -1; // face on the -d side (t lower bound), -1 = infinite
  double Nx = 0.0;
  double Ny = 0.0;
  double C = 0.0;
  double T0 = 0.0; // clipped parameter range; empty when T1 <= T0
  double T1 = 0.0;
  bool StartOnCircle = false;
  bool EndOnCircle = false;

  double Length() const { return this->T1 > this->T0 ? this->T1 - this->T0 : 0.0; }
};

/// theta - sin(theta) without cancellation for small angles.
inline double ThetaMinusSin(double theta)
{
  if (theta < 1e-2)
  {
    const double t2 = theta * theta;
    return theta * t2 / 6.0 * (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0)));
  }
  return theta - std::sin(theta);
}

/// Accumulates area and first moment (about the site) of a clipped cell.
struct CellIntegrals
{
  double Area = 0.0;
  double Mx = 0.0;
  double My = 0.0;

  /// Oriented segment p -> q, coordinates relative to the site.
  void AddSegment(double px, double py, double qx, double qy)
  {
    const double cross = px * qy - py * qx;
    this->Area += 0.5 * cross;
    this->Mx += (px + qx) * cross / 6.0;
    this->My += (py + qy) * cross / 6.0;
  }

  /// Counter-clockwise arc of the unit circle from angle a to b (b >= a),
  /// site at (sx, sy): its chord plus the circular segment between chord and arc.
  void AddArc(double a, double b, double sx, double sy)
  {
    const double theta = b - a;
    this->AddSegment(std::cos(a) - sx, std::sin(a) - sy, std::cos(b) - sx, std::sin(b) - sy);
    const double segmentArea = 0.5 * ThetaMinusSin(theta);
    const double half = std::sin(0.5 * theta);
    const double moment = 2.0 / 3.0 * half * half * half; // |first moment| about the origin
    const double mid = 0.5 * (a + b);
    this->Area += segmentArea;
    this->Mx += moment * std::cos(mid) - segmentArea * sx;
    this->My += moment * std::sin(mid) - segmentArea * sy;
  }
};

using Interval = std::pair<double, double>;

/// Intersects a set of disjoint angular intervals within [0, 2 pi] with the
/// counter-clockwise arc [start, start + length] (start in [0, 2 pi)).
void IntersectArcs(
  std::vector<Interval>& set, double start, double length, std::vector<Interval>& scratch)
{
  Interval pieces[2];
  int numberOfPieces = 0;
  pieces[numberOfPieces++] = Interval(start, std::min(start + length, TwoPi));
  if (start + length > TwoPi)
  {
    pieces[numberOfPieces++] = Interval(0.0, start + length - TwoPi);
  }
  scratch.clear();
  for (const Interval& s : set)
  {
    for (int k = 0; k < numberOfPieces; ++k)
    {
      const double lo = std::max(s.first, pieces[k].first);
      const double hi = std::min(s.second, pieces[k].second);
      if (hi > lo)
      {
        scratch.emplace_back(lo, hi);
      }
    }
  }
  set.swap(scratch);
}

inline double NormalizeAngle(double angle)
{
  angle = std::fmod(angle, TwoPi);
  if (angle < 0.0)
  {
    angle += TwoPi;
  }
  return angle >= TwoPi ? 0.0 : angle;
}

/// Sorts items by an integer key in [0, range) with a counting pass, then
/// each key's bucket by `less`: for items whose order is (key, less), the
/// order std::sort with that comparison gives, in O(n + range) plus the
/// sorts of the buckets (about three items each here). The canonical order
/// of the diagram's faces and edges took ~4 % of stage 2 at 100k faces as
/// two std::sorts.
///   items  changed in place, key(item) in [0, range)
///   start, next, sorted  scratch (their capacity is kept)
template <typename T, typename Key, typename Less>
void BucketSort(std::vector<T>& items, int range, const Key& key, const Less& less,
  std::vector<int>& start, std::vector<int>& next, std::vector<T>& sorted)
{
  start.assign(static_cast<std::size_t>(range) + 1, 0);
  for (const T& item : items)
  {
    ++start[static_cast<std::size_t>(key(item)) + 1];
  }
  for (int k = 0; k < range; ++k)
  {
    start[static_cast<std::size_t>(k) + 1] += start[static_cast<std::size_t>(k)];
  }
  next.assign(start.begin(), start.end() - 1);
  sorted.resize(items.size());
  for (const T& item : items)
  {
    sorted[static_cast<std::size_t>(next[static_cast<std::size_t>(key(item))]++)] = item;
  }
  for (int k = 0; k < range; ++k)
  {
    std::sort(sorted.begin() + start[static_cast<std::size_t>(k)],
      sorted.begin() + start[static_cast<std::size_t>(k) + 1], less);
  }
  items.swap(sorted);
}

/// Outcome of FlipToRegularTriangulation.
enum class FlipOutcome
{
  Regular, // every edge is locally regular: the regular triangulation
  Hidden,  // a site lies above the lower hull: it has no power cell
  Stalled  // a non-regular edge remains that no flip can remove
};

/// Lawson flips of a triangulation of all the sites to the regular
/// triangulation of the weights W (CGAL's convention, rounded weights: the
/// combinatorics CGAL would compute). Each flip of a non-regular edge lowers
/// the lifted surface, so the flips end; an edge whose quadrilateral is not
/// convex cannot be flipped, and is tried again after the others. A
/// reflex corner of such an edge with only three neighbours whose lifted
/// point lies strictly above their plane lies above the lower hull (the hull
/// is below every triangle of lifted sites), so that site is hidden. Where
/// every edge is locally regular the lifted surface is convex: the
/// triangulation is the regular one. The predicates are exact (the
/// filtered power test of the diagram, Epick's orientation).
///   X, Y, W  the sites' coordinates and weights
///   triangles, neighbours  the triangulation (counter-clockwise; neighbour
///         k across the side opposite corner k, -1 on the hull), flipped in place
///   stack, stalled  scratch
FlipOutcome FlipToRegularTriangulation(const double* X, const double* Y, const double* W,
  std::vector<std::array<int, 3>>& triangles, std::vector<std::array<int, 3>>& neighbours,
  std::vector<std::pair<int, int>>& stack, std::vector<std::pair<int, int>>& stalled)
{
  const auto orientation = Epick().orientation_2_object();
  auto orient = [&](int a, int b, int c)
  {
    return static_cast<int>(
      orientation(BarePoint(X[a], Y[a]), BarePoint(X[b], Y[b]), BarePoint(X[c], Y[c])));
  };
  // Side of t of the power circle of the counter-clockwise a, b, c: +1 where
  // t's lifted point lies below their plane (the edge is not regular).
  auto powerSide = [&](int a, int b, int c, int t)
  {
    const double p[3] = { X[a], Y[a], W[a] }, q[3] = { X[b], Y[b], W[b] },
                 r[3] = { X[c], Y[c], W[c] }, u[3] = { X[t], Y[t], W[t] };
    return PowerSideOfOrientedPowerCircle(p, q, r, u, true);
  };
  // Whether corner `reflex` of the non-convex quadrilateral has only the
  // three neighbours other, across and first (its star: the two triangles of
  // the edge and the one both reach across their sides at it), and lies
  // strictly above their plane.
  auto hiddenCorner =
    [&](int reflex, int t, int sideOfT, int u, int sideOfU, int first, int across, int other)
  {
    const int w = neighbours[static_cast<std::size_t>(t)][static_cast<std::size_t>(sideOfT)];
    if (w < 0 || w != neighbours[static_cast<std::size_t>(u)][static_cast<std::size_t>(sideOfU)])
    {
      return false;
    }
    const int turn = orient(first, across, other);
    if (turn == 0)
    {
      return false;
    }
    return (turn > 0 ? powerSide(first, across, other, reflex)
                     : powerSide(first, other, across, reflex)) < 0;
  };
  const std::size_t numberOfTriangles = triangles.size();
  stack.clear();
  stalled.clear();
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (neighbours[t][static_cast<std::size_t>(k)] > static_cast<int>(t))
      {
        stack.emplace_back(static_cast<int>(t), k);
      }
    }
  }
  // Flips at most: a guard against a cycle, which exact predicates rule out.
  const std::size_t flipLimit = 64 * numberOfTriangles + 1024;
  std::size_t flips = 0;
  std::size_t flipsAtLastRound = 0;
  while (true)
  {
    while (!stack.empty())
    {
      const auto [t, k] = stack.back();
      stack.pop_back();
      std::array<int, 3>& T = triangles[static_cast<std::size_t>(t)];
      std::array<int, 3>& NT = neighbours[static_cast<std::size_t>(t)];
      const int u = NT[static_cast<std::size_t>(k)];
      if (u < 0)
      {
        continue;
      }
      std::array<int, 3>& U = triangles[static_cast<std::size_t>(u)];
      std::array<int, 3>& NU = neighbours[static_cast<std::size_t>(u)];
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      int j = 0;
      while (j < 3 && NU[static_cast<std::size_t>(j)] != t)
      {
        ++j;
      }
      if (j == 3)
      {
        return FlipOutcome::Stalled; // not a triangulation: cannot happen
      }
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      // t = (a, b, c), u = (d, c, b): the edge bc between them.
      const int a = T[static_cast<std::size_t>(k)], b = T[static_cast<std::size_t>(k1)],
                c = T[static_cast<std::size_t>(k2)], d = U[static_cast<std::size_t>(j)];
      if (powerSide(a, b, c, d) <= 0)
      {
        continue; // locally regular (or a tie: either diagonal)
      }
      const bool convexAtB = orient(a, b, d) > 0, convexAtC = orient(a, d, c) > 0;
      if (!convexAtB || !convexAtC)
      {
        // b's star: t, u and the triangle across ab (t) and bd (u).
        if ((!convexAtB && hiddenCorner(b, t, k2, u, j1, a, d, c)) ||
          (!convexAtC && hiddenCorner(c, t, k1, u, j2, a, b, d)))
        {
          return FlipOutcome::Hidden;
        }
        stalled.emplace_back(t, k);
        continue;
      }
      if (++flips > flipLimit)
      {
        return FlipOutcome::Stalled;
      }
      // The diagonal ad: t = (a, b, d), u = (a, d, c).
      const int acrossCA = NT[static_cast<std::size_t>(k1)],
                acrossAB = NT[static_cast<std::size_t>(k2)],
                acrossBD = NU[static_cast<std::size_t>(j1)],
                acrossDC = NU[static_cast<std::size_t>(j2)];
      T = { a, b, d };
      NT = { acrossBD, u, acrossAB };
      U = { a, d, c };
      NU = { acrossDC, acrossCA, t };
      auto repoint = [&](int triangle, int from, int to)
      {
        if (triangle >= 0)
        {
          for (int& m : neighbours[static_cast<std::size_t>(triangle)])
          {
            if (m == from)
            {
              m = to;
              return;
            }
          }
        }
      };
      repoint(acrossBD, u, t);
      repoint(acrossCA, t, u);
      stack.emplace_back(t, 0);
      stack.emplace_back(t, 2);
      stack.emplace_back(u, 0);
      stack.emplace_back(u, 1);
    }
    if (stalled.empty())
    {
      return FlipOutcome::Regular;
    }
    if (flips == flipsAtLastRound)
    {
      return FlipOutcome::Stalled; // a whole round without a flip
    }
    flipsAtLastRound = flips;
    stack.swap(stalled);
    stalled.clear();
  }
}

/// Copies the triangulation of `start` into faces and neighbours, and
/// whether it is one of the n sites at X, Y (else the flips may not start
/// from it): indices in range, every site a corner, every triangle
/// counter-clockwise, neighbours that see each other, and as many triangles
/// as a triangulated disk of all n sites with that many hull sides has.
///   corner  scratch
bool CopyTriangulation(const DiskPowerDiagram& start, const double* X, const double* Y, int n,
  std::vector<std::array<int, 3>>& faces, std::vector<std::array<int, 3>>& neighbours,
  std::vector<char>& corner)
{
  const Eigen::Index numberOfTriangles = start.Triangles.rows();
  faces.resize(static_cast<std::size_t>(numberOfTriangles));
  neighbours.resize(static_cast<std::size_t>(numberOfTriangles));
  corner.assign(static_cast<std::size_t>(n), 0);
  const auto orientation = Epick().orientation_2_object();
  bool usable = true;
  for (Eigen::Index t = 0; t < numberOfTriangles && usable; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int v = start.Triangles(t, k), m = start.TriangleNeighbours(t, k);
      usable = usable && v >= 0 && v < n && m >= -1 && m < numberOfTriangles;
      faces[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)] = v;
      neighbours[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)] = m;
    }
    if (usable)
    {
      const std::array<int, 3>& f = faces[static_cast<std::size_t>(t)];
      for (int v : f)
      {
        corner[static_cast<std::size_t>(v)] = 1;
      }
      usable = orientation(BarePoint(X[f[0]], Y[f[0]]), BarePoint(X[f[1]], Y[f[1]]),
                 BarePoint(X[f[2]], Y[f[2]])) == CGAL::LEFT_TURN;
    }
  }
  usable = usable && std::all_of(corner.begin(), corner.end(), [](char c) { return c != 0; });
  Eigen::Index hullSides = 0;
  for (std::size_t t = 0; usable && t < faces.size(); ++t)
  {
    for (const int m : neighbours[t])
    {
      hullSides += m < 0 ? 1 : 0;
      const std::array<int, 3>& back = neighbours[static_cast<std::size_t>(std::max(m, 0))];
      usable =
        usable && (m < 0 || std::find(back.begin(), back.end(), static_cast<int>(t)) != back.end());
    }
  }
  return usable && numberOfTriangles == 2 * static_cast<Eigen::Index>(n) - 2 - hullSides;
}

} // namespace

struct PowerDiagramWorkspace::Buffers
{
  std::vector<int> VisibleSites;
  std::vector<std::array<int, 3>> Faces, SortedFaces, Neighbours, SortedNeighbours;
  std::vector<std::pair<int, int>> FlipStack, Stalled;
  std::vector<PowerEdge> Edges, SortedEdges;
  std::vector<int> FaceOrder, SortedFaceOrder, FaceRank;
  std::vector<int> BucketStart, BucketNext;
  std::vector<double> Centres;
  std::vector<char> Crossed;
  std::vector<int> Offsets, Incidence, Fill;
};

PowerDiagramWorkspace::PowerDiagramWorkspace()
  : Data(std::make_unique<Buffers>())
{
}

PowerDiagramWorkspace::~PowerDiagramWorkspace() = default;
PowerDiagramWorkspace::PowerDiagramWorkspace(PowerDiagramWorkspace&&) noexcept = default;
PowerDiagramWorkspace& PowerDiagramWorkspace::operator=(PowerDiagramWorkspace&&) noexcept = default;

Status ComputeDiskPowerDiagram(const Eigen::MatrixXd& sites, const Eigen::VectorXd& weights,
  DiskPowerDiagram* diagram, int numberOfThreads)
{
  return ComputeDiskPowerDiagram(
    sites, weights, Eigen::VectorXd::Zero(weights.size()), diagram, numberOfThreads);
}

int PowerSideOfOrientedPowerCircle(
  const double p[3], const double q[3], const double r[3], const double t[3], bool filtered)
{
  if (filtered)
  {
    const int sign = CertainPowerSide(p, q, r, t);
    if (sign != 0)
    {
      return sign;
    }
  }
  auto point = [](const double* v) { return WeightedPoint(BarePoint(v[0], v[1]), v[2]); };
  return static_cast<int>(
    Epick().power_side_of_oriented_power_circle_2_object()(point(p), point(q), point(r), point(t)));
}

std::vector<int> PowerDiagramInsertionOrder(const Eigen::MatrixXd& sites)
{
  const std::size_t n = static_cast<std::size_t>(sites.rows());
  std::vector<BarePoint> points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    points.emplace_back(
      sites(static_cast<Eigen::Index>(i), 0), sites(static_cast<Eigen::Index>(i), 1));
  }
  // The sort of Regular_triangulation_2::insert(first, last): indices sorted
  // by their points, after CGAL's fixed-seed shuffle, so the same order.
  std::vector<std::size_t> indices(n);
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  using Traits =
    CGAL::Spatial_sort_traits_adapter_2<Epick, CGAL::Pointer_property_map<BarePoint>::type>;
  CGAL::spatial_sort(indices.begin(), indices.end(), Traits(CGAL::make_property_map(points)));
  return std::vector<int>(indices.begin(), indices.end());
}

Status ComputeDiskPowerDiagram(const Eigen::MatrixXd& sites, const Eigen::VectorXd& weights,
  const Eigen::VectorXd& weightCorrections, DiskPowerDiagram* diagram, int numberOfThreads,
  bool stopAtEmptyCell, const std::vector<int>* insertionOrder, PowerDiagramWorkspace* workspace,
  const DiskPowerDiagram* start)
{
  if (diagram == nullptr)
  {
    return Status(StatusCode::InvalidParameter, "ComputeDiskPowerDiagram: null output");
  }
  const Eigen::Index n = sites.rows();
  if (sites.cols() != 2 || weights.size() != n || weightCorrections.size() != n)
  {
    return Status(StatusCode::InvalidParameter,
      "ComputeDiskPowerDiagram: expected #S by 2 sites and #S weights");
  }
  if (insertionOrder != nullptr)
  {
    // A permutation of the sites, or an index out of range would be read.
    std::vector<bool> seen(static_cast<std::size_t>(n), false);
    bool permutation = static_cast<Eigen::Index>(insertionOrder->size()) == n;
    for (std::size_t k = 0; permutation && k < insertionOrder->size(); ++k)
    {
      const int i = (*insertionOrder)[k];
      permutation = i >= 0 && i < n && !seen[static_cast<std::size_t>(i)];
      if (permutation)
      {
        seen[static_cast<std::size_t>(i)] = true;
      }
    }
    if (!permutation)
    {
      return Status(StatusCode::InvalidParameter,
        "ComputeDiskPowerDiagram: the insertion order is not a permutation of the sites");
    }
  }
  if (!sites.allFinite() || !weights.allFinite() || !weightCorrections.allFinite())
  {
    return Status(
      StatusCode::InvalidParameter, "ComputeDiskPowerDiagram: non-finite site position or weight");
  }

  diagram->CellAreas = Eigen::VectorXd::Zero(n);
  diagram->CellCentroids = sites;
  diagram->ArcAngles = Eigen::VectorXd::Zero(n);
  diagram->ArcMidpoints = Eigen::MatrixXd::Zero(n, 2);
  diagram->Edges.resize(0, 2);
  diagram->EdgeLengths.resize(0);
  diagram->EdgeEndpoints.resize(0, 4);
  diagram->NumberOfHiddenSites = static_cast<int>(n);
  diagram->Complete = true;
  if (n == 0)
  {
    return Status::Success();
  }

  const double* X = sites.data();
  const double* Y = sites.data() + n;
  const double* W = weights.data();
  const double* WL = weightCorrections.data();
  // w_a - w_b of the double-double weights: the high parts of close weights
  // subtract exactly, so the difference keeps its relative accuracy even when
  // |w| is many orders of magnitude above it (sites 1e-11 apart, |w| ~ 0.1).
  auto weightDifference = [W, WL](int a, int b) { return (W[a] - W[b]) + (WL[a] - WL[b]); };

  std::unique_ptr<PowerDiagramWorkspace> local;
  if (workspace == nullptr)
  {
    local = std::make_unique<PowerDiagramWorkspace>();
    workspace = local.get();
  }
  PowerDiagramWorkspace::Buffers& scratch = workspace->Get();
  std::vector<int>& visibleSites = scratch.VisibleSites;
  std::vector<std::array<int, 3>>& faces = scratch.Faces;
  std::vector<std::array<int, 3>>& neighbours = scratch.Neighbours;
  std::vector<PowerEdge>& edges = scratch.Edges;
  visibleSites.clear();
  faces.clear();
  neighbours.clear();
  edges.clear();
  diagram->Triangles.resize(0, 3);
  diagram->TriangleNeighbours.resize(0, 3);
  diagram->FlippedFromStart = false;

  // 1. The regular triangulation: its faces (counter-clockwise) and their
  // neighbours (across the side opposite each corner, -1 on the hull).
  // a. Flipped from the start diagram's, where it has one of every site.
  if (start != nullptr && start != diagram && start->NumberOfHiddenSites == 0 &&
    start->CellAreas.size() == n && start->Triangles.rows() > 0 && start->Triangles.cols() == 3 &&
    start->TriangleNeighbours.rows() == start->Triangles.rows() &&
    start->TriangleNeighbours.cols() == 3)
  {
    const bool usable =
      CopyTriangulation(*start, X, Y, static_cast<int>(n), faces, neighbours, scratch.Crossed);
    const FlipOutcome outcome = usable
      ? FlipToRegularTriangulation(X, Y, W, faces, neighbours, scratch.FlipStack, scratch.Stalled)
      : FlipOutcome::Stalled;
    if (outcome == FlipOutcome::Hidden && stopAtEmptyCell)
    {
      diagram->NumberOfHiddenSites = 1;
      diagram->Complete = false;
      return Status::Success();
    }
    if (outcome == FlipOutcome::Regular)
    {
      diagram->FlippedFromStart = true;
      visibleSites.resize(static_cast<std::size_t>(n));
      std::iota(visibleSites.begin(), visibleSites.end(), 0);
    }
    else
    {
      faces.clear();
      neighbours.clear();
    }
  }
  // b. Otherwise CGAL's, inserted in spatial order, each site located from
  // the face of the last one inserted (as CGAL's range insertion does).
  int dimension = 2;
  if (!diagram->FlippedFromStart)
  {
    std::vector<int> sortedHere;
    if (insertionOrder == nullptr)
    {
      sortedHere = PowerDiagramInsertionOrder(sites);
      insertionOrder = &sortedHere;
    }
    RegularTriangulation rt;
    RegularTriangulation::Face_handle hint;
    for (const int i : *insertionOrder)
    {
      const RegularTriangulation::Vertex_handle v =
        rt.insert(WeightedPoint(BarePoint(sites(i, 0), sites(i, 1)), weights(i)), hint);
      if (v != RegularTriangulation::Vertex_handle()) // null: the site is hidden
      {
        v->info() = i;
        hint = v->face();
      }
    }
    visibleSites.reserve(rt.number_of_vertices());
    for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v)
    {
      visibleSites.push_back(v->info());
    }
    dimension = rt.dimension();
    if (dimension == 2)
    {
      for (auto f = rt.all_faces_begin(); f != rt.all_faces_end(); ++f)
      {
        f->info() = -1;
      }
      faces.reserve(rt.number_of_faces());
      for (auto f = rt.finite_faces_begin(); f != rt.finite_faces_end(); ++f)
      {
        f->info() = static_cast<int>(faces.size());
        faces.push_back({ f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info() });
      }
      neighbours.reserve(faces.size());
      for (auto f = rt.finite_faces_begin(); f != rt.finite_faces_end(); ++f)
      {
        neighbours.push_back(
          { f->neighbor(0)->info(), f->neighbor(1)->info(), f->neighbor(2)->info() });
      }
    }
  }
  diagram->NumberOfHiddenSites =
    static_cast<int>(n - static_cast<Eigen::Index>(visibleSites.size()));
  if (stopAtEmptyCell && diagram->NumberOfHiddenSites > 0)
  {
    diagram->Complete = false;
    return Status::Success();
  }

  // 2. Power edges between visible sites, one per side of the faces.
  if (dimension == 2)
  {
    edges.reserve(faces.size() * 3 / 2 + visibleSites.size());
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int g = neighbours[f][static_cast<std::size_t>(k)];
        if (g < 0 || g > static_cast<int>(f))
        {
          // f lies to the left of corner k + 1 -> corner k + 2.
          PowerEdge edge;
          edge.A = faces[f][static_cast<std::size_t>((k + 1) % 3)];
          edge.B = faces[f][static_cast<std::size_t>((k + 2) % 3)];
          edge.LeftFace = static_cast<int>(f);
          edge.RightFace = g;
          edges.push_back(edge);
        }
      }
    }
    // Canonical order. CGAL's storage order of faces and edges follows the
    // insertion history, which depends on heap addresses, and the cell
    // integrals sum over the edges in this order: without sorting, two solves
    // of the same problem in one process (or two processes whose heaps differ)
    // gave maps 5e-10 apart. Faces start at their smallest site (orientation
    // kept, and their neighbours turned with them) and are sorted; edges run
    // from the smaller site to the larger. The flipped triangulation, in
    // another order, gives the same diagram.
    std::vector<int>& faceOrder = scratch.FaceOrder;
    faceOrder.resize(faces.size());
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      std::array<int, 3>& t = faces[f];
      const int smallest = static_cast<int>(std::min_element(t.begin(), t.end()) - t.begin());
      std::rotate(t.begin(), t.begin() + smallest, t.end());
      std::rotate(neighbours[f].begin(), neighbours[f].begin() + smallest, neighbours[f].end());
      faceOrder[f] = static_cast<int>(f);
    }
    BucketSort(
      faceOrder, static_cast<int>(n),
      [&faces](int f) { return faces[static_cast<std::size_t>(f)][0]; },
      [&faces](int a, int b) { return faces[a] < faces[b]; }, scratch.BucketStart,
      scratch.BucketNext, scratch.SortedFaceOrder);
    std::vector<int>& faceRank = scratch.FaceRank;
    std::vector<std::array<int, 3>>& sortedFaces = scratch.SortedFaces;
    std::vector<std::array<int, 3>>& sortedNeighbours = scratch.SortedNeighbours;
    faceRank.resize(faces.size());
    sortedFaces.resize(faces.size());
    sortedNeighbours.resize(faces.size());
    for (std::size_t r = 0; r < faceOrder.size(); ++r)
    {
      faceRank[static_cast<std::size_t>(faceOrder[r])] = static_cast<int>(r);
      sortedFaces[r] = faces[static_cast<std::size_t>(faceOrder[r])];
    }
    auto rank = [&faceRank](int f) { return f >= 0 ? faceRank[static_cast<std::size_t>(f)] : -1; };
    for (std::size_t r = 0; r < faceOrder.size(); ++r)
    {
      const std::array<int, 3>& m = neighbours[static_cast<std::size_t>(faceOrder[r])];
      sortedNeighbours[r] = { rank(m[0]), rank(m[1]), rank(m[2]) };
    }
    faces.swap(sortedFaces);
    neighbours.swap(sortedNeighbours);
    for (PowerEdge& edge : edges)
    {
      edge.LeftFace = rank(edge.LeftFace);
      edge.RightFace = rank(edge.RightFace);
      if (edge.A > edge.B)
      {
        std::swap(edge.A, edge.B);
        std::swap(edge.LeftFace, edge.RightFace);
      }
    }
    BucketSort(
      edges, static_cast<int>(n), [](const PowerEdge& edge) { return edge.A; },
      [](const PowerEdge& a, const PowerEdge& b) { return a.A != b.A ? a.A < b.A : a.B < b.B; },
      scratch.BucketStart, scratch.BucketNext, scratch.SortedEdges);
    const Eigen::Index numberOfTriangles = static_cast<Eigen::Index>(faces.size());
    diagram->Triangles.resize(numberOfTriangles, 3);
    diagram->TriangleNeighbours.resize(numberOfTriangles, 3);
    for (Eigen::Index t = 0; t < numberOfTriangles; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        diagram->Triangles(t, k) = faces[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)];
        diagram->TriangleNeighbours(t, k) =
          neighbours[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)];
      }
    }
  }
  else if (dimension == 1)
  {
    // Collinear visible sites: consecutive ones along the line share a full line.
    const int first = visibleSites[0];
    double dx = 0.0, dy = 0.0;
    for (int s : visibleSites)
    {
      const double ex = X[s] - X[first], ey = Y[s] - Y[first];
      if (ex * ex + ey * ey > dx * dx + dy * dy)
      {
        dx = ex;
        dy = ey;
      }
    }
    std::vector<int> order = visibleSites;
    std::sort(order.begin(), order.end(),
      [&](int a, int b) { return X[a] * dx + Y[a] * dy < X[b] * dx + Y[b] * dy; });
    for (std::size_t k = 0; k + 1 < order.size(); ++k)
    {
      PowerEdge edge;
      edge.A = order[k];
      edge.B = order[k + 1];
      edges.push_back(edge);
    }
  }

  std::vector<double>& centres = scratch.Centres;
  centres.resize(2 * faces.size());
  ParallelFor(faces.size(), numberOfThreads,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t f = begin; f < end; ++f)
      {
        // Relative to corner a: z.e_b = (|e_b|^2 + w_a - w_b) / 2, same for c.
        // Corner a is the one opposite the longest side: then both sides from
        // a are differences of the closest sites, and a face with two sites
        // 1e-11 apart (and one far away) keeps the short side to full relative
        // accuracy instead of as the difference of two rounded long ones.
        int a = faces[f][0], b = faces[f][1], c = faces[f][2];
        {
          auto squared = [X, Y](int p, int q)
          {
            const double dx = X[p] - X[q], dy = Y[p] - Y[q];
            return dx * dx + dy * dy;
          };
          const double ab = squared(a, b), bc = squared(b, c), ca = squared(c, a);
          if (ab >= bc && ab >= ca)
          {
            const int t = a; // rotate (a, b, c) -> (c, a, b)
            a = c;
            c = b;
            b = t;
          }
          else if (ca >= ab && ca >= bc)
          {
            const int t = a; // rotate (a, b, c) -> (b, c, a)
            a = b;
            b = c;
            c = t;
          }
        }
        const double bx = X[b] - X[a], by = Y[b] - Y[a];
        const double cx = X[c] - X[a], cy = Y[c] - Y[a];
        const double rb = 0.5 * (bx * bx + by * by + weightDifference(a, b));
        const double rc = 0.5 * (cx * cx + cy * cy + weightDifference(a, c));
        const double det = bx * cy - by * cx;
        centres[2 * f] = X[a] + (rb * cy - rc * by) / det;
        centres[2 * f + 1] = Y[a] + (rc * bx - rb * cx) / det;
      }
    });

  ParallelFor(edges.size(), numberOfThreads,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t k = begin; k < end; ++k)
      {
        PowerEdge& e = edges[k];
        const double ex = X[e.B] - X[e.A], ey = Y[e.B] - Y[e.A];
        const double length = std::sqrt(ex * ex + ey * ey);
        e.Nx = ex / length;
        e.Ny = ey / length;
        // Cell A: (x - y_A).n <= (L^2 + w_A - w_B) / (2 L).
        e.C = e.Nx * X[e.A] + e.Ny * Y[e.A] + 0.5 * (length + weightDifference(e.A, e.B) / length);
        const double dx = -e.Ny, dy = e.Nx;
        double tLow = -Infinity, tHigh = Infinity;
        if (e.RightFace >= 0)
        {
          tLow = dx * centres[2 * e.RightFace] + dy * centres[2 * e.RightFace + 1];
        }
        if (e.LeftFace >= 0)
        {
          tHigh = dx * centres[2 * e.LeftFace] + dy * centres[2 * e.LeftFace + 1];
        }
        e.T0 = e.T1 = 0.0;
        if (std::abs(e.C) >= 1.0)
        {
          continue;
        }
        const double s = std::sqrt((1.0 - e.C) * (1.0 + e.C));
        e.StartOnCircle = -s >= tLow;
        e.EndOnCircle = s <= tHigh;
        e.T0 = std::max(-s, tLow);
        e.T1 = std::min(s, tHigh);
      }
    });

  // A cell none of whose edges crosses the open disk is empty there, unless
  // it holds the whole disk, which an edge that does cross it rules out.
  if (stopAtEmptyCell && n > 1)
  {
    std::vector<char>& crossed = scratch.Crossed;
    crossed.assign(static_cast<std::size_t>(n), 0);
    bool anyCrossing = false;
    for (const PowerEdge& e : edges)
    {
      if (e.T1 > e.T0)
      {
        crossed[static_cast<std::size_t>(e.A)] = crossed[static_cast<std::size_t>(e.B)] = 1;
        anyCrossing = true;
      }
    }
    const bool emptyCell = anyCrossing &&
      std::any_of(visibleSites.begin(), visibleSites.end(),
        [&crossed](int i) { return crossed[static_cast<std::size_t>(i)] == 0; });
    if (emptyCell)
    {
      diagram->Complete = false;
      return Status::Success();
    }
  }

  // 3. Cells: CSR incidence of edges, then the clipped boundary of each cell.
  std::vector<int>& offsets = scratch.Offsets;
  offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  for (const PowerEdge& e : edges)
  {
    ++offsets[e.A + 1];
    ++offsets[e.B + 1];
  }
  for (Eigen::Index i = 0; i < n; ++i)
  {
    offsets[i + 1] += offsets[i];
  }
  std::vector<int>& incidence = scratch.Incidence;
  incidence.resize(static_cast<std::size_t>(offsets[n]));
  {
    std::vector<int>& fill = scratch.Fill;
    fill.assign(offsets.begin(), offsets.end() - 1);
    for (std::size_t k = 0; k < edges.size(); ++k)
    {
      incidence[fill[edges[k].A]++] = static_cast<int>(k);
      incidence[fill[edges[k].B]++] = static_cast<int>(k);
    }
  }

  double* areas = diagram->CellAreas.data();
  ParallelFor(visibleSites.size(), numberOfThreads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<Interval> arcs, scratch;
      for (std::size_t v = begin; v < end; ++v)
      {
        const int i = visibleSites[v];
        const double sx = X[i], sy = Y[i];
        CellIntegrals cell;
        bool touchesCircle = false;
        bool anySegment = false;
        for (int p = offsets[i]; p < offsets[i + 1]; ++p)
        {
          const PowerEdge& e = edges[incidence[p]];
          if (e.T1 <= e.T0)
          {
            continue;
          }
          anySegment = true;
          touchesCircle = touchesCircle || e.StartOnCircle || e.EndOnCircle;
          const double dx = -e.Ny, dy = e.Nx;
          const double px = e.C * e.Nx + e.T0 * dx - sx, py = e.C * e.Ny + e.T0 * dy - sy;
          const double qx = e.C * e.Nx + e.T1 * dx - sx, qy = e.C * e.Ny + e.T1 * dy - sy;
          if (e.A == i)
          {
            cell.AddSegment(px, py, qx, qy);
          }
          else
          {
            cell.AddSegment(qx, qy, px, py);
          }
        }
        if (touchesCircle || !anySegment)
        {
          // The circle inside the cell: intersection of the arcs its half-planes keep.
          arcs.assign(1, Interval(0.0, TwoPi));
          for (int p = offsets[i]; p < offsets[i + 1] && !arcs.empty(); ++p)
          {
            const PowerEdge& e = edges[incidence[p]];
            // Half-plane m.x <= c with m the outward normal of cell i.
            const double sign = e.A == i ? 1.0 : -1.0;
            const double c = sign * e.C;
            if (c >= 1.0)
            {
              continue;
            }
            if (c <= -1.0)
            {
              arcs.clear();
              break;
            }
            const double phi = std::atan2(sign * e.Ny, sign * e.Nx);
            const double alpha = std::acos(c);
            IntersectArcs(arcs, NormalizeAngle(phi + alpha), TwoPi - 2.0 * alpha, scratch);
          }
          double arcAngle = 0.0, ux = 0.0, uy = 0.0;
          for (const Interval& arc : arcs)
          {
            cell.AddArc(arc.first, arc.second, sx, sy);
            const double theta = arc.second - arc.first;
            const double chord = 2.0 * std::sin(0.5 * theta);
            const double mid = 0.5 * (arc.first + arc.second);
            arcAngle += theta;
            ux += chord * std::cos(mid);
            uy += chord * std::sin(mid);
          }
          diagram->ArcAngles(i) = arcAngle;
          const double norm = std::sqrt(ux * ux + uy * uy);
          if (arcAngle > 0.0 && norm > 0.0)
          {
            diagram->ArcMidpoints(i, 0) = ux / norm;
            diagram->ArcMidpoints(i, 1) = uy / norm;
          }
        }
        const double area = std::max(0.0, cell.Area);
        areas[i] = area;
        if (area > 0.0)
        {
          diagram->CellCentroids(i, 0) = sx + cell.Mx / area;
          diagram->CellCentroids(i, 1) = sy + cell.My / area;
        }
      }
    });

  // 4. Shared edges with positive length inside the disk.
  std::size_t count = 0;
  for (const PowerEdge& e : edges)
  {
    count += e.T1 > e.T0 ? 1 : 0;
  }
  diagram->Edges.resize(static_cast<Eigen::Index>(count), 2);
  diagram->EdgeLengths.resize(static_cast<Eigen::Index>(count));
  diagram->EdgeEndpoints.resize(static_cast<Eigen::Index>(count), 4);
  Eigen::Index row = 0;
  for (const PowerEdge& e : edges)
  {
    if (e.T1 <= e.T0)
    {
      continue;
    }
    diagram->Edges(row, 0) = std::min(e.A, e.B);
    diagram->Edges(row, 1) = std::max(e.A, e.B);
    diagram->EdgeLengths(row) = e.T1 - e.T0;
    diagram->EdgeEndpoints(row, 0) = e.C * e.Nx - e.T0 * e.Ny;
    diagram->EdgeEndpoints(row, 1) = e.C * e.Ny + e.T0 * e.Nx;
    diagram->EdgeEndpoints(row, 2) = e.C * e.Nx - e.T1 * e.Ny;
    diagram->EdgeEndpoints(row, 3) = e.C * e.Ny + e.T1 * e.Nx;
    ++row;
  }
  return Status::Success();
}

} // namespace omtparam
