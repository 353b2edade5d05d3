// SPDX-License-Identifier: GPL-3.0-or-later
// The bijective disk map (Tutte / Floater embedding with virtual hole centres
// and area reweighting) on meshes whose conformal map is strongly distorted:
// nothing inverted or collapsed, the exterior exactly on the unit circle, the
// holes strictly inside and star-shaped around their centres.
#include "AreaPreservingMap.h"
#include "BijectiveDiskMap.h"
#include "MeshTopology.h"
#include "RicciFlow.h"
#include "SyntheticMeshes.h"
#include "TriangleMesh.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

using namespace omtparam;
using namespace omtparam::synthetic;

namespace
{

/// Boundary loops with the longest (in 3-D) first.
std::vector<std::vector<int>> ExteriorFirst(const TriangleMesh& mesh)
{
  MeshTopology topology(mesh.NumberOfVertices(), mesh.F);
  std::vector<std::vector<int>> loops = topology.BoundaryLoops();
  const int longest = LongestBoundaryLoop(mesh.V, loops);
  std::swap(loops[0], loops[static_cast<size_t>(longest)]);
  return loops;
}

// The contract of every bijective map.
void CheckBijective(const TriangleMesh& mesh, const std::vector<std::vector<int>>& loops,
  const Eigen::MatrixXd& UV, const std::vector<Eigen::Vector2d>& centers)
{
  ASSERT_EQ(UV.rows(), mesh.NumberOfVertices());
  ASSERT_EQ(UV.cols(), 2);
  ASSERT_TRUE(UV.allFinite());
  const Eigen::VectorXd areas = SignedFaceAreas2D(UV, mesh.F);
  EXPECT_EQ((areas.array() <= 0.0).count(), 0) << "inverted faces";
  EXPECT_EQ(CountCollapsedFaces(UV, mesh.F), 0) << "collapsed faces";
  for (int v : loops[0])
  {
    EXPECT_NEAR(UV.row(v).norm(), 1.0, 4e-16);
  }
  std::vector<char> exterior(static_cast<size_t>(mesh.NumberOfVertices()), 0);
  for (int v : loops[0])
  {
    exterior[static_cast<size_t>(v)] = 1;
  }
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    if (!exterior[static_cast<size_t>(v)])
    {
      EXPECT_LT(UV.row(v).norm(), 1.0) << "vertex " << v;
    }
  }
  ASSERT_EQ(centers.size(), loops.size() - 1);
  for (size_t k = 1; k < loops.size(); ++k)
  {
    // Each hole is star-shaped around its centre: the fan triangles are positive.
    const std::vector<int>& loop = loops[k];
    const Eigen::Vector2d c = centers[k - 1];
    EXPECT_LT(c.norm(), 1.0);
    for (size_t t = 0; t < loop.size(); ++t)
    {
      const Eigen::Vector2d a = UV.row(loop[t]).transpose();
      const Eigen::Vector2d b = UV.row(loop[(t + 1) % loop.size()]).transpose();
      const Eigen::Vector2d u = a - b, w = c - b;
      EXPECT_GT(u.x() * w.y() - u.y() * w.x(), 0.0) << "hole " << k << " edge " << t;
    }
  }
}

} // namespace

