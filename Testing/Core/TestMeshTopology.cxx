// SPDX-License-Identifier: GPL-3.0-or-later
// MeshTopology and the per-element geometry of TriangleMesh on meshes whose
// answers are known in closed form.
#include "MeshTopology.h"
#include "SyntheticMeshes.h"
#include "TriangleMesh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <numeric>
#include <stdexcept>

using namespace omtparam;
using namespace omtparam::synthetic;

namespace
{
// Shoelace area of a closed planar polygon: > 0 when counter-clockwise.
double SignedPolygonArea(const Eigen::MatrixXd& V, const std::vector<int>& loop)
{
  double twiceArea = 0.0;
  for (size_t i = 0; i < loop.size(); ++i)
  {
    const int a = loop[i], b = loop[(i + 1) % loop.size()];
    twiceArea += V(a, 0) * V(b, 1) - V(b, 0) * V(a, 1);
  }
  return 0.5 * twiceArea;
}

// Area of a regular n-gon inscribed in a circle of radius r.
double InscribedPolygonArea(int n, double r)
{
  return 0.5 * n * r * r * std::sin(2.0 * Pi / n);
}

int CountBoundaryVertices(const MeshTopology& topology)
{
  const auto& flags = topology.BoundaryVertices();
  return static_cast<int>(std::count(flags.begin(), flags.end(), true));
}
} // namespace

TEST(MeshTopology, DiskCountsLoopAndIncidence)
{
  const int rings = 8;
  const TriangleMesh disk = MakeDisk(rings);
  ASSERT_EQ(disk.NumberOfVertices(), 217);
  ASSERT_EQ(disk.NumberOfFaces(), 384);
  const MeshTopology topology(disk.NumberOfVertices(), disk.F);

  EXPECT_EQ(topology.NumberOfEdges(), 600); // V + F - chi
  EXPECT_EQ(topology.EulerCharacteristic(), 1);
  EXPECT_EQ(topology.Genus(), 0);
  EXPECT_EQ(topology.NumberOfComponents(), 1);
  EXPECT_EQ(topology.NumberOfUnreferencedVertices(), 0);
  EXPECT_EQ(topology.NumberOfNonManifoldEdges(), 0);
  EXPECT_EQ(topology.NumberOfNonManifoldVertices(), 0);
  EXPECT_EQ(topology.NumberOfInconsistentEdges(), 0);
  EXPECT_EQ(CountBoundaryVertices(topology), 48);

  // One loop: the outer ring 169..216, in increasing angle (counter-clockwise).
  ASSERT_EQ(topology.BoundaryLoops().size(), 1u);
  const std::vector<int>& loop = topology.BoundaryLoops()[0];
  std::vector<int> expected(48);
  std::iota(expected.begin(), expected.end(), 169);
  EXPECT_EQ(loop, expected);
  EXPECT_NEAR(SignedPolygonArea(disk.V, loop), InscribedPolygonArea(48, 1.0), 1e-12);
  EXPECT_NEAR(BoundaryLoopLength(disk.V, loop), 96.0 * std::sin(Pi / 48.0), 1e-12);
  EXPECT_EQ(topology.VertexBoundaryLoop()(169), 0);
  EXPECT_EQ(topology.VertexBoundaryLoop()(0), -1);

  // Edges are sorted with i < j, face sides map to them, edge faces are consistent.
  const Eigen::MatrixXi& E = topology.Edges();
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    ASSERT_LT(E(e, 0), E(e, 1));
    if (e > 0)
    {
      ASSERT_TRUE(E(e - 1, 0) < E(e, 0) || (E(e - 1, 0) == E(e, 0) && E(e - 1, 1) < E(e, 1)));
    }
    ASSERT_EQ(topology.FindEdge(E(e, 1), E(e, 0)), e);
  }
  int boundaryEdges = 0;
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const int count = topology.EdgeFaceCounts()(e);
    ASSERT_TRUE(count == 1 || count == 2);
    boundaryEdges += count == 1;
    EXPECT_EQ(topology.EdgeFaces()(e, 1) == -1, count == 1);
    if (count == 2)
    {
      EXPECT_LT(topology.EdgeFaces()(e, 0), topology.EdgeFaces()(e, 1));
    }
  }
  EXPECT_EQ(boundaryEdges, 48);
  for (int f = 0; f < disk.NumberOfFaces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int e = topology.FaceEdges()(f, k);
      const int a = disk.F(f, (k + 1) % 3), b = disk.F(f, (k + 2) % 3);
      ASSERT_EQ(E(e, 0), std::min(a, b));
      ASSERT_EQ(E(e, 1), std::max(a, b));
      ASSERT_TRUE(topology.EdgeFaces()(e, 0) == f || topology.EdgeFaces()(e, 1) == f);
    }
  }
  EXPECT_EQ(topology.FindEdge(0, 216), -1);
  EXPECT_EQ(topology.FindEdge(0, 1), topology.FaceEdges()(0, 2)); // face 0 = (0, 1, 2)
}

