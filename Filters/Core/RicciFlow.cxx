// SPDX-License-Identifier: GPL-3.0-or-later
#include "RicciFlow.h"

#include "Distortion.h"
#include "IntrinsicTriangulation.h"
#include "MeshTopology.h"
#include "SparseSolver.h"

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <deque>
#include <limits>
#include <sstream>
#include <string>

namespace omtparam
{

namespace
{
/// Largest |distance to the fitted centre - radius| over planar points (the
/// numerator of the roundness measure); the fitted radius goes to `radius`.
///   P  #P by 2 points
double LargestCircleDeviation(const Eigen::MatrixXd& P, double* radius)
{
  Eigen::Vector2d center;
  FitCircle(P, center, *radius);
  double deviation = 0.0;
  for (Eigen::Index t = 0; t < P.rows(); ++t)
  {
    deviation = std::max(deviation, std::fabs((P.row(t).transpose() - center).norm() - *radius));
  }
  return deviation;
}

using Complex = std::complex<double>;

/// Angle opposite side a of a triangle with sides a, b, c (half-angle tangent
/// formula: accurate for needles too). Returns false when the triangle
/// inequality fails.
inline bool CornerAngles(double a, double b, double c, double& ta, double& tb, double& tc)
{
  const double p = a + b + c;
  const double ua = -a + b + c, ub = a - b + c, uc = a + b - c;
  if (!(ua > 0.0 && ub > 0.0 && uc > 0.0 && p > 0.0) || !std::isfinite(p))
  {
    return false;
  }
  ta = 2.0 * std::atan(std::sqrt(ub * uc / (p * ua)));
  tb = 2.0 * std::atan(std::sqrt(ua * uc / (p * ub)));
  tc = 2.0 * std::atan(std::sqrt(ua * ub / (p * uc)));
  return true;
}

/// Radius R of the circle in which chords of the given lengths subtend central
/// angles summing to 2 pi, and those angles. When one chord is longer than
/// the rest together can balance, it subtends the larger arc.
void InscribedCentralAngles(const std::vector<double>& chords, std::vector<double>& angles)
{
  const size_t m = chords.size();
  angles.assign(m, 2.0 * Pi / static_cast<double>(m));
  size_t longest = 0;
  for (size_t t = 1; t < m; ++t)
  {
    if (chords[t] > chords[longest])
    {
      longest = t;
    }
  }
  const double half = 0.5 * chords[longest];
  if (!(half > 0.0))
  {
    return;
  }
  // The angles' sum at R, and its derivative in log R
  // (d 2 asin(u) / d log R = -2 u / sqrt(1 - u^2), u = c / 2R).
  auto sumAngles = [&](double R, bool big, double* slope = nullptr)
  {
    double s = 0.0, d = 0.0;
    for (size_t t = 0; t < m; ++t)
    {
      const double u = std::min(1.0, chords[t] / (2.0 * R));
      double c = 2.0 * std::asin(u);
      double dc = u < 1.0 ? -2.0 * u / std::sqrt((1.0 - u) * (1.0 + u)) : 0.0;
      if (big && t == longest)
      {
        c = 2.0 * Pi - c;
        dc = -dc;
      }
      s += c;
      d += dc;
    }
    if (slope != nullptr)
    {
      *slope = d;
    }
    return s;
  };
  const bool big = sumAngles(half, false) < 2.0 * Pi;
  // The sum minus 2 pi, signed to be positive while R is too small (it then
  // falls with R on the bracket).
  auto excess = [&](double x, double* slope)
  {
    const double s = sumAngles(std::exp(x), big, slope) - 2.0 * Pi;
    *slope = big ? -*slope : *slope;
    return big ? -s : s;
  };
  // Bracket (lo, hi) of log R: the excess changes sign once on (half, inf).
  double lo = std::log(half), hi = std::log(half);
  double span = 1.0;
  while (true)
  {
    hi = std::log(half) + span;
    double slope = 0.0;
    if (excess(hi, &slope) < 0.0)
    {
      break;
    }
    span *= 2.0;
    if (span > 1e3)
    {
      return;
    }
  }
  // Newton's method on log R, kept inside the bracket (bisection where a
  // step would leave it): ~5 sums of the loop's arcsines instead of the ~50
  // that bisection to the same precision took (the rule targets of every
  // outer iteration of the flow call this once per loop).
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(1.0, std::fabs(hi)); ++it)
  {
    double slope = 0.0;
    const double e = excess(x, &slope);
    if (e == 0.0)
    {
      break;
    }
    const double step = e / slope;
    if (std::fabs(step) <= 1e-15 * std::max(1.0, std::fabs(x)))
    {
      break; // x is the root to rounding (a smaller step may not move it at all)
    }
    (e > 0.0 ? lo : hi) = x;
    x -= step;
    if (!(x > lo && x < hi))
    {
      x = 0.5 * (lo + hi);
    }
  }
  const double R = std::exp(x);
  for (size_t t = 0; t < m; ++t)
  {
    angles[t] = 2.0 * std::asin(std::min(1.0, chords[t] / (2.0 * R)));
    if (big && t == longest)
    {
      angles[t] = 2.0 * Pi - angles[t];
    }
  }
  // Remove the last rounding so that the angles total 2 pi exactly.
  double s = 0.0;
  for (double a : angles)
  {
    s += a;
  }
  for (double& a : angles)
  {
    a *= 2.0 * Pi / s;
  }
}

/// The solver state: an intrinsic triangulation with its discrete conformal
/// data, the conformal factors and the derived metric.
class FlowSolver
{
public:
  FlowSolver(const TriangleMesh& mesh, ConformalScheme scheme)
    : Mesh(mesh)
    , Scheme(scheme)
    , T(mesh.NumberOfVertices(), mesh.F)
  {
    this->NV = mesh.NumberOfVertices();
    this->NE = this->T.NumberOfEdges();
    this->NH = this->T.NumberOfHalfedges();
  }

  Status Initialize(const std::vector<std::vector<int>>& loops);
  bool Evaluate();
  void ComputeFaceAngles(int f);
  bool FaceJacobian(int f, double J[3][3]) const;
  double EdgeWeight(int e) const;
  int FlipToDelaunay();
  void AssembleHessian(Eigen::SparseMatrix<double>& H, bool project) const;
  void RuleTargets(Eigen::VectorXd& rule) const;
  Eigen::VectorXd BoundaryTargets() const;
  void SetBoundaryTargets(const Eigen::VectorXd& x);
  std::vector<int> BoundaryOrder; // loop vertices, loop after loop
  void FindEars(const TriangleMesh& mesh);
  /// Vertices of loop l that the inscribed-circle rule uses (ear apexes left
  /// out), as loop positions.
  std::vector<size_t> CircleVertices(size_t l) const;
  /// Length of the chord from loop position t to the next circle vertex.
  double ChordLength(size_t l, size_t t) const;
  /// Turning angle at loop position t of the loop with its ears cut off.
  double ChordTurning(size_t l, size_t t) const;
  double IntrinsicRoundness() const;
  double CurvatureError() const { return (this->K - this->Target).cwiseAbs().maxCoeff(); }
  double Merit() const { return (this->K - this->Target).squaredNorm(); }
  void ComputeLengths();
  /// The cut that opens a flat cylinder (two straight boundary loops) into a
  /// strip: the exterior loop's first half-edge points along +i, and a path of
  /// faces from the inner loop to the exterior loop crosses the half-edges in
  /// Crossing (+1 or -1: the multiple of i Period their edge vector gains).
  struct StripCut
  {
    int UpHalfedge = -1;
    double Period = 0.0;
    std::vector<signed char> Crossing; // per half-edge
  };
  bool MakeStripCut(size_t inner, size_t exterior, StripCut& cut) const;
  /// Least-squares layout of the current metric; with a cut, of the strip.
  Status Layout(
    SparseCholeskySolver& solver, Eigen::MatrixXd& X, const StripCut* cut = nullptr) const;

  double Length(int e, int i, int j) const
  {
    if (this->Scheme == ConformalScheme::CirclePacking)
    {
      const double ri = std::exp(this->U(i)), rj = std::exp(this->U(j));
      const double l2 = ri * ri + rj * rj + 2.0 * ri * rj * this->Param[static_cast<size_t>(e)];
      return l2 > 0.0 ? std::sqrt(l2) : std::numeric_limits<double>::quiet_NaN();
    }
    return this->Param[static_cast<size_t>(e)] * std::exp(0.5 * (this->U(i) + this->U(j)));
  }
  /// d l_e / d u_i for the edge e = (i, j) of current length l.
  double LengthDerivative(int e, int i, int j, double l) const
  {
    if (this->Scheme == ConformalScheme::CirclePacking)
    {
      const double ri = std::exp(this->U(i)), rj = std::exp(this->U(j));
      return (ri * ri + ri * rj * this->Param[static_cast<size_t>(e)]) / l;
    }
    return 0.5 * l;
  }