// A bent tube 40 radii long closed at one end: its conformal map spans a factor
// e^-40 in scale and collapses the faces near the cap in double precision; the
// bijective map keeps every face.
TEST(BijectiveDiskMap, LongClosedTubeHasNoCollapsedFace)
{
  TriangleMesh mesh = MakeClosedTube(40.0, 24);
  // Bent (centreline x = z^2 / 40, curvature radius >= 20), so that no symmetry
  // puts the cap at the centre of the disk.
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i)
  {
    mesh.V(i, 0) += mesh.V(i, 2) * mesh.V(i, 2) / 40.0;
  }
  const std::vector<std::vector<int>> loops = ExteriorFirst(mesh);
  ASSERT_EQ(loops.size(), 1u);
  RicciFlowOptions flowOptions;
  flowOptions.ExteriorLoop = 0;
  RicciFlowResult flow;
  ASSERT_TRUE(ComputeCircleDomainMap(mesh, loops, flowOptions, &flow).Ok());
  // The flow itself avoids the collapse by centring the tip (see
  // RicciFlow.LongClosedTubeIsCentredOnItsTip); its exterior loop is the start.

  const std::vector<const Eigen::MatrixXd*> exteriors = { &flow.UV, nullptr };
  for (const Eigen::MatrixXd* exteriorUV : exteriors)
  {
    SCOPED_TRACE(exteriorUV ? "conformal exterior" : "arc-length exterior");
    Eigen::MatrixXd UV;
    std::vector<Eigen::Vector2d> centers;
    BijectiveDiskMapStatistics statistics;
    const Status status =
      ComputeBijectiveDiskMap(mesh, loops, exteriorUV ? *exteriorUV : Eigen::MatrixXd(), &UV,
        &centers, BijectiveDiskMapOptions(), &statistics);
    ASSERT_TRUE(status.Ok()) << status.Message;
    CheckBijective(mesh, loops, UV, centers);
    EXPECT_EQ(statistics.InvertedFaces, 0);
    EXPECT_EQ(statistics.CollapsedFaces, 0);
    // The plain mean-value embedding shrinks like the conformal map; the
    // reweighting undoes it.
    EXPECT_GT(statistics.InitialCollapsedFaces, 0);
    EXPECT_LT(statistics.AreaRatioStd, statistics.InitialAreaRatioStd);
    if (exteriorUV)
    {
      // The given exterior positions are kept (projected onto the circle).
      for (int v : loops[0])
      {
        EXPECT_LT((UV.row(v) - exteriorUV->row(v) / exteriorUV->row(v).norm()).norm(), 1e-15);
      }
    }
  }
}

// RespaceRimAngles on a planar disk (its boundary a regular polygon, so its
// 3-D loop edges are equal) whose UV angles are warped unevenly: the loop
// comes back to equal gaps, points inside the inner radius do not move, no
// point changes its radius, and the angular order on every circle is kept.
TEST(BijectiveDiskMap, RespaceRimAnglesSpacesTheLoopByItsLength)
{
  const TriangleMesh mesh = MakeDisk(12);
  const std::vector<std::vector<int>> loops = ExteriorFirst(mesh);
  const std::vector<int>& loop = loops[0];
  const std::size_t n = loop.size();
  // The warp a -> a + 0.4 sin(a) (monotone): loop gaps from 0.6 to 1.4 times even.
  auto warp = [](double a) { return a + 0.4 * std::sin(a); };
  Eigen::MatrixXd UV(mesh.NumberOfVertices(), 2);
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    const double r = mesh.V.row(v).head<2>().norm();
    const double a = warp(std::atan2(mesh.V(v, 1), mesh.V(v, 0)));
    UV.row(v) << r * std::cos(a), r * std::sin(a);
  }
  for (bool reversed : { false, true })
  {
    SCOPED_TRACE(reversed ? "loop given clockwise" : "loop given counterclockwise");
    std::vector<int> given = loop;
    if (reversed)
    {
      std::reverse(given.begin(), given.end());
    }
    Eigen::MatrixXd respaced = UV;
    const double inner = 0.6;
    ASSERT_TRUE(RespaceRimAngles(mesh, given, inner, respaced).Ok());
    std::vector<double> angles;
    for (int v : loop)
    {
      angles.push_back(std::atan2(respaced(v, 1), respaced(v, 0)));
    }
    std::sort(angles.begin(), angles.end());
    double smallest = 10.0, largest = 0.0;
    for (std::size_t k = 0; k < n; ++k)
    {
      const double gap = k + 1 < n ? angles[k + 1] - angles[k] : angles[0] + 2.0 * Pi - angles[k];
      smallest = std::min(smallest, gap);
      largest = std::max(largest, gap);
    }
    EXPECT_NEAR(smallest, 2.0 * Pi / static_cast<double>(n), 1e-12);
    EXPECT_NEAR(largest, 2.0 * Pi / static_cast<double>(n), 1e-12);
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      const double r = UV.row(v).norm();
      EXPECT_NEAR(respaced.row(v).norm(), r, 1e-15) << "vertex " << v;
      if (r <= inner)
      {
        EXPECT_EQ(respaced.row(v), UV.row(v)) << "vertex " << v;
      }
    }
    // The disk's rings: each keeps the angular order of its points.
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      for (int w = 0; w < mesh.NumberOfVertices(); ++w)
      {
        const double r = UV.row(v).norm();
        if (v == w || r <= inner || std::fabs(UV.row(w).norm() - r) > 1e-12)
        {
          continue;
        }
        const double before =
          std::remainder(std::atan2(UV(w, 1), UV(w, 0)) - std::atan2(UV(v, 1), UV(v, 0)), 2.0 * Pi);
        const double after = std::remainder(
          std::atan2(respaced(w, 1), respaced(w, 0)) - std::atan2(respaced(v, 1), respaced(v, 0)),
          2.0 * Pi);
        if (std::fabs(before) < 0.5)
        {
          EXPECT_GT(before * after, 0.0) << "vertices " << v << " and " << w;
        }
      }
    }
  }
  // Refused, UV unchanged: an inner radius of 1, and loop angles that do not
  // increase (two loop vertices swapped).
  Eigen::MatrixXd copy = UV;
  EXPECT_EQ(RespaceRimAngles(mesh, loop, 1.0, copy).Code, StatusCode::InvalidParameter);
  std::vector<int> swapped = loop;
  std::swap(swapped[3], swapped[7]);
  EXPECT_EQ(RespaceRimAngles(mesh, swapped, 0.5, copy).Code, StatusCode::InvalidParameter);
  EXPECT_EQ(copy, UV);
}

