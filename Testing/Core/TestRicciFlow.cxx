// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1 (Ricci flow onto a circle domain) against answers known in closed
// form: a cylinder maps to the annulus of inner radius e^(-H/R), a planar
// circle domain maps to itself up to a Mobius transformation, and the map is
// invariant under rigid motions and scaling of the input. Every successful
// run is also checked for the solver contract: curvature error within the
// tolerance, every loop round, no inverted face, UV in the closed unit disk.
#include "Distortion.h"
#include "IntrinsicTriangulation.h"
#include "MeshTopology.h"
#include "RicciFlow.h"
#include "SyntheticMeshes.h"
#include "TriangleMesh.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

using namespace omtparam;
using namespace omtparam::synthetic;

namespace
{
using Complex = std::complex<double>;

const ConformalScheme Schemes[] = { ConformalScheme::CirclePacking,
  ConformalScheme::VertexScaling };

// Runs the solver and checks the contract every result must meet.
RicciFlowResult MapAndCheck(const TriangleMesh& mesh, ConformalScheme scheme,
  const RicciFlowOptions& base = RicciFlowOptions())
{
  MeshTopology topology(mesh.NumberOfVertices(), mesh.F);
  RicciFlowOptions options = base;
  options.Scheme = scheme;
  RicciFlowResult result;
  const Status status = ComputeCircleDomainMap(mesh, topology.BoundaryLoops(), options, &result);
  EXPECT_TRUE(status.Ok()) << ConformalSchemeName(scheme) << ": " << status.Message;
  if (!status.Ok())
  {
    return result;
  }
  EXPECT_EQ(result.UV.rows(), mesh.NumberOfVertices());
  EXPECT_EQ(result.UV.cols(), 2);
  EXPECT_LE(result.CurvatureError, options.CurvatureTolerance);
  EXPECT_LE(result.Roundness, options.RoundnessTolerance);
  for (const std::vector<int>& loop : topology.BoundaryLoops())
  {
    EXPECT_LE(LoopRoundness(result.UV, loop), options.RoundnessTolerance);
  }
  EXPECT_EQ(result.InvertedFaces, 0);
  const Eigen::VectorXd areas = SignedFaceAreas2D(result.UV, mesh.F);
  EXPECT_EQ((areas.array() <= 0.0).count(), 0) << "inverted faces";
  EXPECT_LE(result.UV.rowwise().norm().maxCoeff(), 1.0 + 1e-12);
  // The exterior loop is the unit circle.
  for (int v : topology.BoundaryLoops()[static_cast<size_t>(result.ExteriorLoop)])
  {
    EXPECT_NEAR(result.UV.row(v).norm(), 1.0, 1e-12);
  }
  EXPECT_EQ(result.HoleRadii.size(), topology.BoundaryLoops().size() - 1);
  EXPECT_EQ(result.HoleCenters.size(), result.HoleRadii.size());
  return result;
}

// Least-squares Mobius map w = (a z + b) / (c z + d) through the pairs (z, w):
// the smallest right singular vector of [z, 1, -z w, -w].
double MobiusFitResidual(const Eigen::MatrixXd& Z, const Eigen::MatrixXd& W)
{
  const Eigen::Index n = Z.rows();
  Eigen::MatrixXcd A(n, 4);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const Complex z(Z(i, 0), Z(i, 1)), w(W(i, 0), W(i, 1));
    A(i, 0) = z;
    A(i, 1) = 1.0;
    A(i, 2) = -z * w;
    A(i, 3) = -w;
  }
  Eigen::JacobiSVD<Eigen::MatrixXcd> svd(A, Eigen::ComputeThinV);
  const Eigen::VectorXcd m = svd.matrixV().col(3);
  double residual = 0.0;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const Complex z(Z(i, 0), Z(i, 1)), w(W(i, 0), W(i, 1));
    residual = std::max(residual, std::abs((m(0) * z + m(1)) / (m(2) * z + m(3)) - w));
  }
  return residual;
}