TEST(MeshTopology, AnnulusHasTwoOppositelyOrientedLoops)
{
  const TriangleMesh annulus = MakeAnnulus(0.5, 1.0, 4, 32);
  const MeshTopology topology(annulus.NumberOfVertices(), annulus.F);
  EXPECT_EQ(topology.EulerCharacteristic(), 0);
  EXPECT_EQ(topology.Genus(), 0);
  ASSERT_EQ(topology.BoundaryLoops().size(), 2u);
  const auto& inner = topology.BoundaryLoops()[0]; // starts at vertex 0
  const auto& outer = topology.BoundaryLoops()[1]; // starts at vertex 4 * 32
  EXPECT_EQ(inner.front(), 0);
  EXPECT_EQ(outer.front(), 128);
  ASSERT_EQ(inner.size(), 32u);
  ASSERT_EQ(outer.size(), 32u);
  // The surface is on the left: the hole runs clockwise, the outside counter-clockwise.
  EXPECT_NEAR(SignedPolygonArea(annulus.V, inner), -InscribedPolygonArea(32, 0.5), 1e-12);
  EXPECT_NEAR(SignedPolygonArea(annulus.V, outer), InscribedPolygonArea(32, 1.0), 1e-12);
  EXPECT_EQ(inner[1], 31); // clockwise: 0, 31, 30, ...
  EXPECT_EQ(outer[1], 129);
  EXPECT_EQ(LongestBoundaryLoop(annulus.V, topology.BoundaryLoops()), 1);
  EXPECT_NEAR(BoundaryLoopLength(annulus.V, inner), 32.0 * std::sin(Pi / 32.0), 1e-12);
  EXPECT_EQ(LongestBoundaryLoop(annulus.V, {}), -1);
}

TEST(MeshTopology, CircleDomainWithThreeHoles)
{
  const std::vector<Circle> holes = { { 0.4, 0.0, 0.2 }, { -0.3, 0.35, 0.15 },
    { -0.25, -0.4, 0.25 } };
  const TriangleMesh domain = MakeCircleDomain(holes, 0.05);
  const MeshTopology topology(domain.NumberOfVertices(), domain.F);
  EXPECT_EQ(topology.NumberOfComponents(), 1);
  EXPECT_EQ(topology.NumberOfNonManifoldVertices(), 0);
  EXPECT_EQ(topology.NumberOfInconsistentEdges(), 0);
  EXPECT_EQ(topology.EulerCharacteristic(), -2);
  EXPECT_EQ(topology.Genus(), 0);
  ASSERT_EQ(topology.BoundaryLoops().size(), 4u);

  // Each loop lies exactly on one circle; the outer one (the longest) runs
  // counter-clockwise, the holes clockwise.
  const int longest = LongestBoundaryLoop(domain.V, topology.BoundaryLoops());
  std::vector<Circle> circles = holes;
  circles.push_back({ 0.0, 0.0, 1.0 });
  int holeLoops = 0;
  for (int l = 0; l < 4; ++l)
  {
    const auto& loop = topology.BoundaryLoops()[l];
    const Eigen::RowVector3d p = domain.V.row(loop[0]);
    int onCircle = -1;
    for (int c = 0; c < 4; ++c)
    {
      if (std::abs(std::hypot(p(0) - circles[c].X, p(1) - circles[c].Y) - circles[c].Radius) <
        1e-12)
      {
        onCircle = c;
      }
    }
    ASSERT_GE(onCircle, 0);
    for (int v : loop)
    {
      EXPECT_NEAR(
        std::hypot(domain.V(v, 0) - circles[onCircle].X, domain.V(v, 1) - circles[onCircle].Y),
        circles[onCircle].Radius, 1e-12);
    }
    const double r = circles[onCircle].Radius;
    const double area = SignedPolygonArea(domain.V, loop);
    if (onCircle == 3)
    {
      EXPECT_EQ(l, longest);
      EXPECT_NEAR(area, Pi * r * r, 0.01);
      EXPECT_NEAR(BoundaryLoopLength(domain.V, loop), 2.0 * Pi, 0.01);
    }
    else
    {
      ++holeLoops;
      EXPECT_NEAR(area, -Pi * r * r, 0.01 * r);
    }
  }
  EXPECT_EQ(holeLoops, 3);

  // Every face counter-clockwise; total area = pi (1 - sum r^2) up to the chords.
  const Eigen::VectorXd signedAreas = SignedFaceAreas2D(domain.V, domain.F);
  EXPECT_GT(signedAreas.minCoeff(), 0.0);
  EXPECT_NEAR(signedAreas.sum(), Pi * (1.0 - 0.04 - 0.0225 - 0.0625), 0.01);
}