  const TriangleMesh& Mesh;
  ConformalScheme Scheme;
  IntrinsicTriangulation T;
  int NV = 0, NE = 0, NH = 0;
  std::vector<double> Param; // inversive distance (CirclePacking) or l0 (VertexScaling)
  Eigen::VectorXd U;
  Eigen::VectorXd U0;        // U of the input metric (U - U0: log of the length scale)
  std::vector<double> L;     // current edge lengths
  std::vector<double> Theta; // corner angle at the tail of each half-edge
  Eigen::VectorXd K;         // curvature (angle deficit / turning angle)
  Eigen::VectorXd Target;
  std::vector<char> Boundary;
  std::vector<std::vector<int>> Loops;
  std::vector<std::vector<int>> LoopEdges;     // edge t joins Loops[l][t] and Loops[l][t + 1]
  std::vector<std::vector<int>> LoopHalfedges; // its boundary half-edge Loops[l][t] -> [t + 1]
  std::vector<double> LoopSign;                // +1 exterior, -1 inner
  /// An ear: a boundary vertex of an inner loop whose only face is one
  /// triangle (Before, Apex, After), two of its sides being boundary edges.
  struct Ear
  {
    int Apex = -1, Before = -1, After = -1;
    int HalfedgeIn = -1;    // Before -> Apex (corner at Before)
    int HalfedgeOut = -1;   // Apex -> After (corner at Apex)
    int HalfedgeChord = -1; // After -> Before (corner at After), never flipped
    double ApexAngle = 0.0; // the 3-D corner angle at Apex, kept by the map
  };
  std::vector<Ear> Ears;
  std::vector<std::vector<int>> LoopEarAt; // per loop position: index into Ears or -1
  std::vector<char> NoFlip;                // per edge
  int Flips = 0;
};

Status FlowSolver::Initialize(const std::vector<std::vector<int>>& loops)
{
  const Eigen::MatrixXd& V = this->Mesh.V;
  this->Boundary.assign(static_cast<size_t>(this->NV), 0);
  // Outgoing boundary half-edge of every boundary vertex.
  std::vector<int> outgoing(static_cast<size_t>(this->NV), -1);
  int boundaryHalfedges = 0;
  for (int h = 0; h < this->NH; ++h)
  {
    if (this->T.Twin(h) < 0)
    {
      outgoing[static_cast<size_t>(this->T.TailVertex(h))] = h;
      ++boundaryHalfedges;
    }
  }
  this->Loops = loops;
  this->LoopEdges.assign(loops.size(), {});
  this->LoopHalfedges.assign(loops.size(), {});
  this->LoopEarAt.assign(loops.size(), {});
  this->NoFlip.assign(static_cast<size_t>(this->NE), 0);
  size_t covered = 0;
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
      const int v = loop[t], w = loop[(t + 1) % loop.size()];
      const int h = v >= 0 && v < this->NV ? outgoing[static_cast<size_t>(v)] : -1;
      if (h < 0 || this->T.TipVertex(h) != w)
      {
        return Status(StatusCode::InvalidParameter,
          "boundary loop " + std::to_string(l) +
            " does not follow the mesh boundary with the surface on its left");
      }
      this->Boundary[static_cast<size_t>(v)] = 1;
      this->LoopEdges[l].push_back(this->T.Edge(h));
      this->LoopHalfedges[l].push_back(h);
    }
    covered += loop.size();
    this->BoundaryOrder.insert(this->BoundaryOrder.end(), loop.begin(), loop.end());
    this->LoopEarAt[l].assign(loop.size(), -1);
  }
  if (static_cast<int>(covered) != boundaryHalfedges)
  {
    return Status(StatusCode::InvalidParameter,
      "the boundary loops cover " + std::to_string(covered) + " of the " +
        std::to_string(boundaryHalfedges) + " boundary edges");
  }

  // Input edge lengths.
  std::vector<double> l0(static_cast<size_t>(this->NE));
  for (int e = 0; e < this->NE; ++e)
  {
    int i, j;
    this->T.EdgeVertices(e, i, j);
    l0[static_cast<size_t>(e)] = (V.row(i) - V.row(j)).norm();
  }
  this->U = Eigen::VectorXd::Zero(this->NV);
  if (this->Scheme == ConformalScheme::VertexScaling)
  {
    this->Param = l0;
  }
  else
  {
    // Radii: smallest circumradius of the incident faces (§3.1 step 1).
    Eigen::VectorXd gamma =
      Eigen::VectorXd::Constant(this->NV, std::numeric_limits<double>::infinity());
    for (int f = 0; f < this->T.NumberOfFaces(); ++f)
    {
      const double a = l0[static_cast<size_t>(this->T.Edge(3 * f))];
      const double b = l0[static_cast<size_t>(this->T.Edge(3 * f + 1))];
      const double c = l0[static_cast<size_t>(this->T.Edge(3 * f + 2))];
      const double p = a + b + c;
      const double q = (-a + b + c) * (a - b + c) * (a + b - c) * p;
      if (!(q > 0.0))
      {
        continue;
      }
      const double R = a * b * c / std::sqrt(q); // abc / (4 area)
      for (int k = 0; k < 3; ++k)
      {
        const int v = this->T.TailVertex(3 * f + k);
        gamma(v) = std::min(gamma(v), R);
      }
    }
    for (int v = 0; v < this->NV; ++v)
    {
      if (!std::isfinite(gamma(v)))
      {
        return Status(StatusCode::NumericalFailure,
          "vertex " + std::to_string(v) +
            " has only degenerate (zero-area) faces: remove them (e.g. vtkCleanPolyData)");
      }
      this->U(v) = std::log(gamma(v));
    }
    this->Param.resize(static_cast<size_t>(this->NE));
    for (int e = 0; e < this->NE; ++e)
    {
      int i, j;
      this->T.EdgeVertices(e, i, j);
      const double ri = gamma(i), rj = gamma(j), l = l0[static_cast<size_t>(e)];
      this->Param[static_cast<size_t>(e)] = (l * l - ri * ri - rj * rj) / (2.0 * ri * rj);
    }
  }
  this->U0 = this->U;
  this->L.assign(static_cast<size_t>(this->NE), 0.0);
  this->Theta.assign(static_cast<size_t>(this->NH), 0.0);
  this->K = Eigen::VectorXd::Zero(this->NV);
  this->Target = Eigen::VectorXd::Zero(this->NV);
  if (!this->Evaluate())
  {
    int degenerate = 0;
    for (int f = 0; f < this->T.NumberOfFaces(); ++f)
    {
      double ta, tb, tc;
      if (!CornerAngles(this->L[static_cast<size_t>(this->T.Edge(3 * f + 1))],
            this->L[static_cast<size_t>(this->T.Edge(3 * f + 2))],
            this->L[static_cast<size_t>(this->T.Edge(3 * f))], ta, tb, tc))
      {
        ++degenerate;
      }
    }
    return Status(StatusCode::NumericalFailure,
      std::to_string(degenerate) +
        " degenerate (zero-area) faces: remove them first (e.g. vtkCleanPolyData with a "
        "tolerance)");
  }
  return Status::Success();
}

void FlowSolver::ComputeLengths()
{
  for (int e = 0; e < this->NE; ++e)
  {
    int i, j;
    this->T.EdgeVertices(e, i, j);
    this->L[static_cast<size_t>(e)] = this->Length(e, i, j);
  }
}

// Corner c of face f is the tail of half-edge 3f + c; the side opposite it is
// the half-edge 3f + (c + 1) % 3.
void FlowSolver::ComputeFaceAngles(int f)
{
  const double l0 = this->L[static_cast<size_t>(this->T.Edge(3 * f))];
  const double l1 = this->L[static_cast<size_t>(this->T.Edge(3 * f + 1))];
  const double l2 = this->L[static_cast<size_t>(this->T.Edge(3 * f + 2))];
  double t0 = 0, t1 = 0, t2 = 0;
  if (!CornerAngles(l1, l2, l0, t0, t1, t2))
  {
    t0 = t1 = t2 = std::numeric_limits<double>::quiet_NaN();
  }
  this->Theta[static_cast<size_t>(3 * f)] = t0;
  this->Theta[static_cast<size_t>(3 * f + 1)] = t1;
  this->Theta[static_cast<size_t>(3 * f + 2)] = t2;
}

bool FlowSolver::Evaluate()
{
  this->ComputeLengths();
  const int nf = this->T.NumberOfFaces();
  bool valid = true;
  for (int f = 0; f < nf; ++f)
  {
    this->ComputeFaceAngles(f);
    valid = valid && std::isfinite(this->Theta[static_cast<size_t>(3 * f)]);
  }
  if (!valid)
  {
    return false;
  }
  for (int v = 0; v < this->NV; ++v)
  {
    this->K(v) = this->Boundary[static_cast<size_t>(v)] ? Pi : 2.0 * Pi;
  }
  for (int h = 0; h < this->NH; ++h)
  {
    this->K(this->T.TailVertex(h)) -= this->Theta[static_cast<size_t>(h)];
  }
  return true;
}

