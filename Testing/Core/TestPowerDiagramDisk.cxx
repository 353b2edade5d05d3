// SPDX-License-Identifier: GPL-3.0-or-later
// Power diagrams clipped by the unit disk: closed forms for simple cells, an
// independent brute-force clipper for random diagrams, derivative identities
// for the shared edge lengths, degenerate cases and speed.
#include "PowerDiagramDisk.h"
#include "TriangleMesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

namespace
{
using omtparam::ComputeDiskPowerDiagram;
using omtparam::DiskPowerDiagram;

using omtparam::Pi;

/// Area of the cap { x in D : x_0 >= c } of the unit disk.
double CapArea(double c)
{
  return std::acos(c) - c * std::sqrt(1.0 - c * c);
}

/// Random points uniformly distributed in the disk of radius r.
Eigen::MatrixXd RandomSitesInDisk(int n, double r, unsigned seed)
{
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXd sites(n, 2);
  for (int i = 0; i < n;)
  {
    const double x = uniform(generator), y = uniform(generator);
    if (x * x + y * y < 1.0)
    {
      sites(i, 0) = r * x;
      sites(i, 1) = r * y;
      ++i;
    }
  }
  return sites;
}

/// Brute force: the unit circle as an m-gon clipped by the half-planes of all
/// other sites (Sutherland-Hodgman); returns area and centroid of cell i.
void BruteForceCell(const Eigen::MatrixXd& sites, const Eigen::VectorXd& weights, int i, int m,
  double* area, Eigen::Vector2d* centroid)
{
  std::vector<Eigen::Vector2d> polygon(m), next;
  for (int k = 0; k < m; ++k)
  {
    const double angle = 2.0 * Pi * k / m;
    polygon[k] = Eigen::Vector2d(std::cos(angle), std::sin(angle));
  }
  const Eigen::Vector2d yi = sites.row(i).transpose();
  for (int j = 0; j < sites.rows() && !polygon.empty(); ++j)
  {
    if (j == i)
    {
      continue;
    }
    // Cell i: 2 x.(y_j - y_i) <= |y_j|^2 - |y_i|^2 + w_i - w_j.
    const Eigen::Vector2d yj = sites.row(j).transpose();
    const Eigen::Vector2d e = yj - yi;
    const double c = 0.5 * (yj.squaredNorm() - yi.squaredNorm() + weights(i) - weights(j));
    next.clear();
    for (std::size_t k = 0; k < polygon.size(); ++k)
    {
      const Eigen::Vector2d& p = polygon[k];
      const Eigen::Vector2d& q = polygon[(k + 1) % polygon.size()];
      const double fp = p.dot(e) - c, fq = q.dot(e) - c;
      if (fp <= 0.0)
      {
        next.push_back(p);
      }
      if ((fp < 0.0) != (fq < 0.0) && fp != fq)
      {
        next.push_back(p + (q - p) * (fp / (fp - fq)));
      }
    }
    polygon.swap(next);
  }
  double a = 0.0;
  Eigen::Vector2d moment(0.0, 0.0);
  for (std::size_t k = 0; k < polygon.size(); ++k)
  {
    const Eigen::Vector2d p = polygon[k] - yi;
    const Eigen::Vector2d q = polygon[(k + 1) % polygon.size()] - yi;
    const double cross = p.x() * q.y() - p.y() * q.x();
    a += 0.5 * cross;
    moment += (p + q) * cross / 6.0;
  }
  *area = a;
  *centroid = a > 0.0 ? Eigen::Vector2d(yi + moment / a) : yi;
}

double EdgeLength(const DiskPowerDiagram& d, int i, int j)
{
  for (Eigen::Index e = 0; e < d.Edges.rows(); ++e)
  {
    if ((d.Edges(e, 0) == i && d.Edges(e, 1) == j) || (d.Edges(e, 0) == j && d.Edges(e, 1) == i))
    {
      return d.EdgeLengths(e);
    }
  }
  return 0.0;
}
} // namespace

TEST(PowerDiagramDisk, SingleSiteIsTheWholeDisk)
{
  Eigen::MatrixXd sites(1, 2);
  sites << 0.3, -0.2;
  DiskPowerDiagram d;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, Eigen::VectorXd::Zero(1), &d).Ok());
  EXPECT_NEAR(d.CellAreas(0), Pi, 1e-14);
  EXPECT_NEAR(d.CellCentroids(0, 0), 0.0, 1e-14);
  EXPECT_NEAR(d.CellCentroids(0, 1), 0.0, 1e-14);
  EXPECT_NEAR(d.ArcAngles(0), 2.0 * Pi, 1e-14);
  EXPECT_EQ(d.Edges.rows(), 0);
}