TEST(MeshTopology, DiskWithPolygonalHoles)
{
  const TriangleMesh domain =
    MakeDiskWithPolygonalHoles({ { 0.45, 0.0, 0.2 }, { -0.4, 0.3, 0.2 }, { -0.3, -0.4, 0.2 } }, 30);
  const MeshTopology topology(domain.NumberOfVertices(), domain.F);
  EXPECT_EQ(topology.NumberOfUnreferencedVertices(), 0);
  EXPECT_EQ(topology.NumberOfNonManifoldVertices(), 0);
  EXPECT_EQ(topology.BoundaryLoops().size(), 4u);
  EXPECT_EQ(topology.EulerCharacteristic(), -2);
  EXPECT_EQ(topology.Genus(), 0);
  // The outer ring of 180 vertices is untouched and is the longest loop.
  const int longest = LongestBoundaryLoop(domain.V, topology.BoundaryLoops());
  EXPECT_EQ(topology.BoundaryLoops()[longest].size(), 180u);
}

TEST(MeshTopology, CylinderAndColonTubeHaveTwoLoops)
{
  const TriangleMesh cylinder = MakeCylinder(1.0, 2.0, 32, 10);
  const MeshTopology topology(cylinder.NumberOfVertices(), cylinder.F);
  EXPECT_EQ(topology.EulerCharacteristic(), 0);
  EXPECT_EQ(topology.Genus(), 0);
  ASSERT_EQ(topology.BoundaryLoops().size(), 2u);
  for (int l = 0; l < 2; ++l)
  {
    const auto& loop = topology.BoundaryLoops()[l];
    ASSERT_EQ(loop.size(), 32u);
    for (int v : loop)
    {
      EXPECT_DOUBLE_EQ(cylinder.V(v, 2), l == 0 ? 0.0 : 2.0);
    }
  }
  // Outward normals: the face normal points away from the axis.
  for (int f = 0; f < cylinder.NumberOfFaces(); ++f)
  {
    const Eigen::Vector3d a = cylinder.V.row(cylinder.F(f, 0)).transpose();
    const Eigen::Vector3d b = cylinder.V.row(cylinder.F(f, 1)).transpose();
    const Eigen::Vector3d c = cylinder.V.row(cylinder.F(f, 2)).transpose();
    Eigen::Vector3d radial = (a + b + c) / 3.0;
    radial.z() = 0.0;
    ASSERT_GT((b - a).cross(c - a).dot(radial), 0.0);
  }

  ColonTubeParameters parameters;
  const TriangleMesh colon = MakeColonTube(parameters);
  ASSERT_EQ(colon.NumberOfFaces(), 15360);
  const MeshTopology colonTopology(colon.NumberOfVertices(), colon.F);
  EXPECT_EQ(colonTopology.EulerCharacteristic(), 0);
  EXPECT_EQ(colonTopology.Genus(), 0);
  EXPECT_EQ(colonTopology.NumberOfInconsistentEdges(), 0);
  ASSERT_EQ(colonTopology.BoundaryLoops().size(), 2u);
  EXPECT_EQ(colonTopology.BoundaryLoops()[0].size(), 64u);
  EXPECT_EQ(colonTopology.BoundaryLoops()[1].size(), 64u);
  // The two ends are the cross-sections at t = 0 and t = 1, centred on the S-curve.
  for (int l = 0; l < 2; ++l)
  {
    Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
    for (int v : colonTopology.BoundaryLoops()[l])
    {
      centre += colon.V.row(v) / 64.0;
    }
    EXPECT_NEAR(centre(0), l == 0 ? 0.0 : parameters.Length, 2.0);
    EXPECT_NEAR(centre(1), 0.0, 2.0);
  }
  // Outward: each face normal points away from the centre of its cross-section.
  int outward = 0;
  for (int f = 0; f < colon.NumberOfFaces(); ++f)
  {
    const int section = colon.F(f, 0) / parameters.Around;
    const Eigen::Vector3d centre =
      colon.V.middleRows(section * parameters.Around, parameters.Around)
        .colwise()
        .mean()
        .transpose();
    const Eigen::Vector3d a = colon.V.row(colon.F(f, 0)).transpose();
    const Eigen::Vector3d b = colon.V.row(colon.F(f, 1)).transpose();
    const Eigen::Vector3d c = colon.V.row(colon.F(f, 2)).transpose();
    outward += (b - a).cross(c - a).dot((a + b + c) / 3.0 - centre) > 0.0;
  }
  EXPECT_EQ(outward, colon.NumberOfFaces());
}