// J[c][x] = d theta_c / d u_x for the corners of face f, from
// d theta_c = l_c / (2 A) (d l_c - cos theta_{c+2} d l_{c+1} - cos theta_{c+1} d l_{c+2}),
// l_c being the side opposite corner c.
bool FlowSolver::FaceJacobian(int f, double J[3][3]) const
{
  int v[3];
  int e[3];
  double l[3], th[3];
  for (int c = 0; c < 3; ++c)
  {
    v[c] = this->T.TailVertex(3 * f + c);
    e[c] = this->T.Edge(3 * f + (c + 1) % 3); // side opposite corner c
    th[c] = this->Theta[static_cast<size_t>(3 * f + c)];
  }
  for (int c = 0; c < 3; ++c)
  {
    l[c] = this->L[static_cast<size_t>(e[c])];
  }
  const double area = 0.5 * l[1] * l[2] * std::sin(th[0]);
  if (!(area > 0.0))
  {
    return false;
  }
  // N[s][x] = d l_s / d u_x: side s joins corners s+1 and s+2.
  double N[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
  for (int s = 0; s < 3; ++s)
  {
    const int a = (s + 1) % 3, b = (s + 2) % 3;
    N[s][a] = this->LengthDerivative(e[s], v[a], v[b], l[s]);
    N[s][b] = this->LengthDerivative(e[s], v[b], v[a], l[s]);
  }
  for (int c = 0; c < 3; ++c)
  {
    const double g = l[c] / (2.0 * area);
    const double m0 = g, m1 = -g * std::cos(th[(c + 2) % 3]), m2 = -g * std::cos(th[(c + 1) % 3]);
    for (int x = 0; x < 3; ++x)
    {
      J[c][x] = m0 * N[c][x] + m1 * N[(c + 1) % 3][x] + m2 * N[(c + 2) % 3][x];
    }
  }
  // Symmetric in theory (the energy exists); symmetrise the rounding.
  for (int a = 0; a < 3; ++a)
  {
    for (int b = a + 1; b < 3; ++b)
    {
      const double s = 0.5 * (J[a][b] + J[b][a]);
      J[a][b] = J[b][a] = s;
    }
  }
  return true;
}

// Weight -dK_i/du_j of edge e = (i, j): the power-dual-edge ratio |e*| / |e|
// of eq. 7 (cotangent weight for vertex scaling). Negative = not (power-)Delaunay.
double FlowSolver::EdgeWeight(int e) const
{
  double w = 0.0;
  const int h = this->T.EdgeHalfedgeOf(e);
  for (int side = 0; side < 2; ++side)
  {
    const int g = side == 0 ? h : this->T.Twin(h);
    if (g < 0)
    {
      continue;
    }
    double J[3][3];
    if (!this->FaceJacobian(IntrinsicTriangulation::Face(g), J))
    {
      return std::numeric_limits<double>::quiet_NaN();
    }
    const int c = g % 3, d = (g + 1) % 3; // corners at the ends of g
    w += J[c][d];
  }
  return w;
}

int FlowSolver::FlipToDelaunay()
{
  std::deque<int> queue;
  std::vector<char> queued(static_cast<size_t>(this->NE), 0);
  for (int e = 0; e < this->NE; ++e)
  {
    if (!this->T.IsBoundaryEdge(e))
    {
      queue.push_back(e);
      queued[static_cast<size_t>(e)] = 1;
    }
  }
  int flips = 0;
  const long long cap = 20LL * this->NE + 1000;
  while (!queue.empty() && flips < cap)
  {
    const int e = queue.front();
    queue.pop_front();
    queued[static_cast<size_t>(e)] = 0;
    const int h = this->T.EdgeHalfedgeOf(e);
    const int t = this->T.Twin(h);
    if (t < 0 || this->NoFlip[static_cast<size_t>(e)])
    {
      continue;
    }
    const int h1 = IntrinsicTriangulation::Next(h), h2 = IntrinsicTriangulation::Prev(h);
    const int t1 = IntrinsicTriangulation::Next(t), t2 = IntrinsicTriangulation::Prev(t);
    const int k = this->T.TailVertex(h2), l = this->T.TailVertex(t2);
    if (k == l)
    {
      continue;
    }
    const double lij = this->L[static_cast<size_t>(e)];
    const double ljk = this->L[static_cast<size_t>(this->T.Edge(h1))];
    const double lki = this->L[static_cast<size_t>(this->T.Edge(h2))];
    const double lil = this->L[static_cast<size_t>(this->T.Edge(t1))];
    const double llj = this->L[static_cast<size_t>(this->T.Edge(t2))];
    double newLength = 0.0;
    if (this->Scheme == ConformalScheme::VertexScaling)
    {
      // Delaunay test valid for any Penner lengths (cos alpha + cos beta >= 0 on
      // Euclidean triangles), Ptolemy update of the flipped edge.
      const double c0 = (ljk * ljk + lki * lki - lij * lij) / (ljk * lki);
      const double c1 = (lil * lil + llj * llj - lij * lij) / (lil * llj);
      if (!(c0 + c1 < -1e-12))
      {
        continue;
      }
      newLength = (lki * llj + ljk * lil) / lij;
      if (!this->T.Flip(e))
      {
        continue;
      }
      this->Param[static_cast<size_t>(e)] = newLength * std::exp(-0.5 * (this->U(k) + this->U(l)));
    }
    else
    {
      const double w = this->EdgeWeight(e);
      if (!(w < -1e-12 * (1.0 + std::fabs(w))))
      {
        continue;
      }
      // Only a convex quadrilateral can be flipped.
      const double ai = this->Theta[static_cast<size_t>(h)] + this->Theta[static_cast<size_t>(t1)];
      const double aj = this->Theta[static_cast<size_t>(h1)] + this->Theta[static_cast<size_t>(t)];
      if (!(ai < Pi - 1e-9 && aj < Pi - 1e-9))
      {
        continue;
      }
      const double l2 = lki * lki + lil * lil - 2.0 * lki * lil * std::cos(ai);
      newLength = std::sqrt(std::max(l2, 0.0));
      if (!this->T.Flip(e))
      {
        continue;
      }
      const double rk = std::exp(this->U(k)), rl = std::exp(this->U(l));
      this->Param[static_cast<size_t>(e)] =
        (newLength * newLength - rk * rk - rl * rl) / (2.0 * rk * rl);
      newLength = this->Length(e, k, l);
    }
    this->L[static_cast<size_t>(e)] = newLength;
    ++flips;
    const int hn = this->T.EdgeHalfedgeOf(e);
    const int tn = this->T.Twin(hn);
    this->ComputeFaceAngles(IntrinsicTriangulation::Face(hn));
    this->ComputeFaceAngles(IntrinsicTriangulation::Face(tn));
    for (int g : { IntrinsicTriangulation::Next(hn), IntrinsicTriangulation::Prev(hn),
           IntrinsicTriangulation::Next(tn), IntrinsicTriangulation::Prev(tn) })
    {
      const int eg = this->T.Edge(g);
      if (!queued[static_cast<size_t>(eg)] && !this->T.IsBoundaryEdge(eg))
      {
        queued[static_cast<size_t>(eg)] = 1;
        queue.push_back(eg);
      }
    }
  }
  this->Flips += flips;
  return flips;
}

// H = dK/du, lower triangle. The entry of edge (i, j) is -w_ij, the diagonal
// the sum of the weights (eq. 7).
void FlowSolver::AssembleHessian(Eigen::SparseMatrix<double>& H, bool project) const
{
  // The faces' entries are summed per edge and per vertex first, then given
  // as one triplet each: a third of the six per face, which setFromTriplets
  // had to sort and sum (perf: a third of each assembly on amoeba_annulus'
  // 14k faces; its stage 1 0.125 -> 0.115-0.125 s). Entry (a, b) of a face
  // is that of its edge opposite the third corner; an edge keeps its own
  // entry even where another edge joins the same two vertices (the intrinsic
  // triangulation may have such), and setFromTriplets sums the two.
  const int nf = this->T.NumberOfFaces();
  std::vector<double> edgeValue(static_cast<size_t>(this->NE), 0.0);
  std::vector<int> edgeRow(static_cast<size_t>(this->NE), -1), edgeColumn(edgeRow);
  std::vector<double> diagonal(static_cast<size_t>(this->NV), 0.0);
  for (int f = 0; f < nf; ++f)
  {
    double J[3][3];
    if (!this->FaceJacobian(f, J))
    {
      continue;
    }
    int v[3];
    int e[3]; // e[c]: the edge opposite corner c
    for (int c = 0; c < 3; ++c)
    {
      v[c] = this->T.TailVertex(3 * f + c);
      e[c] = this->T.Edge(3 * f + (c + 1) % 3);
    }
    if (project)
    {
      // Per-triangle projection onto the positive semi-definite cone
      // (projected Newton): -J with negative eigenvalues clamped to zero.
      Eigen::Matrix3d M;
      for (int a = 0; a < 3; ++a)
      {
        for (int b = 0; b < 3; ++b)
        {
          M(a, b) = -J[a][b];
        }
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
      eig.computeDirect(M);
      if (eig.eigenvalues().minCoeff() < 0.0)
      {
        const Eigen::Vector3d lambda = eig.eigenvalues().cwiseMax(0.0);
        M = eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
        for (int a = 0; a < 3; ++a)
        {
          for (int b = 0; b < 3; ++b)
          {
            J[a][b] = -M(a, b);
          }
        }
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      diagonal[static_cast<size_t>(v[a])] -= J[a][a];
      for (int b = a + 1; b < 3; ++b)
      {
        const size_t edge = static_cast<size_t>(e[3 - a - b]);
        edgeValue[edge] -= J[a][b];
        edgeRow[edge] = std::max(v[a], v[b]);
        edgeColumn[edge] = std::min(v[a], v[b]);
      }
    }
  }
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(this->NE + this->NV));
  for (int i = 0; i < this->NV; ++i)
  {
    entries.emplace_back(i, i, diagonal[static_cast<size_t>(i)]);
  }
  for (size_t edge = 0; edge < edgeValue.size(); ++edge)
  {
    if (edgeRow[edge] >= 0)
    {
      entries.emplace_back(edgeRow[edge], edgeColumn[edge], edgeValue[edge]);
    }
  }
  H.resize(this->NV, this->NV);
  H.setFromTriplets(entries.begin(), entries.end());
}

// Ears of the inner loops. With all three of its vertices on the hole's
// circle an ear triangle is inverted (the loop runs clockwise round the hole),
// so the rule treats the ear's two boundary edges as one chord, its interior
// edge: the circle passes through the other loop vertices and the apex lies
// off it, inside the hole, with the ear keeping its 3-D apex angle. Exterior
// ears are left alone (on the unit circle they are counter-clockwise).
void FlowSolver::FindEars(const TriangleMesh& mesh)
{
  for (size_t l = 0; l < this->Loops.size(); ++l)
  {
    if (this->LoopSign[l] > 0.0)
    {
      continue;
    }
    const size_t m = this->Loops[l].size();
    std::vector<Ear> found;
    std::vector<size_t> positions;
    for (size_t t = 0; t < m; ++t)
    {
      const int hOut = this->LoopHalfedges[l][t];
      const int hIn = this->LoopHalfedges[l][(t + m - 1) % m];
      if (IntrinsicTriangulation::Face(hOut) != IntrinsicTriangulation::Face(hIn))
      {
        continue;
      }
      Ear ear;
      ear.Apex = this->Loops[l][t];
      ear.Before = this->Loops[l][(t + m - 1) % m];
      ear.After = this->Loops[l][(t + 1) % m];
      ear.HalfedgeIn = hIn;
      ear.HalfedgeOut = hOut;
      ear.HalfedgeChord = IntrinsicTriangulation::Next(hOut);
      if (this->T.Twin(ear.HalfedgeChord) < 0)
      {
        continue; // a lone triangle: nothing to cut off
      }
      const Eigen::VectorXd p = mesh.V.row(ear.Apex).transpose();
      const Eigen::VectorXd u = mesh.V.row(ear.Before).transpose() - p;
      const Eigen::VectorXd w = mesh.V.row(ear.After).transpose() - p;
      const double cross =
        std::sqrt(std::max(0.0, u.squaredNorm() * w.squaredNorm() - u.dot(w) * u.dot(w)));
      ear.ApexAngle = std::atan2(cross, u.dot(w));
      if (!(ear.ApexAngle > 0.0 && ear.ApexAngle < Pi))
      {
        continue; // degenerate: Initialize refuses such a face anyway
      }
      found.push_back(ear);
      positions.push_back(t);
    }
    // Two neighbouring ears would be one lone triangle; the cut loop needs 3 vertices.
    if (found.empty() || m - found.size() < 3)
    {
      continue;
    }
    for (size_t k = 0; k < found.size(); ++k)
    {
      this->LoopEarAt[l][positions[k]] = static_cast<int>(this->Ears.size());
      this->NoFlip[static_cast<size_t>(this->T.Edge(found[k].HalfedgeChord))] = 1;
      this->Ears.push_back(found[k]);
    }
  }
}

std::vector<size_t> FlowSolver::CircleVertices(size_t l) const
{
  std::vector<size_t> keep;
  for (size_t t = 0; t < this->Loops[l].size(); ++t)
  {
    if (this->LoopEarAt[l][t] < 0)
    {
      keep.push_back(t);
    }
  }
  return keep;
}

double FlowSolver::ChordLength(size_t l, size_t t) const
{
  const size_t m = this->Loops[l].size();
  const int ear = this->LoopEarAt[l][(t + 1) % m];
  const int e = ear >= 0 ? this->T.Edge(this->Ears[static_cast<size_t>(ear)].HalfedgeChord)
                         : this->LoopEdges[l][t];
  return this->L[static_cast<size_t>(e)];
}

double FlowSolver::ChordTurning(size_t l, size_t t) const
{
  const size_t m = this->Loops[l].size();
  double k = this->K(this->Loops[l][t]);
  const int next = this->LoopEarAt[l][(t + 1) % m], previous = this->LoopEarAt[l][(t + m - 1) % m];
  if (next >= 0)
  {
    k += this->Theta[static_cast<size_t>(this->Ears[static_cast<size_t>(next)].HalfedgeIn)];
  }
  if (previous >= 0)
  {
    k += this->Theta[static_cast<size_t>(this->Ears[static_cast<size_t>(previous)].HalfedgeChord)];
  }
  return k;
}

// The targets of the inscribed-polygon rule for the current boundary lengths,
// in BoundaryOrder. On a loop with ears the polygon is the loop with its ears
// cut off: an ear's apex gets the turning angle pi - (3-D apex angle), its
// neighbours the rule's turning angle less their (current) corner angle in
// the ear, scaled so that the ear's three angles total pi. Every loop's
// targets still total +-2 pi.
void FlowSolver::RuleTargets(Eigen::VectorXd& rule) const
{
  rule.resize(static_cast<Eigen::Index>(this->BoundaryOrder.size()));
  std::vector<double> chords, angles;
  Eigen::Index offset = 0;
  for (size_t l = 0; l < this->Loops.size(); ++l)
  {
    const size_t m = this->Loops[l].size();
    const std::vector<size_t> keep = this->CircleVertices(l);
    const size_t n = keep.size();
    chords.resize(n);
    for (size_t k = 0; k < n; ++k)
    {
      chords[k] = this->ChordLength(l, keep[k]);
    }
    InscribedCentralAngles(chords, angles);
    for (size_t k = 0; k < n; ++k)
    {
      rule(offset + static_cast<Eigen::Index>(keep[k])) =
        this->LoopSign[l] * 0.5 * (angles[(k + n - 1) % n] + angles[k]);
    }
    for (size_t t = 0; t < m; ++t)
    {
      const int index = this->LoopEarAt[l][t];
      if (index < 0)
      {
        continue;
      }
      const Ear& ear = this->Ears[static_cast<size_t>(index)];
      const double rest = Pi - ear.ApexAngle;
      double before = this->Theta[static_cast<size_t>(ear.HalfedgeIn)];
      double after = this->Theta[static_cast<size_t>(ear.HalfedgeChord)];
      const double sum = before + after;
      if (std::isfinite(sum) && sum > 0.0)
      {
        before *= rest / sum;
        after *= rest / sum;
      }
      else
      {
        before = after = 0.5 * rest;
      }
      rule(offset + static_cast<Eigen::Index>(t)) = rest;
      rule(offset + static_cast<Eigen::Index>((t + m - 1) % m)) -= before;
      rule(offset + static_cast<Eigen::Index>((t + 1) % m)) -= after;
    }
    offset += static_cast<Eigen::Index>(m);
  }
}

Eigen::VectorXd FlowSolver::BoundaryTargets() const
{
  Eigen::VectorXd x(static_cast<Eigen::Index>(this->BoundaryOrder.size()));
  for (size_t b = 0; b < this->BoundaryOrder.size(); ++b)
  {
    x(static_cast<Eigen::Index>(b)) = this->Target(this->BoundaryOrder[b]);
  }
  return x;
}

void FlowSolver::SetBoundaryTargets(const Eigen::VectorXd& x)
{
  for (size_t b = 0; b < this->BoundaryOrder.size(); ++b)
  {
    this->Target(this->BoundaryOrder[b]) = x(static_cast<Eigen::Index>(b));
  }
}

// Develops each boundary loop (its ears cut off) from its edge lengths and
// turning angles (no layout of the interior needed) and measures how far it is
// from its fitted circle.
double FlowSolver::IntrinsicRoundness() const
{
  double worst = 0.0;
  for (size_t l = 0; l < this->Loops.size(); ++l)
  {
    const std::vector<size_t> keep = this->CircleVertices(l);
    const size_t n = keep.size();
    Eigen::MatrixXd P(static_cast<Eigen::Index>(n), 2);
    Complex p(0.0, 0.0), dir(1.0, 0.0);
    double heading = 0.0;
    for (size_t k = 0; k < n; ++k)
    {
      P(static_cast<Eigen::Index>(k), 0) = p.real();
      P(static_cast<Eigen::Index>(k), 1) = p.imag();
      p += this->ChordLength(l, keep[k]) * dir;
      heading += this->ChordTurning(l, keep[(k + 1) % n]);
      dir = std::polar(1.0, heading);
    }
    double radius;
    double r = LargestCircleDeviation(P, &radius);
    // Closing gap of the developed polygon counts too.
    r = std::max(r, std::abs(p));
    worst = std::max(worst, r / radius);
  }
  return worst;
}

// The faces form a path from a face on the inner loop to a face on the
// exterior loop (breadth-first over interior edges). Along it the angle
// coordinate jumps by the period: +1 on the inner loop's boundary half-edge of
// the first face (the inner loop runs along -i in the strip), -1 / +1 on the
// two half-edges of every interior edge the path crosses, -1 on the exterior
// boundary half-edge of the last face, so the sum round every face is 0.
bool FlowSolver::MakeStripCut(size_t inner, size_t exterior, StripCut& cut) const
{
  const int nf = this->T.NumberOfFaces();
  std::vector<int> parent(static_cast<size_t>(nf), -2); // half-edge we came through
  std::vector<int> startHalfedge(static_cast<size_t>(nf), -1);
  std::vector<int> exteriorHalfedge(static_cast<size_t>(nf), -1);
  std::deque<int> queue;
  for (int e : this->LoopEdges[inner])
  {
    const int h = this->T.EdgeHalfedgeOf(e);
    const int f = IntrinsicTriangulation::Face(h);
    if (parent[static_cast<size_t>(f)] == -2)
    {
      parent[static_cast<size_t>(f)] = -1;
      startHalfedge[static_cast<size_t>(f)] = h;
      queue.push_back(f);
    }
  }
  for (int e : this->LoopEdges[exterior])
  {
    const int h = this->T.EdgeHalfedgeOf(e);
    exteriorHalfedge[static_cast<size_t>(IntrinsicTriangulation::Face(h))] = h;
  }
  int last = -1;
  while (!queue.empty() && last < 0)
  {
    const int f = queue.front();
    queue.pop_front();
    if (exteriorHalfedge[static_cast<size_t>(f)] >= 0)
    {
      last = f;
      break;
    }
    for (int c = 0; c < 3; ++c)
    {
      const int t = this->T.Twin(3 * f + c);
      if (t >= 0 && parent[static_cast<size_t>(IntrinsicTriangulation::Face(t))] == -2)
      {
        parent[static_cast<size_t>(IntrinsicTriangulation::Face(t))] = 3 * f + c;
        queue.push_back(IntrinsicTriangulation::Face(t));
      }
    }
  }
  if (last < 0)
  {
    return false;
  }
  cut.Crossing.assign(static_cast<size_t>(this->NH), 0);
  cut.Crossing[static_cast<size_t>(exteriorHalfedge[static_cast<size_t>(last)])] = -1;
  int f = last;
  while (parent[static_cast<size_t>(f)] >= 0)
  {
    const int h = parent[static_cast<size_t>(f)];
    cut.Crossing[static_cast<size_t>(h)] = -1;
    cut.Crossing[static_cast<size_t>(this->T.Twin(h))] = 1;
    f = IntrinsicTriangulation::Face(h);
  }
  cut.Crossing[static_cast<size_t>(startHalfedge[static_cast<size_t>(f)])] += 1;
  cut.UpHalfedge = this->T.EdgeHalfedgeOf(this->LoopEdges[exterior].front());
  cut.Period = 0.0;
  for (int e : this->LoopEdges[exterior])
  {
    cut.Period += this->L[static_cast<size_t>(e)];
  }
  return true;
}

Status FlowSolver::Layout(
  SparseCholeskySolver& solver, Eigen::MatrixXd& X, const StripCut* cut) const
{
  const int nf = this->T.NumberOfFaces();
  // Direction (unit complex) of the first half-edge of every face, by a
  // breadth-first walk; the directions of the other half-edges follow from the
  // corner angles.
  std::vector<Complex> dir(static_cast<size_t>(nf), Complex(0.0, 0.0));
  std::vector<char> seen(static_cast<size_t>(nf), 0);
  auto halfedgeDirection = [&](int h)
  {
    const int f = h / 3, s = h % 3;
    double turn = 0.0;
    for (int q = 1; q <= s; ++q)
    {
      turn += Pi - this->Theta[static_cast<size_t>(3 * f + q)];
    }
    return dir[static_cast<size_t>(f)] * std::polar(1.0, turn);
  };
  std::deque<int> queue;
  dir[0] = Complex(1.0, 0.0);
  seen[0] = 1;
  queue.push_back(0);
  while (!queue.empty())
  {
    const int f = queue.front();
    queue.pop_front();
    for (int s = 0; s < 3; ++s)
    {
      const int h = 3 * f + s;
      const int t = this->T.Twin(h);
      if (t < 0 || seen[static_cast<size_t>(t / 3)])
      {
        continue;
      }
      const int g = t / 3;
      // Direction of t is minus that of h; back out the first half-edge of g.
      dir[static_cast<size_t>(g)] = Complex(1.0, 0.0);
      const Complex rel = halfedgeDirection(t); // relative to dir[g] = 1
      dir[static_cast<size_t>(g)] = -halfedgeDirection(h) / rel;
      dir[static_cast<size_t>(g)] /= std::abs(dir[static_cast<size_t>(g)]);
      seen[static_cast<size_t>(g)] = 1;
      queue.push_back(g);
    }
  }
  if (cut)
  {
    // Strip frame: the exterior loop runs along +i.
    const Complex up = halfedgeDirection(cut->UpHalfedge);
    const Complex r = Complex(0.0, 1.0) / up * std::abs(up);
    for (Complex& d : dir)
    {
      d *= r;
    }
  }
  // Least squares: sum over half-edges h = (i -> j) of |x_j - x_i - v_h|^2.
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(2 * this->NH));
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(this->NV, 2);
  for (int h = 0; h < this->NH; ++h)
  {
    const double l = this->L[static_cast<size_t>(this->T.Edge(h))];
    Complex v = l * halfedgeDirection(h);
    if (cut)
    {
      v += Complex(0.0, cut->Period * cut->Crossing[static_cast<size_t>(h)]);
    }
    // Uniform weights: the data are consistent up to the curvature residual,
    // and lengths can span many orders of magnitude (weights 1 / l^2 would make
    // the system hopelessly ill-conditioned).
    const double w = 1.0;
    const int i = this->T.TailVertex(h), j = this->T.TipVertex(h);
    entries.emplace_back(i, i, w);
    entries.emplace_back(j, j, w);
    entries.emplace_back(std::max(i, j), std::min(i, j), -w);
    b(j, 0) += w * v.real();
    b(j, 1) += w * v.imag();
    b(i, 0) -= w * v.real();
    b(i, 1) -= w * v.imag();
  }
  Eigen::SparseMatrix<double> A(this->NV, this->NV);
  A.setFromTriplets(entries.begin(), entries.end());
  Status status = solver.Factorize(A);
  if (!status.Ok())
  {
    return status;
  }
  X = solver.Solve(b);
  // Iterative refinement: the lengths may span many orders of magnitude.
  for (int it = 0; it < 2; ++it)
  {
    const Eigen::MatrixXd r = b - A.selfadjointView<Eigen::Lower>() * X;
    X += solver.Solve(r);
  }
  return Status::Success();
}

/// Disk automorphism z -> (z - a) / (1 - conj(a) z) applied to every row.
void ApplyDiskAutomorphism(Eigen::MatrixXd& X, Complex a)
{
  for (Eigen::Index i = 0; i < X.rows(); ++i)
  {
    const Complex z(X(i, 0), X(i, 1));
    const Complex w = (z - a) / (1.0 - std::conj(a) * z);
    X(i, 0) = w.real();
    X(i, 1) = w.imag();
  }
}

/// Moves the weighted centroid of the points to the origin by disk automorphisms.
void CenterByDiskAutomorphism(Eigen::MatrixXd& X, const Eigen::VectorXd& weights)
{
  const double total = weights.sum();
  for (int it = 0; it < 100; ++it)
  {
    Complex c(0.0, 0.0), m2(0.0, 0.0);
    for (Eigen::Index i = 0; i < X.rows(); ++i)
    {
      const Complex z(X(i, 0), X(i, 1));
      c += weights(i) * z;
      m2 += weights(i) * z * z;
    }
    c /= total;
    m2 /= total;
    if (std::abs(c) < 1e-15)
    {
      break;
    }
    // Centroid after phi_a is about c - a + conj(a) m2: solve a - m2 conj(a) = c.
    // Writing a = x + i y gives a real 2 by 2 system.
    Eigen::Matrix2d M;
    M << 1.0 - m2.real(), -m2.imag(), -m2.imag(), 1.0 + m2.real();
    Eigen::Vector2d rhs(c.real(), c.imag());
    Eigen::Vector2d xy = M.fullPivLu().solve(rhs);
    Complex a(xy(0), xy(1));
    if (!std::isfinite(std::abs(a)))
    {
      a = c;
    }
    const double limit = 0.5;
    if (std::abs(a) > limit)
    {
      a *= limit / std::abs(a);
    }
    ApplyDiskAutomorphism(X, a);
  }
}

/// Anderson (type II) step for the fixed point x = G(x) from the history
/// x_0..x_k, G(x_0)..G(x_k): x_{k+1} = G(x_k) - dG gamma, gamma minimising
/// |f_k - dF gamma| with f = G(x) - x. The weights of the combination sum to
/// one, so every loop keeps its total turning. Falls back to G(x_k) when the
/// combination would ask for turning angles beyond +-pi/2 (or, where the rule
/// itself asks for more, as at ears, beyond the rule's angle + 0.25).
Eigen::VectorXd AndersonStep(
  const std::vector<Eigen::VectorXd>& X, const std::vector<Eigen::VectorXd>& G)
{
  const int k = static_cast<int>(X.size()) - 1;
  const Eigen::VectorXd fk = G[static_cast<size_t>(k)] - X[static_cast<size_t>(k)];
  if (k == 0)
  {
    return G[0];
  }
  Eigen::MatrixXd dF(fk.size(), k), dG(fk.size(), k);
  for (int q = 0; q < k; ++q)
  {
    const Eigen::VectorXd f0 = G[static_cast<size_t>(q)] - X[static_cast<size_t>(q)];
    const Eigen::VectorXd f1 = G[static_cast<size_t>(q + 1)] - X[static_cast<size_t>(q + 1)];
    dF.col(q) = f1 - f0;
    dG.col(q) = G[static_cast<size_t>(q + 1)] - G[static_cast<size_t>(q)];
  }
  const Eigen::VectorXd gamma = dF.colPivHouseholderQr().solve(fk);
  Eigen::VectorXd next = G[static_cast<size_t>(k)] - dG * gamma;
  if (!next.allFinite())
  {
    return G[static_cast<size_t>(k)];
  }
  for (Eigen::Index i = 0; i < next.size(); ++i)
  {
    // Ear apexes and their neighbours have large targets of their own.
    const double limit = std::max(0.5 * Pi, std::fabs(G[static_cast<size_t>(k)](i)) + 0.25);
    if (std::fabs(next(i)) > limit)
    {
      return G[static_cast<size_t>(k)];
    }
  }
  return next;
}

/// Interior of a planar map replaced by the harmonic map of the 3-D mesh
/// (cotangent weights) with the boundary vertices held in place: for a fixed
/// boundary this is the least-squares conformal map (Dirichlet energy minus
/// the image area, which the boundary fixes). It reproduces linear maps
/// exactly, so a planar input laid out by a similarity stays unchanged.
///   V  #V by 3, F  #F by 3, boundary  #V flags of the held vertices
///   X  #V by 2 positions, interior rows replaced on success
///   returns Ok, or NumericalFailure when the cotangent Laplacian of the
///   interior is not positive definite (X untouched)
Status SolveHarmonicInterior(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
  const std::vector<bool>& boundary, Eigen::MatrixXd& X)
{
  const Eigen::Index n = X.rows();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(F.rows()) * 12);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      // Corner c is opposite the edge (i, j).
      const int k = F(f, c), i = F(f, (c + 1) % 3), j = F(f, (c + 2) % 3);
      const Eigen::Vector3d a = (V.row(i) - V.row(k)).transpose();
      const Eigen::Vector3d b = (V.row(j) - V.row(k)).transpose();
      const double sine = a.cross(b).norm();
      if (!(sine > 0.0))
      {
        continue; // a face without area has no angle to keep
      }
      const double w = 0.5 * a.dot(b) / sine;
      entries.emplace_back(i, j, -w);
      entries.emplace_back(j, i, -w);
      entries.emplace_back(i, i, w);
      entries.emplace_back(j, j, w);
    }
  }
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(entries.begin(), entries.end());
  std::vector<int> held;
  Eigen::MatrixXd fixedPart = Eigen::MatrixXd::Zero(n, 2);
  for (Eigen::Index v = 0; v < n; ++v)
  {
    if (boundary[static_cast<std::size_t>(v)])
    {
      held.push_back(static_cast<int>(v));
      fixedPart.row(v) = X.row(v);
    }
  }
  SparseCholeskySolver solver;
  solver.SetPinned(held);
  const Status status = solver.Factorize(L);
  if (!status.Ok())
  {
    return status;
  }
  // L (fixed + free) = 0 on the interior rows.
  const Eigen::MatrixXd freePart = solver.Solve(-(L * fixedPart));
  if (!freePart.allFinite())
  {
    return Status(StatusCode::NumericalFailure, "harmonic interior: non-finite solution");
  }
  X = fixedPart + freePart;
  return Status::Success();
}

