// SPDX-License-Identifier: GPL-3.0-or-later
// ValidatePolyAnnulus: one code and one actionable line per defect, in order.
#include "MeshValidation.h"
#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <limits>
#include <string>

using namespace omtparam;
using namespace omtparam::synthetic;

namespace
{
// Every defect message is one line that names the defect and then the remedy.
void ExpectOneActionableLine(const Status& status)
{
  EXPECT_FALSE(status.Message.empty());
  EXPECT_EQ(status.Message.find('\n'), std::string::npos) << status.Message;
  EXPECT_EQ(status.Message.find('\r'), std::string::npos) << status.Message;
  EXPECT_NE(status.Message.find(": "), std::string::npos) << status.Message;
}

bool StartsWith(const std::string& text, const std::string& prefix)
{
  return text.compare(0, prefix.size(), prefix) == 0;
}

TriangleMesh TorusWithOneHole()
{
  TriangleMesh torus = MakeTorus(3.0, 1.0, 24, 12);
  torus.F = torus.F.bottomRows(torus.F.rows() - 1).eval();
  return torus;
}
} // namespace

TEST(MeshValidation, AcceptsPolyAnnuli)
{
  const TriangleMesh disk = MakeDisk(8);
  ValidationReport report;
  Status status = ValidatePolyAnnulus(disk.V, disk.F, &report);
  EXPECT_TRUE(status.Ok()) << status.Message;
  EXPECT_TRUE(status.Message.empty());
  EXPECT_TRUE(report.HasTopology);
  EXPECT_EQ(report.NumberOfVertices, 217);
  EXPECT_EQ(report.NumberOfFaces, 384);
  EXPECT_EQ(report.NumberOfEdges, 600);
  EXPECT_EQ(report.NumberOfBoundaryLoops, 1);
  EXPECT_EQ(report.NumberOfComponents, 1);
  EXPECT_EQ(report.EulerCharacteristic, 1);
  EXPECT_EQ(report.Genus, 0);
  EXPECT_TRUE(report.Warnings.empty());

  const TriangleMesh domain =
    MakeCircleDomain({ { 0.4, 0.0, 0.2 }, { -0.3, 0.35, 0.15 }, { -0.25, -0.4, 0.25 } }, 0.08);
  status = ValidatePolyAnnulus(domain.V, domain.F, &report);
  EXPECT_TRUE(status.Ok()) << status.Message;
  EXPECT_EQ(report.NumberOfBoundaryLoops, 4);
  EXPECT_EQ(report.EulerCharacteristic, -2);
  EXPECT_EQ(report.Genus, 0);

  const TriangleMesh cylinder = MakeCylinder(1.0, 2.0, 32, 10);
  status = ValidatePolyAnnulus(cylinder.V, cylinder.F, &report);
  EXPECT_TRUE(status.Ok()) << status.Message;
  EXPECT_EQ(report.NumberOfBoundaryLoops, 2);

  const TriangleMesh colon = MakeColonTube();
  status = ValidatePolyAnnulus(colon.V, colon.F, &report);
  EXPECT_TRUE(status.Ok()) << status.Message;
  EXPECT_EQ(report.NumberOfFaces, 15360);
  EXPECT_EQ(report.NumberOfBoundaryLoops, 2);
  EXPECT_EQ(report.Genus, 0);
  EXPECT_TRUE(report.Warnings.empty());

  // 2-D points are accepted too, and the report is optional.
  EXPECT_TRUE(ValidatePolyAnnulus(disk.V.leftCols(2), disk.F).Ok());
}

TEST(MeshValidation, EmptyAndMalformedInput)
{
  ValidationReport report;
  Status status = ValidatePolyAnnulus(Eigen::MatrixXd(0, 3), Eigen::MatrixXi(0, 3), &report);
  EXPECT_EQ(status.Code, StatusCode::EmptyInput);
  EXPECT_EQ(status.Message, "input has no triangles");
  EXPECT_FALSE(report.HasTopology);

  TriangleMesh disk = MakeDisk(3);
  status = ValidatePolyAnnulus(disk.V, disk.F.leftCols(2));
  EXPECT_EQ(status.Code, StatusCode::InvalidCellIndices);
  ExpectOneActionableLine(status);

  disk.F(0, 0) = disk.NumberOfVertices();
  disk.F(5, 2) = -1;
  status = ValidatePolyAnnulus(disk.V, disk.F);
  EXPECT_EQ(status.Code, StatusCode::InvalidCellIndices);
  EXPECT_TRUE(StartsWith(status.Message, "2 triangles reference point ids outside [0, 37)"))
    << status.Message;
  ExpectOneActionableLine(status);
}