TEST(PowerDiagramDisk, TwoSitesGiveCapsWithClosedForms)
{
  // Cells { x_0 <= c } and { x_0 >= c }: pick the weights that put the bisector at c.
  for (double c : { 0.0, 0.3, -0.7, 0.999 })
  {
    Eigen::MatrixXd sites(2, 2);
    sites << -0.2, 0.0, 0.4, 0.0;
    // 2 c (y1 - y0) = |y1|^2 - |y0|^2 + w0 - w1 with w0 = 0.
    Eigen::VectorXd w(2);
    w << 0.0, 0.4 * 0.4 - 0.2 * 0.2 - 2.0 * c * 0.6;
    DiskPowerDiagram d;
    ASSERT_TRUE(ComputeDiskPowerDiagram(sites, w, &d).Ok());
    const double cap = CapArea(c);
    EXPECT_NEAR(d.CellAreas(1), cap, 1e-13) << "c = " << c;
    EXPECT_NEAR(d.CellAreas(0), Pi - cap, 1e-13) << "c = " << c;
    // Centroid of the cap: (2/3) (1 - c^2)^{3/2} / area.
    const double s = std::sqrt(1.0 - c * c);
    // (c = 0.999: a cap of area 6e-5 whose site is 0.6 away; rounding of the
    // chord endpoints times that lever arm is ~1e-11.)
    EXPECT_NEAR(d.CellCentroids(1, 0), 2.0 / 3.0 * s * s * s / cap, 1e-10);
    EXPECT_NEAR(d.CellCentroids(0, 0), -2.0 / 3.0 * s * s * s / (Pi - cap), 1e-12);
    EXPECT_NEAR(d.CellCentroids(1, 1), 0.0, 1e-10);
    ASSERT_EQ(d.Edges.rows(), 1);
    EXPECT_NEAR(d.EdgeLengths(0), 2.0 * s, 1e-13);
    EXPECT_NEAR(d.EdgeEndpoints(0, 0), c, 1e-13);
    EXPECT_NEAR(d.EdgeEndpoints(0, 2), c, 1e-13);
    EXPECT_NEAR(std::abs(d.EdgeEndpoints(0, 1) - d.EdgeEndpoints(0, 3)), 2.0 * s, 1e-13);
    EXPECT_NEAR(d.ArcAngles(1), 2.0 * std::acos(c), 1e-12);
    EXPECT_NEAR(d.ArcMidpoints(1, 0), 1.0, 1e-13);
  }
}

TEST(PowerDiagramDisk, CollinearSitesGiveSlabs)
{
  Eigen::MatrixXd sites(3, 2);
  sites << -0.5, 0.0, 0.0, 0.0, 0.5, 0.0;
  DiskPowerDiagram d;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, Eigen::VectorXd::Zero(3), &d).Ok());
  const double cap = CapArea(0.25);
  EXPECT_NEAR(d.CellAreas(0), cap, 1e-13);
  EXPECT_NEAR(d.CellAreas(2), cap, 1e-13);
  EXPECT_NEAR(d.CellAreas(1), Pi - 2.0 * cap, 1e-13);
  EXPECT_NEAR(EdgeLength(d, 0, 1), 2.0 * std::sqrt(1.0 - 0.0625), 1e-13);
  EXPECT_EQ(EdgeLength(d, 0, 2), 0.0);
}

TEST(PowerDiagramDisk, MatchesBruteForceClippingOnRandomDiagrams)
{
  // Sites spread beyond the disk too, random weights: cells inside, crossing the
  // circle, outside it, unbounded hull cells and hidden sites all occur.
  const int n = 120;
  Eigen::MatrixXd sites = RandomSitesInDisk(n, 1.3, 7);
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> uniform(-0.05, 0.05);
  Eigen::VectorXd w(n);
  for (int i = 0; i < n; ++i)
  {
    w(i) = uniform(generator);
  }
  w(5) = -2.0; // certainly hidden
  DiskPowerDiagram d;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, w, &d).Ok());
  EXPECT_GE(d.NumberOfHiddenSites, 1);
  EXPECT_NEAR(d.CellAreas.sum(), Pi, 1e-12);
  const int m = 1 << 16; // inscribed polygon: area error < 2 pi^3 / (3 m^2) ~ 5e-9 in total
  int empty = 0, crossing = 0;
  for (int i = 0; i < n; ++i)
  {
    double area;
    Eigen::Vector2d centroid;
    BruteForceCell(sites, w, i, m, &area, &centroid);
    EXPECT_NEAR(d.CellAreas(i), area, 1e-8) << "cell " << i;
    if (area > 1e-4)
    {
      EXPECT_NEAR(d.CellCentroids(i, 0), centroid.x(), 1e-6) << "cell " << i;
      EXPECT_NEAR(d.CellCentroids(i, 1), centroid.y(), 1e-6) << "cell " << i;
    }
    empty += d.CellAreas(i) == 0.0 ? 1 : 0;
    crossing += d.ArcAngles(i) > 0.0 ? 1 : 0;
  }
  EXPECT_EQ(d.CellAreas(5), 0.0);
  EXPECT_GT(empty, 10);    // hidden and outside cells
  EXPECT_GT(crossing, 10); // cells cut by the circle
}

