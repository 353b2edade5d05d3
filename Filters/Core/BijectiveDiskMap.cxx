// SPDX-License-Identifier: GPL-3.0-or-later
#include "BijectiveDiskMap.h"

#include "Distortion.h"
#include "MeshTopology.h"

#include "RicciFlow.h"
#include "SparseSolver.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

namespace omtparam
{

namespace
{
/// The radius from which the radial area start's rim is respaced
/// (RespaceRimAngles). colon_rectosigmoid, the one real mesh with that
/// start, 2026-12-22: inverted faces 104 -> 16, area-ratio std 5.73 -> 0.46,
/// within ±10 % 69 % -> 84 %; from 0.7, 0.8, 0.85, 0.88, 0.92 and 0.95 it
/// ends with 46, 30, 26, 19, 33 and 28 inverted faces (std 0.23-2.5). The
/// outcome is that sensitive; no radius reached none.
constexpr double RimRespacingRadius = 0.9;

/// tan(theta / 2) of the corner at p between q and r (sin / (1 + cos), exact
/// for needles; infinite for a flat corner).
double HalfAngleTangent(
  const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r)
{
  const Eigen::Vector3d u = q - p, w = r - p;
  const double nu = u.norm(), nw = w.norm();
  if (!(nu > 0.0 && nw > 0.0))
  {
    return 0.0;
  }
  const double s = u.cross(w).norm() / (nu * nw);
  const double c = u.dot(w) / (nu * nw);
  return 1.0 + c > 0.0 ? s / (1.0 + c) : std::numeric_limits<double>::infinity();
}

long long EdgeKey(int i, int j)
{
  return static_cast<long long>(i) << 32 | static_cast<unsigned int>(j);
}

/// Log of the area ratios of the faces (signed 2-D areas; non-positive ones
/// get the log of a tiny ratio) and their spread.
double LogAreaRatioSpread(
  const Eigen::VectorXd& area3D, const Eigen::VectorXd& area2D, Eigen::VectorXd* ratios)
{
  const double total3D = area3D.sum();
  const double total2D = area2D.cwiseMax(0.0).sum();
  Eigen::VectorXd r(area3D.size());
  for (Eigen::Index f = 0; f < r.size(); ++f)
  {
    const double share3D = area3D(f) / total3D;
    const double share2D = area2D(f) / total2D;
    r(f) = share3D > 0.0 ? share2D / share3D : 1.0;
  }
  if (ratios)
  {
    *ratios = r;
  }
  const Eigen::ArrayXd logs = r.array().max(1e-300).log();
  const double mean = logs.mean();
  return std::sqrt((logs - mean).square().mean());
}
} // namespace

double AreaRatioStandardDeviation(
  const Eigen::MatrixXd& V, const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F)
{
  const Eigen::VectorXd a3 = FaceAreas(V, F);
  const Eigen::VectorXd a2 = SignedFaceAreas2D(UV, F);
  const double t3 = a3.sum(), t2 = a2.sum();
  Eigen::ArrayXd r(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    r(f) = a3(f) > 0.0 ? (a2(f) / t2) / (a3(f) / t3) : 1.0;
  }
  return std::sqrt((r - r.mean()).square().mean());
}

Status ComputeBijectiveDiskMap(const TriangleMesh& mesh, const std::vector<std::vector<int>>& loops,
  const Eigen::MatrixXd& exteriorUV, Eigen::MatrixXd* UV, std::vector<Eigen::Vector2d>* holeCenters,
  const BijectiveDiskMapOptions& options, BijectiveDiskMapStatistics* statistics)
{
  const auto start = std::chrono::steady_clock::now();
  if (!UV || !holeCenters)
  {
    return Status(StatusCode::InvalidParameter, "ComputeBijectiveDiskMap: no output given");
  }
  const int nv = mesh.NumberOfVertices();
  const int nf = mesh.NumberOfFaces();
  if (nv < 3 || nf < 1 || mesh.V.cols() != 3 || mesh.F.cols() != 3)
  {
    return Status(StatusCode::EmptyInput, "the mesh has no triangles");
  }
  if (loops.empty())
  {
    return Status(StatusCode::NoBoundary, "the surface has no boundary loop");
  }
  if (options.ReweightingIterations < 0 || !(options.ReweightingClamp > 1.0))
  {
    return Status(StatusCode::InvalidParameter,
      "reweighting iterations must be >= 0 and the clamp factor above 1");
  }
  // Directed edges of the faces; a loop edge i -> j must be one without a twin.
  std::unordered_map<long long, int> directed;
  directed.reserve(static_cast<size_t>(3 * nf));
  for (int f = 0; f < nf; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      directed[EdgeKey(mesh.F(f, c), mesh.F(f, (c + 1) % 3))] = f;
    }
  }
  std::vector<char> onExterior(static_cast<size_t>(nv), 0);
  for (size_t l = 0; l < loops.size(); ++l)
  {
    const std::vector<int>& loop = loops[l];
    if (loop.size() < 3)
    {
      return Status(StatusCode::InvalidParameter,
        "boundary loop " + std::to_string(l) + " has fewer than 3 vertices");
    }
    for (size_t t = 0; t < loop.size(); ++t)
    {
      const int i = loop[t], j = loop[(t + 1) % loop.size()];
      if (i < 0 || i >= nv || j < 0 || j >= nv || !directed.count(EdgeKey(i, j)) ||
        directed.count(EdgeKey(j, i)))
      {
        return Status(StatusCode::InvalidParameter,
          "boundary loop " + std::to_string(l) +
            " does not follow the mesh boundary with the surface on its left");
      }
      if (l == 0)
      {
        onExterior[static_cast<size_t>(i)] = 1;
      }
    }
  }

