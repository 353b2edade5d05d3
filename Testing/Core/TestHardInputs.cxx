// SPDX-License-Identifier: GPL-3.0-or-later
// Hard but valid inputs through both stages (Ricci flow, then the
// area-preserving map with its default refinement): very skinny triangles, a
// boundary of thousands of edges, ten holes of three edges one of them next to
// the outer boundary, a long thin tube (extreme conformal area distortion),
// vertices of valence 3 and 24, and the whole pipeline under rigid motion and
// uniform scaling. Each must give a valid map: the transport converged to its
// tolerance, no inverted face, every vertex in the closed unit disk, loops
// round; the figures are printed for Documentation/Robustness.md.
#include "AreaPreservingMap.h"
#include "MeshTopology.h"
#include "RicciFlow.h"
#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using namespace omtparam;
namespace syn = omtparam::synthetic;

struct BothStages
{
  RicciFlowResult Conformal;
  AreaPreservingResult Map;
  std::vector<std::vector<int>> Loops;
};

/// Runs stage 1 and stage 2 with their defaults and asserts the contract of a
/// valid map; prints the figures under `name`. exteriorLoop as in
/// RicciFlowOptions (-1: the longest loop).
BothStages MapAndCheck(const std::string& name, const TriangleMesh& mesh, int exteriorLoop = -1)
{
  BothStages run;
  const MeshTopology topology(mesh.NumberOfVertices(), mesh.F);
  run.Loops = topology.BoundaryLoops();
  RicciFlowOptions options;
  options.ExteriorLoop = exteriorLoop;
  Status status = ComputeCircleDomainMap(mesh, run.Loops, options, &run.Conformal);
  EXPECT_TRUE(status.Ok()) << name << ": " << status.Message;
  if (!status.Ok())
  {
    return run;
  }
  status = ComputeAreaPreservingMap(mesh, run.Conformal.UV, run.Loops, run.Conformal.ExteriorLoop,
    run.Conformal.HoleCenters, run.Conformal.HoleRadii, Eigen::VectorXd(), {}, OMTOptions(),
    &run.Map, false, 10);
  EXPECT_TRUE(status.Ok()) << name << ": " << status.Message;
  const AreaPreservingResult& map = run.Map;
  std::cout << "[ figures  ] " << name << ": " << mesh.NumberOfFaces() << " faces, "
            << run.Loops.size() << " loops; Ricci flow " << run.Conformal.NewtonIterations
            << " Newton steps, roundness " << run.Conformal.Roundness << ", inverted "
            << run.Conformal.InvertedFaces << "; OMT " << map.Iterations << " steps (error "
            << map.MaxRelativeAreaError << "), area ratio std " << map.AreaRatioStd << ", max "
            << map.AreaRatioMax << ", within 10 % " << map.FractionWithin10Percent << ", inverted "
            << map.InvertedFaces << "\n";
  if (!status.Ok())
  {
    return run;
  }
  EXPECT_EQ(run.Conformal.InvertedFaces, 0) << name;
  EXPECT_LE(run.Conformal.Roundness, 1e-6) << name;
  EXPECT_LE(map.MaxRelativeAreaError, 1e-8) << name;
  EXPECT_LE(map.Iterations, 50) << name;
  EXPECT_EQ(map.InvertedFaces, 0) << name;
  EXPECT_TRUE(map.UV.allFinite()) << name;
  EXPECT_LE(map.UV.rowwise().norm().maxCoeff(), 1.0 + 1e-9) << name;
  return run;
}

/// z = curvature (x^2 + y^2): a curved cap over a planar mesh.
TriangleMesh Lifted(TriangleMesh mesh, double curvature)
{
  mesh.V.col(2) = curvature * mesh.V.leftCols(2).rowwise().squaredNorm();
  return mesh;
}
} // namespace

TEST(HardInputs, VerySkinnyTriangles)
{
  // A square of 8 by 320 cells: every triangle has an aspect ratio of 40.
  TriangleMesh grid = syn::MakeSquareGrid(8, 320);
  grid.V.col(0).array() -= 0.5;
  grid.V.col(1).array() -= 0.5;
  const BothStages run = MapAndCheck("skinny triangles (aspect 40)", Lifted(grid, 0.5));
  // A valid map, but short of the real-mesh quality target (std 0.04):
  // measured 0.10, from the two columns of faces along the square's long
  // sides, alternately 0.2-0.45 and ~1.15 of their share, where the face-area
  // refinement stalls at near-folds (Documentation/Robustness.md). This bound
  // guards against a regression; it is not the goal.
  EXPECT_LE(run.Map.AreaRatioStd, 0.11);
}

TEST(HardInputs, BoundaryOfThousandsOfEdges)
{
  // A band between two circles of 3000 edges each.
  const BothStages run =
    MapAndCheck("annulus with 2 x 3000 boundary edges", syn::MakeAnnulus(0.8, 1.0, 4, 3000));
  ASSERT_EQ(run.Loops.size(), 2u);
  EXPECT_EQ(run.Loops[0].size(), 3000u);
  EXPECT_LE(run.Map.AreaRatioStd, 0.04);
}