/// Inexact outer iterations. Each boundary update is made once Newton has
/// brought the curvature error below InexactInnerTolerance times the last
/// update's change of the boundary targets (their largest, in radians), and
/// the first one below FirstInnerTolerance times the initial error, instead of
/// at the tolerance every time: the targets the flow converges to are the
/// same, at 2.3-2.7x fewer Newton steps on the real meshes (amoeba_annulus
/// 53 -> 20, hand_disk 37 -> 13) with the same outer iterations, roundness and
/// angle error (Documentation/AlgorithmNotes-RicciFlow.md).
constexpr double InexactInnerTolerance = 0.1;
constexpr double FirstInnerTolerance = 0.01;

/// Counters of one or more flow runs (RunFlow adds to them).
struct FlowCounters
{
  int NewtonIterations = 0;
  int Factorizations = 0;
  int OuterIterations = 0;
  double CurvatureError = 0.0;
};

/// Newton's method on the solver's current targets; with roundLoops, also the
/// outer iterations of the inscribed-circle rule until every loop is round
/// (RicciFlowOptions::RoundnessTolerance), otherwise the targets stay as they
/// are. The solver must be initialised, its targets set and its triangulation
/// evaluated; `cholesky` has the gauge pinned.
///   progress  called with the fraction of this run done; false aborts
Status RunFlow(FlowSolver& solver, const RicciFlowOptions& options, bool roundLoops,
  SparseCholeskySolver& cholesky, FlowCounters& run,
  const std::function<bool(double, const char*)>& progress)
{
  Status status;
  // Outer iterations: x = boundary targets, G(x) = rule targets after Newton
  // converged for x. Anderson acceleration of this fixed-point iteration (the
  // plain iteration is slow, and on annuli it oscillates in the mode that
  // moves a hole).
  const int history = 6;
  std::vector<Eigen::VectorXd> historyX, historyG;

  Eigen::SparseMatrix<double> H;
  const double tol = options.CurvatureTolerance;
  const double initialError = std::max(solver.CurvatureError(), 10.0 * tol);
  int newton = 0, outer = 0, factorizations = 0;
  bool needFactorization = true;
  double checkpointMerit = std::numeric_limits<double>::infinity();
  int checkpointStep = 0;
  bool projected = false;
  bool flippedForValidity = false;
  double error = solver.CurvatureError();
  bool converged = false;
  // The curvature error at which the next boundary update is made: the
  // targets are only solved to the tolerance once they have stopped moving.
  double innerTolerance = roundLoops ? std::max(tol, FirstInnerTolerance * initialError) : tol;
  auto fill = [&]()
  {
    run.NewtonIterations += newton;
    run.Factorizations += factorizations;
    run.OuterIterations += outer;
    run.CurvatureError = error;
  };
  while (true)
  {
    error = solver.CurvatureError();
    const double fraction =
      0.9 * std::log(initialError / std::max(error, tol)) / std::log(initialError / tol);
    if (!progress(fraction, "Ricci flow"))
    {
      fill();
      return Status(StatusCode::Aborted, "aborted by the user");
    }
    if (error <= tol && !roundLoops)
    {
      converged = true;
      break;
    }
    if (error <= innerTolerance)
    {
      const double roundness = solver.IntrinsicRoundness();
      if (roundness <= 0.5 * options.RoundnessTolerance)
      {
        if (error <= tol)
        {
          converged = true;
          break;
        }
        innerTolerance = tol; // round: only the curvature is left to converge
        continue;
      }
      if (outer >= options.MaximumOuterIterations)
      {
        break;
      }
      const Eigen::VectorXd x = solver.BoundaryTargets();
      Eigen::VectorXd g;
      solver.RuleTargets(g);
      innerTolerance = std::max(tol, InexactInnerTolerance * (g - x).cwiseAbs().maxCoeff());
      historyX.push_back(x);
      historyG.push_back(g);
      if (static_cast<int>(historyX.size()) > history + 1)
      {
        historyX.erase(historyX.begin());
        historyG.erase(historyG.begin());
      }
      solver.SetBoundaryTargets(AndersonStep(historyX, historyG));
      ++outer;
      checkpointMerit = std::numeric_limits<double>::infinity();
      checkpointStep = newton;
      continue;
    }
    if (newton >= options.MaximumNewtonIterations)
    {
      break;
    }
    // Stall guard: 25 Newton steps without a 10 % reduction of the residual.
    if (solver.Merit() < 0.81 * checkpointMerit)
    {
      checkpointMerit = solver.Merit();
      checkpointStep = newton;
    }
    else if (newton - checkpointStep >= 25)
    {
      fill();
      std::ostringstream msg;
      msg << "Ricci flow stalled at curvature error " << error << " after " << newton
          << " Newton steps (" << ConformalSchemeName(options.Scheme)
          << " has no valid metric with these targets nearby; try the other scheme)";
      return Status(StatusCode::NotConverged, msg.str());
    }
    ++newton;
    const bool fresh = needFactorization;
    if (fresh)
    {
      // Exact Hessian first; where the circle packing energy is not convex
      // (obtuse or nested vertex circles) the per-triangle projected one.
      projected = false;
      solver.AssembleHessian(H, false);
      status = cholesky.Factorize(H);
      if (!status.Ok())
      {
        projected = true;
        solver.AssembleHessian(H, true);
        status = cholesky.Factorize(H);
      }
      for (double shift = 1e-10; !status.Ok() && shift < 1e3; shift *= 100.0)
      {
        status = cholesky.Factorize(H, shift * H.diagonal().cwiseAbs().mean());
      }
      if (!status.Ok())
      {
        fill();
        return status;
      }
      ++factorizations;
      needFactorization = false;
    }
    const Eigen::VectorXd rhs = solver.Target - solver.K;
    const Eigen::VectorXd delta = cholesky.Solve(rhs).col(0);
    const Eigen::VectorXd u0 = solver.U;
    const double merit0 = solver.Merit();
    double step = 1.0;
    bool accepted = false;
    // A step with a reused (stale) factorization gets two trials; then the
    // Hessian is refactorized.
    const int trials = fresh ? 60 : 2;
    // Directional derivative of the energy (gradient K - Kbar) along delta.
    const double slope0 = (solver.K - solver.Target).dot(delta);
    bool invalidSeen = false;
    for (int trial = 0; trial < trials; ++trial, step *= 0.5)
    {
      if (projected)
      {
        // Energy decrease by Simpson's rule on the slope at 0, t/2, t.
        solver.U = u0 + 0.5 * step * delta;
        if (!solver.Evaluate())
        {
          invalidSeen = true;
          continue;
        }
        const double slopeMid = (solver.K - solver.Target).dot(delta);
        solver.U = u0 + step * delta;
        if (!solver.Evaluate())
        {
          invalidSeen = true;
          continue;
        }
        const double slope1 = (solver.K - solver.Target).dot(delta);
        const double decrease = step / 6.0 * (slope0 + 4.0 * slopeMid + slope1);
        if (decrease <= 1e-4 * step * slope0)
        {
          accepted = true;
          break;
        }
        continue;
      }
      solver.U = u0 + step * delta;
      if (options.Scheme == ConformalScheme::VertexScaling)
      {
        solver.ComputeLengths();
        solver.FlipToDelaunay();
      }
      const bool valid = solver.Evaluate();
      invalidSeen = invalidSeen || !valid;
      if (valid && solver.Merit() <= (1.0 - 1e-4 * step) * merit0)
      {
        accepted = true;
        break;
      }
    }
    if (!accepted && invalidSeen && options.Scheme == ConformalScheme::CirclePacking &&
      !flippedForValidity)
    {
      // A triangle would break the triangle inequality: make the triangulation
      // power-Delaunay at the current (valid) metric and take a new direction.
      solver.U = u0;
      solver.Evaluate();
      flippedForValidity = true;
      if (solver.FlipToDelaunay() > 0)
      {
        solver.Evaluate();
        needFactorization = true;
        continue;
      }
    }
    if (!accepted && !fresh)
    {
      solver.U = u0;
      if (options.Scheme == ConformalScheme::VertexScaling)
      {
        solver.ComputeLengths();
        solver.FlipToDelaunay();
      }
      solver.Evaluate();
      needFactorization = true;
      continue;
    }
    if (!accepted)
    {
      solver.U = u0;
      solver.Evaluate();
      error = solver.CurvatureError();
      fill();
      return Status(StatusCode::NotConverged,
        "Ricci flow line search failed at curvature error " + std::to_string(error));
    }
    flippedForValidity = false;
    if (options.Scheme == ConformalScheme::CirclePacking && invalidSeen)
    {
      // The step was cut short by a triangle about to degenerate: flip.
      if (solver.FlipToDelaunay() > 0)
      {
        solver.Evaluate();
        needFactorization = true;
      }
    }
    // Reuse the factorization while it gives fast (near-Newton) reduction,
    // also across the Delaunay flips of the step: the Hessian of the flipped
    // triangulation differs in a few entries, and a stale factorization that
    // no longer cuts the merit is replaced after two trials anyway (above).
    // Refactorizing at every flip took 2x the factorizations: amoeba_annulus
    // 9 -> 5 (stage 1 0.12 -> 0.09 s), colon_descending 0.26 -> 0.19 s,
    // face_disk 0.23 -> 0.17 s, the other real meshes equal or faster, with
    // 0-3 more Newton steps and the same roundness and angle error
    // (AlgorithmNotes-RicciFlow.md).
    if (solver.Merit() > 1e-2 * merit0)
    {
      needFactorization = true;
    }
  }
  error = solver.CurvatureError();
  fill();
  if (!converged)
  {
    std::ostringstream msg;
    msg << "Ricci flow did not converge in " << newton << " Newton steps and " << outer
        << " boundary updates (curvature error " << error << ", tolerance " << tol
        << "): raise the iteration limits";
    return Status(StatusCode::NotConverged, msg.str());
  }
  return Status::Success();
}

