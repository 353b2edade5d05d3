// SPDX-License-Identifier: GPL-3.0-or-later
#include "FaceAreaNewton.h"

#include "TriangleMesh.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>

namespace omtparam
{

namespace
{

/// e(a) of the header comment and its first two derivatives.
struct RatioEnergy
{
  double CapRatio;
  double CapWeight;

  double Value(double a) const
  {
    const double x = a - this->CapRatio;
    return a + 1.0 / a - 2.0 + (x > 0.0 ? this->CapWeight * x * x * x : 0.0);
  }
  double Slope(double a) const
  {
    const double x = a - this->CapRatio;
    return 1.0 - 1.0 / (a * a) + (x > 0.0 ? 3.0 * this->CapWeight * x * x : 0.0);
  }
  double Curvature(double a) const
  {
    const double x = a - this->CapRatio;
    return 2.0 / (a * a * a) + (x > 0.0 ? 6.0 * this->CapWeight * x : 0.0);
  }
};

/// E over all faces at X (infinite if a face is not positive).
double TotalEnergy(const Eigen::MatrixXi& F, const Eigen::VectorXd& targets,
  const Eigen::MatrixXd& X, const RatioEnergy& energy)
{
  const Eigen::VectorXd areas = SignedFaceAreas2D(X, F);
  double sum = 0.0;
  for (Eigen::Index f = 0; f < areas.size(); ++f)
  {
    const double a = areas(f) / targets(f);
    if (!(a > 0.0))
    {
      return std::numeric_limits<double>::infinity();
    }
    sum += energy.Value(a);
  }
  return sum;
}

/// The positive semi-definite part of one face's term of the Hessian of E,
///   alpha g g^T + beta K,
/// g the gradient of the face's area in its corners (x0 y0 x1 y1 x2 y2), K
/// the area's constant Hessian, alpha >= 0, beta of either sign, in closed
/// form: K's eigenvalues are +-c (c = sqrt(3) / 2, twice each) and 0 on the
/// translations, so with P+- = (I - P0 +- K / c) / 2 the projectors on its
/// two eigenspaces and g+- the parts of g in them, the matrix is beta c and
/// -beta c on the directions of the two spaces orthogonal to g+-, and a 2 by
/// 2 matrix on (g+, g-). The projection keeps the non-negative eigenvalues
/// (matches a 6 by 6 eigen-decomposition to 1e-15, 6x cheaper).
class FaceHessianProjection
{
public:
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  using Matrix6 = Eigen::Matrix<double, 6, 6>;

  FaceHessianProjection()
  {
    // d2A / dx_a dy_b = +1/2 for b the corner after a, -1/2 before.
    this->K.setZero();
    for (int c = 0; c < 3; ++c)
    {
      const int next = (c + 1) % 3;
      this->K(2 * c, 2 * next + 1) = 0.5;
      this->K(2 * next + 1, 2 * c) = 0.5;
      this->K(2 * next, 2 * c + 1) = -0.5;
      this->K(2 * c + 1, 2 * next) = -0.5;
    }
    Matrix6 translations = Matrix6::Zero();
    for (int a = 0; a < 3; ++a)
    {
      for (int b = 0; b < 3; ++b)
      {
        translations(2 * a, 2 * b) = 1.0 / 3.0;
        translations(2 * a + 1, 2 * b + 1) = 1.0 / 3.0;
      }
    }
    const Matrix6 complement = Matrix6::Identity() - translations;
    this->Positive = 0.5 * (complement + this->K / Scale);
    this->Negative = 0.5 * (complement - this->K / Scale);
  }