TEST(MeshValidation, NonFiniteCoordinates)
{
  TriangleMesh disk = MakeDisk(4);
  for (int v = 0; v < 12; ++v)
  {
    disk.V(v, v % 3) =
      v % 2 ? std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
  }
  const Status status = ValidatePolyAnnulus(disk.V, disk.F);
  EXPECT_EQ(status.Code, StatusCode::NonFiniteCoordinates);
  EXPECT_EQ(status.Message, "12 points have NaN or infinite coordinates: remove or repair them");
}

TEST(MeshValidation, RepeatedVertexAndDuplicateFaces)
{
  TriangleMesh disk = MakeDisk(4);
  disk.F(10, 2) = disk.F(10, 0);
  Status status = ValidatePolyAnnulus(disk.V, disk.F);
  EXPECT_EQ(status.Code, StatusCode::RepeatedVertexInFace);
  EXPECT_EQ(
    status.Message, "1 face repeats a vertex: remove degenerate cells with vtkCleanPolyData");

  // Face 3 again, once as is and once reversed: two duplicates.
  TriangleMesh duplicated = MakeDisk(4);
  const Eigen::RowVector3i face = duplicated.F.row(3);
  duplicated.F.conservativeResize(duplicated.F.rows() + 2, 3);
  duplicated.F.row(duplicated.F.rows() - 2) = face;
  duplicated.F.row(duplicated.F.rows() - 1) << face(0), face(2), face(1);
  status = ValidatePolyAnnulus(duplicated.V, duplicated.F);
  EXPECT_EQ(status.Code, StatusCode::DuplicateFaces);
  EXPECT_TRUE(StartsWith(status.Message, "2 faces duplicate another face")) << status.Message;
  ExpectOneActionableLine(status);
}

TEST(MeshValidation, TopologicalDefects)
{
  ValidationReport report;
  const TriangleMesh twoDisks = MakeTwoDisjointDisks(4);
  Status status = ValidatePolyAnnulus(twoDisks.V, twoDisks.F, &report);
  EXPECT_EQ(status.Code, StatusCode::MultipleComponents);
  EXPECT_EQ(status.Message,
    "2 connected components: extract one with vtkConnectivityFilter (e.g. largest region)");
  EXPECT_TRUE(report.HasTopology);
  EXPECT_EQ(report.NumberOfComponents, 2);
  EXPECT_EQ(report.NumberOfBoundaryLoops, 2);

  const TriangleMesh fan = MakeNonManifoldFan();
  status = ValidatePolyAnnulus(fan.V, fan.F);
  EXPECT_EQ(status.Code, StatusCode::NonManifoldEdges);
  EXPECT_TRUE(StartsWith(status.Message, "1 edge is shared by more than two triangles: "))
    << status.Message;
  ExpectOneActionableLine(status);

  const TriangleMesh pinched = MakePinchedDisks(4);
  status = ValidatePolyAnnulus(pinched.V, pinched.F);
  EXPECT_EQ(status.Code, StatusCode::NonManifoldVertices);
  EXPECT_TRUE(StartsWith(status.Message, "1 point is pinched")) << status.Message;
  ExpectOneActionableLine(status);

  TriangleMesh flipped = MakeDisk(4);
  FlipFaces(flipped, { 40 });
  status = ValidatePolyAnnulus(flipped.V, flipped.F);
  EXPECT_EQ(status.Code, StatusCode::InconsistentOrientation);
  EXPECT_EQ(status.Message,
    "3 edges are traversed in the same direction by both their faces: make the orientation "
    "consistent with vtkPolyDataNormals (Consistency on)");

  const TriangleMesh sphere = MakeIcosphere(1);
  status = ValidatePolyAnnulus(sphere.V, sphere.F, &report);
  EXPECT_EQ(status.Code, StatusCode::NoBoundary);
  EXPECT_EQ(status.Message,
    "the surface is closed (genus 0, no boundary loop): a poly-annulus needs at least one; cut "
    "it open, e.g. with vtkClipPolyData");
  EXPECT_EQ(report.EulerCharacteristic, 2);

  const TriangleMesh torus = MakeTorus(3.0, 1.0, 24, 12);
  status = ValidatePolyAnnulus(torus.V, torus.F);
  EXPECT_EQ(status.Code, StatusCode::NoBoundary);
  EXPECT_TRUE(StartsWith(status.Message, "the surface is closed (genus 1, no boundary loop)"));

  const TriangleMesh punctured = TorusWithOneHole();
  status = ValidatePolyAnnulus(punctured.V, punctured.F, &report);
  EXPECT_EQ(status.Code, StatusCode::NonZeroGenus);
  EXPECT_TRUE(StartsWith(status.Message,
    "genus 1 with 1 boundary loop: only genus-0 surfaces can be mapped to a circle domain"))
    << status.Message;
  ExpectOneActionableLine(status);
  EXPECT_EQ(report.Genus, 1);
  EXPECT_EQ(report.EulerCharacteristic, -1);
}