// The planar Delaunay triangulation of a planar mesh with the same vertices
// and boundary (Lawson flips on the opposite-angle criterion).
TriangleMesh PlanarDelaunay(const TriangleMesh& mesh)
{
  IntrinsicTriangulation T(mesh.NumberOfVertices(), mesh.F);
  auto angle = [&mesh](int apex, int a, int b)
  {
    const Eigen::Vector2d u = (mesh.V.row(a) - mesh.V.row(apex)).head(2).transpose();
    const Eigen::Vector2d w = (mesh.V.row(b) - mesh.V.row(apex)).head(2).transpose();
    return std::atan2(u.x() * w.y() - u.y() * w.x(), u.dot(w));
  };
  for (bool flipped = true; flipped;)
  {
    flipped = false;
    for (int e = 0; e < T.NumberOfEdges(); ++e)
    {
      const int h = T.EdgeHalfedgeOf(e), t = T.Twin(h);
      if (t < 0)
      {
        continue;
      }
      const int i = T.TailVertex(h), j = T.TipVertex(h);
      const int k = T.TailVertex(IntrinsicTriangulation::Prev(h));
      const int l = T.TailVertex(IntrinsicTriangulation::Prev(t));
      if (std::fabs(angle(k, i, j)) + std::fabs(angle(l, j, i)) > Pi + 1e-12)
      {
        flipped = T.Flip(e) || flipped;
      }
    }
  }
  TriangleMesh out = mesh;
  out.F = T.Faces();
  return out;
}

} // namespace

// An open cylinder of radius R and height H is conformally the annulus
// e^(-H/R) <= |z| <= 1 (with its hole centred by symmetry).
TEST(RicciFlow, CylinderMapsToAnnulusOfKnownModulus)
{
  const double R = 2.0, H = 3.0;
  const double expected = std::exp(-H / R);
  for (ConformalScheme scheme : Schemes)
  {
    double previousError = 1.0;
    // About 4.8k faces, then about 19k faces (roughly equilateral triangles).
    for (int around : { 100, 200 })
    {
      const int along = static_cast<int>(std::lround(around * H / (2.0 * Pi * R)));
      const TriangleMesh mesh = MakeCylinder(R, H, around, along);
      const RicciFlowResult result = MapAndCheck(mesh, scheme);
      ASSERT_EQ(result.HoleRadii.size(), 1u);
      const double error = std::fabs(result.HoleRadii[0] / expected - 1.0);
      SCOPED_TRACE(std::string(ConformalSchemeName(scheme)) + " faces " +
        std::to_string(mesh.NumberOfFaces()));
      EXPECT_LT(result.HoleCenters[0].norm(), 1e-6);
      EXPECT_LT(error, previousError);
      if (mesh.NumberOfFaces() > 15000)
      {
        EXPECT_LT(error, 0.005);
      }
      previousError = error;
    }
  }
}

// A tube 40 radii long closed at one end shrinks like e^-40 towards its cap,
// beyond what a layout off the origin resolves in doubles. The flow lays it out
// with the apex at the origin instead: the open cylinder is flat already, so
// ring z = z_k goes exactly to the circle of radius e^(-2 pi z_k / P) (P the
// perimeter of the ring polygon). Bent, so that no symmetry helps, it still
// has no collapsed face.
TEST(RicciFlow, LongClosedTubeIsCentredOnItsTip)
{
  const double height = 40.0;
  const int around = 24;
  const TriangleMesh straight = MakeClosedTube(height, around);
  const int apex = straight.NumberOfVertices() - 1;
  const int rings = (straight.NumberOfVertices() - 1) / around;
  const double perimeter = around * 2.0 * std::sin(Pi / around);
  TriangleMesh bent = straight;
  for (Eigen::Index i = 0; i < bent.V.rows(); ++i)
  {
    bent.V(i, 0) += bent.V(i, 2) * bent.V(i, 2) / 40.0;
  }
  for (ConformalScheme scheme : Schemes)
  {
    SCOPED_TRACE(ConformalSchemeName(scheme));
    const RicciFlowResult result = MapAndCheck(straight, scheme);
    EXPECT_EQ(result.CollapsedFaces, 0);
    EXPECT_EQ(result.CentreVertex, apex);
    EXPECT_EQ(result.UV.row(apex).norm(), 0.0);
    double worstLogRadius = 0.0;
    for (int k = 0; k < rings; ++k)
    {
      const double z = straight.V(k * around, 2);
      const double expected = std::exp(-2.0 * Pi * z / perimeter);
      for (int j = 0; j < around; ++j)
      {
        const double r = result.UV.row(k * around + j).norm();
        worstLogRadius = std::max(worstLogRadius, std::fabs(std::log(r / expected)));
      }
    }
    // Radii down to e^-40 = 4e-18, each to its own relative precision.
    EXPECT_LT(worstLogRadius, 1e-6);
    std::cout << ConformalSchemeName(scheme) << ": smallest ring radius "
              << result.UV.row((rings - 1) * around).norm() << ", largest |log r / r_exact| "
              << worstLogRadius << "\n";

    const RicciFlowResult curved = MapAndCheck(bent, scheme);
    EXPECT_EQ(curved.CollapsedFaces, 0);
    EXPECT_EQ(curved.CentreVertex, apex);
  }
}