TEST(PowerDiagramDisk, EdgeLengthsAreTheAreaDerivatives)
{
  // dA_i / dw_j = -l_ij / (2 |y_i - y_j|) for neighbours j != i.
  const int n = 300;
  const Eigen::MatrixXd sites = RandomSitesInDisk(n, 1.0, 3);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  DiskPowerDiagram d0;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, w, &d0).Ok());
  const double step = 1e-7;
  for (int j : { 0, 17, 123, 299 })
  {
    Eigen::VectorXd wp = w, wm = w;
    wp(j) += step;
    wm(j) -= step;
    DiskPowerDiagram dp, dm;
    ASSERT_TRUE(ComputeDiskPowerDiagram(sites, wp, &dp).Ok());
    ASSERT_TRUE(ComputeDiskPowerDiagram(sites, wm, &dm).Ok());
    const Eigen::VectorXd derivative = (dp.CellAreas - dm.CellAreas) / (2.0 * step);
    double diagonal = 0.0;
    for (int i = 0; i < n; ++i)
    {
      if (i == j)
      {
        continue;
      }
      const double expected = -EdgeLength(d0, i, j) / (2.0 * (sites.row(i) - sites.row(j)).norm());
      EXPECT_NEAR(derivative(i), expected, 1e-6 * (1.0 + std::abs(expected)));
      diagonal -= expected;
    }
    EXPECT_NEAR(derivative(j), diagonal, 1e-6 * (1.0 + diagonal));
  }
}

TEST(PowerDiagramDisk, DuplicateSitesAndCellsOutsideTheDisk)
{
  Eigen::MatrixXd sites(5, 2);
  sites << 0.0, 0.0, 0.9, 0.0, -0.3, 0.5, -0.3, -0.5, -0.3, 0.5;
  Eigen::VectorXd w = Eigen::VectorXd::Zero(5);
  // Bisector between sites 0 and 1 at x = 1.05: the visible cell of site 1 misses the disk.
  w(1) = 0.81 - 2.0 * 1.05 * 0.9;
  DiskPowerDiagram d;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, w, &d).Ok());
  EXPECT_EQ(d.CellAreas(1), 0.0);
  EXPECT_EQ(d.NumberOfHiddenSites, 1); // one of the two copies of (-0.3, 0.5)
  EXPECT_TRUE(d.CellAreas(2) == 0.0 || d.CellAreas(4) == 0.0);
  EXPECT_NEAR(d.CellAreas.sum(), Pi, 1e-13);
  for (int i : { 0, 2, 3 })
  {
    double area;
    Eigen::Vector2d centroid;
    BruteForceCell(sites, w, i, 1 << 16, &area, &centroid);
    EXPECT_NEAR(d.CellAreas(i) + (i == 2 ? d.CellAreas(4) : 0.0), area, 1e-8);
  }
}