/// Layout of a disk whose conformal map shrinks exponentially towards one
/// point (a long tube closed at one end), without collapsing it in double
/// precision: the star of that vertex (`tip`) is cut out, the annulus left is
/// flattened by the flow into a cylinder (curvature 0 everywhere, both loops
/// straight, so no outer iterations are needed), laid out as a strip of period
/// P with the exterior loop along x = x_ext, and mapped by
/// z = exp(2 pi (zeta - x_ext) / P), the tip going to 0. The exponential is
/// conformal, the exterior loop lands on the unit circle and the tip's link
/// on a circle round the origin, and every position keeps its relative
/// precision however small it is.
///   exteriorLoop  the disk's boundary loop (surface on its left)
///   UV  #V by 2 positions, factor  #V conformal factors (log of the length
///   scale of the map relative to the input)
///   returns Ok, InvalidParameter when the tip's star does not leave an
///   annulus without ears (the tip or its link on the boundary, a link vertex
///   left with one face), or the flow's status
Status TipCentredLayout(const TriangleMesh& mesh, const std::vector<int>& exteriorLoop, int tip,
  const RicciFlowOptions& options, FlowCounters& run, int& flips, Eigen::MatrixXd& UV,
  Eigen::VectorXd& factor, const std::function<bool(double, const char*)>& progress)
{
  const int nv = mesh.NumberOfVertices();
  std::vector<int> index(static_cast<size_t>(nv), -1);
  TriangleMesh punctured;
  punctured.V.resize(nv - 1, mesh.V.cols());
  for (int v = 0, next = 0; v < nv; ++v)
  {
    if (v != tip)
    {
      punctured.V.row(next) = mesh.V.row(v);
      index[static_cast<size_t>(v)] = next++;
    }
  }
  std::vector<int> kept;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    if (mesh.F(f, 0) != tip && mesh.F(f, 1) != tip && mesh.F(f, 2) != tip)
    {
      kept.push_back(f);
    }
  }
  punctured.F.resize(static_cast<Eigen::Index>(kept.size()), 3);
  std::vector<int> faceCount(static_cast<size_t>(nv - 1), 0);
  for (size_t k = 0; k < kept.size(); ++k)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int v = index[static_cast<size_t>(mesh.F(kept[k], c))];
      punctured.F(static_cast<Eigen::Index>(k), c) = v;
      ++faceCount[static_cast<size_t>(v)];
    }
  }
  const MeshTopology topology(nv - 1, punctured.F);
  const std::vector<std::vector<int>>& loops = topology.BoundaryLoops();
  if (loops.size() != 2 || topology.NumberOfNonManifoldVertices() > 0)
  {
    return Status(StatusCode::InvalidParameter, "the tip's star does not leave an annulus");
  }
  const size_t exterior = std::find(loops[0].begin(), loops[0].end(),
                            index[static_cast<size_t>(exteriorLoop[0])]) != loops[0].end()
    ? 0
    : 1;
  for (const std::vector<int>& loop : loops)
  {
    for (int v : loop)
    {
      if (faceCount[static_cast<size_t>(v)] < 2)
      {
        // An ear cannot lie on a straight boundary with positive area.
        return Status(StatusCode::InvalidParameter, "an ear on the cylinder's boundary");
      }
    }
  }

  FlowSolver solver(punctured, options.Scheme);
  Status status = solver.Initialize(loops);
  if (!status.Ok())
  {
    return status;
  }
  if (options.Scheme == ConformalScheme::VertexScaling)
  {
    solver.FlipToDelaunay();
  }
  if (!solver.Evaluate())
  {
    return Status(StatusCode::NumericalFailure, "invalid triangle after the initial edge flips");
  }
  // Targets: 0 everywhere (Initialize), i.e. flat inside, straight loops.
  SparseCholeskySolver cholesky;
  cholesky.SetPinned({ 0 });
  status = RunFlow(solver, options, false, cholesky, run, progress);
  flips += solver.Flips;
  if (!status.Ok())
  {
    return status;
  }
  FlowSolver::StripCut cut;
  if (!solver.MakeStripCut(1 - exterior, exterior, cut) || !(cut.Period > 0.0))
  {
    return Status(StatusCode::NumericalFailure, "no cut from the tip's link to the exterior loop");
  }
  Eigen::MatrixXd strip;
  status = solver.Layout(cholesky, strip, &cut);
  if (!status.Ok())
  {
    return status;
  }
  double xExterior = 0.0;
  for (int v : loops[exterior])
  {
    xExterior += strip(v, 0);
  }
  xExterior /= static_cast<double>(loops[exterior].size());
  const double scale = 2.0 * Pi / cut.Period;
  UV.resize(nv, 2);
  factor.resize(nv);
  for (int v = 0; v < nv; ++v)
  {
    const int w = index[static_cast<size_t>(v)];
    if (w < 0)
    {
      continue;
    }
    const Complex z = std::exp(scale * Complex(strip(w, 0) - xExterior, strip(w, 1)));
    UV(v, 0) = z.real();
    UV(v, 1) = z.imag();
    factor(v) = solver.U(w) + std::log(scale) + scale * (strip(w, 0) - xExterior);
  }
  UV.row(tip).setZero();
  // The tip has no scale of its own in the cylinder: the mean of its link's.
  double sum = 0.0;
  int count = 0;
  for (int v = 0; v < nv; ++v)
  {
    const int w = index[static_cast<size_t>(v)];
    if (w >= 0 && topology.VertexBoundaryLoop()(w) == static_cast<int>(1 - exterior))
    {
      sum += factor(v);
      ++count;
    }
  }
  factor(tip) = count > 0 ? sum / count : 0.0;
  return UV.allFinite() && factor.allFinite()
    ? Status::Success()
    : Status(StatusCode::NumericalFailure, "non-finite cylinder layout");
}

} // namespace