TEST(MeshTopology, ClosedSurfaces)
{
  const TriangleMesh sphere = MakeIcosphere(2);
  ASSERT_EQ(sphere.NumberOfVertices(), 162);
  ASSERT_EQ(sphere.NumberOfFaces(), 320);
  const MeshTopology sphereTopology(sphere.NumberOfVertices(), sphere.F);
  EXPECT_EQ(sphereTopology.NumberOfEdges(), 480);
  EXPECT_EQ(sphereTopology.EulerCharacteristic(), 2);
  EXPECT_TRUE(sphereTopology.BoundaryLoops().empty());
  EXPECT_EQ(CountBoundaryVertices(sphereTopology), 0);
  EXPECT_EQ(sphereTopology.Genus(), 0);
  EXPECT_EQ(sphereTopology.NumberOfInconsistentEdges(), 0);

  const TriangleMesh torus = MakeTorus(3.0, 1.0, 24, 12);
  const MeshTopology torusTopology(torus.NumberOfVertices(), torus.F);
  EXPECT_EQ(torusTopology.EulerCharacteristic(), 0);
  EXPECT_EQ(torusTopology.Genus(), 1);
  EXPECT_TRUE(torusTopology.BoundaryLoops().empty());
  EXPECT_EQ(torusTopology.NumberOfInconsistentEdges(), 0);
  // Outward: away from the tube's centre circle.
  for (int f = 0; f < torus.NumberOfFaces(); ++f)
  {
    const Eigen::Vector3d a = torus.V.row(torus.F(f, 0)).transpose();
    const Eigen::Vector3d b = torus.V.row(torus.F(f, 1)).transpose();
    const Eigen::Vector3d c = torus.V.row(torus.F(f, 2)).transpose();
    const Eigen::Vector3d p = (a + b + c) / 3.0;
    const Eigen::Vector3d tubeCentre = 3.0 * Eigen::Vector3d(p.x(), p.y(), 0.0).normalized();
    ASSERT_GT((b - a).cross(c - a).dot(p - tubeCentre), 0.0);
  }
}

