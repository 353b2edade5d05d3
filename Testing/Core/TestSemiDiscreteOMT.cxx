// SPDX-License-Identifier: GPL-3.0-or-later
// The semi-discrete OMT solver and the area-preserving map built on it:
// measure preserved cell by cell, identity for uniform density, the closed-form
// radial map for a radial density, cylinders, hole scales, importance, and the
// distortion figures on a curved surface.
#include "AreaPreservingMap.h"
#include "MeshTopology.h"
#include "PowerDiagramDisk.h"
#include "RicciFlow.h"
#include "SemiDiscreteOMT.h"
#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
using namespace omtparam;

Eigen::MatrixXd RandomSitesInDisk(int n, unsigned seed)
{
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXd sites(n, 2);
  for (int i = 0; i < n;)
  {
    const double x = uniform(generator), y = uniform(generator);
    if (x * x + y * y < 1.0)
    {
      sites(i, 0) = x;
      sites(i, 1) = y;
      ++i;
    }
  }
  return sites;
}

/// Every cell within 1e-8 of its target, relatively (areas and targets #S).
void ExpectCellsAtTargets(const Eigen::VectorXd& areas, const Eigen::VectorXd& targets)
{
  for (Eigen::Index i = 0; i < targets.size(); ++i)
  {
    EXPECT_NEAR(areas(i) / targets(i), 1.0, 1e-8) << "cell " << i;
  }
}

/// Solves the transport with the default options and expects it converged
/// within maximumIterations Newton steps, every cell at its target; prints
/// the figures under label.
void ExpectConvergence(const Eigen::MatrixXd& sites, const Eigen::VectorXd& targets,
  const std::string& label, int maximumIterations)
{
  OMTOptions options;
  OMTResult result;
  const Status status = SolveSemiDiscreteOMTOnDisk(sites, targets, options, &result);
  ASSERT_TRUE(status.Ok()) << status.Message;
  std::cout << "[ figures  ] " << label << ": " << result.Iterations << " Newton steps, "
            << result.StepHalvings << " halvings, error " << result.MaxRelativeAreaError << "\n";
  EXPECT_LT(result.MaxRelativeAreaError, options.Tolerance);
  EXPECT_LE(result.Iterations, maximumIterations);
  ExpectCellsAtTargets(result.CellAreas, targets);
}

/// Sites p |p|^exponent of n uniform random points p of the disk: squeezed
/// towards the centre as by the conformal map of a long tube.
Eigen::MatrixXd CompressedSites(int n, int exponent)
{
  Eigen::MatrixXd sites = RandomSitesInDisk(n, 12);
  for (int i = 0; i < n; ++i)
  {
    sites.row(i) *= std::pow(sites.row(i).norm(), exponent);
  }
  return sites;
}

/// A planar mesh (z = 0) and its identity "conformal" map, with its loops.
struct PlanarProblem
{
  TriangleMesh Mesh;
  Eigen::MatrixXd UV;
  std::vector<std::vector<int>> Loops;
  int Exterior = 0;
  std::vector<Eigen::Vector2d> Centers;
  std::vector<double> Radii;
};

PlanarProblem MakePlanarProblem(
  const TriangleMesh& planar, const std::vector<synthetic::Circle>& holes)
{
  PlanarProblem p;
  p.Mesh = planar;
  p.UV = planar.V.leftCols(2);
  const MeshTopology topology(planar.NumberOfVertices(), planar.F);
  p.Loops = topology.BoundaryLoops();
  // The exterior loop is the one farthest from the origin.
  double farthest = -1.0;
  for (std::size_t l = 0; l < p.Loops.size(); ++l)
  {
    const double r = p.UV.row(p.Loops[l][0]).norm();
    if (r > farthest)
    {
      farthest = r;
      p.Exterior = static_cast<int>(l);
    }
  }
  // Inner loops in loop order: match each to its circle.
  for (std::size_t l = 0; l < p.Loops.size(); ++l)
  {
    if (static_cast<int>(l) == p.Exterior)
    {
      continue;
    }
    const Eigen::Vector2d q = p.UV.row(p.Loops[l][0]).transpose();
    double best = 1e300;
    synthetic::Circle match;
    for (const auto& c : holes)
    {
      const double d = std::abs((q - Eigen::Vector2d(c.X, c.Y)).norm() - c.Radius);
      if (d < best)
      {
        best = d;
        match = c;
      }
    }
    p.Centers.emplace_back(match.X, match.Y);
    p.Radii.push_back(match.Radius);
  }
  return p;
}

/// The planar mesh of p lifted onto the paraboloid z = x^2 + y^2 (its
/// "conformal" map p.UV stays the planar one, far from area-preserving).
TriangleMesh LiftOntoParaboloid(const PlanarProblem& p)
{
  TriangleMesh lifted = p.Mesh;
  lifted.V.conservativeResize(Eigen::NoChange, 3);
  lifted.V.col(2) = p.UV.rowwise().squaredNorm();
  return lifted;
}