TEST(PowerDiagramDisk, StopsAtTheFirstEmptyCellOnlyWhenOneIsEmpty)
{
  // Five sites, no duplicate: with zero weights every cell is non-empty and
  // the stopping diagram equals the full one bit for bit.
  Eigen::MatrixXd sites(5, 2);
  sites << 0.0, 0.0, 0.9, 0.0, -0.3, 0.5, -0.3, -0.5, 0.2, 0.6;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(5);
  DiskPowerDiagram full, stopping;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, zero, zero, &full, 0, false).Ok());
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, zero, zero, &stopping, 0, true).Ok());
  EXPECT_TRUE(full.Complete);
  EXPECT_TRUE(stopping.Complete);
  EXPECT_GT(full.CellAreas.minCoeff(), 0.0);
  EXPECT_EQ((stopping.CellAreas - full.CellAreas).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((stopping.CellCentroids - full.CellCentroids).cwiseAbs().maxCoeff(), 0.0);

  // Site 1's visible cell beyond the bisector x = 1.05 misses the disk.
  Eigen::VectorXd outside = zero;
  outside(1) = 0.81 - 2.0 * 1.05 * 0.9;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, outside, zero, &full, 0, false).Ok());
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, outside, zero, &stopping, 0, true).Ok());
  EXPECT_TRUE(full.Complete);
  EXPECT_EQ(full.NumberOfHiddenSites, 0);
  EXPECT_EQ(full.CellAreas(1), 0.0);
  EXPECT_FALSE(stopping.Complete);
  EXPECT_EQ(stopping.NumberOfHiddenSites, 0);
  EXPECT_EQ(stopping.CellAreas.maxCoeff(), 0.0);

  // Site 0 hidden by its neighbours' weights.
  Eigen::VectorXd hidden = zero;
  hidden(0) = -2.0;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, hidden, zero, &stopping, 0, true).Ok());
  EXPECT_FALSE(stopping.Complete);
  EXPECT_EQ(stopping.NumberOfHiddenSites, 1);

  // One site: its cell holds the whole disk, which is no empty cell.
  ASSERT_TRUE(
    ComputeDiskPowerDiagram(sites.topRows(1), zero.head(1), zero.head(1), &stopping, 0, true).Ok());
  EXPECT_TRUE(stopping.Complete);
  EXPECT_NEAR(stopping.CellAreas(0), Pi, 1e-14);
}

TEST(PowerDiagramDisk, TinyCellsKeepTheirRelativeAccuracy)
{
  // A fine uniform grid: each cell's area must match its neighbours' to ~1e-12
  // relatively, far below the OMT tolerance.
  const int k = 400;
  std::vector<Eigen::Vector2d> points;
  for (int a = 0; a < k; ++a)
  {
    for (int b = 0; b < k; ++b)
    {
      const Eigen::Vector2d p(-1.0 + (a + 0.5) * 2.0 / k, -1.0 + (b + 0.5) * 2.0 / k);
      if (p.norm() < 0.99)
      {
        points.push_back(p);
      }
    }
  }
  Eigen::MatrixXd sites(points.size(), 2);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    sites.row(i) = points[i].transpose();
  }
  DiskPowerDiagram d;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, Eigen::VectorXd::Zero(sites.rows()), &d).Ok());
  const double cell = 4.0 / (k * k);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < sites.rows(); ++i)
  {
    if (sites.row(i).norm() < 0.97)
    {
      worst = std::max(worst, std::abs(d.CellAreas(i) - cell) / cell);
    }
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(PowerDiagramDisk, HundredThousandSitesTileTheDisk)
{
  const int n = 100000;
  const Eigen::MatrixXd sites = RandomSitesInDisk(n, 1.0, 5);
  std::mt19937 generator(2);
  std::uniform_real_distribution<double> uniform(-1e-6, 1e-6);
  Eigen::VectorXd w(n);
  for (int i = 0; i < n; ++i)
  {
    w(i) = uniform(generator);
  }
  DiskPowerDiagram d;
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, w, &d).Ok());
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ figures  ] 100k-site clipped power diagram: " << seconds << " s\n";
  EXPECT_NEAR(d.CellAreas.sum(), Pi, 1e-11);
}

// Two sites 1e-11 apart with weights ~0.3: the bisector sits at
// (L + (w_1 - w_2) / L) / 2 from the first site, so an error of one ulp of
// 0.3 in the weights moves it by ~3e-6. With double-double weights
// (high + correction) the cap it cuts keeps its closed-form area to 1e-12.
TEST(PowerDiagramDisk, DoubleDoubleWeightsResolveSitesOneE11Apart)
{
  Eigen::MatrixXd sites(2, 2);
  sites << 0.3, 0.0, 0.3 + 1e-11, 0.0;
  const double L = sites(1, 0) - sites(0, 0); // exact (Sterbenz)
  const double offset = 1e-3;                 // bisector 1e-3 beyond the first site
  const double dw = (2.0 * offset - L) * L;   // w_1 - w_2
  // w_1 = 0.3 + dw as a double-double (TwoSum), w_2 = 0.3.
  const double high = 0.3 + dw;
  const double bb = high - 0.3;
  const double low = (0.3 - (high - bb)) + (dw - bb);
  Eigen::VectorXd weights(2), corrections(2);
  weights << high, 0.3;
  corrections << low, 0.0;
  DiskPowerDiagram diagram;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, weights, corrections, &diagram).Ok());
  const double c = sites(0, 0) + 0.5 * (L + dw / L);
  const double cap = CapArea(c);
  EXPECT_NEAR(diagram.CellAreas(1) / cap, 1.0, 1e-12);
  EXPECT_NEAR(diagram.CellAreas(0) / (Pi - cap), 1.0, 1e-12);
  DiskPowerDiagram rounded;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, weights, &rounded).Ok());
  std::cout << "[ figures  ] sites 1e-11 apart: relative cap error "
            << diagram.CellAreas(1) / cap - 1.0 << " (double-double weights), "
            << rounded.CellAreas(1) / cap - 1.0 << " (weights rounded to double)\n";
}