  Matrix6 Project(const Vector6& g, double alpha, double beta) const
  {
    Vector6 plus = this->Positive * g, minus = this->Negative * g;
    const double plusNorm = plus.norm(), minusNorm = minus.norm();
    const double bc = beta * Scale;
    Matrix6 h = bc > 0.0 ? Matrix6(bc * this->Positive) : Matrix6(-bc * this->Negative);
    if (plusNorm > 0.0)
    {
      plus /= plusNorm;
      h -= std::max(bc, 0.0) * plus * plus.transpose();
    }
    if (minusNorm > 0.0)
    {
      minus /= minusNorm;
      h -= std::max(-bc, 0.0) * minus * minus.transpose();
    }
    // On (g+, g-): [bc + alpha n+^2, alpha n+ n-; alpha n+ n-, -bc + alpha n-^2].
    const double m00 = bc + alpha * plusNorm * plusNorm;
    const double m11 = -bc + alpha * minusNorm * minusNorm;
    const double m01 = alpha * plusNorm * minusNorm;
    const double mean = 0.5 * (m00 + m11);
    const double radius = std::hypot(0.5 * (m00 - m11), m01);
    if (!(radius > 0.0))
    {
      // A multiple of the identity on the plane.
      h += std::max(mean, 0.0) * (plus * plus.transpose() + minus * minus.transpose());
      return h;
    }
    for (const double lambda : { mean + radius, mean - radius })
    {
      if (!(lambda > 0.0))
      {
        continue;
      }
      // The eigenvector (m01, lambda - m00), or (lambda - m11, m01) where that vanishes.
      double e0 = m01, e1 = lambda - m00;
      if (std::abs(e0) + std::abs(e1) < 1e-3 * radius)
      {
        e0 = lambda - m11;
        e1 = m01;
      }
      const double norm = std::hypot(e0, e1);
      const Vector6 w = (e0 / norm) * plus + (e1 / norm) * minus;
      h += lambda * w * w.transpose();
    }
    return h;
  }

private:
  static constexpr double Scale = 0.8660254037844386; // sqrt(3) / 2
  Matrix6 K, Positive, Negative;
};

} // namespace

FaceAreaNewtonResult MinimizeFaceAreaEnergy(const Eigen::MatrixXi& F,
  const Eigen::VectorXd& targets, const std::vector<bool>& movable,
  const std::vector<bool>& onCircle, const FaceAreaNewtonOptions& options, Eigen::MatrixXd& UV,
  const std::function<bool(const Eigen::MatrixXd&)>& done)
{
  FaceAreaNewtonResult result;
  const int nv = static_cast<int>(UV.rows());
  const RatioEnergy energyOf{ options.CapRatio, options.CapWeight };
  double current = TotalEnergy(F, targets, UV, energyOf);
  result.InitialEnergy = result.FinalEnergy = current;
  if (!std::isfinite(current) || (done && done(UV)))
  {
    return result;
  }
  // Unknowns: x and y of a free vertex, the tangential move of a circle vertex.
  std::vector<int> column(static_cast<std::size_t>(nv), -1);
  int unknowns = 0;
  for (int v = 0; v < nv; ++v)
  {
    if (movable[static_cast<std::size_t>(v)])
    {
      column[static_cast<std::size_t>(v)] = unknowns;
      unknowns += onCircle[static_cast<std::size_t>(v)] ? 1 : 2;
    }
  }
  std::vector<int> faces; // those with a movable corner
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    if (column[static_cast<std::size_t>(F(f, 0))] >= 0 ||
      column[static_cast<std::size_t>(F(f, 1))] >= 0 ||
      column[static_cast<std::size_t>(F(f, 2))] >= 0)
    {
      faces.push_back(static_cast<int>(f));
    }
  }
  if (unknowns == 0)
  {
    return result;
  }
  const FaceHessianProjection projection;
  SparseCholeskySolver solver;
  solver.SetOrdering(options.Ordering);
  // The pattern is the same at every step: the first step's triplets fix it
  // and where each goes in H's values; later steps add into those places in
  // the same order.
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<int> slots;
  Eigen::SparseMatrix<double> H(unknowns, unknowns);
  Eigen::VectorXd diagonal(unknowns);
  for (int iteration = 0; iteration < options.MaximumIterations; ++iteration)
  {
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(unknowns);
    Eigen::MatrixXd tangent = Eigen::MatrixXd::Zero(nv, 2);
    for (int v = 0; v < nv; ++v)
    {
      if (column[static_cast<std::size_t>(v)] >= 0 && onCircle[static_cast<std::size_t>(v)])
      {
        tangent.row(v) = Eigen::RowVector2d(-UV(v, 1), UV(v, 0)).normalized();
      }
    }
    // dE/dp of the circle vertices, for the bend of their path.
    Eigen::MatrixXd circleGradient = Eigen::MatrixXd::Zero(nv, 2);
    std::size_t entry = 0;
    auto add = [&](int row, int col, double value)
    {
      if (slots.empty())
      {
        triplets.emplace_back(row, col, value);
      }
      else
      {
        H.valuePtr()[slots[entry++]] += value;
      }
    };
    if (!slots.empty())
    {
      std::fill(H.valuePtr(), H.valuePtr() + H.nonZeros(), 0.0);
    }
    for (int f : faces)
    {
      const int corners[3] = { F(f, 0), F(f, 1), F(f, 2) };
      Eigen::Matrix<double, 6, 1> g;
      for (int c = 0; c < 3; ++c)
      {
        const int next = corners[(c + 1) % 3], previous = corners[(c + 2) % 3];
        g(2 * c) = 0.5 * (UV(next, 1) - UV(previous, 1));
        g(2 * c + 1) = 0.5 * (UV(previous, 0) - UV(next, 0));
      }
      const double area = 0.5 *
        ((UV(corners[1], 0) - UV(corners[0], 0)) * (UV(corners[2], 1) - UV(corners[0], 1)) -
          (UV(corners[1], 1) - UV(corners[0], 1)) * (UV(corners[2], 0) - UV(corners[0], 0)));
      const double a = area / targets(f);
      const double slope = energyOf.Slope(a) / targets(f);
      const Eigen::Matrix<double, 6, 1> faceGradient = slope * g;
      // Below its target a face's curvature is taken from the Gauss-Newton
      // model of sqrt(a) - 1 / sqrt(a), (a + 1)^2 / (2 a^3), not e'' = 2 / a^3:
      // a collapsed face then opens threefold per step instead of by half.
      const double curvature =
        a < 1.0 ? 0.25 * (a + 1.0) * (a + 1.0) * energyOf.Curvature(a) : energyOf.Curvature(a);
      const Eigen::Matrix<double, 6, 6> hessian =
        projection.Project(g, curvature / (targets(f) * targets(f)), slope);
      // Each corner's unknowns as a 2 by k basis.
      Eigen::Matrix2d basis[3];
      int count[3];
      for (int c = 0; c < 3; ++c)
      {
        const int v = corners[c];
        if (column[static_cast<std::size_t>(v)] < 0)
        {
          count[c] = 0;
        }
        else if (onCircle[static_cast<std::size_t>(v)])
        {
          count[c] = 1;
          basis[c].col(0) = tangent.row(v).transpose();
          circleGradient.row(v) += faceGradient.segment<2>(2 * c).transpose();
        }
        else
        {
          count[c] = 2;
          basis[c].setIdentity();
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        const int cv = column[static_cast<std::size_t>(corners[c])];
        for (int i = 0; i < count[c]; ++i)
        {
          gradient(cv + i) += basis[c].col(i).dot(faceGradient.segment<2>(2 * c));
        }
        for (int d = 0; d < 3; ++d)
        {
          const int dv = column[static_cast<std::size_t>(corners[d])];
          const Eigen::Matrix2d block = hessian.block<2, 2>(2 * c, 2 * d);
          for (int i = 0; i < count[c]; ++i)
          {
            for (int j = 0; j < count[d]; ++j)
            {
              if (cv + i >= dv + j)
              {
                add(cv + i, dv + j, basis[c].col(i).dot(block * basis[d].col(j)));
              }
            }
          }
        }
      }
    }
    // A circle vertex's path p(t) = (p + t tau) / |p + t tau| bends by -p t^2 / 2:
    // its term -p . dE/dp, where positive. Every unknown gets its diagonal entry.
    for (int v = 0; v < nv; ++v)
    {
      const int cv = column[static_cast<std::size_t>(v)];
      if (cv < 0)
      {
        continue;
      }
      const double bend = onCircle[static_cast<std::size_t>(v)]
        ? std::max(0.0, -UV.row(v).dot(circleGradient.row(v)))
        : 0.0;
      add(cv, cv, bend);
      if (!onCircle[static_cast<std::size_t>(v)])
      {
        add(cv + 1, cv + 1, 0.0);
      }
    }
    if (slots.empty())
    {
      H.setFromTriplets(triplets.begin(), triplets.end());
      H.makeCompressed();
      slots.resize(triplets.size());
      for (std::size_t k = 0; k < triplets.size(); ++k)
      {
        const int* begin = H.innerIndexPtr() + H.outerIndexPtr()[triplets[k].col()];
        const int* end = H.innerIndexPtr() + H.outerIndexPtr()[triplets[k].col() + 1];
        slots[k] =
          static_cast<int>(std::lower_bound(begin, end, triplets[k].row()) - H.innerIndexPtr());
      }
      triplets.clear();
      triplets.shrink_to_fit();
    }
    for (int k = 0; k < unknowns; ++k)
    {
      diagonal(k) = H.coeff(k, k);
    }
    // Marquardt's relative shift: the rotation of the whole map is a null
    // direction of E when the circle slides, and a uniform shift sized by the
    // stiffest face (~1e10 times the softest) damped the soft unknowns to
    // gradient steps.
    Eigen::VectorXd step;
    bool solved = false;
    for (double mu = options.InitialShift; mu < 1.0 && !solved; mu *= 100.0)
    {
      for (int k = 0; k < unknowns; ++k)
      {
        H.coeffRef(k, k) = (1.0 + mu) * diagonal(k) + std::numeric_limits<double>::min();
      }
      if (solver.Factorize(H).Ok())
      {
        ++result.Factorizations;
        step = -solver.Solve(gradient).col(0);
        solved = step.allFinite();
      }
    }
    const double slopeAlongStep = solved ? gradient.dot(step) : 0.0;
    if (!(slopeAlongStep < 0.0))
    {
      break;
    }
    auto moveBy = [&](double length, Eigen::MatrixXd& X)
    {
      X = UV;
      for (int v = 0; v < nv; ++v)
      {
        const int cv = column[static_cast<std::size_t>(v)];
        if (cv < 0)
        {
          continue;
        }
        if (onCircle[static_cast<std::size_t>(v)])
        {
          X.row(v) += length * step(cv) * tangent.row(v);
          X.row(v) /= X.row(v).norm();
        }
        else
        {
          X(v, 0) += length * step(cv);
          X(v, 1) += length * step(cv + 1);
        }
      }
      return TotalEnergy(F, targets, X, energyOf);
    };
    // Backtracking from the full step (Armijo, every face positive), then, if
    // the full step was taken, doublings while E still falls: the projected
    // Hessian overstates the curvature where it drops a face's negative part.
    Eigen::MatrixXd trial, longer;
    double length = 1.0, energy = current;
    bool lowered = false;
    for (; length > 1e-10; length *= 0.5)
    {
      energy = moveBy(length, trial);
      if (energy <= current + 1e-4 * length * slopeAlongStep)
      {
        lowered = true;
        break;
      }
    }
    for (int doubling = 0; lowered && length >= 1.0 && doubling < options.StepDoublings; ++doubling)
    {
      const double further = moveBy(2.0 * length, longer);
      if (!(further < energy))
      {
        break;
      }
      energy = further;
      length *= 2.0;
      trial.swap(longer);
    }
    if (!lowered)
    {
      break;
    }
    const double decrease = current - energy;
    UV.swap(trial);
    current = energy;
    result.Iterations = iteration + 1;
    if ((done && done(UV)) || decrease < options.RelativeDecrease * current)
    {
      break;
    }
  }
  result.FinalEnergy = current;
  return result;
}

} // namespace omtparam