  // Exterior positions on the unit circle, strictly counter-clockwise.
  const std::vector<int>& exterior = loops[0];
  const size_t m = exterior.size();
  Eigen::MatrixXd boundary(static_cast<Eigen::Index>(m), 2);
  if (exteriorUV.size() == 0)
  {
    const std::vector<double> cumulative = BoundaryLoopArcLengths(mesh.V, exterior);
    if (!(cumulative[m] > 0.0))
    {
      return Status(StatusCode::InvalidParameter, "the exterior loop has zero length");
    }
    for (size_t t = 0; t < m; ++t)
    {
      // Zero-length edges still get distinct positions.
      const double s =
        (cumulative[t] + 1e-9 * cumulative[m] * static_cast<double>(t) / static_cast<double>(m)) /
        (cumulative[m] * (1.0 + 1e-9));
      boundary(static_cast<Eigen::Index>(t), 0) = std::cos(2.0 * Pi * s);
      boundary(static_cast<Eigen::Index>(t), 1) = std::sin(2.0 * Pi * s);
    }
  }
  else
  {
    const bool byLoop = exteriorUV.rows() == static_cast<Eigen::Index>(m);
    if ((!byLoop && exteriorUV.rows() != nv) || exteriorUV.cols() != 2)
    {
      return Status(StatusCode::InvalidParameter,
        "exteriorUV must have 2 columns and one row per exterior loop vertex or per mesh vertex");
    }
    double turning = 0.0;
    for (size_t t = 0; t < m; ++t)
    {
      const Eigen::Vector2d z =
        exteriorUV.row(byLoop ? static_cast<Eigen::Index>(t) : exterior[t]).transpose();
      const Eigen::Vector2d w =
        exteriorUV.row(byLoop ? static_cast<Eigen::Index>((t + 1) % m) : exterior[(t + 1) % m])
          .transpose();
      if (!(z.norm() > 0.0) || !z.allFinite())
      {
        return Status(StatusCode::InvalidParameter, "exteriorUV has a zero or non-finite row");
      }
      boundary.row(static_cast<Eigen::Index>(t)) = z.transpose() / z.norm();
      const double step = std::atan2(z.x() * w.y() - z.y() * w.x(), z.dot(w));
      if (!(step > 0.0))
      {
        return Status(StatusCode::InvalidParameter,
          "exteriorUV is not strictly counter-clockwise round the circle (vertex " +
            std::to_string(exterior[t]) + "): pass it empty for arc-length spacing");
      }
      turning += step;
    }
    if (std::fabs(turning - 2.0 * Pi) > 1e-6)
    {
      return Status(StatusCode::InvalidParameter,
        "exteriorUV winds " + std::to_string(turning / (2.0 * Pi)) +
          " times round the origin instead of once");
    }
  }