// A planar circle domain is its own circle domain: the map is a Mobius
// transformation of the unit disk.
TEST(RicciFlow, PlanarCircleDomainMapsToItselfUpToMobius)
{
  const std::vector<Circle> holes = { { 0.45, 0.05, 0.18 }, { -0.35, 0.35, 0.15 },
    { -0.15, -0.45, 0.12 } };
  const TriangleMesh input = MakeCircleDomain(holes, 0.05);
  // The circle packing metric reproduces the input lengths on any
  // triangulation; vertex scaling with Delaunay flips is exact on a Delaunay
  // input (the constrained mesher leaves a few non-Delaunay edges, whose
  // Ptolemy flips change the discrete conformal class).
  const TriangleMesh delaunay = PlanarDelaunay(input);
  for (const TriangleMesh* mesh : { &input, &delaunay })
  {
    for (ConformalScheme scheme : Schemes)
    {
      if (mesh == &input && scheme == ConformalScheme::VertexScaling)
      {
        continue;
      }
      SCOPED_TRACE(std::string(ConformalSchemeName(scheme)) +
        (mesh == &input ? " constrained Delaunay input" : " Delaunay input"));
      const RicciFlowResult result = MapAndCheck(*mesh, scheme);
      EXPECT_LT(MobiusFitResidual(mesh->V.leftCols(2), result.UV), 1e-6);
      ASSERT_EQ(result.HoleRadii.size(), 3u);
    }
  }
}

TEST(RicciFlow, PlanarDiskMapsToItselfUpToMobius)
{
  const TriangleMesh mesh = PlanarDelaunay(MakeCircleDomain({}, 0.05));
  for (ConformalScheme scheme : Schemes)
  {
    SCOPED_TRACE(ConformalSchemeName(scheme));
    const RicciFlowResult result = MapAndCheck(mesh, scheme);
    EXPECT_LT(MobiusFitResidual(mesh.V.leftCols(2), result.UV), 1e-6);
  }
}

// The map depends on the intrinsic geometry only.
TEST(RicciFlow, InvariantUnderRigidMotionAndScaling)
{
  ColonTubeParameters parameters;
  parameters.Around = 32;
  parameters.Along = 60;
  const TriangleMesh mesh = MakeColonTube(parameters);
  const TriangleMesh moved = RigidlyMovedAndScaled(mesh, 0.01);
  // Both ends of the tube have about the same length: name the exterior one
  // (the choice of the longest is tested elsewhere).
  RicciFlowOptions options;
  options.ExteriorLoop = 0;
  for (ConformalScheme scheme : Schemes)
  {
    SCOPED_TRACE(ConformalSchemeName(scheme));
    const RicciFlowResult a = MapAndCheck(mesh, scheme, options);
    const RicciFlowResult b = MapAndCheck(moved, scheme, options);
    ASSERT_EQ(a.UV.rows(), b.UV.rows());
    EXPECT_EQ(a.ExteriorLoop, b.ExteriorLoop);
    EXPECT_LT((a.UV - b.UV).cwiseAbs().maxCoeff(), 1e-6);
    ASSERT_EQ(a.HoleRadii.size(), 1u);
    EXPECT_NEAR(a.HoleRadii[0], b.HoleRadii[0], 1e-7);
  }
}