// The tip-centred conformal map of a tube 40 radii long closed at one end has
// sites down to radius 4e-18: the transport cannot start there. The radial
// area start puts ring k at the radius whose disk share is the 3-D area share
// beyond it, and the transport converges from it.
TEST(BijectiveDiskMap, RadialAreaStartLetsTheTransportStartOnALongClosedTube)
{
  const int around = 24;
  const TriangleMesh mesh = MakeClosedTube(40.0, around);
  const std::vector<std::vector<int>> loops = ExteriorFirst(mesh);
  RicciFlowOptions flowOptions;
  flowOptions.ExteriorLoop = 0;
  RicciFlowResult flow;
  ASSERT_TRUE(ComputeCircleDomainMap(mesh, loops, flowOptions, &flow).Ok());
  ASSERT_GE(flow.CentreVertex, 0);

  TransportStart start;
  ASSERT_TRUE(ComputeTransportStart(mesh, loops, 0, flow.UV, &start).Ok());
  EXPECT_EQ(start.Kind, TransportStartKind::RadialAreaStart);
  EXPECT_EQ(start.CollapsedFaces, 0);
  EXPECT_LT(start.SmallestAreaRatio, 1e-24);

  // Ring k (vertices k around .. k around + around - 1, at height z_k): the
  // share of the 3-D area of the vertices above it plus half its own.
  const Eigen::VectorXd area = VertexAreas(mesh.V, mesh.F);
  const int rings = (mesh.NumberOfVertices() - 1) / around;
  double above = area(mesh.NumberOfVertices() - 1), worst = 0.0, worstBody = 0.0;
  for (int k = rings - 1; k > 0; --k)
  {
    const double ring = area.segment(k * around, around).sum();
    const double expected = std::sqrt((above + 0.5 * ring) / area.sum());
    above += ring;
    for (int j = 0; j < around; ++j)
    {
      const double error = std::fabs(start.UV.row(k * around + j).norm() / expected - 1.0);
      worst = std::max(worst, error);
      worstBody = k > 1 && k < rings - 2 ? std::max(worstBody, error) : worstBody;
    }
  }
  std::cout << "largest relative radius error of the radial start " << worst << ", " << worstBody
            << " without the rings at the ends\n";
  // Exact where the area per unit log |z| is uniform over the window; the two
  // rings next to the cap, and the one next to the open loop (whose points stay
  // on the circle), have no neighbours on one side of theirs.
  EXPECT_LT(worstBody, 1e-9);
  EXPECT_LT(worst, 0.05);

  OMTOptions omt;
  AreaPreservingResult fromConformal, fromRadial;
  EXPECT_FALSE(ComputeAreaPreservingMap(
    mesh, flow.UV, loops, 0, {}, {}, Eigen::VectorXd(), {}, omt, &fromConformal, false, 0)
                 .Ok());
  const Status status = ComputeAreaPreservingMap(
    mesh, start.UV, loops, 0, {}, {}, Eigen::VectorXd(), {}, omt, &fromRadial, false, 0);
  ASSERT_TRUE(status.Ok()) << status.Message;
  EXPECT_LE(fromRadial.MaxRelativeAreaError, omt.Tolerance);
}