TEST(PowerDiagramDisk, FilteredPowerTestHasTheExactSign)
{
  // Quadruples on or next to a common power circle, where a filter whose
  // error bound is too small would get the sign wrong: lifted points
  // (dx, dy, dz) on a plane through t's (exact zeros, from coordinates on a
  // 2^-10 grid), then one weight moved by 1-4 units in the last place, and
  // the same at the scale of the compressed sites of the transport (offsets
  // of 1e-9 around weights of ~0.1; not exact zeros there).
  using omtparam::PowerSideOfOrientedPowerCircle;
  std::mt19937 generator(7);
  std::uniform_int_distribution<int> grid(-1024, 1024);
  std::uniform_int_distribution<int> slope(-32, 32);
  std::uniform_int_distribution<int> ulps(-4, 4);
  int cases = 0, zeros = 0, disagreements = 0;
  for (int scaleIndex = 0; scaleIndex < 2; ++scaleIndex)
  {
    const double scale = scaleIndex == 0 ? 1.0 / 1024.0 : 1e-9 / 1024.0;
    for (int k = 0; k < 20000; ++k)
    {
      double t[3] = { 0.5 * grid(generator) / 1024.0, 0.5 * grid(generator) / 1024.0,
        0.125 + grid(generator) / 1024.0 };
      const double alpha = slope(generator) / 16.0, beta = slope(generator) / 16.0;
      double rows[3][3];
      for (auto& row : rows)
      {
        const double dx = scale * grid(generator), dy = scale * grid(generator);
        row[0] = t[0] + dx;
        row[1] = t[1] + dy;
        const double ex = row[0] - t[0], ey = row[1] - t[1];
        row[2] = t[2] + ex * ex + ey * ey - (alpha * ex + beta * ey);
      }
      const int moved = k % 4;
      for (int step = ulps(generator); step != 0; step += step > 0 ? -1 : 1)
      {
        double& w = moved < 3 ? rows[moved][2] : t[2];
        w = std::nextafter(w, step > 0 ? 2.0 : -2.0);
      }
      const int exact = PowerSideOfOrientedPowerCircle(rows[0], rows[1], rows[2], t, false);
      const int filtered = PowerSideOfOrientedPowerCircle(rows[0], rows[1], rows[2], t, true);
      ++cases;
      zeros += exact == 0 ? 1 : 0;
      disagreements += exact != filtered ? 1 : 0;
    }
  }
  // Four points exactly on a circle (3-4-5 triangles scaled by 1/8), equal
  // weights: on the power circle, 0 both ways. Then random quadruples.
  const double circle[4][3] = { { 0.375, 0.5, 0.25 }, { 0.625, 0.0, 0.25 }, { 0.5, -0.375, 0.25 },
    { 0.0, 0.625, 0.25 } };
  EXPECT_EQ(PowerSideOfOrientedPowerCircle(circle[0], circle[1], circle[2], circle[3], false), 0);
  EXPECT_EQ(PowerSideOfOrientedPowerCircle(circle[0], circle[1], circle[2], circle[3], true), 0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int k = 0; k < 20000; ++k)
  {
    double v[4][3];
    for (auto& row : v)
    {
      row[0] = uniform(generator);
      row[1] = uniform(generator);
      row[2] = uniform(generator);
    }
    ++cases;
    disagreements += PowerSideOfOrientedPowerCircle(v[0], v[1], v[2], v[3], true) !=
        PowerSideOfOrientedPowerCircle(v[0], v[1], v[2], v[3], false)
      ? 1
      : 0;
  }
  std::cout << "[ figures  ] power test: " << cases << " quadruples, " << zeros
            << " exactly on the circle, " << disagreements << " disagreements\n";
  EXPECT_GT(zeros, 1000);
  EXPECT_EQ(disagreements, 0);
}