// A colon-like tube with haustral folds: both ends round, nothing inverted.
TEST(RicciFlow, ColonTubeBothSchemes)
{
  ColonTubeParameters parameters;
  parameters.Around = 48;
  parameters.Along = 90;
  const TriangleMesh mesh = MakeColonTube(parameters);
  for (ConformalScheme scheme : Schemes)
  {
    SCOPED_TRACE(ConformalSchemeName(scheme));
    const RicciFlowResult result = MapAndCheck(mesh, scheme);
    ASSERT_EQ(result.HoleRadii.size(), 1u);
    EXPECT_GT(result.HoleRadii[0], 0.0);
    EXPECT_LT(result.HoleRadii[0], 1.0);
  }
}

// The harmonic interior (the default) keeps every contract of the map
// (MapAndCheck) and never raises the mean corner-angle error; on a curved
// surface with holes (a paraboloid z = |x|^2 over a planar circle domain) it
// halves vertex scaling's. Switched off, the interior points are the flow's own.
TEST(RicciFlow, HarmonicInteriorLowersTheAngleError)
{
  const std::vector<Circle> holes = { { 0.35, 0.1, 0.2 }, { -0.3, -0.3, 0.15 } };
  TriangleMesh mesh = PlanarDelaunay(MakeCircleDomain(holes, 0.04));
  const Eigen::VectorXd height = mesh.V.leftCols(2).rowwise().squaredNorm();
  mesh.V.conservativeResize(Eigen::NoChange, 3);
  mesh.V.col(2) = height;
  for (ConformalScheme scheme : Schemes)
  {
    SCOPED_TRACE(ConformalSchemeName(scheme));
    RicciFlowOptions flowOnly;
    flowOnly.HarmonicInterior = false;
    const RicciFlowResult flow = MapAndCheck(mesh, scheme, flowOnly);
    const RicciFlowResult harmonic = MapAndCheck(mesh, scheme);
    EXPECT_FALSE(flow.HarmonicInterior);
    DistortionStatistics flowDistortion, harmonicDistortion;
    ComputeDistortion(mesh.V, flow.UV, mesh.F, &flowDistortion);
    ComputeDistortion(mesh.V, harmonic.UV, mesh.F, &harmonicDistortion);
    // Never worse; circle packing is already closer to conformal here (measured
    // 0.30 deg, harmonic 0.51) and keeps its points, vertex scaling's 1.02
    // deg drop to 0.51.
    EXPECT_LE(harmonicDistortion.MeanAngleErrorDegrees, flowDistortion.MeanAngleErrorDegrees);
    if (scheme == ConformalScheme::VertexScaling)
    {
      EXPECT_TRUE(harmonic.HarmonicInterior);
      EXPECT_LT(
        harmonicDistortion.MeanAngleErrorDegrees, 0.6 * flowDistortion.MeanAngleErrorDegrees);
    }
    std::cout << ConformalSchemeName(scheme) << " mean angle error: flow "
              << flowDistortion.MeanAngleErrorDegrees << " deg, harmonic interior "
              << harmonicDistortion.MeanAngleErrorDegrees << " deg\n";
  }
}

// Glues a triangle onto the boundary edge that leaves loop vertex `t`: its new
// apex (the edge's midpoint scaled by `scale` about the origin) becomes an ear,
// a boundary vertex whose only face has two boundary edges.
TriangleMesh GlueEar(const TriangleMesh& mesh, const std::vector<int>& loop, size_t t, double scale)
{
  TriangleMesh out = mesh;
  const int a = loop[t], b = loop[(t + 1) % loop.size()];
  const Eigen::RowVectorXd apex = 0.5 * scale * (mesh.V.row(a) + mesh.V.row(b));
  out.V.conservativeResize(mesh.V.rows() + 1, Eigen::NoChange);
  out.V.row(mesh.V.rows()) = apex;
  out.F.conservativeResize(mesh.F.rows() + 1, Eigen::NoChange);
  // The loop runs a -> b with the surface on its left: the new face is on the right.
  out.F.row(mesh.F.rows()) << b, a, static_cast<int>(mesh.V.rows());
  return out;
}