int CountCollapsedFaces(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F)
{
  int count = 0;
  const double eps = std::numeric_limits<double>::epsilon();
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    const Eigen::Vector2d a = UV.row(F(f, 0)).transpose();
    const Eigen::Vector2d b = UV.row(F(f, 1)).transpose();
    const Eigen::Vector2d c = UV.row(F(f, 2)).transpose();
    const Eigen::Vector2d u = b - a, v = c - a;
    const double twiceArea = u.x() * v.y() - u.y() * v.x();
    const double size = std::max({ a.norm(), b.norm(), c.norm() });
    const double edge = std::max({ u.norm(), v.norm(), (c - b).norm() });
    if (!(twiceArea > CollapseFactor * eps * size * edge))
    {
      ++count;
    }
  }
  return count;
}

const char* ConformalSchemeName(ConformalScheme scheme)
{
  return scheme == ConformalScheme::CirclePacking ? "CirclePacking" : "VertexScaling";
}

void FitCircle(const Eigen::MatrixXd& P, Eigen::Vector2d& center, double& radius)
{
  const Eigen::Index n = P.rows();
  const Eigen::Vector2d mean = P.leftCols(2).colwise().mean().transpose();
  // Algebraic (Kasa) fit on centred points: x^2 + y^2 + D x + E y + F = 0.
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd rhs(n);
  double scale = 0.0;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    scale = std::max(scale, (P.row(i).head(2).transpose() - mean).norm());
  }
  if (!(scale > 0.0))
  {
    center = mean;
    radius = 0.0;
    return;
  }
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const Eigen::Vector2d q = (P.row(i).head(2).transpose() - mean) / scale;
    A(i, 0) = q.x();
    A(i, 1) = q.y();
    A(i, 2) = 1.0;
    rhs(i) = -q.squaredNorm();
  }
  const Eigen::Vector3d s = A.colPivHouseholderQr().solve(rhs);
  Eigen::Vector2d c(-0.5 * s(0), -0.5 * s(1));
  double r = std::sqrt(std::max(0.0, c.squaredNorm() - s(2)));
  // Geometric refinement (Gauss-Newton on sum (|q - c| - r)^2).
  for (int it = 0; it < 5; ++it)
  {
    Eigen::MatrixXd G(n, 3);
    Eigen::VectorXd res(n);
    for (Eigen::Index i = 0; i < n; ++i)
    {
      const Eigen::Vector2d q = (P.row(i).head(2).transpose() - mean) / scale;
      const Eigen::Vector2d d = q - c;
      const double dn = d.norm();
      if (!(dn > 0.0))
      {
        G.row(i).setZero();
        res(i) = 0.0;
        continue;
      }
      G(i, 0) = -d.x() / dn;
      G(i, 1) = -d.y() / dn;
      G(i, 2) = -1.0;
      res(i) = dn - r;
    }
    const Eigen::Vector3d step = G.colPivHouseholderQr().solve(-res);
    c += step.head(2);
    r += step(2);
    if (step.norm() < 1e-15)
    {
      break;
    }
  }
  center = mean + scale * c;
  radius = scale * r;
}