TEST(PowerDiagramDisk, GivenInsertionOrderGivesTheSameDiagram)
{
  const Eigen::MatrixXd sites = RandomSitesInDisk(3000, 0.99, 11);
  std::mt19937 generator(12);
  std::uniform_real_distribution<double> uniform(0.0, 1e-3);
  Eigen::VectorXd weights(sites.rows());
  for (Eigen::Index i = 0; i < sites.rows(); ++i)
  {
    weights(i) = uniform(generator);
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sites.rows());
  const std::vector<int> order = omtparam::PowerDiagramInsertionOrder(sites);
  std::vector<int> sorted(order);
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < static_cast<int>(sorted.size()); ++i)
  {
    ASSERT_EQ(sorted[static_cast<std::size_t>(i)], i);
  }
  DiskPowerDiagram sortedHere, given;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, weights, zero, &sortedHere).Ok());
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, weights, zero, &given, 0, false, &order).Ok());
  EXPECT_GT(sortedHere.NumberOfHiddenSites, 0); // the hidden-site path is exercised
  EXPECT_EQ(sortedHere.NumberOfHiddenSites, given.NumberOfHiddenSites);
  EXPECT_EQ((sortedHere.CellAreas - given.CellAreas).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((sortedHere.CellCentroids - given.CellCentroids).cwiseAbs().maxCoeff(), 0.0);
  ASSERT_EQ(sortedHere.Edges.rows(), given.Edges.rows());
  EXPECT_EQ((sortedHere.Edges - given.Edges).cwiseAbs().maxCoeff(), 0);
  const std::vector<int> tooShort(order.begin(), order.end() - 1);
  EXPECT_EQ(ComputeDiskPowerDiagram(sites, weights, zero, &given, 0, false, &tooShort).Code,
    omtparam::StatusCode::InvalidParameter);
  std::vector<int> repeated(order), outOfRange(order);
  repeated[5] = repeated[6];
  outOfRange[7] = static_cast<int>(sites.rows());
  EXPECT_EQ(ComputeDiskPowerDiagram(sites, weights, zero, &given, 0, false, &repeated).Code,
    omtparam::StatusCode::InvalidParameter);
  EXPECT_EQ(ComputeDiskPowerDiagram(sites, weights, zero, &given, 0, false, &outOfRange).Code,
    omtparam::StatusCode::InvalidParameter);
}

