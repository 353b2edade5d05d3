// SPDX-License-Identifier: GPL-3.0-or-later
//
// Centroid bias. On an irregular mesh the centroid of a power cell is not where
// the continuous transport sends its site: even for a flat circle domain with
// uniform density (exact answer: the identity) the plain centroid rule moves
// every vertex by ~0.07 h (h = edge length) in a direction set by the local
// mesh irregularity, which gives a per-face area-ratio std of ~0.10 that does
// NOT shrink under refinement (measured: 0.105 at 39k and at 157k faces). We
// therefore solve a second, reference OMT problem on the same sites whose
// masses are the conformal image's own 2-D barycentric areas (answer: the
// identity), take its placement P0 minus the conformal positions y as the
// bias of this mesh, and subtract it mapped by the local Jacobian J_k of the
// map P0 -> P (least squares over the 1-ring): x_k = P_k - J_k (P0_k - y_k).
// Boundary vertices are then snapped back to the unit circle / their hole cell.
// This is exact for the identity problem and cut the std on a paraboloid over
// the disk from 0.105 to 0.009 (39k faces), at the price of one more OMT solve
// (cheap: it starts from Voronoi and takes a few Newton steps).
//
// Inverted faces. Measured on real face scans (with a conformal map from
// vertex scaling), the plain centroid rule inverts tens of faces, none of them
// on the boundary: they sit where the conformal map compresses the surface
// most, where a cell is many site spacings wide and its centroid no longer
// respects the orientation of the (tiny) conformal triangles. The safeguard
// RepairFoldOvers puts the vertices of inverted faces back to the plain
// placement and then, if needed, at the mean of their neighbours (a few
// passes); the count is reported as RepairedVertices.
#include "AreaPreservingMap.h"

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace omtparam
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

std::string Format(double value)
{
  std::ostringstream stream;
  stream.precision(4);
  stream << value;
  return stream.str();
}

/// The paper's placement: cell centroids; exterior-loop vertices at the midpoint
/// of their cell's arc of the unit circle; inner-loop vertices at the midpoint
/// of the edge their cell shares with their hole's cell.
///   returns #V by 2
Eigen::MatrixXd PlaceOnCells(const DiskPowerDiagram& diagram, int nv,
  const std::vector<int>& exteriorLoop, const std::vector<int>& holeOfVertex)
{
  Eigen::MatrixXd UV = diagram.CellCentroids.topRows(nv);
  for (int k : exteriorLoop)
  {
    if (diagram.ArcAngles(k) > 0.0)
    {
      UV.row(k) = diagram.ArcMidpoints.row(k);
    }
    else
    {
      UV.row(k) /= UV.row(k).norm();
    }
  }
  for (Eigen::Index e = 0; e < diagram.Edges.rows(); ++e)
  {
    const int i = diagram.Edges(e, 0), j = diagram.Edges(e, 1); // i < j: j may be a hole
    if (i < nv && j >= nv && holeOfVertex[i] == j - nv)
    {
      UV(i, 0) = 0.5 * (diagram.EdgeEndpoints(e, 0) + diagram.EdgeEndpoints(e, 2));
      UV(i, 1) = 0.5 * (diagram.EdgeEndpoints(e, 1) + diagram.EdgeEndpoints(e, 3));
    }
  }
  return UV;
}

/// Puts exterior-loop vertices on the unit circle (radially) and inner-loop
/// vertices on the nearest point of the boundary of their hole's cell.
void SnapBoundary(const DiskPowerDiagram& diagram, int nv, const std::vector<int>& exteriorLoop,
  const std::vector<int>& holeOfVertex, Eigen::MatrixXd& UV)
{
  for (int k : exteriorLoop)
  {
    UV.row(k) /= UV.row(k).norm();
  }
  std::vector<std::vector<Eigen::Index>> holeEdges;
  for (Eigen::Index e = 0; e < diagram.Edges.rows(); ++e)
  {
    const int j = diagram.Edges(e, 1);
    if (j >= nv)
    {
      holeEdges.resize(std::max<std::size_t>(holeEdges.size(), j - nv + 1));
      holeEdges[j - nv].push_back(e);
    }
  }
  for (int k = 0; k < nv; ++k)
  {
    const int h = holeOfVertex[k];
    if (h < 0 || h >= static_cast<int>(holeEdges.size()))
    {
      continue;
    }
    const Eigen::Vector2d p = UV.row(k).transpose();
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector2d nearest = p;
    for (Eigen::Index e : holeEdges[h])
    {
      const Eigen::Vector2d a(diagram.EdgeEndpoints(e, 0), diagram.EdgeEndpoints(e, 1));
      const Eigen::Vector2d b(diagram.EdgeEndpoints(e, 2), diagram.EdgeEndpoints(e, 3));
      const Eigen::Vector2d ab = b - a;
      const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
      const Eigen::Vector2d q = a + t * ab;
      if ((q - p).squaredNorm() < best)
      {
        best = (q - p).squaredNorm();
        nearest = q;
      }
    }
    UV.row(k) = nearest.transpose();
  }
}