TEST(MeshTopology, ComponentsAndDefects)
{
  const TriangleMesh twoDisks = MakeTwoDisjointDisks(4);
  const MeshTopology twoTopology(twoDisks.NumberOfVertices(), twoDisks.F);
  EXPECT_EQ(twoTopology.NumberOfComponents(), 2);
  EXPECT_EQ(twoTopology.FaceComponents()(0), 0);
  EXPECT_EQ(twoTopology.FaceComponents()(95), 0);
  EXPECT_EQ(twoTopology.FaceComponents()(96), 1);
  EXPECT_EQ(twoTopology.FaceComponents().sum(), 96);
  EXPECT_EQ(twoTopology.BoundaryLoops().size(), 2u);
  EXPECT_EQ(twoTopology.EulerCharacteristic(), 2);
  EXPECT_EQ(twoTopology.Genus(), 0);

  const TriangleMesh fan = MakeNonManifoldFan();
  const MeshTopology fanTopology(fan.NumberOfVertices(), fan.F);
  EXPECT_EQ(fanTopology.NumberOfNonManifoldEdges(), 1);
  EXPECT_EQ(fanTopology.EdgeFaceCounts()(fanTopology.FindEdge(0, 1)), 3);
  EXPECT_EQ(fanTopology.NumberOfEdges(), 7);
  EXPECT_EQ(fanTopology.NumberOfComponents(), 1);

  const TriangleMesh pinched = MakePinchedDisks(4);
  ASSERT_EQ(pinched.NumberOfVertices(), 2 * 61 - 1);
  const MeshTopology pinchedTopology(pinched.NumberOfVertices(), pinched.F);
  EXPECT_EQ(pinchedTopology.NumberOfNonManifoldVertices(), 1);
  EXPECT_EQ(pinchedTopology.NumberOfNonManifoldEdges(), 0);
  EXPECT_EQ(pinchedTopology.NumberOfComponents(), 1);
  EXPECT_EQ(pinchedTopology.NumberOfInconsistentEdges(), 0);

  // An interior face flipped: its three edges are inconsistent; a face with one
  // boundary side flipped: its two interior sides.
  TriangleMesh flipped = MakeDisk(4);
  FlipFaces(flipped, { 40 });
  const MeshTopology flippedTopology(flipped.NumberOfVertices(), flipped.F);
  EXPECT_EQ(flippedTopology.NumberOfInconsistentEdges(), 3);
  TriangleMesh flippedBoundary = MakeDisk(4);
  FlipFaces(flippedBoundary, { 94 }); // outer-ring face with one boundary side
  const MeshTopology flippedBoundaryTopology(flippedBoundary.NumberOfVertices(), flippedBoundary.F);
  EXPECT_EQ(flippedBoundaryTopology.NumberOfInconsistentEdges(), 2);

  // Unreferenced vertices are counted and left out of chi.
  TriangleMesh isolated = MakeDisk(4);
  isolated.V.conservativeResize(isolated.V.rows() + 2, 3);
  isolated.V.bottomRows(2).setConstant(5.0);
  const MeshTopology isolatedTopology(isolated.NumberOfVertices(), isolated.F);
  EXPECT_EQ(isolatedTopology.NumberOfUnreferencedVertices(), 2);
  EXPECT_EQ(isolatedTopology.EulerCharacteristic(), 1);
  EXPECT_EQ(isolatedTopology.VertexBoundaryLoop()(62), -1);

  EXPECT_THROW(
    MeshTopology(3, (Eigen::MatrixXi(1, 3) << 0, 1, 3).finished()), std::invalid_argument);
}

TEST(MeshTopology, LargeGridIsCorrect)
{
  // ~1.6M faces, the size of the largest scans the filters must take.
  const int n = 895;
  const TriangleMesh grid = MakeSquareGrid(n, n);
  ASSERT_EQ(grid.NumberOfFaces(), 2 * n * n);
  const auto start = std::chrono::steady_clock::now();
  const MeshTopology topology(grid.NumberOfVertices(), grid.F);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("Seconds", std::to_string(seconds));
  std::cout << "MeshTopology on " << grid.NumberOfFaces() << " faces: " << seconds << " s\n";
  EXPECT_EQ(topology.NumberOfEdges(), 2 * n * (n + 1) + n * n);
  EXPECT_EQ(topology.EulerCharacteristic(), 1);
  ASSERT_EQ(topology.BoundaryLoops().size(), 1u);
  EXPECT_EQ(topology.BoundaryLoops()[0].size(), static_cast<size_t>(4 * n));
  EXPECT_NEAR(SignedPolygonArea(grid.V, topology.BoundaryLoops()[0]), 1.0, 1e-12);
  EXPECT_EQ(topology.NumberOfComponents(), 1);
  EXPECT_EQ(topology.NumberOfNonManifoldVertices(), 0);
}

