// SPDX-License-Identifier: GPL-3.0-or-later
// The foldover-free untangling (FoldoverFreeUntangling.h) on a planar disk
// whose middle is folded over, against the vertex-by-vertex untangler.
#include "AreaPreservingMap.h"
#include "FoldoverFreeUntangling.h"
#include "MeshTopology.h"
#include "SyntheticMeshes.h"
#include "TriangleMesh.h"

#include <gtest/gtest.h>

#include <iostream>
#include <vector>

namespace
{
using namespace omtparam;

int NonPositiveFaces(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F)
{
  return static_cast<int>((SignedFaceAreas2D(UV, F).array() <= 0.0).count());
}

/// The edge vectors (p1 - p0, p2 - p0) of every face of a planar map.
Eigen::MatrixXd EdgeVectors(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F)
{
  Eigen::MatrixXd edges(F.rows(), 4);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    edges.row(f) << UV.row(F(f, 1)) - UV.row(F(f, 0)), UV.row(F(f, 2)) - UV.row(F(f, 0));
  }
  return edges;
}

struct FoldedDisk
{
  TriangleMesh Mesh;
  Eigen::MatrixXd Flat;   // the disk itself
  Eigen::MatrixXd Folded; // its middle mirrored across the x axis, shifted
  std::vector<bool> Boundary;
};

/// A disk whose vertices within radius 0.3 are mirrored across the x axis
/// and shifted by 0.15 along it: the faces of the middle turn over and the
/// ring around them tangles: the vertex-by-vertex untangler leaves 10 of
/// the 104 faces it turns over (measured), the single kernels being empty.
FoldedDisk MakeFoldedDisk()
{
  FoldedDisk d;
  d.Mesh = synthetic::MakeDisk(16);
  d.Flat = d.Mesh.V.leftCols(2);
  d.Folded = d.Flat;
  const int nv = d.Mesh.NumberOfVertices();
  d.Boundary.assign(static_cast<std::size_t>(nv), false);
  const MeshTopology topology(nv, d.Mesh.F);
  for (const auto& loop : topology.BoundaryLoops())
  {
    for (int k : loop)
    {
      d.Boundary[static_cast<std::size_t>(k)] = true;
    }
  }
  for (int k = 0; k < nv; ++k)
  {
    if (d.Flat.row(k).norm() < 0.3)
    {
      d.Folded(k, 0) = d.Flat(k, 0) + 0.15;
      d.Folded(k, 1) = -d.Flat(k, 1);
    }
  }
  return d;
}

TEST(FoldoverFreeUntangling, UntanglesAFoldedMiddleAndKeepsTheFixedVertices)
{
  const FoldedDisk d = MakeFoldedDisk();
  const Eigen::MatrixXi& F = d.Mesh.F;
  const int before = NonPositiveFaces(d.Folded, F);
  ASSERT_GT(before, 50) << "the fold must turn faces over for the test to mean anything";

  Eigen::MatrixXd vertexWise = d.Folded;
  const int vertexWiseLeft = UntangleInvertedFaces(F, d.Boundary, 100, vertexWise);

  std::vector<bool> movable(d.Boundary.size());
  for (std::size_t k = 0; k < movable.size(); ++k)
  {
    movable[k] = !d.Boundary[k];
  }
  Eigen::MatrixXd UV = d.Folded;
  const int left = UntangleFoldoverFree(F, EdgeVectors(d.Flat, F), movable, {}, UV);
  std::cout << "[ figures  ] folded disk: " << before << " non-positive faces; vertex by vertex "
            << vertexWiseLeft << " left, foldover-free " << left << " left\n";
  EXPECT_EQ(left, 0);
  EXPECT_EQ(NonPositiveFaces(UV, F), 0);
  for (Eigen::Index k = 0; k < UV.rows(); ++k)
  {
    EXPECT_LE(UV.row(k).norm(), 1.0 + 1e-12);
    if (!movable[static_cast<std::size_t>(k)])
    {
      EXPECT_EQ(UV.row(k), d.Folded.row(k));
    }
  }
}

TEST(FoldoverFreeUntangling, LeavesEmbeddingsAndBadReferencesAlone)
{
  const FoldedDisk d = MakeFoldedDisk();
  const Eigen::MatrixXi& F = d.Mesh.F;
  std::vector<bool> movable(d.Boundary.size(), true);
  // An embedding: nothing to untangle, nothing moves.
  Eigen::MatrixXd UV = d.Flat;
  EXPECT_EQ(UntangleFoldoverFree(F, EdgeVectors(d.Flat, F), movable, {}, UV), 0);
  EXPECT_EQ((UV - d.Flat).cwiseAbs().maxCoeff(), 0.0);
  // A reference triangle turned over, or references of the wrong shape: refused, UV unchanged.
  Eigen::MatrixXd reference = EdgeVectors(d.Flat, F);
  reference.row(0) << reference(0, 2), reference(0, 3), reference(0, 0), reference(0, 1);
  UV = d.Folded;
  const int before = NonPositiveFaces(UV, F);
  EXPECT_EQ(UntangleFoldoverFree(F, reference, movable, {}, UV), before);
  EXPECT_EQ((UV - d.Folded).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(UntangleFoldoverFree(F, reference.leftCols(2), movable, {}, UV), before);
  EXPECT_EQ((UV - d.Folded).cwiseAbs().maxCoeff(), 0.0);
}
} // namespace