/// Neighbours of every vertex in the mesh (each once).
std::vector<std::vector<int>> VertexRings(int nv, const Eigen::MatrixXi& F)
{
  std::vector<std::vector<int>> rings(static_cast<std::size_t>(nv));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      rings[F(f, c)].push_back(F(f, (c + 1) % 3));
      rings[F(f, c)].push_back(F(f, (c + 2) % 3));
    }
  }
  for (auto& ring : rings)
  {
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  }
  return rings;
}

/// Fold-over safeguard: vertices of inverted faces fall back to the plain
/// placement; interior vertices still on inverted faces are then moved to the
/// mean of their neighbours, a few passes at most.
///   returns the number of vertices moved
int RepairFoldOvers(const Eigen::MatrixXi& F, const Eigen::MatrixXd& plain,
  const std::vector<bool>& onBoundary, const std::vector<std::vector<int>>& rings,
  Eigen::MatrixXd& UV)
{
  std::vector<char> moved(static_cast<std::size_t>(UV.rows()), 0);
  for (int pass = 0; pass < 20; ++pass)
  {
    const Eigen::VectorXd areas = SignedFaceAreas2D(UV, F);
    std::vector<int> culprits;
    for (Eigen::Index f = 0; f < F.rows(); ++f)
    {
      if (areas(f) <= 0.0)
      {
        for (int c = 0; c < 3; ++c)
        {
          culprits.push_back(F(f, c));
        }
      }
    }
    if (culprits.empty())
    {
      break;
    }
    for (int k : culprits)
    {
      if (pass == 0)
      {
        UV.row(k) = plain.row(k);
      }
      else if (!onBoundary[k] && !rings[k].empty())
      {
        Eigen::RowVector2d mean = Eigen::RowVector2d::Zero();
        for (int j : rings[k])
        {
          mean += UV.row(j);
        }
        UV.row(k) = mean / static_cast<double>(rings[k].size());
      }
      moved[k] = 1;
    }
  }
  return static_cast<int>(std::count(moved.begin(), moved.end(), 1));
}

/// Signed area enclosed by a closed loop of UV points (positive counter-clockwise).
double LoopArea(const Eigen::MatrixXd& UV, const std::vector<int>& loop)
{
  double area = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    const int a = loop[k], b = loop[(k + 1) % loop.size()];
    area += 0.5 * (UV(a, 0) * UV(b, 1) - UV(a, 1) * UV(b, 0));
  }
  return area;
}
} // namespace

void ComputeAreaRatioStatistics(const Eigen::MatrixXd& V, const Eigen::MatrixXd& UV,
  const Eigen::MatrixXi& F, AreaPreservingResult* result)
{
  const Eigen::VectorXd areas3d = FaceAreas(V, F);
  const Eigen::VectorXd areas2d = SignedFaceAreas2D(UV, F);
  const double total3d = areas3d.sum();
  const double total2d = areas2d.sum();
  const Eigen::Index m = F.rows();
  result->AreaRatio.resize(m);
  result->InvertedFaces = 0;
  int within = 0;
  for (Eigen::Index f = 0; f < m; ++f)
  {
    const double ratio = areas3d(f) > 0.0 ? (areas2d(f) / total2d) / (areas3d(f) / total3d) : 1.0;
    result->AreaRatio(f) = ratio;
    result->InvertedFaces += areas2d(f) <= 0.0 ? 1 : 0;
    within += (ratio >= 0.9 && ratio <= 1.1) ? 1 : 0;
  }
  if (m == 0)
  {
    return;
  }
  result->AreaRatioMin = result->AreaRatio.minCoeff();
  result->AreaRatioMax = result->AreaRatio.maxCoeff();
  result->AreaRatioMean = result->AreaRatio.mean();
  result->AreaRatioStd =
    std::sqrt((result->AreaRatio.array() - result->AreaRatioMean).square().mean());
  result->FractionWithin10Percent = static_cast<double>(within) / static_cast<double>(m);
}