TEST(TriangleMeshGeometry, DiskAreaApproachesPi)
{
  const int rings = 20;
  const TriangleMesh disk = MakeDisk(rings);
  const Eigen::VectorXd areas = FaceAreas(disk.V, disk.F);
  // Exactly the inscribed 120-gon, and pi to the chord error pi (2 pi / N)^2 / 6.
  EXPECT_NEAR(areas.sum(), InscribedPolygonArea(120, 1.0), 1e-12);
  EXPECT_NEAR(areas.sum(), Pi, 1.5e-3);
  EXPECT_GT(areas.minCoeff(), 0.5 * areas.mean()); // roughly uniform triangles
  EXPECT_LT(areas.maxCoeff(), 2.0 * areas.mean());
  const Eigen::VectorXd vertexAreas = VertexAreas(disk.V, disk.F);
  EXPECT_NEAR(vertexAreas.sum(), areas.sum(), 1e-12);
  // The centre's six faces of the first ring (equilateral, side 1/20).
  EXPECT_NEAR(vertexAreas(0), 6.0 * std::sqrt(3.0) / 4.0 / 400.0 / 3.0, 1e-15);

  const Eigen::VectorXd signedAreas = SignedFaceAreas2D(disk.V.leftCols(2), disk.F);
  EXPECT_GT(signedAreas.minCoeff(), 0.0);
  EXPECT_NEAR(signedAreas.sum(), areas.sum(), 1e-12);
  TriangleMesh flipped = disk;
  FlipFaces(flipped, { 7 });
  EXPECT_NEAR(SignedFaceAreas2D(flipped.V, flipped.F)(7), -areas(7), 1e-16);
}

TEST(TriangleMeshGeometry, CylinderAreaAndSides)
{
  const double radius = 2.0, height = 3.0;
  const int around = 64;
  const TriangleMesh cylinder = MakeCylinder(radius, height, around, 8);
  const Eigen::VectorXd areas = FaceAreas(cylinder.V, cylinder.F);
  // The inscribed prism exactly; 2 pi R H to the chord error.
  EXPECT_NEAR(areas.sum(), 2.0 * around * radius * std::sin(Pi / around) * height, 1e-10);
  EXPECT_NEAR(areas.sum() / (2.0 * Pi * radius * height), 1.0, 1e-3);
  EXPECT_NEAR(VertexAreas(cylinder.V, cylinder.F).sum(), areas.sum(), 1e-10);

  // A 3-4-5 right triangle, in 2-D and 3-D.
  Eigen::MatrixXd V(3, 2);
  V << 0, 0, 3, 0, 0, 4;
  const Eigen::MatrixXi F = (Eigen::MatrixXi(1, 3) << 0, 1, 2).finished();
  const Eigen::MatrixXd sides = FaceSideLengths(V, F);
  EXPECT_DOUBLE_EQ(sides(0, 0), 5.0);
  EXPECT_DOUBLE_EQ(sides(0, 1), 4.0);
  EXPECT_DOUBLE_EQ(sides(0, 2), 3.0);
  EXPECT_DOUBLE_EQ(FaceAreas(V, F)(0), 6.0);
  EXPECT_DOUBLE_EQ(SignedFaceAreas2D(V, F)(0), 6.0);
  Eigen::MatrixXd V3(4, 3);
  V3 << 0, 0, 0, 0, 3, 0, 0, 0, 4, 9, 9, 9;
  EXPECT_DOUBLE_EQ(FaceAreas(V3, F)(0), 6.0);
  const Eigen::VectorXd vertexAreas = VertexAreas(V3, F);
  EXPECT_DOUBLE_EQ(vertexAreas(1), 2.0);
  EXPECT_DOUBLE_EQ(vertexAreas(3), 0.0); // unreferenced
}