  // The closed disk: virtual centres of the inner loops and their fans.
  const int holes = static_cast<int>(loops.size()) - 1;
  const int n = nv + holes;
  Eigen::MatrixXd X3(n, 3);
  X3.topRows(nv) = mesh.V;
  std::vector<Eigen::Vector3i> faces;
  std::vector<int> owner; // real face of every face (itself, or the face across a fan's loop edge)
  faces.reserve(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f)
  {
    faces.emplace_back(mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2));
    owner.push_back(f);
  }
  for (int k = 0; k < holes; ++k)
  {
    const std::vector<int>& loop = loops[static_cast<size_t>(k + 1)];
    const int centre = nv + k;
    Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
    for (int v : loop)
    {
      c += mesh.V.row(v);
    }
    X3.row(centre) = c / static_cast<double>(loop.size());
    for (size_t t = 0; t < loop.size(); ++t)
    {
      const int i = loop[t], j = loop[(t + 1) % loop.size()];
      faces.emplace_back(j, i, centre);
      owner.push_back(directed[EdgeKey(i, j)]);
    }
  }
  const int nfAll = static_cast<int>(faces.size());
  // Mean-value terms per face and side: side s joins corners s+1 and s+2.
  Eigen::MatrixXd term(nfAll, 3);
  std::vector<double> finiteTerms;
  for (int f = 0; f < nfAll; ++f)
  {
    const Eigen::Vector3d p[3] = { X3.row(faces[static_cast<size_t>(f)](0)).transpose(),
      X3.row(faces[static_cast<size_t>(f)](1)).transpose(),
      X3.row(faces[static_cast<size_t>(f)](2)).transpose() };
    double tangent[3];
    for (int c = 0; c < 3; ++c)
    {
      tangent[c] = HalfAngleTangent(p[c], p[(c + 1) % 3], p[(c + 2) % 3]);
    }
    for (int s = 0; s < 3; ++s)
    {
      const int a = (s + 1) % 3, b = (s + 2) % 3;
      const double length = (p[a] - p[b]).norm();
      term(f, s) = (tangent[a] + tangent[b]) / length;
      if (std::isfinite(term(f, s)) && term(f, s) > 0.0)
      {
        finiteTerms.push_back(term(f, s));
      }
    }
  }
  if (finiteTerms.empty())
  {
    return Status(StatusCode::NumericalFailure, "every face of the mesh is degenerate");
  }
  std::nth_element(
    finiteTerms.begin(), finiteTerms.begin() + finiteTerms.size() / 2, finiteTerms.end());
  const double median = finiteTerms[finiteTerms.size() / 2];
  // Degenerate corners (flat or zero angles, zero-length sides): clamp, so
  // every weight stays positive and finite.
  for (int f = 0; f < nfAll; ++f)
  {
    for (int s = 0; s < 3; ++s)
    {
      double& w = term(f, s);
      w = std::isfinite(w) ? std::min(std::max(w, 1e-8 * median), 1e8 * median) : 1e8 * median;
    }
  }

  std::vector<int> pinned;
  for (int v : exterior)
  {
    pinned.push_back(v);
  }
  SparseCholeskySolver solver;
  solver.SetPinned(pinned);
  Eigen::VectorXd factor = Eigen::VectorXd::Ones(nf); // per real face
  const Eigen::VectorXd area3D = FaceAreas(mesh.V, mesh.F);

  // One Tutte embedding for the current face factors.
  auto embed = [&](Eigen::MatrixXd& X) -> Status
  {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<size_t>(9 * nfAll));
    for (int f = 0; f < nfAll; ++f)
    {
      const double scale = factor(owner[static_cast<size_t>(f)]);
      for (int s = 0; s < 3; ++s)
      {
        const int i = faces[static_cast<size_t>(f)]((s + 1) % 3);
        const int j = faces[static_cast<size_t>(f)]((s + 2) % 3);
        const double w = scale * term(f, s);
        entries.emplace_back(i, i, w);
        entries.emplace_back(j, j, w);
        entries.emplace_back(std::max(i, j), std::min(i, j), -w);
      }
    }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SparseMatrix<double> full(A.selfadjointView<Eigen::Lower>());
    Status status = solver.Factorize(A);
    if (!status.Ok())
    {
      return status;
    }
    X = Eigen::MatrixXd::Zero(n, 2);
    for (size_t t = 0; t < m; ++t)
    {
      X.row(exterior[t]) = boundary.row(static_cast<Eigen::Index>(t));
    }
    // Residual of the convex-combination equations, sum_j w_ij (x_j - x_i),
    // in difference form (accurate where positions are close together).
    auto residual = [&](const Eigen::MatrixXd& Y)
    {
      Eigen::MatrixXd r = Eigen::MatrixXd::Zero(n, 2);
      for (int col = 0; col < full.outerSize(); ++col)
      {
        for (Eigen::SparseMatrix<double>::InnerIterator it(full, col); it; ++it)
        {
          if (it.row() != it.col())
          {
            r.row(it.row()) += -it.value() * (Y.row(it.col()) - Y.row(it.row()));
          }
        }
      }
      for (int v : exterior)
      {
        r.row(v).setZero();
      }
      return r;
    };
    for (int it = 0; it < 4; ++it)
    {
      const Eigen::MatrixXd r = residual(X);
      const Eigen::MatrixXd dx = solver.Solve(r);
      X += dx;
      for (size_t t = 0; t < m; ++t)
      {
        X.row(exterior[t]) = boundary.row(static_cast<Eigen::Index>(t));
      }
      if (dx.cwiseAbs().maxCoeff() < 1e-17)
      {
        break;
      }
    }
    return X.allFinite() ? Status::Success()
                         : Status(StatusCode::NumericalFailure, "the embedding is not finite");
  };

  Eigen::MatrixXd X, best;
  Status status = embed(X);
  if (!status.Ok())
  {
    return status;
  }
  auto score = [&](const Eigen::MatrixXd& Y, int& collapsed, Eigen::VectorXd* ratios)
  {
    const Eigen::MatrixXd uv = Y.topRows(nv);
    collapsed = CountCollapsedFaces(uv, mesh.F);
    return LogAreaRatioSpread(area3D, SignedFaceAreas2D(uv, mesh.F), ratios);
  };
  Eigen::VectorXd ratios;
  int collapsed = 0;
  double spread = score(X, collapsed, &ratios);
  best = X;
  int bestCollapsed = collapsed, bestIteration = 0, iterations = 0;
  double bestSpread = spread;
  const int initialCollapsed = collapsed;
  const double initialStd = AreaRatioStandardDeviation(mesh.V, X.topRows(nv), mesh.F);
  int sinceImprovement = 0;
  for (int pass = 1; pass <= options.ReweightingIterations && sinceImprovement < 3; ++pass)
  {
    // Faces too small in 2-D get smaller weights (and expand), too large ones larger.
    const double clamp = options.ReweightingClamp;
    for (int f = 0; f < nf; ++f)
    {
      factor(f) *= std::min(std::max(ratios(f), 1.0 / clamp), clamp);
    }
    factor /= factor.maxCoeff();
    factor = factor.cwiseMax(1e-200);
    status = embed(X);
    if (!status.Ok())
    {
      break;
    }
    iterations = pass;
    spread = score(X, collapsed, &ratios);
    if (collapsed < bestCollapsed || (collapsed == bestCollapsed && spread < 0.99 * bestSpread))
    {
      best = X;
      bestCollapsed = collapsed;
      bestSpread = spread;
      bestIteration = pass;
      sinceImprovement = 0;
    }
    else
    {
      ++sinceImprovement;
    }
  }

  *UV = best.topRows(nv);
  holeCenters->clear();
  for (int k = 0; k < holes; ++k)
  {
    holeCenters->push_back(best.row(nv + k).transpose());
  }
  if (statistics)
  {
    statistics->Iterations = iterations;
    statistics->BestIteration = bestIteration;
    statistics->InvertedFaces =
      static_cast<int>((SignedFaceAreas2D(*UV, mesh.F).array() <= 0.0).count());
    statistics->CollapsedFaces = bestCollapsed;
    statistics->AreaRatioStd = AreaRatioStandardDeviation(mesh.V, *UV, mesh.F);
    statistics->InitialCollapsedFaces = initialCollapsed;
    statistics->InitialAreaRatioStd = initialStd;
    statistics->Seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return Status::Success();
}