/// ComputeAreaPreservingMap of p's map on mesh (p's holes), no importance, no
/// hole scales.
Status MapPlanarProblem(const PlanarProblem& p, const TriangleMesh& mesh, bool correctCentroidBias,
  int faceAreaRefinementSteps, AreaPreservingResult* result,
  const OMTOptions& options = OMTOptions())
{
  return ComputeAreaPreservingMap(mesh, p.UV, p.Loops, p.Exterior, p.Centers, p.Radii,
    Eigen::VectorXd(), {}, options, result, correctCentroidBias, faceAreaRefinementSteps);
}

double MaxDisplacement(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
  return (a - b).rowwise().norm().maxCoeff();
}
} // namespace

TEST(SemiDiscreteOMT, MeasureIsPreservedCellByCell)
{
  const int n = 2000;
  const Eigen::MatrixXd sites = RandomSitesInDisk(n, 21);
  std::mt19937 generator(4);
  std::uniform_real_distribution<double> uniform(0.2, 5.0);
  Eigen::VectorXd targets(n);
  for (int i = 0; i < n; ++i)
  {
    targets(i) = uniform(generator);
  }
  targets *= Pi / targets.sum();
  OMTOptions options;
  OMTResult result;
  const Status status = SolveSemiDiscreteOMTOnDisk(sites, targets, options, &result);
  ASSERT_TRUE(status.Ok()) << status.Message;
  std::cout << "[ figures  ] 2000 random masses (ratio 25): " << result.Iterations
            << " Newton steps, " << result.StepHalvings << " halvings, error "
            << result.MaxRelativeAreaError << ", " << result.Seconds << " s\n";
  EXPECT_LT(result.MaxRelativeAreaError, options.Tolerance);
  EXPECT_LE(result.Iterations, 30);
  // Recompute the diagram from the returned heights: every cell has its mass.
  DiskPowerDiagram check;
  ASSERT_TRUE(
    ComputeDiskPowerDiagram(sites, sites.rowwise().squaredNorm() + 2.0 * result.Heights, &check)
      .Ok());
  ExpectCellsAtTargets(check.CellAreas, targets);
  EXPECT_NEAR(result.Heights.dot(targets), 0.0, 1e-12);
}

// Conformal maps of long tubes squeeze sites to 1e-11 of each other
// (amoeba_annulus) while their targets stay ~1/n of pi: the cells of such a
// cluster are set by weight differences far below one ulp of the weights, and
// their tiny targets are invisible to the l2 residual. Both once stalled the
// solver (relative error 1e-4); it must reach the tolerance.
TEST(SemiDiscreteOMT, ConvergesWithSitesOneE11Apart)
{
  const int spread = 400;
  Eigen::MatrixXd sites(spread + 4, 2);
  sites.topRows(spread) = RandomSitesInDisk(spread, 8);
  // A cluster in general position (no three collinear, no four cocircular).
  const double offsets[4][2] = { { 0.0, 0.0 }, { 1.0, 0.2 }, { 0.3, 1.1 }, { -0.6, 0.7 } };
  for (int k = 0; k < 4; ++k)
  {
    sites(spread + k, 0) = 0.31 + 1e-11 * offsets[k][0];
    sites(spread + k, 1) = -0.17 + 1e-11 * offsets[k][1];
  }
  std::mt19937 generator(5);
  std::uniform_real_distribution<double> uniform(0.5, 2.0);
  Eigen::VectorXd targets(spread + 4);
  for (int i = 0; i < spread + 4; ++i)
  {
    targets(i) = uniform(generator);
  }
  targets.tail(4) *= 1e-3; // and small targets next to big ones
  targets *= Pi / targets.sum();
  ExpectConvergence(sites, targets, "cluster 1e-11 apart", 50);
}

// A conformal map of a long tube squeezes the sites towards one point. Here
// the sites are p |p|^7 for uniform random points p, with equal targets, so
// the central cells start at a tiny share of their targets and the damping
// cuts the plain Newton step to what they can grow without emptying a cell. Aiming the
// compressed cells at the geometric mean of area and target
// (NewtonRightHandSide) converges in 18 Newton steps; the plain residual took
// 35 (and 26 against 15 for p |p|^5).
TEST(SemiDiscreteOMT, CompressedStartConvergesInFewSteps)
{
  const int n = 3000;
  const Eigen::MatrixXd sites = CompressedSites(n, 7);
  ExpectConvergence(sites, Eigen::VectorXd::Constant(n, Pi / n), "compressed start", 22);
}

