// SPDX-License-Identifier: GPL-3.0-or-later
#include "FoldoverFreeUntangling.h"

#include "TriangleMesh.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace omtparam
{

namespace
{

/// L-BFGS pairs kept.
constexpr int LbfgsMemory = 8;

/// chi(D, eps) of the header comment: a positive stand-in for D.
double Chi(double d, double eps)
{
  return 0.5 * (d + std::sqrt(eps * eps + d * d));
}

/// The faces that touch a movable vertex, with the inverses and areas of their
/// reference triangles, and the unknowns (two per movable vertex).
struct Patch
{
  std::vector<int> Faces;
  std::vector<Eigen::Matrix2d> ReferenceInverse;
  std::vector<double> ReferenceArea;
  /// #V: the first of the vertex's two unknowns, or -1.
  std::vector<int> Unknown;
  std::vector<int> Vertices;
  /// Per movable vertex: 1, or its squared radius where it starts outside the
  /// disk by rounding (it may not move farther out).
  std::vector<double> SquaredRadiusLimit;
};

/// E (header comment) over the patch at positions X, its gradient on the
/// unknowns when asked, and the smallest det J.
double Energy(const Patch& patch, const Eigen::MatrixXi& F, const Eigen::MatrixXd& X, double eps,
  double theta, Eigen::VectorXd* gradient, double* smallestDet)
{
  double sum = 0.0;
  double smallest = std::numeric_limits<double>::infinity();
  if (gradient != nullptr)
  {
    gradient->setZero();
  }
  for (std::size_t i = 0; i < patch.Faces.size(); ++i)
  {
    const int f = patch.Faces[i];
    const int v0 = F(f, 0), v1 = F(f, 1), v2 = F(f, 2);
    Eigen::Matrix2d U;
    U << X(v1, 0) - X(v0, 0), X(v2, 0) - X(v0, 0), X(v1, 1) - X(v0, 1), X(v2, 1) - X(v0, 1);
    const Eigen::Matrix2d J = U * patch.ReferenceInverse[i];
    const double d = J.determinant();
    smallest = std::min(smallest, d);
    const double root = std::sqrt(eps * eps + d * d);
    const double chi = 0.5 * (d + root);
    const double numerator = (1.0 - theta) * J.squaredNorm() + theta * (d * d + 1.0);
    const double w = patch.ReferenceArea[i];
    sum += w * numerator / chi;
    if (gradient != nullptr)
    {
      // d(numerator / chi)/dJ; d(det J)/dJ is the cofactor matrix.
      Eigen::Matrix2d cofactor;
      cofactor << J(1, 1), -J(1, 0), -J(0, 1), J(0, 0);
      const double dChi = chi / root;
      const Eigen::Matrix2d dJ = w *
        ((1.0 - theta) * 2.0 * J / chi +
          (theta * 2.0 * d / chi - numerator * dChi / (chi * chi)) * cofactor);
      const Eigen::Matrix2d dU = dJ * patch.ReferenceInverse[i].transpose();
      const int corners[3] = { v0, v1, v2 };
      const double gx[3] = { -dU(0, 0) - dU(0, 1), dU(0, 0), dU(0, 1) };
      const double gy[3] = { -dU(1, 0) - dU(1, 1), dU(1, 0), dU(1, 1) };
      for (int c = 0; c < 3; ++c)
      {
        const int u = patch.Unknown[static_cast<std::size_t>(corners[c])];
        if (u >= 0)
        {
          (*gradient)(u) += gx[c];
          (*gradient)(u + 1) += gy[c];
        }
      }
    }
  }
  if (smallestDet != nullptr)
  {
    *smallestDet = smallest;
  }
  return sum;
}

void Scatter(const Patch& patch, const Eigen::VectorXd& x, Eigen::MatrixXd& X)
{
  for (int v : patch.Vertices)
  {
    const int u = patch.Unknown[static_cast<std::size_t>(v)];
    X(v, 0) = x(u);
    X(v, 1) = x(u + 1);
  }
}

/// Minimizes E(., eps) by L-BFGS with a backtracking (Armijo) line search from
/// the patch's unknowns x; X holds the positions and follows x.
void Minimize(const Patch& patch, const Eigen::MatrixXi& F, double eps,
  const FoldoverFreeOptions& options, Eigen::VectorXd& x, Eigen::MatrixXd& X)
{
  const Eigen::Index n = x.size();
  Eigen::VectorXd g(n), gNew(n);
  double value = Energy(patch, F, X, eps, options.AreaWeight, &g, nullptr);
  std::deque<std::pair<Eigen::VectorXd, Eigen::VectorXd>> memory;
  for (int iteration = 0; iteration < options.MaximumInnerIterations; ++iteration)
  {
    // Two-loop recursion: d = -H g.
    Eigen::VectorXd d = -g;
    std::vector<double> alpha(memory.size());
    for (std::size_t k = memory.size(); k-- > 0;)
    {
      const auto& [s, y] = memory[k];
      alpha[k] = s.dot(d) / s.dot(y);
      d -= alpha[k] * y;
    }
    if (!memory.empty())
    {
      const auto& [s, y] = memory.back();
      d *= s.dot(y) / y.dot(y);
    }
    else
    {
      // First step: move the fastest vertex by a hundredth of the largest
      // reference triangle's size.
      const double largest = g.cwiseAbs().maxCoeff();
      if (!(largest > 0.0))
      {
        return;
      }
      d *= 1e-2 *
        std::sqrt(*std::max_element(patch.ReferenceArea.begin(), patch.ReferenceArea.end())) /
        largest;
    }
    for (std::size_t k = 0; k < memory.size(); ++k)
    {
      const auto& [s, y] = memory[k];
      d += (alpha[k] - y.dot(d) / s.dot(y)) * s;
    }
    double slope = g.dot(d);
    if (!(slope < 0.0))
    {
      memory.clear();
      d = -g;
      slope = g.dot(d);
      if (!(slope < 0.0))
      {
        return;
      }
    }
    double t = 1.0;
    bool accepted = false;
    Eigen::VectorXd trial;
    double trialValue = value;
    for (int backtrack = 0; backtrack < 50; ++backtrack, t *= 0.5)
    {
      trial = x + t * d;
      Scatter(patch, trial, X);
      trialValue = Energy(patch, F, X, eps, options.AreaWeight, &gNew, nullptr);
      if (std::isfinite(trialValue) && trialValue <= value + 1e-4 * t * slope)
      {
        accepted = true;
        break;
      }
    }
    if (!accepted)
    {
      Scatter(patch, x, X);
      if (memory.empty())
      {
        return;
      }
      memory.clear(); // retry once along the gradient
      continue;
    }
    Eigen::VectorXd s = trial - x;
    Eigen::VectorXd y = gNew - g;
    const bool converged = value - trialValue <= 1e-10 * std::abs(value);
    x.swap(trial);
    g.swap(gNew);
    value = trialValue;
    if (s.dot(y) > 1e-12 * s.norm() * y.norm())
    {
      memory.emplace_back(std::move(s), std::move(y));
      if (static_cast<int>(memory.size()) > LbfgsMemory)
      {
        memory.pop_front();
      }
    }
    if (converged)
    {
      return;
    }
  }
}

int CountNonPositive(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F)
{
  return static_cast<int>((SignedFaceAreas2D(UV, F).array() <= 0.0).count());
}

bool BuildPatch(const Eigen::MatrixXi& F, const Eigen::MatrixXd& referenceEdges,
  const std::vector<bool>& movable, const Eigen::MatrixXd& UV, Patch& patch, Eigen::VectorXd& x)
{
  const int nv = static_cast<int>(UV.rows());
  patch.Unknown.assign(static_cast<std::size_t>(nv), -1);
  for (int v = 0; v < nv; ++v)
  {
    if (movable[static_cast<std::size_t>(v)])
    {
      patch.Unknown[static_cast<std::size_t>(v)] = 2 * static_cast<int>(patch.Vertices.size());
      patch.Vertices.push_back(v);
    }
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    if (!movable[F(f, 0)] && !movable[F(f, 1)] && !movable[F(f, 2)])
    {
      continue;
    }
    Eigen::Matrix2d R;
    R << referenceEdges(f, 0), referenceEdges(f, 2), referenceEdges(f, 1), referenceEdges(f, 3);
    const double det = R.determinant();
    if (!(det > 0.0) || !std::isfinite(det))
    {
      return false; // every reference triangle must be positive
    }
    patch.Faces.push_back(static_cast<int>(f));
    patch.ReferenceInverse.push_back(R.inverse());
    patch.ReferenceArea.push_back(0.5 * det);
  }
  if (patch.Vertices.empty())
  {
    return false;
  }
  x.resize(2 * static_cast<Eigen::Index>(patch.Vertices.size()));
  for (std::size_t k = 0; k < patch.Vertices.size(); ++k)
  {
    x(2 * k) = UV(patch.Vertices[k], 0);
    x(2 * k + 1) = UV(patch.Vertices[k], 1);
    patch.SquaredRadiusLimit.push_back(std::max(1.0, UV.row(patch.Vertices[k]).squaredNorm()));
  }
  return true;
}

} // namespace

int UntangleFoldoverFree(const Eigen::MatrixXi& F, const Eigen::MatrixXd& referenceEdges,
  const std::vector<bool>& movable, const FoldoverFreeOptions& options, Eigen::MatrixXd& UV)
{
  const int nv = static_cast<int>(UV.rows());
  const int before = CountNonPositive(UV, F);
  if (before == 0 || referenceEdges.rows() != F.rows() || referenceEdges.cols() != 4 ||
    static_cast<int>(movable.size()) != nv)
  {
    return before;
  }
  Patch patch;
  Eigen::VectorXd x;
  if (!BuildPatch(F, referenceEdges, movable, UV, patch, x))
  {
    return before;
  }
  Eigen::MatrixXd X = UV;
  double smallest = 0.0;
  Energy(patch, F, X, 0.0, options.AreaWeight, nullptr, &smallest);
  double eps = std::sqrt(1e-12 + 0.04 * std::pow(std::min(smallest, 0.0), 2));
  for (int outer = 0; outer < options.MaximumOuterIterations; ++outer)
  {
    const double previous = Energy(patch, F, X, eps, options.AreaWeight, nullptr, nullptr);
    Minimize(patch, F, eps, options, x, X);
    const double value = Energy(patch, F, X, eps, options.AreaWeight, nullptr, &smallest);
    if (smallest > 0.0 && CountNonPositive(X, F) == 0)
    {
      break;
    }
    const double sigma = std::max(1.0 - value / previous, 0.1);
    const double mu = (1.0 - sigma) * Chi(smallest, eps);
    eps = smallest < mu ? 2.0 * std::sqrt(mu * (mu - smallest)) : 1e-10;
  }
  if (options.KeepInsideUnitDisk)
  {
    // An embedding with the exterior loop on the circle lies inside it; a
    // partial untangling may not, and its strays go back to the circle.
    for (std::size_t k = 0; k < patch.Vertices.size(); ++k)
    {
      const int v = patch.Vertices[k];
      const double squared = X.row(v).squaredNorm();
      if (squared > patch.SquaredRadiusLimit[k])
      {
        X.row(v) *= std::sqrt(patch.SquaredRadiusLimit[k] / squared);
      }
    }
  }
  const int after = CountNonPositive(X, F);
  if (after < before)
  {
    UV = X;
    return after;
  }
  return before;
}

} // namespace omtparam