Status ComputeRadialAreaStart(const TriangleMesh& mesh, const std::vector<int>& exteriorLoop,
  const Eigen::MatrixXd& UV, Eigen::MatrixXd* startUV, int bins)
{
  const int nv = mesh.NumberOfVertices();
  if (!startUV || UV.rows() != nv || UV.cols() != 2 || exteriorLoop.empty())
  {
    return Status(StatusCode::InvalidParameter, "radial area start: sizes do not match");
  }
  std::vector<char> onCircle(static_cast<size_t>(nv), 0);
  for (int v : exteriorLoop)
  {
    if (v < 0 || v >= nv)
    {
      return Status(StatusCode::InvalidParameter, "radial area start: loop vertex out of range");
    }
    onCircle[static_cast<size_t>(v)] = 1;
  }
  const Eigen::VectorXd area = VertexAreas(mesh.V, mesh.F);
  const double total = area.sum();
  Eigen::VectorXd logRadius =
    Eigen::VectorXd::Constant(nv, -std::numeric_limits<double>::infinity());
  double lowest = 0.0;
  int interior = 0;
  for (int v = 0; v < nv; ++v)
  {
    const double r = UV.row(v).norm();
    if (!(r <= 1.0 + 1e-9) || !std::isfinite(r))
    {
      return Status(StatusCode::InvalidParameter,
        "radial area start: point " + std::to_string(v) + " is outside the unit disk");
    }
    if (!onCircle[static_cast<size_t>(v)])
    {
      ++interior;
      if (r > 0.0)
      {
        logRadius(v) = std::min(0.0, std::log(r));
        lowest = std::min(lowest, logRadius(v));
      }
    }
  }
  if (!(total > 0.0) || interior == 0)
  {
    return Status(StatusCode::InvalidParameter, "radial area start: no interior area");
  }
  const int m =
    bins > 0 ? bins : std::max(16, static_cast<int>(std::sqrt(static_cast<double>(interior))));
  // Every point's area is spread evenly over a window of log |z| of this width
  // round its own value; the area inside a point is then the areas below its
  // window, half its own and its neighbours' shares within the window. Points
  // at one radius get one radius (no ordering noise), and a point's share
  // grows continuously and never decreases with its radius.
  const double width = std::max(-lowest, 1e-300) / m;
  double atOrigin = 0.0;
  std::vector<std::pair<double, double>> sorted; // (log |z|, area)
  for (int v = 0; v < nv; ++v)
  {
    if (onCircle[static_cast<size_t>(v)])
    {
      continue;
    }
    if (std::isinf(logRadius(v)))
    {
      atOrigin += area(v);
    }
    else
    {
      sorted.emplace_back(logRadius(v), area(v));
    }
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> logs(sorted.size()), prefixArea(sorted.size() + 1, 0.0),
    prefixMoment(sorted.size() + 1, 0.0);
  for (size_t k = 0; k < sorted.size(); ++k)
  {
    logs[k] = sorted[k].first;
    prefixArea[k + 1] = prefixArea[k] + sorted[k].second;
    prefixMoment[k + 1] = prefixMoment[k] + sorted[k].second * sorted[k].first;
  }
  Eigen::MatrixXd& S = *startUV;
  S.resize(nv, 2);
  for (int v = 0; v < nv; ++v)
  {
    if (onCircle[static_cast<size_t>(v)])
    {
      S.row(v) = UV.row(v) / UV.row(v).norm();
      continue;
    }
    if (std::isinf(logRadius(v)))
    {
      S.row(v).setZero();
      continue;
    }
    const double t = logRadius(v);
    const size_t a = static_cast<size_t>(
      std::lower_bound(logs.begin(), logs.end(), t - 0.5 * width) - logs.begin());
    const size_t b = static_cast<size_t>(
      std::upper_bound(logs.begin(), logs.end(), t + 0.5 * width) - logs.begin());
    // Sum over the window of area * (t - t_u + width / 2) / width.
    const double window =
      ((t + 0.5 * width) * (prefixArea[b] - prefixArea[a]) - (prefixMoment[b] - prefixMoment[a])) /
      width;
    const double inside = atOrigin + prefixArea[a] + std::max(0.0, window);
    S.row(v) = UV.row(v) / UV.row(v).norm() * std::sqrt(std::min(1.0, inside / total));
  }
  return Status::Success();
}

Status RespaceRimAngles(const TriangleMesh& mesh, const std::vector<int>& exteriorLoop,
  double innerRadius, Eigen::MatrixXd& UV)
{
  const std::size_t n = exteriorLoop.size();
  if (UV.rows() != mesh.NumberOfVertices() || UV.cols() != 2 || n < 3 ||
    !(innerRadius >= 0.0 && innerRadius < 1.0))
  {
    return Status(StatusCode::InvalidParameter, "rim respacing: arguments do not fit the mesh");
  }
  // The loop's angles, unwrapped in loop order (reversed where the loop runs
  // clockwise), and its cumulative 3-D length.
  const bool clockwise = LoopSignedArea2D(UV, exteriorLoop) < 0.0;
  std::vector<int> loop(exteriorLoop);
  if (clockwise)
  {
    std::reverse(loop.begin(), loop.end());
  }
  const std::vector<double> length = BoundaryLoopArcLengths(mesh.V, loop);
  std::vector<double> from(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    from[k] = std::atan2(UV(loop[k], 1), UV(loop[k], 0));
    if (k > 0)
    {
      from[k] = from[k - 1] + std::remainder(from[k] - from[k - 1], 2.0 * Pi);
      if (!(from[k] > from[k - 1]))
      {
        return Status(StatusCode::InvalidParameter, "rim respacing: loop angles not increasing");
      }
    }
    if (!(length[k + 1] > length[k]))
    {
      return Status(StatusCode::InvalidParameter, "rim respacing: a loop edge of zero length");
    }
  }
  if (!(from[n - 1] < from[0] + 2.0 * Pi))
  {
    return Status(StatusCode::InvalidParameter, "rim respacing: the loop turns more than once");
  }
  std::vector<double> to(n);
  double offset = 0.0;
  for (std::size_t k = 0; k < n; ++k)
  {
    to[k] = 2.0 * Pi * length[k] / length[n];
    offset += from[k] - to[k];
  }
  offset /= static_cast<double>(n);
  for (double& angle : to)
  {
    angle += offset;
  }
  // The periodic piecewise-linear map from[k] -> to[k].
  auto respaced = [&](double angle)
  {
    const double turns = std::floor((angle - from[0]) / (2.0 * Pi));
    const double a = angle - 2.0 * Pi * turns; // in [from[0], from[0] + 2 pi)
    const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(from.begin(), from.end(), a) - from.begin());
    const double a0 = from[k - 1], b0 = to[k - 1];
    const double a1 = k < n ? from[k] : from[0] + 2.0 * Pi;
    const double b1 = k < n ? to[k] : to[0] + 2.0 * Pi;
    return b0 + (a - a0) / (a1 - a0) * (b1 - b0) + 2.0 * Pi * turns;
  };
  for (Eigen::Index v = 0; v < UV.rows(); ++v)
  {
    const double r = UV.row(v).norm();
    if (!(r > innerRadius))
    {
      continue;
    }
    const double t = std::min(1.0, (r - innerRadius) / (1.0 - innerRadius));
    const double w = t * t * (3.0 - 2.0 * t);
    const double angle = std::atan2(UV(v, 1), UV(v, 0));
    const double turned = angle + w * (respaced(angle) - angle);
    UV(v, 0) = r * std::cos(turned);
    UV(v, 1) = r * std::sin(turned);
  }
  return Status::Success();
}