// An ear on an inner loop cannot keep all three vertices on the hole's circle
// and stay positive: the circle passes through the other loop vertices, the
// apex lies off it (inside the hole), and nothing is inverted. Ears on the
// exterior loop stay on the unit circle.
TEST(RicciFlow, EarsOnInnerLoopsStayPositive)
{
  const std::vector<Circle> holes = { { 0.4, 0.1, 0.2 }, { -0.35, -0.2, 0.18 } };
  const TriangleMesh annulus = MakeAnnulus(0.4, 1.0, 10, 64);
  const TriangleMesh domain = PlanarDelaunay(MakeCircleDomain(holes, 0.06));
  // (mesh, ear on the exterior loop too): with the circle packing scheme an
  // exterior ear, flattened onto the unit circle, stalls the solver (an
  // existing limit of that scheme, not of the ear rule).
  const std::vector<std::pair<const TriangleMesh*, bool>> cases = { { &annulus, true },
    { &annulus, false }, { &domain, false } };
  for (const auto& [base, exteriorEar] : cases)
  {
    MeshTopology baseTopology(base->NumberOfVertices(), base->F);
    const std::vector<std::vector<int>>& baseLoops = baseTopology.BoundaryLoops();
    const int exterior = LongestBoundaryLoop(base->V, baseLoops);
    TriangleMesh mesh = *base;
    std::vector<int> innerEars;
    for (size_t l = 0; l < baseLoops.size(); ++l)
    {
      const bool inner = static_cast<int>(l) != exterior;
      // Two ears on every inner loop (apex inside the hole).
      const std::vector<size_t> where = inner ? std::vector<size_t>{ 0, baseLoops[l].size() / 2 }
        : exteriorEar                         ? std::vector<size_t>{ 3 }
                                              : std::vector<size_t>{};
      for (size_t t : where)
      {
        if (!inner)
        {
          mesh = GlueEar(mesh, baseLoops[l], t, 1.05);
          continue;
        }
        innerEars.push_back(mesh.NumberOfVertices());
        // Apex inside the hole: scale about the centre of the hole's circle.
        Eigen::MatrixXd P(static_cast<Eigen::Index>(baseLoops[l].size()), 2);
        for (size_t q = 0; q < baseLoops[l].size(); ++q)
        {
          P.row(static_cast<Eigen::Index>(q)) = base->V.row(baseLoops[l][q]).head(2);
        }
        Eigen::Vector2d centre;
        double radius;
        FitCircle(P, centre, radius);
        mesh = Translated(
          GlueEar(Translated(mesh, -centre.x(), -centre.y(), 0.0), baseLoops[l], t, 0.85),
          centre.x(), centre.y(), 0.0);
      }
    }
    // Not a circle domain any more: stretched, and bent out of the plane.
    for (Eigen::Index i = 0; i < mesh.V.rows(); ++i)
    {
      mesh.V(i, 0) *= 1.25;
      mesh.V(i, 2) = 0.3 * mesh.V(i, 0) * mesh.V(i, 0);
    }
    MeshTopology topology(mesh.NumberOfVertices(), mesh.F);
    ASSERT_EQ(topology.BoundaryLoops().size(), baseLoops.size());
    for (ConformalScheme scheme : Schemes)
    {
      if (exteriorEar && scheme == ConformalScheme::CirclePacking)
      {
        continue;
      }
      SCOPED_TRACE(std::string(ConformalSchemeName(scheme)) +
        (base == &annulus ? " annulus" : " circle domain") +
        (exteriorEar ? " with an exterior ear" : ""));
      RicciFlowOptions options;
      options.Scheme = scheme;
      RicciFlowResult result;
      const Status status =
        ComputeCircleDomainMap(mesh, topology.BoundaryLoops(), options, &result);
      EXPECT_TRUE(status.Ok()) << StatusCodeName(status.Code) << ": " << status.Message;
      if (!status.Ok())
      {
        continue;
      }
      std::vector<int> ears = result.EarVertices;
      std::sort(ears.begin(), ears.end());
      EXPECT_EQ(ears, innerEars);
      EXPECT_EQ(result.InvertedFaces, 0);
      EXPECT_EQ(result.CollapsedFaces, 0);
      EXPECT_EQ((SignedFaceAreas2D(result.UV, mesh.F).array() <= 0.0).count(), 0);
      EXPECT_LE(result.CurvatureError, options.CurvatureTolerance);
      EXPECT_LE(result.Roundness, options.RoundnessTolerance);
      EXPECT_LE(result.UV.rowwise().norm().maxCoeff(), 1.0 + 1e-12);
      ASSERT_EQ(result.HoleCenters.size(), topology.BoundaryLoops().size() - 1);
      size_t hole = 0;
      for (size_t l = 0; l < topology.BoundaryLoops().size(); ++l)
      {
        std::vector<int> onCircle;
        for (int v : topology.BoundaryLoops()[l])
        {
          if (!std::binary_search(ears.begin(), ears.end(), v))
          {
            onCircle.push_back(v);
          }
        }
        // Roundness of the non-ear vertices; the exterior ear is on the unit circle.
        EXPECT_LE(LoopRoundness(result.UV, onCircle), options.RoundnessTolerance);
        if (static_cast<int>(l) == result.ExteriorLoop)
        {
          EXPECT_EQ(onCircle.size(), topology.BoundaryLoops()[l].size());
          continue;
        }
        // The ear apexes lie strictly inside their hole's circle.
        for (int v : topology.BoundaryLoops()[l])
        {
          if (std::binary_search(ears.begin(), ears.end(), v))
          {
            EXPECT_LT((result.UV.row(v).transpose() - result.HoleCenters[hole]).norm(),
              result.HoleRadii[hole] * (1.0 - 1e-6));
          }
        }
        ++hole;
      }
    }
  }
}