// The sites of vertices whose 3-D faces are slivers get targets far below
// their share of the disk, often next to each other (colon_splenic starts
// with cells up to 108 times their targets). Here 3,000 uniform random sites
// with equal targets, and next to every 50th a second site a tenth of the
// mean spacing away, both with a hundredth of the others' target. Aiming the
// cells above twice their targets at the geometric mean of area and target
// while some cell is over 20 times its target (NewtonRightHandSide)
// converges in 8 Newton steps; the plain residual took 11 (with a five
// hundredth: 9 against 13), its full steps emptying such cells.
TEST(SemiDiscreteOMT, SwollenStartConvergesInFewSteps)
{
  const int n = 3000, pairs = 60;
  Eigen::MatrixXd sites(n + pairs, 2);
  sites.topRows(n) = RandomSitesInDisk(n, 11);
  Eigen::VectorXd targets = Eigen::VectorXd::Ones(n + pairs);
  for (int k = 0; k < pairs; ++k)
  {
    // A site at a tenth of the mean spacing from every 50th one, both small.
    const int i = 50 * k;
    sites(n + k, 0) = sites(i, 0) + 0.1 * std::sqrt(Pi / n);
    sites(n + k, 1) = sites(i, 1);
    targets(i) = targets(n + k) = 0.01;
  }
  targets *= Pi / targets.sum();
  ExpectConvergence(sites, targets, "swollen start", 9);
}