TEST(MeshValidation, ChecksRunInOrder)
{
  // Two components, one of them with a flipped face: components come first.
  TriangleMesh mesh = MakeTwoDisjointDisks(4);
  FlipFaces(mesh, { 40 });
  EXPECT_EQ(ValidatePolyAnnulus(mesh.V, mesh.F).Code, StatusCode::MultipleComponents);
  // A NaN point and a repeated vertex: coordinates come first.
  mesh.V(0, 0) = std::numeric_limits<double>::quiet_NaN();
  mesh.F(3, 1) = mesh.F(3, 0);
  EXPECT_EQ(ValidatePolyAnnulus(mesh.V, mesh.F).Code, StatusCode::NonFiniteCoordinates);
  // A non-manifold fan that is also split in two components: components first.
  const TriangleMesh fanAndDisk = AppendMeshes(MakeNonManifoldFan(), MakeDisk(2));
  EXPECT_EQ(ValidatePolyAnnulus(fanAndDisk.V, fanAndDisk.F).Code, StatusCode::MultipleComponents);
}

TEST(MeshValidation, WarningsDoNotFail)
{
  // An unreferenced point that coincides with vertex 0.
  TriangleMesh disk = MakeDisk(4);
  disk.V.conservativeResize(disk.V.rows() + 1, 3);
  disk.V.row(disk.V.rows() - 1) = disk.V.row(0);
  ValidationReport report;
  Status status = ValidatePolyAnnulus(disk.V, disk.F, &report);
  EXPECT_TRUE(status.Ok()) << status.Message;
  EXPECT_EQ(report.NumberOfUnreferencedVertices, 1);
  EXPECT_EQ(report.NumberOfCoincidentVertices, 1);
  ASSERT_EQ(report.Warnings.size(), 2u);
  EXPECT_TRUE(StartsWith(report.Warnings[0], "1 point is used by no triangle"))
    << report.Warnings[0];
  EXPECT_TRUE(StartsWith(report.Warnings[1], "1 point coincides with another point"))
    << report.Warnings[1];

  // A triangle with a zero-area sliver filling its base: still a disk.
  TriangleMesh sliver;
  sliver.V.resize(4, 3);
  sliver.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 1, 1, 0;
  sliver.F.resize(3, 3);
  sliver.F << 0, 1, 3, 1, 2, 3, 0, 2, 1;
  status = ValidatePolyAnnulus(sliver.V, sliver.F, &report);
  EXPECT_TRUE(status.Ok()) << status.Message;
  EXPECT_EQ(report.NumberOfZeroAreaFaces, 1);
  EXPECT_EQ(report.NumberOfBoundaryLoops, 1);
  ASSERT_EQ(report.Warnings.size(), 1u);
  EXPECT_TRUE(StartsWith(report.Warnings[0], "1 triangle has zero area")) << report.Warnings[0];
  for (const std::string& warning : report.Warnings)
  {
    EXPECT_EQ(warning.find('\n'), std::string::npos);
  }

  // Warnings are kept when a later check fails.
  TriangleMesh twoDisks = MakeTwoDisjointDisks(3);
  twoDisks.V.conservativeResize(twoDisks.V.rows() + 1, 3);
  twoDisks.V.row(twoDisks.V.rows() - 1) << 7.0, 7.0, 7.0;
  status = ValidatePolyAnnulus(twoDisks.V, twoDisks.F, &report);
  EXPECT_EQ(status.Code, StatusCode::MultipleComponents);
  EXPECT_EQ(report.NumberOfUnreferencedVertices, 1);
  EXPECT_EQ(report.Warnings.size(), 1u);
}

TEST(MeshValidation, LargeGridIsAccepted)
{
  // ~1.6M faces, the size of the largest scans (the time is printed, not asserted:
  // speed belongs to the benchmarks).
  const TriangleMesh grid = MakeSquareGrid(895, 895);
  ValidationReport report;
  const auto start = std::chrono::steady_clock::now();
  const Status status = ValidatePolyAnnulus(grid.V, grid.F, &report);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "ValidatePolyAnnulus on " << grid.NumberOfFaces() << " faces: " << seconds << " s\n";
  EXPECT_TRUE(status.Ok()) << status.Message;
  EXPECT_EQ(report.NumberOfFaces, 1602050);
  EXPECT_EQ(report.NumberOfBoundaryLoops, 1);
  EXPECT_EQ(report.EulerCharacteristic, 1);
}
