// SPDX-License-Identifier: GPL-3.0-or-later
// The vertex-by-vertex face-area relaxation (FaceAreaNewton.h) on a planar
// disk whose vertices were jittered: the targets are the disk's own face
// areas, so the minimization must take the ratios back towards 1 without
// folding a face, moving a held vertex or leaving the circle.
#include "FaceAreaNewton.h"
#include "MeshTopology.h"
#include "SyntheticMeshes.h"
#include "TriangleMesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace
{
using namespace omtparam;

struct JitteredDisk
{
  TriangleMesh Mesh;
  Eigen::VectorXd Targets; // the flat disk's face areas
  Eigen::MatrixXd UV;      // the disk, jittered
  std::vector<bool> OnCircle;
};

/// The disk with each interior vertex moved by up to a quarter of the ring
/// spacing (and the circle vertices by up to `circleJitter` of their angular
/// spacing along it), seeded, so every face stays positive.
JitteredDisk MakeJitteredDisk(double circleJitter)
{
  JitteredDisk d;
  const int rings = 12;
  d.Mesh = synthetic::MakeDisk(rings);
  const Eigen::MatrixXd flat = d.Mesh.V.leftCols(2);
  d.Targets = SignedFaceAreas2D(flat, d.Mesh.F);
  const int nv = d.Mesh.NumberOfVertices();
  d.OnCircle.assign(static_cast<std::size_t>(nv), false);
  const MeshTopology topology(nv, d.Mesh.F);
  const std::vector<int>& loop = topology.BoundaryLoops().front();
  for (int k : loop)
  {
    d.OnCircle[static_cast<std::size_t>(k)] = true;
  }
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  d.UV = flat;
  const double spacing = 1.0 / rings;
  const double angularSpacing = 2.0 * M_PI / static_cast<double>(loop.size());
  for (int k = 0; k < nv; ++k)
  {
    if (d.OnCircle[static_cast<std::size_t>(k)])
    {
      const double angle =
        std::atan2(flat(k, 1), flat(k, 0)) + circleJitter * angularSpacing * unit(random);
      d.UV.row(k) << std::cos(angle), std::sin(angle);
    }
    else
    {
      d.UV(k, 0) += 0.25 * spacing * unit(random);
      d.UV(k, 1) += 0.25 * spacing * unit(random);
    }
  }
  return d;
}

/// Standard deviation of the area ratios.
double RatioStd(const Eigen::MatrixXd& UV, const JitteredDisk& d)
{
  const Eigen::ArrayXd ratio = SignedFaceAreas2D(UV, d.Mesh.F).array() / d.Targets.array();
  return std::sqrt((ratio - ratio.mean()).square().mean());
}

TEST(FaceAreaNewton, TakesAJitteredDiskBackToItsAreas)
{
  JitteredDisk d = MakeJitteredDisk(0.2);
  ASSERT_GT((SignedFaceAreas2D(d.UV, d.Mesh.F).array()).minCoeff(), 0.0);
  const double before = RatioStd(d.UV, d);
  ASSERT_GT(before, 0.2) << "the jitter must disturb the areas for the test to mean anything";
  const std::vector<bool> movable(d.OnCircle.size(), true);
  const FaceAreaNewtonResult result =
    MinimizeFaceAreaEnergy(d.Mesh.F, d.Targets, movable, d.OnCircle, FaceAreaNewtonOptions(), d.UV);
  const double after = RatioStd(d.UV, d);
  std::cout << "std " << before << " -> " << after << " in " << result.Iterations << " steps\n";
  EXPECT_LT(after, 1e-3);
  EXPECT_LT(result.FinalEnergy, 1e-6 * result.InitialEnergy);
  EXPECT_EQ(result.Factorizations, result.Iterations); // the first shift factorizes
  EXPECT_GT(SignedFaceAreas2D(d.UV, d.Mesh.F).minCoeff(), 0.0);
  for (std::size_t k = 0; k < d.OnCircle.size(); ++k)
  {
    if (d.OnCircle[k])
    {
      EXPECT_NEAR(d.UV.row(static_cast<Eigen::Index>(k)).norm(), 1.0, 1e-12);
    }
  }
}

TEST(FaceAreaNewton, SlidesCircleVerticesAndHoldsTheRest)
{
  // Only the circle is jittered and only the circle may move.
  JitteredDisk d = MakeJitteredDisk(0.3);
  const Eigen::MatrixXd flat = d.Mesh.V.leftCols(2);
  for (std::size_t k = 0; k < d.OnCircle.size(); ++k)
  {
    if (!d.OnCircle[k])
    {
      d.UV.row(static_cast<Eigen::Index>(k)) = flat.row(static_cast<Eigen::Index>(k));
    }
  }
  const Eigen::MatrixXd start = d.UV;
  const double before = RatioStd(d.UV, d);
  const FaceAreaNewtonResult result = MinimizeFaceAreaEnergy(
    d.Mesh.F, d.Targets, d.OnCircle, d.OnCircle, FaceAreaNewtonOptions(), d.UV);
  const double after = RatioStd(d.UV, d);
  std::cout << "std " << before << " -> " << after << " in " << result.Iterations << " steps\n";
  EXPECT_LT(after, 0.2 * before);
  for (std::size_t k = 0; k < d.OnCircle.size(); ++k)
  {
    const Eigen::Index v = static_cast<Eigen::Index>(k);
    if (d.OnCircle[k])
    {
      EXPECT_NEAR(d.UV.row(v).norm(), 1.0, 1e-12);
    }
    else
    {
      EXPECT_EQ(d.UV(v, 0), start(v, 0));
      EXPECT_EQ(d.UV(v, 1), start(v, 1));
    }
  }
}

TEST(FaceAreaNewton, StopsWhenDoneSaysSo)
{
  JitteredDisk d = MakeJitteredDisk(0.2);
  const std::vector<bool> movable(d.OnCircle.size(), true);
  int calls = 0;
  const FaceAreaNewtonResult result =
    MinimizeFaceAreaEnergy(d.Mesh.F, d.Targets, movable, d.OnCircle, FaceAreaNewtonOptions(), d.UV,
      [&](const Eigen::MatrixXd&) { return ++calls == 4; });
  EXPECT_EQ(calls, 4); // once before the first step, then after each
  EXPECT_EQ(result.Iterations, 3);
  EXPECT_LT(result.FinalEnergy, result.InitialEnergy);
}

TEST(FaceAreaNewton, TheCapLowersTheLargestRatio)
{
  // The flat disk with one face's target halved and one of its corners free:
  // no position gives every face its target, and at the best one the cubic
  // term above 1.2 trades the others' ratios for that face's.
  double largest[2];
  for (int capped = 0; capped < 2; ++capped)
  {
    JitteredDisk d = MakeJitteredDisk(0.0);
    d.UV = d.Mesh.V.leftCols(2);
    const Eigen::Index face = d.Mesh.F.rows() / 3;
    d.Targets(face) *= 0.5;
    std::vector<bool> movable(d.OnCircle.size(), false);
    movable[static_cast<std::size_t>(d.Mesh.F(face, 0))] = true;
    ASSERT_FALSE(d.OnCircle[static_cast<std::size_t>(d.Mesh.F(face, 0))]);
    FaceAreaNewtonOptions options;
    options.CapRatio = 1.2;
    options.CapWeight = capped ? 50.0 : 0.0;
    MinimizeFaceAreaEnergy(d.Mesh.F, d.Targets, movable, d.OnCircle, options, d.UV);
    largest[capped] = (SignedFaceAreas2D(d.UV, d.Mesh.F).array() / d.Targets.array()).maxCoeff();
  }
  std::cout << "largest ratio " << largest[0] << " without the cap, " << largest[1] << " with\n";
  EXPECT_GT(largest[0], 1.25);
  EXPECT_LT(largest[1], largest[0] - 0.05);
}

TEST(FaceAreaNewton, LeavesATangledMapAlone)
{
  JitteredDisk d = MakeJitteredDisk(0.0);
  // Fold one face: swap two vertices of an interior face.
  const Eigen::Index f = d.Mesh.F.rows() / 2;
  d.UV.row(d.Mesh.F(f, 0)).swap(d.UV.row(d.Mesh.F(f, 1)));
  const Eigen::MatrixXd start = d.UV;
  const std::vector<bool> movable(d.OnCircle.size(), true);
  const FaceAreaNewtonResult result =
    MinimizeFaceAreaEnergy(d.Mesh.F, d.Targets, movable, d.OnCircle, FaceAreaNewtonOptions(), d.UV);
  EXPECT_TRUE(std::isinf(result.InitialEnergy));
  EXPECT_EQ(result.Iterations, 0);
  EXPECT_TRUE(d.UV == start);
}

} // namespace