const char* TransportStartName(TransportStartKind kind)
{
  switch (kind)
  {
    case TransportStartKind::RadialAreaStart:
      return "RadialAreaStart";
    case TransportStartKind::BijectiveDiskMap:
      return "BijectiveDiskMap";
    default:
      return "ConformalMap";
  }
}

Status ComputeTransportStart(const TriangleMesh& mesh, const std::vector<std::vector<int>>& loops,
  int exterior, const Eigen::MatrixXd& conformalUV, TransportStart* start)
{
  if (!start || exterior < 0 || exterior >= static_cast<int>(loops.size()) ||
    conformalUV.rows() != mesh.NumberOfVertices() || conformalUV.cols() != 2)
  {
    return Status(StatusCode::InvalidParameter, "transport start: arguments do not fit the mesh");
  }
  *start = TransportStart();
  start->UV = conformalUV;
  start->CollapsedFaces = CountCollapsedFaces(conformalUV, mesh.F);
  {
    AreaRatioStatistics ratios;
    ComputeAreaRatioStatistics(mesh.V, conformalUV, mesh.F, &ratios);
    start->SmallestAreaRatio = ratios.Min;
  }
  std::vector<Eigen::Vector2d> bijectiveCenters;
  if (start->CollapsedFaces == 0 && loops.size() == 1 && start->SmallestAreaRatio < 1e-24)
  {
    // The sites need no faces: faces the radial map turns over do not matter here.
    Eigen::MatrixXd radial;
    if (ComputeRadialAreaStart(mesh, loops[0], conformalUV, &radial).Ok())
    {
      // Not respaced where the loop does not allow it: the radial start as it is.
      RespaceRimAngles(mesh, loops[0], RimRespacingRadius, radial);
      start->UV = radial;
      start->Kind = TransportStartKind::RadialAreaStart;
    }
  }
  if (start->CollapsedFaces > 0 ||
    (start->SmallestAreaRatio < 1e-24 && start->Kind == TransportStartKind::ConformalMap))
  {
    // The bijective map wants the exterior loop first, then the inner loops
    // in input order (its hole centres come in that order).
    std::vector<std::vector<int>> ordered = { loops[static_cast<size_t>(exterior)] };
    for (size_t l = 0; l < loops.size(); ++l)
    {
      if (static_cast<int>(l) != exterior)
      {
        ordered.push_back(loops[l]);
      }
    }
    const Status status =
      ComputeBijectiveDiskMap(mesh, ordered, conformalUV, &start->UV, &bijectiveCenters);
    if (!status.Ok())
    {
      return status;
    }
    start->Kind = TransportStartKind::BijectiveDiskMap;
  }
  for (size_t l = 0; l < loops.size(); ++l)
  {
    if (static_cast<int>(l) == exterior)
    {
      continue;
    }
    Eigen::Vector2d center;
    double radius = 0.0;
    if (start->Kind == TransportStartKind::BijectiveDiskMap)
    {
      // The hole is a star-shaped polygon round its virtual centre: its area
      // sets the hole's mass.
      center = bijectiveCenters[start->HoleCenters.size()];
      radius = std::sqrt(std::abs(LoopSignedArea2D(start->UV, loops[l])) / Pi);
    }
    else
    {
      Eigen::MatrixXd points(static_cast<Eigen::Index>(loops[l].size()), 2);
      for (size_t k = 0; k < loops[l].size(); ++k)
      {
        points.row(static_cast<Eigen::Index>(k)) = start->UV.row(loops[l][k]);
      }
      FitCircle(points, center, radius);
    }
    start->HoleCenters.push_back(center);
    start->HoleRadii.push_back(radius);
  }
  return Status::Success();
}

} // namespace omtparam