// Two trial steps of the damped line search run at once on two threads where
// the last Newton step needed more than one; the outcome must be that of one
// trial at a time (NumberOfThreads 1): the same bits, steps and rejections.
TEST(SemiDiscreteOMT, TrialStepsOnTwoThreadsGiveTheSameBitsAsOne)
{
  const int n = 3000;
  const Eigen::MatrixXd sites = CompressedSites(n, 5);
  const Eigen::VectorXd targets = Eigen::VectorXd::Constant(n, Pi / n);
  OMTOptions two, one;
  two.NumberOfThreads = 2;
  one.NumberOfThreads = 1;
  OMTResult onTwo, onOne;
  ASSERT_TRUE(SolveSemiDiscreteOMTOnDisk(sites, targets, two, &onTwo).Ok());
  ASSERT_TRUE(SolveSemiDiscreteOMTOnDisk(sites, targets, one, &onOne).Ok());
  std::cout << "[ figures  ] p |p|^5: " << onTwo.Iterations << " Newton steps, "
            << onTwo.StepHalvings << " rejected trials\n";
  EXPECT_GT(onTwo.StepHalvings, 0); // the line search did reject steps
  EXPECT_EQ(onTwo.Iterations, onOne.Iterations);
  EXPECT_EQ(onTwo.StepHalvings, onOne.StepHalvings);
  EXPECT_EQ((onTwo.Heights - onOne.Heights).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((onTwo.CellCentroids - onOne.CellCentroids).cwiseAbs().maxCoeff(), 0.0);
}

TEST(SemiDiscreteOMT, ReportsNonConvergenceAbortAndBadInput)
{
  const Eigen::MatrixXd sites = RandomSitesInDisk(500, 8);
  Eigen::VectorXd targets = Eigen::VectorXd::Ones(500);
  targets.head(250) *= 10.0;
  targets *= Pi / targets.sum();
  OMTOptions options;
  options.MaximumIterations = 1;
  OMTResult result;
  Status status = SolveSemiDiscreteOMTOnDisk(sites, targets, options, &result);
  EXPECT_EQ(status.Code, StatusCode::NotConverged);
  EXPECT_NE(status.Message.find("1 Newton steps"), std::string::npos) << status.Message;
  EXPECT_NE(status.Message.find("error"), std::string::npos) << status.Message;

  options.MaximumIterations = 100;
  int calls = 0;
  options.Progress = [&calls](double fraction)
  {
    EXPECT_GE(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    return ++calls < 2;
  };
  status = SolveSemiDiscreteOMTOnDisk(sites, targets, options, &result);
  EXPECT_EQ(status.Code, StatusCode::Aborted);
  EXPECT_EQ(calls, 2);

  options.Progress = nullptr;
  EXPECT_EQ(SolveSemiDiscreteOMTOnDisk(sites, targets * 2.0, options, &result).Code,
    StatusCode::InvalidParameter); // total is not pi
  Eigen::MatrixXd duplicated = sites;
  duplicated.row(7) = duplicated.row(3);
  EXPECT_EQ(SolveSemiDiscreteOMTOnDisk(duplicated, targets, options, &result).Code,
    StatusCode::InvalidParameter);
  Eigen::MatrixXd outside = sites;
  outside(0, 0) = 1.5;
  EXPECT_EQ(SolveSemiDiscreteOMTOnDisk(outside, targets, options, &result).Code,
    StatusCode::InvalidParameter);
}

TEST(AreaPreservingMap, UniformDiskIsCloseToIdentityAndConvergesUnderRefinement)
{
  // Planar disk, uniform density: the exact answer is the identity. The
  // paper's plain centroid rule differs from it by a first-order
  // discretisation error (max |UV - id| < 0.1 h, h = edge length, halving
  // with h); the bias-corrected placement removes it up to rounding.
  double previous = 1e300;
  for (int rings : { 8, 16, 32 })
  {
    const PlanarProblem p = MakePlanarProblem(synthetic::MakeDisk(rings), {});
    AreaPreservingResult plain, corrected;
    Status status = MapPlanarProblem(p, p.Mesh, false, 0, &plain);
    ASSERT_TRUE(status.Ok()) << status.Message;
    status = MapPlanarProblem(p, p.Mesh, true, 0, &corrected);
    ASSERT_TRUE(status.Ok()) << status.Message;
    const double error = MaxDisplacement(plain.UV, p.UV);
    const double h = 1.0 / rings;
    std::cout << "[ figures  ] uniform disk, " << rings
              << " rings: plain centroids max |UV - id| = " << error << " = " << error / h
              << " h (area ratio std " << plain.AreaRatioStd << "), corrected "
              << MaxDisplacement(corrected.UV, p.UV) << " (std " << corrected.AreaRatioStd << "), "
              << plain.Iterations << " Newton steps\n";
    EXPECT_LT(error, 0.1 * h);
    EXPECT_LT(error, 0.55 * previous);
    EXPECT_LT(MaxDisplacement(corrected.UV, p.UV), 1e-10);
    EXPECT_EQ(plain.InvertedFaces, 0);
    EXPECT_EQ(corrected.InvertedFaces, 0);
    EXPECT_LT(plain.MaxRelativeAreaError, 1e-8);
    for (int k : p.Loops[p.Exterior])
    {
      EXPECT_NEAR(plain.UV.row(k).norm(), 1.0, 1e-14);
      EXPECT_NEAR(corrected.UV.row(k).norm(), 1.0, 1e-14);
    }
    previous = error;
  }
}

TEST(AreaPreservingMap, RadialDensityGivesTheClosedFormRadialMap)
{
  // Density rho(r) = 1 + 3 r^2 on the target (here: the importance of the
  // vertices of a planar disk). A radial map pushing the uniform disk onto rho
  // sends radius s to R with s^2 = int_0^R rho t dt / int_0^1 rho t dt, so the
  // vertex at conformal radius R lands at s(R) = sqrt((2 R^2 + 3 R^4) / 5).
  double previous = 1e300;
  for (int rings : { 12, 24, 48 })
  {
    const PlanarProblem p = MakePlanarProblem(synthetic::MakeDisk(rings), {});
    const int n = p.Mesh.NumberOfVertices();
    Eigen::VectorXd importance(n);
    for (int k = 0; k < n; ++k)
    {
      const double r = p.UV.row(k).norm();
      importance(k) = 1.0 + 3.0 * r * r;
    }
    AreaPreservingResult result;
    const Status status = ComputeAreaPreservingMap(
      p.Mesh, p.UV, p.Loops, p.Exterior, {}, {}, importance, {}, OMTOptions(), &result);
    ASSERT_TRUE(status.Ok()) << status.Message;
    double radialError = 0.0, angularError = 0.0;
    for (int k = 0; k < n; ++k)
    {
      const double R = p.UV.row(k).norm();
      const double s = std::sqrt((2.0 * R * R + 3.0 * R * R * R * R) / 5.0);
      radialError = std::max(radialError, std::abs(result.UV.row(k).norm() - s));
      if (R > 0.0)
      {
        const Eigen::Vector2d u = result.UV.row(k).transpose().normalized();
        const Eigen::Vector2d v = p.UV.row(k).transpose() / R;
        angularError = std::max(angularError, std::abs(u.x() * v.y() - u.y() * v.x()) * s);
      }
    }
    std::cout << "[ figures  ] radial density, " << rings << " rings: max radial error "
              << radialError << ", max tangential error " << angularError << "\n";
    // Measured: 0.0011, 0.00067, 0.00037 at 12, 24, 48 rings (first order).
    EXPECT_LT(radialError, 0.02 / rings);
    EXPECT_LT(angularError, 0.02 / rings);
    EXPECT_LT(radialError, 0.7 * previous);
    EXPECT_EQ(result.InvertedFaces, 0);
    previous = radialError;
  }
}

TEST(AreaPreservingMap, CylinderRingsOfEqualHeightGetEqualArea)
{
  // The cylinder r = 1, 0 <= z <= 1 maps conformally onto the annulus
  // e^{-1} <= |w| <= 1 by w = e^{z - 1} e^{i theta}; after OMT every band
  // between consecutive rings has the same 2-D area.
  const int around = 96, along = 24;
  const TriangleMesh cylinder = synthetic::MakeCylinder(1.0, 1.0, around, along);
  const int n = cylinder.NumberOfVertices();
  Eigen::MatrixXd uv(n, 2);
  for (int k = 0; k < n; ++k)
  {
    const double scale = std::exp(cylinder.V(k, 2) - 1.0);
    const double theta = std::atan2(cylinder.V(k, 1), cylinder.V(k, 0));
    uv(k, 0) = scale * std::cos(theta);
    uv(k, 1) = -scale * std::sin(theta); // orientation-preserving: conj(e^{z - 1 + i theta})
  }
  const MeshTopology topology(n, cylinder.F);
  const auto& loops = topology.BoundaryLoops();
  ASSERT_EQ(loops.size(), 2u);
  const int exterior = cylinder.V(loops[0][0], 2) > 0.5 ? 0 : 1;
  const double inner = std::exp(-1.0);
  AreaPreservingResult result;
  const Status status = ComputeAreaPreservingMap(cylinder, uv, loops, exterior,
    { Eigen::Vector2d(0.0, 0.0) }, { inner }, Eigen::VectorXd(), {}, OMTOptions(), &result);
  ASSERT_TRUE(status.Ok()) << status.Message;
  const Eigen::VectorXd areas = SignedFaceAreas2D(result.UV, cylinder.F);
  std::vector<double> bands(along, 0.0);
  for (int f = 0; f < cylinder.NumberOfFaces(); ++f)
  {
    const double z = (cylinder.V(cylinder.F(f, 0), 2) + cylinder.V(cylinder.F(f, 1), 2) +
                       cylinder.V(cylinder.F(f, 2), 2)) /
      3.0;
    bands[std::min(along - 1, static_cast<int>(z * along))] += areas(f);
  }
  const double mean = (Pi - Pi * inner * inner) / along; // holes keep their conformal area
  double worst = 0.0;
  for (double band : bands)
  {
    worst = std::max(worst, std::abs(band / mean - 1.0));
  }
  double worstInterior = 0.0;
  for (int i = 1; i + 1 < along; ++i)
  {
    worstInterior = std::max(worstInterior, std::abs(bands[i] / mean - 1.0));
  }
  std::cout << "[ figures  ] cylinder: worst band area error " << worst
            << " (bands off the boundary " << worstInterior << "), area ratio std "
            << result.AreaRatioStd << ", hole area / conformal "
            << result.HoleAreas[0] / (Pi * inner * inner) << "\n";
  // The two bands along the boundary circles are off by O(h) (2.3 % here, 1.2 %
  // at twice the resolution); the other bands agree to 0.1 %.
  EXPECT_LT(worst, 0.03);
  EXPECT_LT(worstInterior, 0.002);
  EXPECT_EQ(result.InvertedFaces, 0);
  EXPECT_NEAR(result.HoleAreas[0] / (Pi * inner * inner), 1.0, 0.01);
}

TEST(AreaPreservingMap, HoleScaleTwoDoublesTheHoleArea)
{
  const std::vector<synthetic::Circle> holes = { { 0.35, 0.1, 0.25 }, { -0.4, -0.3, 0.15 } };
  const PlanarProblem p = MakePlanarProblem(synthetic::MakeCircleDomain(holes, 0.03), holes);
  ASSERT_EQ(p.Centers.size(), 2u);
  AreaPreservingResult plain, scaled;
  Status status = ComputeAreaPreservingMap(p.Mesh, p.UV, p.Loops, p.Exterior, p.Centers, p.Radii,
    Eigen::VectorXd(), {}, OMTOptions(), &plain);
  ASSERT_TRUE(status.Ok()) << status.Message;
  status = ComputeAreaPreservingMap(p.Mesh, p.UV, p.Loops, p.Exterior, p.Centers, p.Radii,
    Eigen::VectorXd(), { 2.0, 1.0 }, OMTOptions(), &scaled);
  ASSERT_TRUE(status.Ok()) << status.Message;
  const double ratio0 = scaled.HoleAreas[0] / plain.HoleAreas[0];
  const double ratio1 = scaled.HoleAreas[1] / plain.HoleAreas[1];
  std::cout << "[ figures  ] hole scale 2: area x" << ratio0 << " (other hole x" << ratio1
            << "), area ratio std " << scaled.AreaRatioStd << "\n";
  EXPECT_NEAR(ratio0, 2.0, 0.02);
  EXPECT_NEAR(ratio1, 1.0, 0.01);
  EXPECT_EQ(plain.InvertedFaces, 0);
  EXPECT_EQ(scaled.InvertedFaces, 0);
  // Inner boundary vertices on their hole's cell boundary, exterior ones on the circle.
  for (int k : p.Loops[p.Exterior])
  {
    EXPECT_NEAR(scaled.UV.row(k).norm(), 1.0, 1e-14);
  }
}

// A hole the circle domain makes far smaller than its loop's vertices (a long
// tube's far end) gets the floor share HoleAreaFloor * (loop vertices) * pi /
// #V instead, scales applying on top; real-sized holes are left alone.
TEST(AreaPreservingMap, TinyHoleIsRaisedToTheFloor)
{
  const std::vector<synthetic::Circle> holes = { { 0.35, 0.1, 0.25 }, { -0.4, -0.3, 0.15 } };
  const PlanarProblem p = MakePlanarProblem(synthetic::MakeCircleDomain(holes, 0.03), holes);
  ASSERT_EQ(p.Centers.size(), 2u);
  std::vector<double> radii = p.Radii;
  radii[1] = 1e-6; // as the conformal map of a long open tube sizes its far hole
  std::vector<std::size_t> loopSizes;
  for (std::size_t l = 0; l < p.Loops.size(); ++l)
  {
    if (static_cast<int>(l) != p.Exterior)
    {
      loopSizes.push_back(p.Loops[l].size());
    }
  }
  const double floor =
    HoleAreaFloor * static_cast<double>(loopSizes[1]) * Pi / p.Mesh.NumberOfVertices();
  for (double scale : { 1.0, 2.0 })
  {
    AreaPreservingResult result;
    const Status status = ComputeAreaPreservingMap(p.Mesh, p.UV, p.Loops, p.Exterior, p.Centers,
      radii, Eigen::VectorXd(), { 1.0, scale }, OMTOptions(), &result);
    ASSERT_TRUE(status.Ok()) << status.Message;
    EXPECT_EQ(result.EnlargedHoles, 1);
    // Hole cells follow the vertex cells in TargetAreas; the total is pi.
    const double hole = result.TargetAreas(p.Mesh.NumberOfVertices() + 1);
    EXPECT_NEAR(hole / (scale * floor), 1.0, 0.01) << "scale " << scale;
    EXPECT_GT(result.HoleAreas[1], 0.0);
    EXPECT_EQ(result.InvertedFaces, 0);
  }
  AreaPreservingResult plain;
  ASSERT_TRUE(ComputeAreaPreservingMap(p.Mesh, p.UV, p.Loops, p.Exterior, p.Centers, p.Radii,
    Eigen::VectorXd(), {}, OMTOptions(), &plain)
                .Ok());
  EXPECT_EQ(plain.EnlargedHoles, 0);
}

// Two solves of one problem in one process give the same bits. CGAL's storage
// order of the power diagram follows heap addresses, which differ on the
// second solve; before the diagram's faces and edges were put in a canonical
// order, the two maps of this cylinder were 5e-10 apart.
TEST(AreaPreservingMap, RepeatedSolveIsBitIdentical)
{
  const TriangleMesh mesh = synthetic::MakeCylinder(1.0, 2.0, 64, 20);
  MeshTopology topology(mesh.NumberOfVertices(), mesh.F);
  RicciFlowResult flow;
  ASSERT_TRUE(
    ComputeCircleDomainMap(mesh, topology.BoundaryLoops(), RicciFlowOptions(), &flow).Ok());
  AreaPreservingResult first, second;
  for (AreaPreservingResult* result : { &first, &second })
  {
    ASSERT_TRUE(ComputeAreaPreservingMap(mesh, flow.UV, topology.BoundaryLoops(), flow.ExteriorLoop,
      flow.HoleCenters, flow.HoleRadii, Eigen::VectorXd(), {}, OMTOptions(), result, true, 10)
                  .Ok());
  }
  EXPECT_EQ((first.UV - second.UV).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(first.MaxRelativeAreaError, second.MaxRelativeAreaError);
}

TEST(AreaPreservingMap, ImportanceFourQuadruplesTheRegionShare)
{
  // Importance given per face (as a cell array): vertex factor = area-weighted
  // mean of its faces' factors, so the vertex masses are exactly a third of the
  // importance-weighted face areas.
  const PlanarProblem p = MakePlanarProblem(synthetic::MakeCircleDomain({}, 0.025), {});
  const int n = p.Mesh.NumberOfVertices(), m = p.Mesh.NumberOfFaces();
  const Eigen::VectorXd faceAreas = FaceAreas(p.Mesh.V, p.Mesh.F);
  std::vector<bool> inRegion(m);
  Eigen::VectorXd weighted = Eigen::VectorXd::Zero(n), plain = Eigen::VectorXd::Zero(n);
  for (int f = 0; f < m; ++f)
  {
    const double x =
      (p.UV(p.Mesh.F(f, 0), 0) + p.UV(p.Mesh.F(f, 1), 0) + p.UV(p.Mesh.F(f, 2), 0)) / 3.0;
    inRegion[f] = x > 0.2;
    for (int c = 0; c < 3; ++c)
    {
      weighted(p.Mesh.F(f, c)) += faceAreas(f) * (inRegion[f] ? 4.0 : 1.0);
      plain(p.Mesh.F(f, c)) += faceAreas(f);
    }
  }
  const Eigen::VectorXd importance = weighted.cwiseQuotient(plain);
  AreaPreservingResult result;
  const Status status = ComputeAreaPreservingMap(
    p.Mesh, p.UV, p.Loops, p.Exterior, {}, {}, importance, {}, OMTOptions(), &result);
  ASSERT_TRUE(status.Ok()) << status.Message;
  const Eigen::VectorXd areas2d = SignedFaceAreas2D(result.UV, p.Mesh.F);
  double in2 = 0.0, out2 = 0.0, in3 = 0.0, out3 = 0.0;
  for (int f = 0; f < m; ++f)
  {
    (inRegion[f] ? in2 : out2) += areas2d(f);
    (inRegion[f] ? in3 : out3) += faceAreas(f);
  }
  const double factor = (in2 / out2) / (in3 / out3);
  std::cout << "[ figures  ] importance 4: region share x" << factor << "\n";
  EXPECT_NEAR(factor, 4.0, 0.08);
  EXPECT_EQ(result.InvertedFaces, 0);
}

TEST(AreaPreservingMap, CurvedSurfaceMeetsTheQualityTargets)
{
  // A paraboloid z = r^2 over a Delaunay-refined unit disk, with the planar
  // projection as the "conformal" map: its area distortion runs from 1 to
  // sqrt(5) = 2.24, which OMT must remove.
  const PlanarProblem p = MakePlanarProblem(synthetic::MakeCircleDomain({}, 0.02), {});
  const TriangleMesh lifted = LiftOntoParaboloid(p);
  AreaPreservingResult result;
  const Status status = MapPlanarProblem(p, lifted, true, 0, &result);
  ASSERT_TRUE(status.Ok()) << status.Message;
  AreaPreservingResult before;
  ComputeAreaRatioStatistics(lifted.V, p.UV, lifted.F, &before);
  std::cout << "[ figures  ] paraboloid, " << lifted.NumberOfFaces()
            << " faces: " << result.Iterations << " Newton steps, std " << before.AreaRatioStd
            << " -> " << result.AreaRatioStd << ", max " << result.AreaRatioMax << ", within 10 % "
            << result.FractionWithin10Percent << ", " << result.Seconds << " s\n";
  EXPECT_LE(result.Iterations, 50);
  EXPECT_EQ(result.InvertedFaces, 0);
  EXPECT_LE(result.AreaRatioStd, 0.04);
  EXPECT_LE(result.AreaRatioMax, 2.0);
  EXPECT_GE(result.FractionWithin10Percent, 0.95);
}

TEST(AreaPreservingMap, FaceAreaRefinementFixesTheFaceAreas)
{
  // The paraboloid of CurvedSurfaceMeetsTheQualityTargets, on a coarser mesh:
  // the face-area refinement must bring every face to its 3-D area share
  // without inverting any (measured: std 0.010 -> 0.0017, max 1.021, from
  // the plain centroids as in the filter, its fixed pass in two halves and a
  // seam pass; 0.0021 and 1.021 with whole-mesh passes; without the seam
  // pass 0.0023 and 1.027, which breaks the bound on the maximum).
  const PlanarProblem p = MakePlanarProblem(synthetic::MakeCircleDomain({}, 0.04), {});
  const TriangleMesh lifted = LiftOntoParaboloid(p);
  AreaPreservingResult omtOnly, refined;
  Status status = MapPlanarProblem(p, lifted, true, 0, &omtOnly);
  ASSERT_TRUE(status.Ok()) << status.Message;
  status = MapPlanarProblem(p, lifted, false, 10, &refined);
  ASSERT_TRUE(status.Ok()) << status.Message;
  std::cout << "[ figures  ] paraboloid, " << lifted.NumberOfFaces() << " faces: std "
            << omtOnly.AreaRatioStd << " -> " << refined.AreaRatioStd << " after "
            << refined.RefinementSteps << " refinement steps, max " << refined.AreaRatioMax << "\n";
  EXPECT_EQ(omtOnly.RefinementSteps, 0);
  EXPECT_GT(refined.RefinementSteps, 0);
  EXPECT_EQ(refined.InvertedFaces, 0);
  EXPECT_LE(refined.AreaRatioStd, 0.0025);
  EXPECT_LE(refined.AreaRatioMax, 1.025);
  EXPECT_LT(refined.AreaRatioStd, 0.25 * omtOnly.AreaRatioStd);
  for (int k : p.Loops[p.Exterior])
  {
    EXPECT_NEAR(refined.UV.row(k).norm(), 1.0, 1e-14);
  }
}

TEST(AreaPreservingMap, RefinementPassesStopWhenTheyNoLongerMove)
{
  // With a step budget far beyond what the passes need, each pass must stop
  // once two steps in a row lower sum r^2 by less than 0.5 % (StalledSteps in
  // AreaPreservingMap.cxx), not spend the budget, and still meet the bounds
  // of FaceAreaRefinementFixesTheFaceAreas (measured: 49 steps in all, std
  // 0.0014; 20 steps and 0.0017 with 10 per pass; with whole-mesh passes 39
  // steps and 0.0022).
  const PlanarProblem p = MakePlanarProblem(synthetic::MakeCircleDomain({}, 0.04), {});
  const TriangleMesh lifted = LiftOntoParaboloid(p);
  AreaPreservingResult standard, generous;
  Status status = MapPlanarProblem(p, lifted, false, 10, &standard);
  ASSERT_TRUE(status.Ok()) << status.Message;
  constexpr int budget = 1000;
  status = MapPlanarProblem(p, lifted, false, budget, &generous);
  ASSERT_TRUE(status.Ok()) << status.Message;
  std::cout << "[ figures  ] paraboloid, " << lifted.NumberOfFaces()
            << " faces: " << standard.RefinementSteps << " steps, std " << standard.AreaRatioStd
            << "; budget " << budget << " per pass: " << generous.RefinementSteps << " steps, std "
            << generous.AreaRatioStd << "\n";
  EXPECT_GT(generous.RefinementSteps, standard.RefinementSteps);
  EXPECT_LT(generous.RefinementSteps, budget / 5);
  EXPECT_LE(generous.AreaRatioStd, 0.0025);
  EXPECT_LE(generous.AreaRatioMax, 1.025);
  EXPECT_EQ(generous.InvertedFaces, 0);
}

TEST(AreaPreservingMap, RefinementInTwoHalvesMeetsTheBoundsOfTheWholeMeshPasses)
{
  // The paraboloid over a disk with a hole across the middle (the median
  // that divides the halves runs through it, so the hole must go wholly to
  // one half): the refinement in two halves and a seam pass (the default,
  // OMTOptions::SplitRefinement) must meet the bounds the whole-mesh passes
  // meet and keep the hole's area (measured, 22,573 faces: std 0.0019 both
  // ways, max 1.015 whole and 1.028 in halves). Two runs on two threads give
  // the same bits; one thread gives the same map up to the rounding of the
  // transport's threaded geometry.
  const std::vector<synthetic::Circle> holes = { { 0.05, -0.1, 0.3 } };
  const PlanarProblem p = MakePlanarProblem(synthetic::MakeCircleDomain(holes, 0.025), holes);
  ASSERT_EQ(p.Centers.size(), 1u);
  ASSERT_GE(p.Mesh.NumberOfVertices(), 2 * 4000) << "too small for the refinement to split";
  const TriangleMesh lifted = LiftOntoParaboloid(p);
  OMTOptions whole, oneThread;
  whole.SplitRefinement = false;
  oneThread.NumberOfThreads = 1;
  AreaPreservingResult wholeMap, halves, again, halvesOneThread;
  Status status = MapPlanarProblem(p, lifted, false, 10, &wholeMap, whole);
  ASSERT_TRUE(status.Ok()) << status.Message;
  for (AreaPreservingResult* result : { &halves, &again })
  {
    status = MapPlanarProblem(p, lifted, false, 10, result);
    ASSERT_TRUE(status.Ok()) << status.Message;
  }
  status = MapPlanarProblem(p, lifted, false, 10, &halvesOneThread, oneThread);
  ASSERT_TRUE(status.Ok()) << status.Message;
  std::cout << "[ figures  ] paraboloid with a hole, " << lifted.NumberOfFaces()
            << " faces: whole-mesh passes std " << wholeMap.AreaRatioStd << ", max "
            << wholeMap.AreaRatioMax << "; two halves std " << halves.AreaRatioStd << ", max "
            << halves.AreaRatioMax << ", hole area " << halves.HoleAreas[0] << " (whole "
            << wholeMap.HoleAreas[0] << ")\n";
  EXPECT_GT(MaxDisplacement(wholeMap.UV, halves.UV), 1e-6) << "the passes did not split";
  EXPECT_EQ((halves.UV - again.UV).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LE(MaxDisplacement(halves.UV, halvesOneThread.UV), 1e-12);
  EXPECT_EQ(halves.InvertedFaces, 0);
  EXPECT_LE(halves.AreaRatioStd, 1.25 * wholeMap.AreaRatioStd);
  EXPECT_LE(halves.AreaRatioMax, 1.03); // 1.032 without the seam pass
  EXPECT_NEAR(halves.HoleAreas[0] / wholeMap.HoleAreas[0], 1.0, 0.01);
  for (int k : p.Loops[p.Exterior])
  {
    EXPECT_NEAR(halves.UV.row(k).norm(), 1.0, 1e-14);
  }
}

TEST(AreaPreservingMap, UntanglingTurnsInvertedFacesAndKeepsTheBoundary)
{
  // A planar disk whose interior vertices are scrambled: one vertex pushed
  // across its 1-ring, then a cluster of 12 neighbouring ones shuffled (their
  // kernels empty until the neighbours make room). The untangling must leave
  // no non-positive face, move no boundary vertex and keep the map in the disk.
  const PlanarProblem p = MakePlanarProblem(synthetic::MakeDisk(12), {});
  const int nv = p.Mesh.NumberOfVertices();
  std::vector<bool> fixed(static_cast<std::size_t>(nv), false);
  for (const auto& loop : p.Loops)
  {
    for (int k : loop)
    {
      fixed[k] = true;
    }
  }
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  Eigen::MatrixXd UV = p.UV;
  int scrambled = 0;
  for (int k = 0; k < nv && scrambled < 13; ++k)
  {
    if (!fixed[k] && UV.row(k).norm() < 0.5)
    {
      UV(k, 0) += jitter(generator);
      UV(k, 1) += jitter(generator);
      ++scrambled;
    }
  }
  const auto nonPositive = [&](const Eigen::MatrixXd& X)
  { return static_cast<int>((SignedFaceAreas2D(X, p.Mesh.F).array() <= 0.0).count()); };
  const int before = nonPositive(UV);
  ASSERT_GT(before, 5) << "the scramble must invert faces for the test to mean anything";
  const int remaining = UntangleInvertedFaces(p.Mesh.F, fixed, 100, UV);
  std::cout << "[ figures  ] untangling: " << before << " -> " << remaining
            << " non-positive faces\n";
  EXPECT_EQ(remaining, 0);
  EXPECT_EQ(nonPositive(UV), 0);
  for (int k = 0; k < nv; ++k)
  {
    EXPECT_LE(UV.row(k).norm(), 1.0 + 1e-12);
    if (fixed[k])
    {
      EXPECT_EQ(UV.row(k), p.UV.row(k));
    }
  }
}