TEST(PowerDiagramDisk, ReusedWorkspaceGivesTheSameDiagrams)
{
  // One workspace through diagrams of other sizes and weights, stopped and
  // full, collinear and two-dimensional: each equals the diagram computed
  // without one, bit for bit (no state leaks from the last call).
  omtparam::PowerDiagramWorkspace workspace;
  std::mt19937 generator(21);
  std::uniform_real_distribution<double> uniform(0.0, 2e-3);
  int compared = 0;
  for (const int n : { 3000, 200, 5000, 1, 800 })
  {
    const Eigen::MatrixXd sites = RandomSitesInDisk(n, 0.99, static_cast<unsigned>(n));
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd weights(n);
    for (int i = 0; i < n; ++i)
    {
      weights(i) = uniform(generator);
    }
    for (const bool stop : { false, true })
    {
      DiskPowerDiagram fresh, reused;
      ASSERT_TRUE(ComputeDiskPowerDiagram(sites, weights, zero, &fresh, 0, stop).Ok());
      ASSERT_TRUE(
        ComputeDiskPowerDiagram(sites, weights, zero, &reused, 0, stop, nullptr, &workspace).Ok());
      EXPECT_EQ(fresh.Complete, reused.Complete);
      EXPECT_EQ(fresh.NumberOfHiddenSites, reused.NumberOfHiddenSites);
      EXPECT_EQ((fresh.CellAreas - reused.CellAreas).cwiseAbs().maxCoeff(), 0.0);
      EXPECT_EQ((fresh.CellCentroids - reused.CellCentroids).cwiseAbs().maxCoeff(), 0.0);
      ASSERT_EQ(fresh.Edges.rows(), reused.Edges.rows());
      if (fresh.Edges.rows() > 0)
      {
        EXPECT_EQ((fresh.Edges - reused.Edges).cwiseAbs().maxCoeff(), 0);
        EXPECT_EQ((fresh.EdgeLengths - reused.EdgeLengths).cwiseAbs().maxCoeff(), 0.0);
      }
      compared += fresh.Complete ? 1 : 0;
    }
  }
  // Collinear sites (the one-dimensional triangulation) after the others.
  Eigen::MatrixXd line(4, 2);
  line << -0.6, 0.0, -0.2, 0.0, 0.3, 0.0, 0.7, 0.0;
  const Eigen::VectorXd four = Eigen::VectorXd::Zero(4);
  DiskPowerDiagram fresh, reused;
  ASSERT_TRUE(ComputeDiskPowerDiagram(line, four, four, &fresh).Ok());
  ASSERT_TRUE(
    ComputeDiskPowerDiagram(line, four, four, &reused, 0, false, nullptr, &workspace).Ok());
  EXPECT_EQ((fresh.CellAreas - reused.CellAreas).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(reused.Edges.rows(), 3);
  EXPECT_GE(compared, 5); // the full diagrams, at least, were compared
}

namespace
{
/// Whether two diagrams are the same, bit for bit: triangulation, cells, edges.
void ExpectSameDiagram(const DiskPowerDiagram& expected, const DiskPowerDiagram& actual)
{
  EXPECT_EQ(expected.Complete, actual.Complete);
  EXPECT_EQ(expected.NumberOfHiddenSites, actual.NumberOfHiddenSites);
  ASSERT_EQ(expected.Triangles.rows(), actual.Triangles.rows());
  EXPECT_TRUE(expected.Triangles == actual.Triangles);
  EXPECT_TRUE(expected.TriangleNeighbours == actual.TriangleNeighbours);
  EXPECT_TRUE(expected.CellAreas == actual.CellAreas);
  EXPECT_TRUE(expected.CellCentroids == actual.CellCentroids);
  EXPECT_TRUE(expected.ArcAngles == actual.ArcAngles);
  ASSERT_EQ(expected.Edges.rows(), actual.Edges.rows());
  EXPECT_TRUE(expected.Edges == actual.Edges);
  EXPECT_TRUE(expected.EdgeLengths == actual.EdgeLengths);
}
} // namespace

TEST(PowerDiagramDisk, FlippedFromAStartDiagramGivesTheSameDiagram)
{
  // Diagrams of 2,000 sites (400 of them on the unit circle, as the OMT's
  // exterior loop) whose weights move by 1e-8 to 1e-2 from a start diagram:
  // the start's triangulation flipped to the new weights gives the diagram
  // CGAL builds anew, bit for bit. Large moves hide sites; a stopping
  // computation then stops as CGAL's does, a full one falls back to CGAL.
  const int n = 2000, onCircle = 400;
  Eigen::MatrixXd sites = RandomSitesInDisk(n, 0.98, 5);
  for (int i = 0; i < onCircle; ++i)
  {
    const double angle = 2.0 * Pi * (i + 0.3 * std::sin(7.0 * i)) / onCircle;
    sites(i, 0) = std::cos(angle);
    sites(i, 1) = std::sin(angle);
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  std::mt19937 generator(8);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd startWeights(n);
  for (int i = 0; i < n; ++i)
  {
    startWeights(i) = 1e-6 * uniform(generator);
  }
  DiskPowerDiagram start;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, startWeights, zero, &start).Ok());
  ASSERT_EQ(start.NumberOfHiddenSites, 0);
  ASSERT_EQ(start.Triangles.cols(), 3);
  // Euler: 2n - 2 - (sites on the hull) triangles.
  EXPECT_EQ(start.Triangles.rows(), 2 * n - 2 - onCircle);
  EXPECT_FALSE(start.FlippedFromStart);
  omtparam::PowerDiagramWorkspace workspace;
  int flipped = 0, hidden = 0;
  int changed = 0; // flipped diagrams whose triangulation is not the start's
  for (const double scale : { 1e-8, 1e-7, 1e-6, 3e-6, 1e-5, 1e-3, 1e-2 })
  {
    Eigen::VectorXd weights(n);
    for (int i = 0; i < n; ++i)
    {
      weights(i) = startWeights(i) + scale * uniform(generator);
    }
    for (const bool stop : { false, true })
    {
      DiskPowerDiagram fresh, fromStart;
      ASSERT_TRUE(ComputeDiskPowerDiagram(sites, weights, zero, &fresh, 0, stop).Ok());
      ASSERT_TRUE(ComputeDiskPowerDiagram(
        sites, weights, zero, &fromStart, 0, stop, nullptr, &workspace, &start)
                    .Ok());
      EXPECT_FALSE(fresh.FlippedFromStart);
      if (fresh.NumberOfHiddenSites > 0)
      {
        ++hidden;
        // Stopped at the first hidden site the flips find, or CGAL's answer.
        EXPECT_FALSE(fromStart.FlippedFromStart);
        if (stop)
        {
          EXPECT_FALSE(fromStart.Complete);
          EXPECT_GE(fromStart.NumberOfHiddenSites, 1);
          EXPECT_EQ(fromStart.CellAreas.sum(), 0.0);
          continue;
        }
      }
      else
      {
        flipped += fromStart.FlippedFromStart ? 1 : 0;
        changed += fromStart.FlippedFromStart && !(fresh.Triangles == start.Triangles) ? 1 : 0;
        EXPECT_TRUE(fromStart.FlippedFromStart) << "scale " << scale;
      }
      ExpectSameDiagram(fresh, fromStart);
    }
  }
  EXPECT_GE(flipped, 8); // the flips ran where no site is hidden
  EXPECT_GE(changed, 4); // and changed the triangulation
  EXPECT_GE(hidden, 2);  // the large moves hid sites
}

