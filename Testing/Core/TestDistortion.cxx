// SPDX-License-Identifier: GPL-3.0-or-later
// Distortion figures of a planar map: similarity, shear, inverted faces;
// turning angles of a loop outline.
#include "Distortion.h"
#include "SyntheticMeshes.h"
#include "TriangleMesh.h"

#include <gtest/gtest.h>

namespace
{
using namespace omtparam;

TEST(Distortion, SimilarityShearAndInversion)
{
  const TriangleMesh disk = synthetic::MakeDisk(6);
  const Eigen::MatrixXd V = disk.V;
  // A similarity (scale 3, rotation): no area or angle distortion.
  Eigen::Matrix2d R;
  R << 0.0, -3.0, 3.0, 0.0;
  const Eigen::MatrixXd similar = V.leftCols(2) * R.transpose();
  DistortionStatistics d;
  ComputeDistortion(V, similar, disk.F, &d);
  EXPECT_NEAR(d.Area.Std, 0.0, 1e-12);
  EXPECT_NEAR(d.Area.Mean, 1.0, 1e-12);
  EXPECT_EQ(d.Area.InvertedFaces, 0);
  EXPECT_NEAR(d.MeanAngleErrorDegrees, 0.0, 1e-6);
  EXPECT_NEAR(d.SigmaMax.maxCoeff(), 1.0, 1e-12);
  EXPECT_NEAR(d.SigmaMin.minCoeff(), 1.0, 1e-12);
  EXPECT_NEAR(d.MeanConformalDistortion, 1.0, 1e-12);
  // Stretch x by 2: area ratio 1 after normalisation, singular values sqrt(2), 1/sqrt(2).
  Eigen::MatrixXd stretched = V.leftCols(2);
  stretched.col(0) *= 2.0;
  ComputeDistortion(V, stretched, disk.F, &d);
  EXPECT_NEAR(d.Area.Std, 0.0, 1e-12);
  EXPECT_NEAR(d.SigmaMax(0), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(d.SigmaMin(0), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(d.MeanConformalDistortion, 2.0, 1e-12);
  EXPECT_GT(d.MeanAngleErrorDegrees, 1.0);
  // Moving the centre far out inverts some of the faces around it.
  Eigen::MatrixXd folded = V.leftCols(2);
  folded.row(0) << 0.9, 0.0;
  ComputeDistortion(V, folded, disk.F, &d);
  EXPECT_GT(d.Area.InvertedFaces, 0);
  EXPECT_EQ(d.Area.InvertedFaces, (d.SigmaMin.array() < 0.0).count());
}
// The mean angle error alone is that of the full statistics, on a shear and
// on a folded map, and does not depend on the map's scale or rotation.
TEST(Distortion, MeanAngleErrorAloneMatchesTheStatistics)
{
  const TriangleMesh disk = synthetic::MakeDisk(6);
  const Eigen::MatrixXd V = disk.V;
  Eigen::MatrixXd sheared = V.leftCols(2);
  sheared.col(0) += 0.7 * sheared.col(1);
  Eigen::MatrixXd folded = V.leftCols(2);
  folded.row(0) << 0.9, 0.0;
  for (const Eigen::MatrixXd& map : { sheared, folded })
  {
    DistortionStatistics d;
    ComputeDistortion(V, map, disk.F, &d);
    const double alone = MeanAngleErrorDegrees(V, map, disk.F);
    EXPECT_GT(alone, 1.0);
    EXPECT_NEAR(alone, d.MeanAngleErrorDegrees, 1e-9 * d.MeanAngleErrorDegrees);
    Eigen::Matrix2d R;
    R << 0.0, -5.0, 5.0, 0.0;
    EXPECT_NEAR(MeanAngleErrorDegrees(V, map * R.transpose(), disk.F), alone, 1e-9 * alone);
  }
  EXPECT_NEAR(MeanAngleErrorDegrees(V, V.leftCols(2), disk.F), 0.0, 1e-6);
}

TEST(Distortion, LoopTurningAnglesSeeCornersAndSpikes)
{
  // A square turns by 90 degrees at each corner and not at the midpoints of its sides.
  Eigen::MatrixXd square(8, 2);
  square << 0, 0, 1, 0, 2, 0, 2, 1, 2, 2, 1, 2, 0, 2, 0, 1;
  const Eigen::VectorXd turns = LoopTurningAngles(square, { 0, 1, 2, 3, 4, 5, 6, 7 });
  for (int k = 0; k < 8; ++k)
  {
    EXPECT_NEAR(turns(k), k % 2 == 0 ? 90.0 : 0.0, 1e-12) << k;
  }
  // A spike: the outline goes out to vertex 2 and nearly straight back.
  Eigen::MatrixXd spike(4, 2);
  spike << 0, 0, 1, 0, 3, 0.01, 1, 1;
  const Eigen::VectorXd spiky = LoopTurningAngles(spike, { 0, 1, 2, 3 });
  EXPECT_GT(spiky(2), 150.0);
  EXPECT_LE(spiky.maxCoeff(), 180.0);
}

} // namespace
