// SPDX-License-Identifier: GPL-3.0-or-later
#include "TriangleMesh.h"

#include <cmath>

#include <Eigen/Geometry>

namespace omtparam
{

namespace
{
// Corner positions of face f lifted to 3-D, so that 2-D and 3-D inputs share
// one cross-product formula.
inline void FaceCorners(
  const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, Eigen::Index f, Eigen::Vector3d corners[3])
{
  const Eigen::Index dims = V.cols() < 3 ? V.cols() : 3;
  for (int k = 0; k < 3; ++k)
  {
    corners[k].setZero();
    corners[k].head(dims) = V.row(F(f, k)).head(dims).transpose();
  }
}
} // namespace

Eigen::VectorXd FaceAreas(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F)
{
  Eigen::VectorXd areas(F.rows());
  Eigen::Vector3d p[3];
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    FaceCorners(V, F, f, p);
    areas(f) = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
  }
  return areas;
}

Eigen::VectorXd SignedFaceAreas2D(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F)
{
  Eigen::VectorXd areas(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    const double ax = UV(F(f, 0), 0), ay = UV(F(f, 0), 1);
    const double ux = UV(F(f, 1), 0) - ax, uy = UV(F(f, 1), 1) - ay;
    const double vx = UV(F(f, 2), 0) - ax, vy = UV(F(f, 2), 1) - ay;
    areas(f) = 0.5 * (ux * vy - uy * vx);
  }
  return areas;
}

Eigen::VectorXd VertexAreas(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F)
{
  const Eigen::VectorXd faceAreas = FaceAreas(V, F);
  Eigen::VectorXd areas = Eigen::VectorXd::Zero(V.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      areas(F(f, k)) += faceAreas(f) / 3.0;
    }
  }
  return areas;
}

Eigen::MatrixXd FaceSideLengths(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F)
{
  Eigen::MatrixXd lengths(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      // The side opposite corner k joins the two other corners.
      lengths(f, k) = (V.row(F(f, (k + 1) % 3)) - V.row(F(f, (k + 2) % 3))).norm();
    }
  }
  return lengths;
}

double LoopSignedArea2D(const Eigen::MatrixXd& UV, const std::vector<int>& loop)
{
  double area = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    const int a = loop[k], b = loop[(k + 1) % loop.size()];
    area += 0.5 * (UV(a, 0) * UV(b, 1) - UV(a, 1) * UV(b, 0));
  }
  return area;
}

Eigen::VectorXd LoopTurningAngles(const Eigen::MatrixXd& UV, const std::vector<int>& loop)
{
  const std::size_t n = loop.size();
  Eigen::VectorXd angles = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k)
  {
    const Eigen::RowVector2d in = UV.row(loop[k]) - UV.row(loop[(k + n - 1) % n]);
    const Eigen::RowVector2d out = UV.row(loop[(k + 1) % n]) - UV.row(loop[k]);
    const double cross = in(0) * out(1) - in(1) * out(0);
    angles(static_cast<Eigen::Index>(k)) = std::abs(std::atan2(cross, in.dot(out))) * 180.0 / Pi;
  }
  return angles;
}

} // namespace omtparam