TEST(PowerDiagramDisk, FlipsFindAHiddenSite)
{
  // One site whose weight drops far below its neighbours' has no power cell.
  // From the Voronoi diagram the flips take its star down to three triangles
  // and find it above their plane: a stopping computation stops there, a full
  // one gives CGAL's diagram with the site hidden.
  const int n = 300;
  const Eigen::MatrixXd sites = RandomSitesInDisk(n, 0.95, 17);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  DiskPowerDiagram start;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, zero, zero, &start).Ok());
  Eigen::VectorXd weights = zero;
  weights(123) = -0.5;
  DiskPowerDiagram fresh, stopped, full;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, weights, zero, &fresh).Ok());
  ASSERT_EQ(fresh.NumberOfHiddenSites, 1);
  EXPECT_EQ(fresh.CellAreas(123), 0.0);
  ASSERT_TRUE(
    ComputeDiskPowerDiagram(sites, weights, zero, &stopped, 0, true, nullptr, nullptr, &start)
      .Ok());
  EXPECT_FALSE(stopped.Complete);
  EXPECT_EQ(stopped.NumberOfHiddenSites, 1);
  ASSERT_TRUE(
    ComputeDiskPowerDiagram(sites, weights, zero, &full, 0, false, nullptr, nullptr, &start).Ok());
  EXPECT_FALSE(full.FlippedFromStart);
  ExpectSameDiagram(fresh, full);
}

TEST(PowerDiagramDisk, AStartOfOtherSitesIsNotUsed)
{
  // A start diagram that is not a triangulation of these sites (other
  // positions, indices out of range, a site missing) is ignored, not
  // followed: the diagram is CGAL's.
  const int n = 500;
  const Eigen::MatrixXd sites = RandomSitesInDisk(n, 0.95, 3);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  DiskPowerDiagram expected, other;
  ASSERT_TRUE(ComputeDiskPowerDiagram(sites, zero, zero, &expected).Ok());
  ASSERT_TRUE(ComputeDiskPowerDiagram(RandomSitesInDisk(n, 0.95, 4), zero, zero, &other).Ok());
  DiskPowerDiagram outOfRange = expected, missingSite = expected;
  outOfRange.Triangles(7, 1) = n;
  outOfRange.TriangleNeighbours(9, 2) = static_cast<int>(expected.Triangles.rows());
  // Half the triangles: every site may still be a corner, but the count of
  // a triangulated disk does not hold.
  const Eigen::Index half = expected.Triangles.rows() / 2;
  missingSite.Triangles = expected.Triangles.topRows(half);
  missingSite.TriangleNeighbours = expected.TriangleNeighbours.topRows(half).unaryExpr(
    [half](int m) { return m < half ? m : -1; });
  for (const DiskPowerDiagram* start : { &other, &outOfRange, &missingSite })
  {
    DiskPowerDiagram diagram;
    ASSERT_TRUE(
      ComputeDiskPowerDiagram(sites, zero, zero, &diagram, 0, false, nullptr, nullptr, start).Ok());
    EXPECT_FALSE(diagram.FlippedFromStart);
    ExpectSameDiagram(expected, diagram);
  }
  // The diagram itself as its start: not read while it is overwritten.
  DiskPowerDiagram self = expected;
  ASSERT_TRUE(
    ComputeDiskPowerDiagram(sites, zero, zero, &self, 0, false, nullptr, nullptr, &self).Ok());
  ExpectSameDiagram(expected, self);
}