TEST(RicciFlow, ExteriorLoopOptionSelectsTheUnitCircle)
{
  const TriangleMesh mesh = MakeAnnulus(0.4, 1.0, 12, 96);
  MeshTopology topology(mesh.NumberOfVertices(), mesh.F);
  ASSERT_EQ(topology.BoundaryLoops().size(), 2u);
  const int longest = LongestBoundaryLoop(mesh.V, topology.BoundaryLoops());
  RicciFlowOptions options;
  options.Scheme = ConformalScheme::VertexScaling;
  options.ExteriorLoop = 1 - longest;
  RicciFlowResult result;
  ASSERT_TRUE(ComputeCircleDomainMap(mesh, topology.BoundaryLoops(), options, &result).Ok());
  EXPECT_EQ(result.ExteriorLoop, 1 - longest);
  // The short loop is now the unit circle, the long one the hole: same modulus.
  ASSERT_EQ(result.HoleRadii.size(), 1u);
  EXPECT_NEAR(result.HoleRadii[0], 0.4, 2e-3);
  EXPECT_EQ(result.InvertedFaces, 0);
}

TEST(RicciFlow, RejectsBadArgumentsAndHonoursAbort)
{
  const TriangleMesh mesh = MakeDisk(6);
  MeshTopology topology(mesh.NumberOfVertices(), mesh.F);
  RicciFlowResult result;
  RicciFlowOptions options;
  options.ExteriorLoop = 3;
  EXPECT_EQ(ComputeCircleDomainMap(mesh, topology.BoundaryLoops(), options, &result).Code,
    StatusCode::InvalidParameter);
  options.ExteriorLoop = -1;
  EXPECT_EQ(ComputeCircleDomainMap(mesh, {}, options, &result).Code, StatusCode::NoBoundary);
  std::vector<std::vector<int>> reversed = topology.BoundaryLoops();
  std::reverse(reversed[0].begin(), reversed[0].end());
  EXPECT_EQ(
    ComputeCircleDomainMap(mesh, reversed, options, &result).Code, StatusCode::InvalidParameter);
  EXPECT_EQ(ComputeCircleDomainMap(mesh, topology.BoundaryLoops(), options, nullptr).Code,
    StatusCode::InvalidParameter);
  int calls = 0;
  options.Progress = [&calls](double fraction, const char*)
  {
    EXPECT_GE(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    return ++calls < 2;
  };
  EXPECT_EQ(ComputeCircleDomainMap(mesh, topology.BoundaryLoops(), options, &result).Code,
    StatusCode::Aborted);
  EXPECT_EQ(calls, 2);
}

TEST(RicciFlow, FitCircleRecoversCircle)
{
  Eigen::MatrixXd P(7, 2);
  for (int i = 0; i < 7; ++i)
  {
    const double t = 0.3 + 0.8 * i;
    P(i, 0) = 2.0 + 0.5 * std::cos(t);
    P(i, 1) = -1.0 + 0.5 * std::sin(t);
  }
  Eigen::Vector2d center;
  double radius;
  FitCircle(P, center, radius);
  EXPECT_NEAR(center.x(), 2.0, 1e-12);
  EXPECT_NEAR(center.y(), -1.0, 1e-12);
  EXPECT_NEAR(radius, 0.5, 1e-12);
}