double LoopRoundness(const Eigen::MatrixXd& UV, const std::vector<int>& loop)
{
  Eigen::MatrixXd P(static_cast<Eigen::Index>(loop.size()), 2);
  for (size_t t = 0; t < loop.size(); ++t)
  {
    P.row(static_cast<Eigen::Index>(t)) = UV.row(loop[t]).head(2);
  }
  double radius;
  const double r = LargestCircleDeviation(P, &radius);
  return radius > 0.0 ? r / radius : std::numeric_limits<double>::infinity();
}

Status ComputeCircleDomainMap(const TriangleMesh& mesh,
  const std::vector<std::vector<int>>& boundaryLoops, const RicciFlowOptions& options,
  RicciFlowResult* result)
{
  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&start]()
  { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  if (!result)
  {
    return Status(StatusCode::InvalidParameter, "ComputeCircleDomainMap: no result given");
  }
  *result = RicciFlowResult();
  if (mesh.NumberOfVertices() < 3 || mesh.NumberOfFaces() < 1 || mesh.V.cols() < 2 ||
    mesh.F.cols() != 3)
  {
    return Status(StatusCode::EmptyInput, "the mesh has no triangles");
  }
  if (boundaryLoops.empty())
  {
    return Status(StatusCode::NoBoundary,
      "the surface has no boundary loop: cut it open (a poly-annulus needs one or more)");
  }
  if (!(options.CurvatureTolerance > 0.0) || !(options.RoundnessTolerance > 0.0) ||
    options.MaximumNewtonIterations < 1 || options.MaximumOuterIterations < 0)
  {
    return Status(
      StatusCode::InvalidParameter, "tolerances must be positive and iteration limits at least 1");
  }
  const int loopsCount = static_cast<int>(boundaryLoops.size());
  int exterior = options.ExteriorLoop;
  if (exterior < 0)
  {
    exterior = LongestBoundaryLoop(mesh.V, boundaryLoops);
  }
  if (exterior < 0 || exterior >= loopsCount)
  {
    return Status(StatusCode::InvalidParameter,
      "exterior loop " + std::to_string(options.ExteriorLoop) + " does not exist (the mesh has " +
        std::to_string(loopsCount) + " boundary loops)");
  }
  result->ExteriorLoop = exterior;
  auto progress = [&options](double fraction, const char* phase)
  { return !options.Progress || options.Progress(std::min(1.0, std::max(0.0, fraction)), phase); };

  FlowSolver solver(mesh, options.Scheme);
  Status status = solver.Initialize(boundaryLoops);
  if (!status.Ok())
  {
    return status;
  }
  solver.LoopSign.assign(boundaryLoops.size(), -1.0);
  solver.LoopSign[static_cast<size_t>(exterior)] = 1.0;
  solver.FindEars(mesh);
  // The loops without their ear apexes: the vertices on the circles.
  std::vector<std::vector<int>> circleLoops(boundaryLoops.size());
  for (size_t l = 0; l < boundaryLoops.size(); ++l)
  {
    for (size_t t : solver.CircleVertices(l))
    {
      circleLoops[l].push_back(boundaryLoops[l][t]);
    }
  }
  for (const FlowSolver::Ear& ear : solver.Ears)
  {
    result->EarVertices.push_back(ear.Apex);
  }
  if (options.Scheme == ConformalScheme::VertexScaling)
  {
    solver.FlipToDelaunay();
  }
  if (!solver.Evaluate())
  {
    return Status(StatusCode::NumericalFailure, "invalid triangle after the initial edge flips");
  }
  {
    Eigen::VectorXd rule;
    solver.RuleTargets(rule);
    solver.SetBoundaryTargets(rule);
  }
  SparseCholeskySolver cholesky;
  cholesky.SetPinned({ 0 });
  FlowCounters run;
  status = RunFlow(solver, options, true, cholesky, run, progress);
  result->NewtonIterations = run.NewtonIterations;
  result->Factorizations = run.Factorizations;
  result->OuterIterations = run.OuterIterations;
  result->EdgeFlips = solver.Flips;
  result->CurvatureError = run.CurvatureError;
  result->Seconds = seconds();
  if (!status.Ok())
  {
    return status;
  }

  if (!progress(0.92, "Layout"))
  {
    return Status(StatusCode::Aborted, "aborted by the user");
  }
  Eigen::MatrixXd X;
  status = solver.Layout(cholesky, X);
  if (!status.Ok())
  {
    return status;
  }
  const auto countInverted = [&mesh](const Eigen::MatrixXd& P)
  { return static_cast<int>((SignedFaceAreas2D(P, mesh.F).array() <= 0.0).count()); };
  // The last steps of every layout: the rotation that puts the first exterior
  // vertex on the positive x axis, the roundness of the circle loops (measured
  // before the exterior vertices are put exactly on the unit circle, a move no
  // larger than it), then that projection. Returns the roundness.
  const auto finishNormalisation = [&](Eigen::MatrixXd& P)
  {
    const int v = boundaryLoops[static_cast<size_t>(exterior)].front();
    const Complex r = std::conj(Complex(P(v, 0), P(v, 1)) / std::abs(Complex(P(v, 0), P(v, 1))));
    for (Eigen::Index i = 0; i < P.rows(); ++i)
    {
      const Complex z = Complex(P(i, 0), P(i, 1)) * r;
      P(i, 0) = z.real();
      P(i, 1) = z.imag();
    }
    double roundness = 0.0;
    for (int l = 0; l < loopsCount; ++l)
    {
      roundness = std::max(roundness, LoopRoundness(P, circleLoops[static_cast<size_t>(l)]));
    }
    for (int w : boundaryLoops[static_cast<size_t>(exterior)])
    {
      P.row(w) /= P.row(w).norm();
    }
    return roundness;
  };
  result->HarmonicInterior = false;
  if (options.HarmonicInterior)
  {
    // Kept only where it is better: no more inverted faces, lower mean angle
    // error (measured face_alex_3holes 1.38 -> 1.20 degrees, see
    // Documentation/AlgorithmNotes-RicciFlow.md).
    Eigen::MatrixXd harmonic = X;
    if (SolveHarmonicInterior(
          mesh.V, mesh.F, LoopVertexFlags(static_cast<int>(X.rows()), boundaryLoops), harmonic)
          .Ok())
    {
      if (countInverted(harmonic) <= countInverted(X) &&
        MeanAngleErrorDegrees(mesh.V, harmonic, mesh.F) < MeanAngleErrorDegrees(mesh.V, X, mesh.F))
      {
        X.swap(harmonic);
        result->HarmonicInterior = true;
      }
    }
  }
  // Exterior loop -> unit circle at the origin.
  {
    Eigen::Vector2d center;
    double radius;
    const std::vector<int>& loop = boundaryLoops[static_cast<size_t>(exterior)];
    Eigen::MatrixXd P(static_cast<Eigen::Index>(loop.size()), 2);
    for (size_t t = 0; t < loop.size(); ++t)
    {
      P.row(static_cast<Eigen::Index>(t)) = X.row(loop[t]);
    }
    FitCircle(P, center, radius);
    X.rowwise() -= center.transpose();
    X /= radius;
    result->ConformalFactor = solver.U.array() - std::log(radius);
  }
  // Mobius normalisation: area-weighted centroid at the origin.
  CenterByDiskAutomorphism(X, VertexAreas(mesh.V, mesh.F));
  const double roundness = finishNormalisation(X);
  result->UV = X;
  for (int l = 0; l < loopsCount; ++l)
  {
    const std::vector<int>& loop = circleLoops[static_cast<size_t>(l)];
    if (l == exterior)
    {
      continue;
    }
    Eigen::MatrixXd P(static_cast<Eigen::Index>(loop.size()), 2);
    for (size_t t = 0; t < loop.size(); ++t)
    {
      P.row(static_cast<Eigen::Index>(t)) = X.row(loop[t]);
    }
    Eigen::Vector2d center;
    double radius;
    FitCircle(P, center, radius);
    result->HoleCenters.push_back(center);
    result->HoleRadii.push_back(radius);
  }
  result->Roundness = roundness;
  result->InvertedFaces = countInverted(X);
  result->CollapsedFaces = CountCollapsedFaces(X, mesh.F);
  if (result->CollapsedFaces > 0 && loopsCount == 1)
  {
    // A long tube closed at one end: lay it out with its most shrunk vertex
    // at the origin (TipCentredLayout), where positions keep their relative
    // precision; kept if it collapses fewer faces.
    const std::vector<bool> onLoop = LoopVertexFlags(mesh.NumberOfVertices(), boundaryLoops);
    int tip = -1;
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      if (!onLoop[static_cast<size_t>(v)] &&
        (tip < 0 || solver.U(v) - solver.U0(v) < solver.U(tip) - solver.U0(tip)))
      {
        tip = v;
      }
    }
    Eigen::MatrixXd centred;
    Eigen::VectorXd factor;
    FlowCounters tipRun;
    int flips = 0;
    auto centre = [&](const RicciFlowOptions& flowOptions)
    {
      return TipCentredLayout(mesh, boundaryLoops[static_cast<size_t>(exterior)], tip, flowOptions,
        tipRun, flips, centred, factor,
        [&](double fraction, const char* phase)
        { return progress(0.95 + 0.05 * fraction, phase); });
    };
    Status centredStatus(StatusCode::InvalidParameter, "no interior vertex");
    if (tip >= 0)
    {
      centredStatus = centre(options);
      if (!centredStatus.Ok() && centredStatus.Code != StatusCode::Aborted &&
        options.Scheme != ConformalScheme::VertexScaling)
      {
        // The circle packing fails on some cylinders (bent closed tube of
        // RicciFlow.LongClosedTubeIsCentredOnItsTip); vertex scaling converges.
        RicciFlowOptions fallback = options;
        fallback.Scheme = ConformalScheme::VertexScaling;
        centredStatus = centre(fallback);
      }
    }
    if (centredStatus.Code == StatusCode::Aborted)
    {
      return centredStatus;
    }
    if (centredStatus.Ok())
    {
      const double centredRoundness = finishNormalisation(centred);
      const int collapsed = CountCollapsedFaces(centred, mesh.F);
      if (collapsed < result->CollapsedFaces)
      {
        result->UV = centred;
        result->ConformalFactor = factor;
        result->CentreVertex = tip;
        result->HarmonicInterior = false;
        result->Roundness = centredRoundness;
        result->NewtonIterations += tipRun.NewtonIterations;
        result->Factorizations += tipRun.Factorizations;
        result->EdgeFlips += flips;
        result->CurvatureError = std::max(result->CurvatureError, tipRun.CurvatureError);
        result->InvertedFaces = countInverted(centred);
        result->CollapsedFaces = collapsed;
      }
    }
  }
  result->Seconds = seconds();
  progress(1.0, "Done");
  return Status::Success();
}

} // namespace omtparam