Status ComputeAreaPreservingMap(const TriangleMesh& mesh3d, const Eigen::MatrixXd& conformalUV,
  const std::vector<std::vector<int>>& loops, int exteriorLoop,
  const std::vector<Eigen::Vector2d>& holeCenters, const std::vector<double>& holeRadii,
  const Eigen::VectorXd& vertexImportance, const std::vector<double>& holeScales,
  const OMTOptions& options, AreaPreservingResult* result, bool correctCentroidBias)
{
  const auto start = std::chrono::steady_clock::now();
  if (result == nullptr)
  {
    return Status(StatusCode::InvalidParameter, "ComputeAreaPreservingMap: null result");
  }
  const int nv = mesh3d.NumberOfVertices();
  const int numberOfLoops = static_cast<int>(loops.size());
  const int numberOfHoles = numberOfLoops - 1;
  if (nv == 0 || mesh3d.NumberOfFaces() == 0 || conformalUV.rows() != nv || conformalUV.cols() != 2)
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: expected a non-empty mesh and #V by 2 conformal positions");
  }
  if (exteriorLoop < 0 || exteriorLoop >= numberOfLoops)
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: the exterior loop index is not one of the " +
        std::to_string(numberOfLoops) + " boundary loops");
  }
  if (static_cast<int>(holeCenters.size()) != numberOfHoles ||
    static_cast<int>(holeRadii.size()) != numberOfHoles)
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: expected one hole centre and radius per inner loop (" +
        std::to_string(numberOfHoles) + ")");
  }
  if (vertexImportance.size() != 0 &&
    (vertexImportance.size() != nv || !(vertexImportance.array() > 0.0).all() ||
      !vertexImportance.allFinite()))
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: the importance must be empty or #V positive finite values");
  }
  if (!holeScales.empty() &&
    (static_cast<int>(holeScales.size()) != numberOfHoles ||
      std::any_of(holeScales.begin(), holeScales.end(),
        [](double s) { return !(s > 0.0) || !std::isfinite(s); })))
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: the hole scales must be empty or one positive value per inner loop");
  }
  for (const auto& loop : loops)
  {
    for (int v : loop)
    {
      if (v < 0 || v >= nv)
      {
        return Status(StatusCode::InvalidParameter,
          "Area-preserving map: a boundary loop refers to a vertex that does not exist");
      }
    }
  }

  // Target measure.
  Eigen::VectorXd mu = VertexAreas(mesh3d.V, mesh3d.F);
  if (vertexImportance.size() == nv)
  {
    mu.array() *= vertexImportance.array();
  }
  const Eigen::Index unreferenced = (mu.array() <= 0.0).count();
  if (unreferenced > 0)
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: " + std::to_string(unreferenced) +
        " vertices have no 3-D area (unreferenced or only in zero-area faces); remove them first");
  }
  double holeTotal = 0.0;
  std::vector<double> nu(static_cast<std::size_t>(numberOfHoles));
  for (int h = 0; h < numberOfHoles; ++h)
  {
    nu[h] = Pi * holeRadii[h] * holeRadii[h] * (holeScales.empty() ? 1.0 : holeScales[h]);
    if (!(nu[h] > 0.0) || !std::isfinite(nu[h]))
    {
      return Status(StatusCode::InvalidParameter,
        "Area-preserving map: hole " + std::to_string(h) + " has no positive radius");
    }
    holeTotal += nu[h];
  }
  const double b = 1.0;
  if (b * holeTotal >= 0.95 * Pi)
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: the scaled holes would cover " + Format(100.0 * holeTotal / Pi) +
        " % of the disk; lower the hole scales");
  }
  const double a = (Pi - b * holeTotal) / mu.sum();

  const int ns = nv + numberOfHoles;
  Eigen::MatrixXd sites(ns, 2);
  Eigen::VectorXd targets(ns);
  for (int k = 0; k < nv; ++k)
  {
    Eigen::Vector2d p = conformalUV.row(k).transpose();
    const double r = p.norm();
    if (r > 1.0)
    {
      p /= r; // rounding of the circle-domain normalisation
    }
    sites.row(k) = p.transpose();
    targets(k) = a * mu(k);
  }
  for (int h = 0; h < numberOfHoles; ++h)
  {
    sites.row(nv + h) = holeCenters[h].transpose();
    targets(nv + h) = b * nu[h];
  }
  // Exact total pi despite rounding.
  targets *= Pi / targets.sum();

  // Reference problem: the conformal image with its own 2-D barycentric areas
  // (holes at their conformal size). Its continuous answer is the identity, so
  // its placement minus the conformal positions is the discretisation bias of
  // the centroid rule on this very mesh (see the .cxx header comment).
  Eigen::VectorXd referenceTargets(ns);
  referenceTargets.head(nv) = VertexAreas(sites.topRows(nv), mesh3d.F);
  for (int h = 0; h < numberOfHoles; ++h)
  {
    referenceTargets(nv + h) = Pi * holeRadii[h] * holeRadii[h];
  }
  if (!(referenceTargets.array() > 0.0).all())
  {
    return Status(StatusCode::InvalidParameter,
      "Area-preserving map: the conformal map has vertices with no 2-D area (degenerate faces)");
  }
  referenceTargets *= Pi / referenceTargets.sum();

  OMTOptions stageOptions = options;
  if (options.Progress)
  {
    stageOptions.Progress = [&options](double fraction)
    { return options.Progress(0.2 * fraction); };
  }
  OMTResult reference;
  Status status = correctCentroidBias
    ? SolveSemiDiscreteOMTOnDisk(sites, referenceTargets, stageOptions, &reference)
    : Status::Success();
  if (!status.Ok())
  {
    return Status(status.Code, "reference problem: " + status.Message);
  }
  if (options.Progress)
  {
    stageOptions.Progress = [&options](double fraction)
    { return options.Progress(0.2 + 0.8 * fraction); };
  }
  OMTResult omt;
  status = SolveSemiDiscreteOMTOnDisk(sites, targets, stageOptions, &omt);
  result->Iterations = omt.Iterations;
  result->MaxRelativeAreaError = omt.MaxRelativeAreaError;
  result->SolverSeconds = omt.Seconds + reference.Seconds;
  result->VertexMassScale = a;
  result->HoleMassScale = b;
  result->TargetAreas = targets;
  if (!status.Ok())
  {
    return status;
  }

  std::vector<int> holeOfVertex(static_cast<std::size_t>(nv), -1);
  std::vector<bool> onBoundary(static_cast<std::size_t>(nv), false);
  for (int l = 0, h = 0; l < numberOfLoops; ++l)
  {
    for (int k : loops[l])
    {
      onBoundary[k] = true;
      holeOfVertex[k] = l == exteriorLoop ? -1 : h;
    }
    h += l == exteriorLoop ? 0 : 1;
  }
  const Eigen::MatrixXd plain = PlaceOnCells(omt.Diagram, nv, loops[exteriorLoop], holeOfVertex);
  const Eigen::MatrixXd biased = correctCentroidBias
    ? PlaceOnCells(reference.Diagram, nv, loops[exteriorLoop], holeOfVertex)
    : plain;
  const std::vector<std::vector<int>> rings = VertexRings(nv, mesh3d.F);
  Eigen::MatrixXd UV(nv, 2);
  for (int k = 0; k < nv; ++k)
  {
    // J maps reference placements to actual ones around k (least squares on the 1-ring).
    Eigen::Matrix2d cross = Eigen::Matrix2d::Zero(), gram = Eigen::Matrix2d::Zero();
    for (int j : rings[k])
    {
      const Eigen::Vector2d dp = (plain.row(j) - plain.row(k)).transpose();
      const Eigen::Vector2d dq = (biased.row(j) - biased.row(k)).transpose();
      cross += dp * dq.transpose();
      gram += dq * dq.transpose();
    }
    const Eigen::Vector2d bias = (biased.row(k) - sites.row(k)).transpose();
    Eigen::Vector2d corrected = plain.row(k).transpose();
    if (correctCentroidBias && std::abs(gram.determinant()) > 1e-12 * gram.squaredNorm())
    {
      corrected -= cross * gram.inverse() * bias;
    }
    UV.row(k) = corrected.transpose();
  }
  SnapBoundary(omt.Diagram, nv, loops[exteriorLoop], holeOfVertex, UV);
  result->RepairedVertices = RepairFoldOvers(mesh3d.F, plain, onBoundary, rings, UV);
  result->UV = UV;
  ComputeAreaRatioStatistics(mesh3d.V, result->UV, mesh3d.F, result);
  result->HoleAreas.clear();
  for (int l = 0; l < numberOfLoops; ++l)
  {
    if (l != exteriorLoop)
    {
      // Inner loops run clockwise (surface on their left): negate.
      result->HoleAreas.push_back(-LoopArea(result->UV, loops[l]));
    }
  }
  result->Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status::Success();
}

} // namespace omtparam
