// SPDX-License-Identifier: GPL-3.0-or-later
#include "Distortion.h"

#include "TriangleMesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace omtparam
{

namespace
{
/// Angle at p between q - p and r - p (any dimension).
template <class Vector>
double CornerAngle(const Vector& p, const Vector& q, const Vector& r)
{
  const Vector a = q - p, b = r - p;
  const double na = a.norm(), nb = b.norm();
  if (na == 0.0 || nb == 0.0)
  {
    return 0.0;
  }
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0));
}

/// Sum over the corners of face f of |2-D angle - 3-D angle| (radians);
/// p its 3-D corners, q its 2-D ones (any common scale).
double FaceAngleError(const Eigen::Vector3d p[3], const Eigen::Vector2d q[3])
{
  double error = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    const double a3 = CornerAngle(p[c], p[(c + 1) % 3], p[(c + 2) % 3]);
    const double a2 = CornerAngle(q[c], q[(c + 1) % 3], q[(c + 2) % 3]);
    error += std::abs(a2 - a3);
  }
  return error;
}

/// The corners of face f: 3-D (zero-padded from 2-D input) and scaled 2-D.
void FaceCorners(const Eigen::MatrixXd& V, const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F,
  Eigen::Index f, double scale, Eigen::Vector3d p[3], Eigen::Vector2d q[3])
{
  const Eigen::Index dimension = std::min<Eigen::Index>(V.cols(), 3);
  for (int c = 0; c < 3; ++c)
  {
    p[c] = Eigen::Vector3d::Zero();
    p[c].head(dimension) = V.row(F(f, c)).head(dimension).transpose();
    q[c] = scale * UV.row(F(f, c)).head<2>().transpose();
  }
}
} // namespace

void ComputeAreaRatioStatistics(const Eigen::MatrixXd& V, const Eigen::MatrixXd& UV,
  const Eigen::MatrixXi& F, AreaRatioStatistics* statistics)
{
  const Eigen::VectorXd areas3d = FaceAreas(V, F);
  const Eigen::VectorXd areas2d = SignedFaceAreas2D(UV, F);
  const double total3d = areas3d.sum();
  const double total2d = areas2d.sum();
  const Eigen::Index m = F.rows();
  *statistics = AreaRatioStatistics();
  statistics->AreaRatio.resize(m);
  for (Eigen::Index f = 0; f < m; ++f)
  {
    statistics->AreaRatio(f) =
      areas3d(f) > 0.0 ? (areas2d(f) / total2d) / (areas3d(f) / total3d) : 1.0;
    statistics->InvertedFaces += areas2d(f) <= 0.0 ? 1 : 0;
  }
  SummarizeAreaRatios(statistics);
}

void SummarizeAreaRatios(AreaRatioStatistics* statistics)
{
  const Eigen::VectorXd& ratio = statistics->AreaRatio;
  const Eigen::Index m = ratio.size();
  if (m == 0)
  {
    return;
  }
  const Eigen::Index within = (ratio.array() >= 0.9 && ratio.array() <= 1.1).count();
  statistics->Min = ratio.minCoeff();
  statistics->Max = ratio.maxCoeff();
  statistics->Mean = ratio.mean();
  statistics->Std = std::sqrt((ratio.array() - statistics->Mean).square().mean());
  statistics->FractionWithin10Percent = static_cast<double>(within) / static_cast<double>(m);
}

void ComputeDistortion(const Eigen::MatrixXd& V, const Eigen::MatrixXd& UV,
  const Eigen::MatrixXi& F, DistortionStatistics* statistics)
{
  ComputeAreaRatioStatistics(V, UV, F, &statistics->Area);
  const Eigen::Index m = F.rows();
  statistics->SigmaMax = Eigen::VectorXd::Ones(m);
  statistics->SigmaMin = Eigen::VectorXd::Ones(m);
  statistics->MeanConformalDistortion = 0.0;
  statistics->MeanAngleErrorDegrees = 0.0;
  if (m == 0)
  {
    return;
  }
  const double total3d = FaceAreas(V, F).sum();
  const double total2d = std::abs(SignedFaceAreas2D(UV, F).sum());
  const double scale = total2d > 0.0 ? std::sqrt(total3d / total2d) : 1.0;
  double angleError = 0.0, conformal = 0.0;
  Eigen::Index regular = 0;
  for (Eigen::Index f = 0; f < m; ++f)
  {
    Eigen::Vector3d p[3];
    Eigen::Vector2d q[3];
    FaceCorners(V, UV, F, f, scale, p, q);
    angleError += FaceAngleError(p, q);
    // Local orthonormal frame of the 3-D triangle: e1 along p1 - p0.
    const Eigen::Vector3d d1 = p[1] - p[0], d2 = p[2] - p[0];
    const Eigen::Vector3d normal = d1.cross(d2);
    if (d1.norm() == 0.0 || normal.norm() == 0.0)
    {
      continue;
    }
    const Eigen::Vector3d e1 = d1.normalized();
    const Eigen::Vector3d e2 = normal.normalized().cross(e1);
    Eigen::Matrix2d source, image;
    source << d1.dot(e1), d2.dot(e1), d1.dot(e2), d2.dot(e2);
    image << q[1] - q[0], q[2] - q[0];
    const Eigen::Matrix2d J = image * source.inverse();
    // Singular values of a 2x2 matrix in closed form; the sign of det marks inversion.
    const double e = 0.5 * (J(0, 0) + J(1, 1)), g = 0.5 * (J(1, 0) - J(0, 1));
    const double h = 0.5 * (J(0, 0) - J(1, 1)), k = 0.5 * (J(1, 0) + J(0, 1));
    const double s = std::hypot(e, g), t = std::hypot(h, k);
    statistics->SigmaMax(f) = s + t;
    statistics->SigmaMin(f) = s - t; // negative when det J < 0
    if (statistics->SigmaMin(f) != 0.0)
    {
      conformal += statistics->SigmaMax(f) / std::abs(statistics->SigmaMin(f));
      ++regular;
    }
  }
  statistics->MeanAngleErrorDegrees = angleError / (3.0 * static_cast<double>(m)) * 180.0 / Pi;
  statistics->MeanConformalDistortion =
    regular > 0 ? conformal / static_cast<double>(regular) : 1.0;
}

double MeanAngleErrorDegrees(
  const Eigen::MatrixXd& V, const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F)
{
  const Eigen::Index m = F.rows();
  double angleError = 0.0;
  for (Eigen::Index f = 0; f < m; ++f)
  {
    Eigen::Vector3d p[3];
    Eigen::Vector2d q[3];
    FaceCorners(V, UV, F, f, 1.0, p, q);
    angleError += FaceAngleError(p, q);
  }
  return m > 0 ? angleError / (3.0 * static_cast<double>(m)) * 180.0 / Pi : 0.0;
}

} // namespace omtparam