// A colon-like tube open at both ends (an annulus): the hole closed by its
// virtual centre, strictly inside the disk.
TEST(BijectiveDiskMap, ColonTubeKeepsTheHoleInside)
{
  ColonTubeParameters parameters;
  parameters.Around = 40;
  parameters.Along = 160;
  const TriangleMesh mesh = MakeColonTube(parameters);
  const std::vector<std::vector<int>> loops = ExteriorFirst(mesh);
  ASSERT_EQ(loops.size(), 2u);
  for (int passes : { 0, 30 })
  {
    SCOPED_TRACE("reweighting passes " + std::to_string(passes));
    BijectiveDiskMapOptions options;
    options.ReweightingIterations = passes;
    Eigen::MatrixXd UV;
    std::vector<Eigen::Vector2d> centers;
    ASSERT_TRUE(
      ComputeBijectiveDiskMap(mesh, loops, Eigen::MatrixXd(), &UV, &centers, options).Ok());
    CheckBijective(mesh, loops, UV, centers);
  }
}

// A disk with several holes, given the exterior positions in loop order.
TEST(BijectiveDiskMap, DiskWithHolesAndGivenExterior)
{
  const TriangleMesh mesh =
    MakeDiskWithPolygonalHoles({ { 0.4, 0.1, 0.2 }, { -0.4, 0.2, 0.15 }, { 0.0, -0.5, 0.2 } }, 24);
  const std::vector<std::vector<int>> loops = ExteriorFirst(mesh);
  ASSERT_EQ(loops.size(), 4u);
  // Exterior positions: uneven but counter-clockwise, not quite on the circle.
  const size_t m = loops[0].size();
  Eigen::MatrixXd exterior(static_cast<Eigen::Index>(m), 2);
  for (size_t t = 0; t < m; ++t)
  {
    const double s = static_cast<double>(t) / static_cast<double>(m);
    const double angle = 2.0 * Pi * (s + 0.05 * std::sin(2.0 * Pi * s));
    exterior.row(static_cast<Eigen::Index>(t)) << 2.0 * std::cos(angle), 2.0 * std::sin(angle);
  }
  Eigen::MatrixXd UV;
  std::vector<Eigen::Vector2d> centers;
  ASSERT_TRUE(ComputeBijectiveDiskMap(mesh, loops, exterior, &UV, &centers).Ok());
  CheckBijective(mesh, loops, UV, centers);
  for (size_t t = 0; t < m; ++t)
  {
    EXPECT_LT(
      (UV.row(loops[0][t]) - 0.5 * exterior.row(static_cast<Eigen::Index>(t))).norm(), 1e-15);
  }
}

TEST(BijectiveDiskMap, RejectsBadArguments)
{
  const TriangleMesh mesh = MakeAnnulus(0.4, 1.0, 6, 48);
  const std::vector<std::vector<int>> loops = ExteriorFirst(mesh);
  Eigen::MatrixXd UV;
  std::vector<Eigen::Vector2d> centers;
  EXPECT_EQ(ComputeBijectiveDiskMap(mesh, loops, Eigen::MatrixXd(), nullptr, &centers).Code,
    StatusCode::InvalidParameter);
  EXPECT_EQ(ComputeBijectiveDiskMap(mesh, {}, Eigen::MatrixXd(), &UV, &centers).Code,
    StatusCode::NoBoundary);
  std::vector<std::vector<int>> reversed = loops;
  std::reverse(reversed[1].begin(), reversed[1].end());
  EXPECT_EQ(ComputeBijectiveDiskMap(mesh, reversed, Eigen::MatrixXd(), &UV, &centers).Code,
    StatusCode::InvalidParameter);
  // Clockwise exterior positions.
  Eigen::MatrixXd clockwise = mesh.V.leftCols(2);
  clockwise.col(1) *= -1.0;
  EXPECT_EQ(ComputeBijectiveDiskMap(mesh, loops, clockwise, &UV, &centers).Code,
    StatusCode::InvalidParameter);
  // Wrong shape.
  EXPECT_EQ(ComputeBijectiveDiskMap(mesh, loops, Eigen::MatrixXd::Ones(5, 2), &UV, &centers).Code,
    StatusCode::InvalidParameter);
}