TEST(HardInputs, TenHolesOfThreeEdgesOneNextToTheOuterBoundary)
{
  // Removing a face with no boundary vertex makes a hole of three edges; the
  // faces removed share no vertex, so no vertex is pinched. The first hole is
  // one ring away from the outer boundary.
  const int rings = 16;
  const TriangleMesh disk = syn::MakeDisk(rings);
  const MeshTopology topology(disk.NumberOfVertices(), disk.F);
  const std::vector<bool>& boundary = topology.BoundaryVertices();
  std::vector<bool> used(static_cast<std::size_t>(disk.NumberOfVertices()), false);
  std::vector<int> removed;
  auto take = [&](int f)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (boundary[disk.F(f, c)] || used[disk.F(f, c)])
      {
        return false;
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      used[disk.F(f, c)] = true;
    }
    removed.push_back(f);
    return true;
  };
  // Nearest the rim first: a face whose corners all lie at radius >= (rings-2)/rings.
  for (int f = 0; f < disk.NumberOfFaces() && removed.empty(); ++f)
  {
    const double r = std::min({ disk.V.row(disk.F(f, 0)).norm(), disk.V.row(disk.F(f, 1)).norm(),
      disk.V.row(disk.F(f, 2)).norm() });
    if (r >= (rings - 2.0) / rings - 1e-9)
    {
      take(f);
    }
  }
  ASSERT_EQ(removed.size(), 1u);
  for (int f = 0; f < disk.NumberOfFaces() && removed.size() < 10; f += 37)
  {
    take(f);
  }
  ASSERT_EQ(removed.size(), 10u);
  const TriangleMesh holed = Lifted(syn::RemoveFaces(disk, removed), 0.3);
  const BothStages run = MapAndCheck("ten holes of three edges", holed);
  ASSERT_EQ(run.Loops.size(), 11u);
  for (const auto& loop : run.Loops)
  {
    EXPECT_TRUE(loop.size() == 3u || loop.size() == 6u * rings);
  }
  ASSERT_EQ(run.Map.HoleAreas.size(), 10u);
  for (double area : run.Map.HoleAreas)
  {
    EXPECT_GT(area, 0.0); // every hole stays open, none folds over
  }
  EXPECT_LE(run.Map.AreaRatioStd, 0.04);
}

TEST(HardInputs, LongThinTubeWithExtremeConformalDistortion)
{
  // Height 6 radii: the conformal annulus has inner radius e^-6 = 0.0025, so
  // the conformal map shrinks the far end's area ~160 000-fold.
  const BothStages run =
    MapAndCheck("tube of height 6 radii", syn::MakeCylinder(1.0, 6.0, 48, 144));
  ASSERT_EQ(run.Conformal.HoleRadii.size(), 1u);
  EXPECT_NEAR(run.Conformal.HoleRadii[0], std::exp(-6.0), 0.02 * std::exp(-6.0));
  EXPECT_LE(run.Map.AreaRatioStd, 0.04);
}

TEST(HardInputs, VerticesOfValenceThreeAndTwentyFour)
{
  // The centre of a disk has valence 6; splitting all its faces at their
  // centroids twice gives it valence 24 and adds valence-3 vertices around it.
  TriangleMesh mesh = syn::MakeDisk(10);
  for (int round = 0; round < 2; ++round)
  {
    std::vector<int> around;
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      if (mesh.F(f, 0) == 0 || mesh.F(f, 1) == 0 || mesh.F(f, 2) == 0)
      {
        around.push_back(f);
      }
    }
    mesh = syn::SplitFacesAtCentroids(mesh, around);
  }
  int centreValence = 0, valenceThree = 0;
  {
    std::vector<int> faceCount(static_cast<std::size_t>(mesh.NumberOfVertices()), 0);
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        ++faceCount[mesh.F(f, c)];
      }
    }
    centreValence = faceCount[0]; // interior vertex: as many edges as faces
    for (int count : faceCount)
    {
      valenceThree += count == 3 ? 1 : 0;
    }
  }
  ASSERT_EQ(centreValence, 24);
  ASSERT_GE(valenceThree, 12);
  const BothStages run = MapAndCheck("valence 3 and 24", Lifted(mesh, 0.4));
  EXPECT_LE(run.Map.AreaRatioStd, 0.04);
}

TEST(HardInputs, PipelineIsInvariantUnderRigidMotionAndScaling)
{
  syn::ColonTubeParameters parameters;
  parameters.Around = 32;
  parameters.Along = 40;
  parameters.Length = 120.0;
  const TriangleMesh mesh = syn::MakeColonTube(parameters);
  // Both ends have about the same length: name the exterior one, so that
  // rounding cannot pick the other end in the moved copy.
  const BothStages a = MapAndCheck("colon tube", mesh, 0);
  for (double scale : { 1e-3, 1e3 })
  {
    const BothStages b = MapAndCheck("colon tube moved and scaled by " + std::to_string(scale),
      syn::RigidlyMovedAndScaled(mesh, scale), 0);
    ASSERT_EQ(a.Map.UV.rows(), b.Map.UV.rows());
    // The OMT converges to 1e-10 in each frame and the refinement's accept
    // decisions and held vertices (AlgorithmNotes-OMT.md) amplify that
    // difference: measured UV 9.5e-6 and 4.2e-6 (below 1e-6 before the held
    // vertices). A face's area ratio moves by ~(UV change) / (its edge length
    // in UV, ~0.05-0.1): measured 8.4e-5 and 3.7e-5.
    EXPECT_LT((a.Map.UV - b.Map.UV).cwiseAbs().maxCoeff(), 5e-5);
    EXPECT_LT((a.Map.AreaRatio - b.Map.AreaRatio).cwiseAbs().maxCoeff(), 5e-4);
  }
}
