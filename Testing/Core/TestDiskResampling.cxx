// SPDX-License-Identifier: GPL-3.0-or-later
// Resampling onto an image of the unit disk: linear functions reproduced
// exactly, every pixel centre covered once (against a brute-force exact
// count, also for centres on edges and vertices), hole and region areas from
// pixel counts within the discretisation bound, the nearest-pixel lookup
// round trip, and results independent of the threading.
#include "DiskResampling.h"
#include "MeshTopology.h"
#include "SyntheticMeshes.h"
#include "TriangleMesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/QR>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

namespace
{
namespace syn = omtparam::synthetic;
using omtparam::DiskRaster;
using omtparam::PixelRegion;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

using omtparam::Pi;

/// Exact orientation of (a, b, p), independent of the code under test.
int ExactOrientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p)
{
  return static_cast<int>(CGAL::orientation(
    Kernel::Point_2(a.x(), a.y()), Kernel::Point_2(b.x(), b.y()), Kernel::Point_2(p.x(), p.y())));
}

Eigen::Vector2d Corner(const Eigen::MatrixXd& uv, const Eigen::MatrixXi& F, int t, int m)
{
  return Eigen::Vector2d(uv(F(t, m), 0), uv(F(t, m), 1));
}

/// True when p lies in the closed triangle t (either orientation).
bool InClosedTriangle(
  const Eigen::MatrixXd& uv, const Eigen::MatrixXi& F, int t, const Eigen::Vector2d& p)
{
  const Eigen::Vector2d a = Corner(uv, F, t, 0), b = Corner(uv, F, t, 1), c = Corner(uv, F, t, 2);
  const int s = ExactOrientation(a, b, c);
  if (s == 0)
  {
    return false;
  }
  return s * ExactOrientation(a, b, p) >= 0 && s * ExactOrientation(b, c, p) >= 0 &&
    s * ExactOrientation(c, a, p) >= 0;
}

/// True when p lies on a boundary edge of the mesh (closed segment).
bool OnBoundary(
  const Eigen::MatrixXd& uv, const omtparam::MeshTopology& topology, const Eigen::Vector2d& p)
{
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (topology.EdgeFaceCounts()(e) != 1)
    {
      continue;
    }
    const Eigen::Vector2d a(uv(topology.Edges()(e, 0), 0), uv(topology.Edges()(e, 0), 1));
    const Eigen::Vector2d b(uv(topology.Edges()(e, 1), 0), uv(topology.Edges()(e, 1), 1));
    if (ExactOrientation(a, b, p) == 0 && p.x() >= std::min(a.x(), b.x()) &&
      p.x() <= std::max(a.x(), b.x()) && p.y() >= std::min(a.y(), b.y()) &&
      p.y() <= std::max(a.y(), b.y()))
    {
      return true;
    }
  }
  return false;
}

/// Sum over the boundary loops of the map of the perimeters of their bounding
/// boxes (2 width + 2 height).
double LoopBoxPerimeters(const Eigen::MatrixXd& uv, const Eigen::MatrixXi& F, int* loops)
{
  const omtparam::MeshTopology topology(static_cast<int>(uv.rows()), F);
  double sum = 0.0;
  for (const std::vector<int>& loop : topology.BoundaryLoops())
  {
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (int v : loop)
    {
      lo = lo.cwiseMin(uv.row(v).head<2>().transpose());
      hi = hi.cwiseMax(uv.row(v).head<2>().transpose());
    }
    sum += 2.0 * (hi - lo).sum();
  }
  *loops = static_cast<int>(topology.BoundaryLoops().size());
  return sum;
}

/// Bound on |pixel count h^2 - area| for a region bounded by `curves` convex
/// closed curves whose bounding boxes have perimeters summing to P: only the
/// pixels whose open square meets the boundary can be misclassified (each by
/// at most h^2), and a convex closed curve enters a new square only when it
/// crosses a grid line, at most P / h + 4 times (it is monotone in x and in y
/// on two arcs each).
double PixelAreaBound(double boxPerimeters, int curves, double h)
{
  return (boxPerimeters / h + 4.0 * curves) * h * h;
}

/// Asserts that every pixel centre in the closed union of the map's
/// triangles and not on its boundary is covered exactly once, centres on the
/// boundary at most once and all others not at all; brute force over all
/// triangles with exact predicates.
void ExpectCoveredExactlyOnce(
  const Eigen::MatrixXd& uv, const Eigen::MatrixXi& F, const DiskRaster& raster)
{
  const omtparam::MeshTopology topology(static_cast<int>(uv.rows()), F);
  const int n = raster.Resolution;
  int interior = 0, boundary = 0, failures = 0;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const Eigen::Index p = static_cast<Eigen::Index>(j) * n + i;
      const Eigen::Vector2d centre(raster.PixelCentre(i), raster.PixelCentre(j));
      bool inUnion = false;
      for (int t = 0; t < F.rows() && !inUnion; ++t)
      {
        inUnion = InClosedTriangle(uv, F, t, centre);
      }
      const int coverage = raster.Coverage[p];
      bool ok;
      if (!inUnion)
      {
        ok = coverage == 0 && raster.Triangle[p] == -1;
      }
      else if (OnBoundary(uv, topology, centre))
      {
        ++boundary;
        ok = coverage <= 1;
      }
      else
      {
        ++interior;
        ok = coverage == 1 && raster.Triangle[p] >= 0 &&
          InClosedTriangle(uv, F, raster.Triangle[p], centre);
      }
      if (!ok && ++failures <= 5)
      {
        ADD_FAILURE() << "pixel (" << i << ", " << j << ") centre (" << centre.transpose()
                      << ") coverage " << coverage << " triangle " << raster.Triangle[p];
      }
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(interior, 0);
  std::cout << "  " << interior << " interior centres covered once, " << boundary
            << " on the boundary\n";
}

/// The unit square grid scaled so that its nodes sit exactly on pixel
/// centres 2k+1 (k = 0..cells) of an n-pixel image; edges then run through
/// pixel centres (axis-aligned edges through the centres 2k+2, diagonals
/// through the cell centres).
omtparam::TriangleMesh GridOnPixelCentres(int cells, int n)
{
  omtparam::TriangleMesh grid = syn::MakeSquareGrid(cells, cells);
  for (int v = 0; v < grid.NumberOfVertices(); ++v)
  {
    const int ix = static_cast<int>(std::lround(grid.V(v, 0) * cells));
    const int iy = static_cast<int>(std::lround(grid.V(v, 1) * cells));
    grid.V(v, 0) = -1.0 + (2.0 * (2 * ix + 1) + 1.0) / n;
    grid.V(v, 1) = -1.0 + (2.0 * (2 * iy + 1) + 1.0) / n;
  }
  return grid;
}

/// The cylinder of radius 1 and height `height` mapped onto the annulus
/// r0 <= r <= 1 by angle and a radius profile r(z).
template <typename Profile>
Eigen::MatrixXd CylinderMap(const omtparam::TriangleMesh& cylinder, const Profile& radius)
{
  Eigen::MatrixXd uv(cylinder.V.rows(), 2);
  for (int v = 0; v < cylinder.NumberOfVertices(); ++v)
  {
    const double angle = std::atan2(cylinder.V(v, 1), cylinder.V(v, 0));
    const double r = radius(cylinder.V(v, 2));
    uv(v, 0) = r * std::cos(angle);
    uv(v, 1) = r * std::sin(angle);
  }
  return uv;
}

TEST(DiskResampling, LinearFunctionIsReproducedOnAPlanarCircleDomain)
{
  const omtparam::TriangleMesh domain =
    syn::MakeCircleDomain({ { 0.3, 0.2, 0.2 }, { -0.4, -0.3, 0.15 } }, 0.04);
  const Eigen::MatrixXd uv = domain.V.leftCols(2);
  DiskRaster raster;
  ASSERT_TRUE(omtparam::RasterizeDisk(uv, domain.F, 256, &raster).Ok());

  // f = 3 x - 2 y + 0.5, plus the coordinates themselves.
  Eigen::MatrixXd values(domain.V.rows(), 3);
  values.col(0) = 3.0 * domain.V.col(0) - 2.0 * domain.V.col(1);
  values.col(0).array() += 0.5;
  values.col(1) = domain.V.col(0);
  values.col(2) = domain.V.col(1);
  const omtparam::PixelMatrix image = omtparam::InterpolateAtPixels(raster, domain.F, values, -7.0);
  const double scale = values.col(0).cwiseAbs().maxCoeff();
  double worstF = 0.0, worstUV = 0.0;
  int surface = 0;
  for (int j = 0; j < raster.Resolution; ++j)
  {
    for (int i = 0; i < raster.Resolution; ++i)
    {
      const Eigen::Index p = static_cast<Eigen::Index>(j) * raster.Resolution + i;
      const double x = raster.PixelCentre(i), y = raster.PixelCentre(j);
      if (raster.Region[p] != PixelRegion::Surface)
      {
        EXPECT_EQ(image(p, 0), -7.0);
        continue;
      }
      ++surface;
      worstF = std::max(worstF, std::abs(image(p, 0) - (3.0 * x - 2.0 * y + 0.5)) / scale);
      worstUV = std::max(worstUV, std::hypot(image(p, 1) - x, image(p, 2) - y));
      EXPECT_NEAR(raster.Barycentric.row(p).sum(), 1.0, 1e-15);
      EXPECT_GE(raster.Barycentric.row(p).minCoeff(), 0.0);
    }
  }
  std::cout << "  " << surface << " surface pixels, max relative error of f " << worstF
            << ", of (u, v) " << worstUV << "\n";
  EXPECT_GT(surface, 0.7 * Pi / 4.0 * 256 * 256);
  EXPECT_LE(worstF, 1e-12);
  EXPECT_LE(worstUV, 1e-14);
}

TEST(DiskResampling, LinearFunctionOfTheSurfaceIsReproducedThroughAKnownMap)
{
  // Cylinder of radius 1 and height 2 onto the annulus 0.3 <= r <= 1 (r linear
  // in z): the image value of a linear g(x, y, z) must be g at the image's
  // 3-D position, and that position must lie on the triangle of the pixel.
  const omtparam::TriangleMesh cylinder = syn::MakeCylinder(1.0, 2.0, 64, 20);
  const Eigen::MatrixXd uv = CylinderMap(cylinder, [](double z) { return 0.3 + 0.35 * z; });
  DiskRaster raster;
  ASSERT_TRUE(omtparam::RasterizeDisk(uv, cylinder.F, 300, &raster, 2).Ok());
  Eigen::MatrixXd values(cylinder.V.rows(), 4);
  values.col(0) = 1.5 * cylinder.V.col(0) - 0.25 * cylinder.V.col(1) + 4.0 * cylinder.V.col(2);
  values.col(0).array() -= 2.0;
  values.rightCols(3) = cylinder.V;
  const omtparam::PixelMatrix image = omtparam::InterpolateAtPixels(raster, cylinder.F, values);
  const double scale = values.col(0).cwiseAbs().maxCoeff();
  double worst = 0.0, worstUV = 0.0;
  for (Eigen::Index p = 0; p < raster.NumberOfPixels(); ++p)
  {
    const int t = raster.Triangle[p];
    if (t < 0)
    {
      EXPECT_EQ(image.row(p).cwiseAbs().maxCoeff(), 0.0);
      continue;
    }
    const Eigen::Vector3d position = image.row(p).tail<3>().transpose();
    const omtparam::PixelSample sample = omtparam::SamplePixel(raster, cylinder.V, cylinder.F, p);
    EXPECT_LE((sample.Position - position).norm(), 1e-15);
    const double g = 1.5 * position.x() - 0.25 * position.y() + 4.0 * position.z() - 2.0;
    worst = std::max(worst, std::abs(image(p, 0) - g) / scale);
    // The barycentric coordinates reproduce the pixel centre in the map.
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (int m = 0; m < 3; ++m)
    {
      centre += raster.Barycentric(p, m) * Corner(uv, cylinder.F, t, m);
    }
    const int n = raster.Resolution;
    worstUV = std::max(worstUV,
      (centre -
        Eigen::Vector2d(
          raster.PixelCentre(static_cast<int>(p % n)), raster.PixelCentre(static_cast<int>(p / n))))
        .norm());
  }
  std::cout << "  max relative error of g " << worst << ", of the map " << worstUV << "\n";
  EXPECT_LE(worst, 1e-12);
  EXPECT_LE(worstUV, 1e-14);
}

TEST(DiskResampling, EveryCentreOnAGridThroughPixelCentresIsCoveredOnce)
{
  // Nodes, edges and diagonals pass exactly through pixel centres: only the
  // fill rule decides, and it must give every centre to exactly one triangle.
  const int n = 40;
  const omtparam::TriangleMesh grid = GridOnPixelCentres(18, n);
  const Eigen::MatrixXd uv = grid.V.leftCols(2);
  DiskRaster raster;
  ASSERT_TRUE(omtparam::RasterizeDisk(uv, grid.F, n, &raster).Ok());
  ExpectCoveredExactlyOnce(uv, grid.F, raster);
  // Interior centres: indices 2..36 on each axis.
  const omtparam::DiskRasterCounts counts = omtparam::CountPixels(raster);
  EXPECT_EQ(counts.Overlapping, 0);
  EXPECT_GE(counts.Surface, 35 * 35);
  EXPECT_LE(counts.Surface, 37 * 37);

  // The mirrored map (clockwise triangles) too.
  Eigen::MatrixXd mirrored = uv;
  mirrored.col(0) *= -1.0;
  DiskRaster mirroredRaster;
  ASSERT_TRUE(omtparam::RasterizeDisk(mirrored, grid.F, n, &mirroredRaster).Ok());
  ExpectCoveredExactlyOnce(mirrored, grid.F, mirroredRaster);
}

TEST(DiskResampling, EveryCentreOfAJitteredDiskWithSnappedVerticesIsCoveredOnce)
{
  // A disk map whose interior vertices are jittered, half of them snapped
  // onto pixel centres (so that centres sit on vertices and, often, edges).
  const int n = 64;
  omtparam::TriangleMesh disk = syn::MakeDisk(7);
  const omtparam::MeshTopology topology(disk.NumberOfVertices(), disk.F);
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  Eigen::MatrixXd uv = disk.V.leftCols(2);
  for (int v = 0; v < disk.NumberOfVertices(); ++v)
  {
    if (topology.BoundaryVertices()[v])
    {
      continue;
    }
    Eigen::Vector2d moved =
      uv.row(v).transpose() + Eigen::Vector2d(jitter(generator), jitter(generator));
    if (v % 2 == 0)
    {
      for (int k = 0; k < 2; ++k)
      {
        const int index =
          std::clamp(static_cast<int>(std::floor((moved(k) + 1.0) * 0.5 * n)), 0, n - 1);
        moved(k) = -1.0 + (2.0 * index + 1.0) / n;
      }
    }
    uv.row(v) = moved.transpose();
  }
  ASSERT_GT(omtparam::SignedFaceAreas2D(uv, disk.F).minCoeff(), 0.0) << "jitter folded the map";
  DiskRaster raster;
  ASSERT_TRUE(omtparam::RasterizeDisk(uv, disk.F, n, &raster).Ok());
  ExpectCoveredExactlyOnce(uv, disk.F, raster);
  EXPECT_EQ(omtparam::CountPixels(raster).Overlapping, 0);
}

TEST(DiskResampling, MaskedFractionOfTheDiskIsTheHoleAreaShare)
{
  const std::vector<syn::Circle> holes = { { 0.35, 0.1, 0.25 }, { -0.3, -0.35, 0.2 },
    { -0.25, 0.45, 0.12 } };
  const omtparam::TriangleMesh domain = syn::MakeCircleDomain(holes, 0.03);
  const Eigen::MatrixXd uv = domain.V.leftCols(2);
  for (int n : { 256, 1024 })
  {
    DiskRaster raster;
    ASSERT_TRUE(omtparam::RasterizeDisk(uv, domain.F, n, &raster).Ok());
    const omtparam::DiskRasterCounts counts = omtparam::CountPixels(raster);
    const double h = raster.PixelSize(), pixelArea = h * h;
    EXPECT_EQ(counts.Overlapping, 0);
    EXPECT_EQ(counts.OutsideDisk + counts.Surface + counts.Uncovered, raster.NumberOfPixels());

    // The disk itself (its boundary: the unit circle, one curve, box perimeter 8).
    const double diskBound = PixelAreaBound(8.0, 1, h);
    EXPECT_NEAR((counts.Surface + counts.Uncovered) * pixelArea, Pi, diskBound);

    // The masked part of the disk = the disk minus the map's image (the
    // polygonal holes and the sliver between the outer polygon and the circle),
    // bounded by the unit circle and the map's loops (convex polygons).
    const double mapArea = omtparam::FaceAreas(uv, domain.F).sum();
    int loops = 0;
    const double boxes = LoopBoxPerimeters(uv, domain.F, &loops);
    ASSERT_EQ(loops, 1 + static_cast<int>(holes.size()));
    const double maskBound = PixelAreaBound(boxes + 8.0, loops + 1, h);
    const double maskedArea = counts.Uncovered * pixelArea;
    EXPECT_NEAR(maskedArea, Pi - mapArea, maskBound);
    EXPECT_NEAR(counts.Surface * pixelArea, mapArea, PixelAreaBound(boxes, loops, h));

    // Against the holes' share of the disk: add the polygon-vs-circle difference.
    double holeArea = 0.0;
    for (const syn::Circle& hole : holes)
    {
      holeArea += Pi * hole.Radius * hole.Radius;
    }
    const double polygonGap = std::abs(Pi - mapArea - holeArea);
    const double maskedFraction = maskedArea / ((counts.Surface + counts.Uncovered) * pixelArea);
    std::cout << "  N = " << n << ": masked fraction " << maskedFraction << ", hole share "
              << holeArea / Pi << ", map gap share " << (Pi - mapArea) / Pi << "; |error| "
              << std::abs(maskedArea - (Pi - mapArea)) << " <= bound " << maskBound << "\n";
    EXPECT_NEAR(
      maskedFraction, holeArea / Pi, (maskBound + diskBound + polygonGap) / (Pi - diskBound));
    // Every masked centre is outside the map, every centre outside the disk is uncovered.
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double x = raster.PixelCentre(i), y = raster.PixelCentre(j);
        const PixelRegion region = raster.Region[static_cast<Eigen::Index>(j) * n + i];
        if (x * x + y * y > 1.0)
        {
          ASSERT_EQ(region, PixelRegion::OutsideDisk);
        }
        else
        {
          ASSERT_NE(region, PixelRegion::OutsideDisk);
        }
      }
    }
  }
}

TEST(DiskResampling, PixelCountsPerRegionFollowTheMapsAreaShares)
{
  // Cylinder (radius 1, height 2, area 4 pi) onto the annulus 0.4 <= r <= 1 by
  // two radius profiles: area preserving, r^2 = r0^2 + (1 - r0^2) z / 2, and
  // linear, r = r0 + (1 - r0) z / 2, which shrinks the lower bands. Regions:
  // four bands of equal 3-D area. Pixel counts must give the map's 2-D area of
  // each band (within the discretisation bound) and hence its 3-D area share
  // times the map's area distortion on the band.
  const int around = 128, along = 40, n = 2048;
  const omtparam::TriangleMesh cylinder = syn::MakeCylinder(1.0, 2.0, around, along);
  const double r0 = 0.4;
  const std::vector<std::pair<const char*, Eigen::MatrixXd>> maps = {
    { "area-preserving",
      CylinderMap(
        cylinder, [r0](double z) { return std::sqrt(r0 * r0 + (1.0 - r0 * r0) * z / 2.0); }) },
    { "linear", CylinderMap(cylinder, [r0](double z) { return r0 + (1.0 - r0) * z / 2.0; }) }
  };
  const Eigen::VectorXd area3D = omtparam::FaceAreas(cylinder.V, cylinder.F);
  const int bands = 4;
  std::vector<int> band(cylinder.F.rows());
  for (int t = 0; t < cylinder.F.rows(); ++t)
  {
    const double z = (cylinder.V(cylinder.F(t, 0), 2) + cylinder.V(cylinder.F(t, 1), 2) +
                       cylinder.V(cylinder.F(t, 2), 2)) /
      3.0;
    band[t] = std::min(bands - 1, static_cast<int>(z / 2.0 * bands));
  }
  for (const auto& [name, uv] : maps)
  {
    DiskRaster raster;
    ASSERT_TRUE(omtparam::RasterizeDisk(uv, cylinder.F, n, &raster).Ok());
    const Eigen::VectorXd area2D = omtparam::FaceAreas(uv, cylinder.F);
    const double h = raster.PixelSize();
    std::vector<double> pixels(bands, 0.0), a2(bands, 0.0), a3(bands, 0.0);
    std::vector<double> dmin(bands, 1e300), dmax(bands, 0.0);
    for (int t = 0; t < cylinder.F.rows(); ++t)
    {
      a2[band[t]] += area2D(t);
      a3[band[t]] += area3D(t);
      const double d = (area2D(t) / area2D.sum()) / (area3D(t) / area3D.sum());
      dmin[band[t]] = std::min(dmin[band[t]], d);
      dmax[band[t]] = std::max(dmax[band[t]], d);
    }
    Eigen::Index surface = 0;
    for (Eigen::Index p = 0; p < raster.NumberOfPixels(); ++p)
    {
      if (raster.Triangle[p] >= 0)
      {
        pixels[band[raster.Triangle[p]]] += 1.0;
        ++surface;
      }
    }
    // Band b lies between the rings 10 b and 10 (b + 1), two convex polygons.
    auto ringBox = [&](int ring)
    {
      const Eigen::MatrixXd points = uv.middleRows(ring * around, around);
      return 2.0 * ((points.colwise().maxCoeff() - points.colwise().minCoeff()).sum());
    };
    const int ringsPerBand = along / bands;
    const double surfaceBound = PixelAreaBound(ringBox(0) + ringBox(along), 2, h);
    double worst = 0.0;
    std::cout << "  " << name << " map:";
    for (int b = 0; b < bands; ++b)
    {
      const double bound =
        PixelAreaBound(ringBox(b * ringsPerBand) + ringBox((b + 1) * ringsPerBand), 2, h);
      EXPECT_NEAR(pixels[b] * h * h, a2[b], bound) << name << " band " << b;
      const double pixelShare = pixels[b] / surface;
      const double share2D = a2[b] / area2D.sum();
      const double share3D = a3[b] / area3D.sum();
      // |P_b / S - a_b / A| <= (bound_b + (a_b / A) bound_S) / (A - bound_S).
      const double slack = (bound + share2D * surfaceBound) / (area2D.sum() - surfaceBound);
      EXPECT_NEAR(pixelShare, share2D, slack) << name << " band " << b;
      worst = std::max(worst, std::abs(pixelShare - share2D) / slack);
      EXPECT_GE(pixelShare, dmin[b] * share3D - slack) << name << " band " << b;
      EXPECT_LE(pixelShare, dmax[b] * share3D + slack) << name << " band " << b;
      std::cout << " band " << b << " pixel share " << pixelShare << " (3-D " << share3D
                << ", distortion " << dmin[b] << ".." << dmax[b] << ", slack " << slack << ")";
    }
    std::cout << "; worst error / bound " << worst << "\n";
  }
}

TEST(DiskResampling, NearestPixelLookupRoundTrips)
{
  const omtparam::TriangleMesh domain = syn::MakeCircleDomain({ { 0.2, -0.1, 0.3 } }, 0.05);
  const Eigen::MatrixXd uv = domain.V.leftCols(2);
  const int n = 200;
  DiskRaster raster;
  ASSERT_TRUE(omtparam::RasterizeDisk(uv, domain.F, n, &raster).Ok());

  // Surface point -> map point -> nearest pixel -> its triangle and 3-D point.
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::uniform_int_distribution<int> face(0, static_cast<int>(domain.F.rows()) - 1);
  int sameTriangle = 0, centreInTriangle = 0, onEdge = 0, hits = 0;
  for (int s = 0; s < 20000; ++s)
  {
    const int t = face(generator);
    double a = uniform(generator), b = uniform(generator);
    if (a + b > 1.0)
    {
      a = 1.0 - a;
      b = 1.0 - b;
    }
    const Eigen::Vector3d bary(1.0 - a - b, a, b);
    Eigen::Vector2d point = Eigen::Vector2d::Zero();
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    for (int m = 0; m < 3; ++m)
    {
      point += bary(m) * Corner(uv, domain.F, t, m);
      position += bary(m) * domain.V.row(domain.F(t, m)).transpose();
    }
    const omtparam::PixelSample sample =
      omtparam::LookUpPixel(raster, domain.V, domain.F, point.x(), point.y());
    ASSERT_GE(sample.Pixel, 0);
    const Eigen::Vector2d centre(raster.PixelCentre(static_cast<int>(sample.Pixel % n)),
      raster.PixelCentre(static_cast<int>(sample.Pixel / n)));
    // The pixel's square contains the point.
    EXPECT_LE((point - centre).cwiseAbs().maxCoeff(), 0.5 * raster.PixelSize() * (1.0 + 1e-12));
    if (sample.Triangle < 0)
    {
      continue; // the centre fell in a hole or outside the outer polygon
    }
    ++hits;
    // The identity map: the 3-D point shown is the pixel centre, within half a diagonal.
    EXPECT_LE((sample.Position - position).norm(), std::sqrt(0.5) * raster.PixelSize() + 1e-14);
    EXPECT_NEAR(sample.Position.x(), centre.x(), 1e-14);
    EXPECT_NEAR(sample.Position.y(), centre.y(), 1e-14);
    const Eigen::Vector2d c0 = Corner(uv, domain.F, t, 0), c1 = Corner(uv, domain.F, t, 1),
                          c2 = Corner(uv, domain.F, t, 2);
    const int side = ExactOrientation(c0, c1, c2);
    const bool strictlyInside = side * ExactOrientation(c0, c1, centre) > 0 &&
      side * ExactOrientation(c1, c2, centre) > 0 && side * ExactOrientation(c2, c0, centre) > 0;
    if (strictlyInside)
    {
      // The centre lies in t: the lookup must return t.
      ++centreInTriangle;
      sameTriangle += sample.Triangle == t ? 1 : 0;
    }
    else if (InClosedTriangle(uv, domain.F, t, centre))
    {
      // On an edge or vertex of t: t or a neighbour sharing it.
      ++onEdge;
      int shared = 0;
      for (int m = 0; m < 3; ++m)
      {
        for (int k = 0; k < 3; ++k)
        {
          shared += domain.F(t, m) == domain.F(sample.Triangle, k) ? 1 : 0;
        }
      }
      EXPECT_GE(shared, 1) << "triangle " << t << " looked up as " << sample.Triangle;
    }
  }
  std::cout << "  " << hits << " lookups on the surface, " << centreInTriangle
            << " with the pixel centre inside the sampled triangle, " << sameTriangle
            << " returned that triangle; " << onEdge << " centres on its edges\n";
  EXPECT_GT(centreInTriangle, 2000);
  EXPECT_EQ(sameTriangle, centreInTriangle);

  // Pixel -> triangle + barycentric -> 3-D point -> back to the same pixel.
  int roundTrips = 0;
  for (Eigen::Index p = 0; p < raster.NumberOfPixels(); ++p)
  {
    const omtparam::PixelSample sample = omtparam::SamplePixel(raster, domain.V, domain.F, p);
    if (sample.Triangle < 0)
    {
      continue;
    }
    // Barycentric coordinates of the 3-D point in its triangle, then its map point.
    const Eigen::Vector3d a = domain.V.row(domain.F(sample.Triangle, 0)).transpose();
    const Eigen::Vector3d b = domain.V.row(domain.F(sample.Triangle, 1)).transpose();
    const Eigen::Vector3d c = domain.V.row(domain.F(sample.Triangle, 2)).transpose();
    Eigen::Matrix<double, 3, 2> edges;
    edges << b - a, c - a;
    const Eigen::Vector2d st = edges.colPivHouseholderQr().solve(sample.Position - a);
    const Eigen::Vector2d point = (1.0 - st.sum()) * Corner(uv, domain.F, sample.Triangle, 0) +
      st(0) * Corner(uv, domain.F, sample.Triangle, 1) +
      st(1) * Corner(uv, domain.F, sample.Triangle, 2);
    const omtparam::PixelSample back =
      omtparam::LookUpPixel(raster, domain.V, domain.F, point.x(), point.y());
    ASSERT_EQ(back.Pixel, p);
    ASSERT_EQ(back.Triangle, sample.Triangle);
    ++roundTrips;
  }
  EXPECT_EQ(roundTrips, omtparam::CountPixels(raster).Surface);
}

TEST(DiskResampling, ResultDoesNotDependOnThreadsOrRowSplits)
{
  omtparam::synthetic::ColonTubeParameters parameters;
  parameters.Around = 48;
  parameters.Along = 60;
  const omtparam::TriangleMesh tube = syn::MakeColonTube(parameters);
  // Ends of the tube: the map by cross-section index and angle index.
  Eigen::MatrixXd uv(tube.V.rows(), 2);
  for (int i = 0; i <= parameters.Along; ++i)
  {
    for (int j = 0; j < parameters.Around; ++j)
    {
      const double r = 0.2 + 0.8 * i / parameters.Along, angle = 2.0 * Pi * j / parameters.Around;
      uv.row(i * parameters.Around + j) << r * std::cos(angle), r * std::sin(angle);
    }
  }
  DiskRaster one, two, split;
  ASSERT_TRUE(omtparam::RasterizeDisk(uv, tube.F, 333, &one, 1).Ok());
  ASSERT_TRUE(omtparam::RasterizeDisk(uv, tube.F, 333, &two, 2).Ok());
  omtparam::DiskRasterizer rasterizer;
  ASSERT_TRUE(rasterizer.Prepare(uv, tube.F, 333).Ok());
  rasterizer.Allocate(&split);
  for (int row = 333; row > 0;)
  {
    const int begin = std::max(0, row - 1 - (row * 7) % 13);
    rasterizer.RasterizeRows(begin, row, &split);
    row = begin;
  }
  for (const DiskRaster* other : { &two, &split })
  {
    EXPECT_EQ(other->Triangle, one.Triangle);
    EXPECT_EQ(other->Coverage, one.Coverage);
    EXPECT_TRUE(other->Region == one.Region);
    EXPECT_EQ((other->Barycentric - one.Barycentric).cwiseAbs().maxCoeff(), 0.0);
  }
  EXPECT_EQ(omtparam::CountPixels(one).Overlapping, 0);
  const omtparam::PixelMatrix a = omtparam::InterpolateAtPixels(one, tube.F, tube.V, 0.0, 1);
  const omtparam::PixelMatrix b = omtparam::InterpolateAtPixels(one, tube.F, tube.V, 0.0, 2);
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
}

TEST(DiskResampling, OverlapsAreCountedAndTheLowestTriangleWins)
{
  // Two copies of the same disk map: every centre covered twice, the first copy shown.
  const omtparam::TriangleMesh disk = syn::MakeDisk(5);
  const omtparam::TriangleMesh twice = syn::AppendMeshes(disk, disk);
  DiskRaster raster;
  ASSERT_TRUE(omtparam::RasterizeDisk(twice.V.leftCols(2), twice.F, 64, &raster).Ok());
  const omtparam::DiskRasterCounts counts = omtparam::CountPixels(raster);
  EXPECT_GT(counts.Surface, 0);
  EXPECT_EQ(counts.Overlapping, counts.Surface);
  for (Eigen::Index p = 0; p < raster.NumberOfPixels(); ++p)
  {
    EXPECT_LT(raster.Triangle[p], disk.NumberOfFaces());
  }
}

TEST(DiskResampling, RejectsBadInput)
{
  const omtparam::TriangleMesh disk = syn::MakeDisk(3);
  const Eigen::MatrixXd uv = disk.V.leftCols(2);
  DiskRaster raster;
  EXPECT_EQ(
    omtparam::RasterizeDisk(uv, disk.F, 0, &raster).Code, omtparam::StatusCode::InvalidParameter);
  EXPECT_EQ(omtparam::RasterizeDisk(uv, disk.F, omtparam::MaximumDiskResolution + 1, &raster).Code,
    omtparam::StatusCode::InvalidParameter);
  Eigen::MatrixXi badF = disk.F;
  badF(2, 1) = static_cast<int>(uv.rows());
  const omtparam::Status bad = omtparam::RasterizeDisk(uv, badF, 16, &raster);
  EXPECT_EQ(bad.Code, omtparam::StatusCode::InvalidCellIndices);
  EXPECT_EQ(bad.Message.find('\n'), std::string::npos);
  Eigen::MatrixXd nanUV = uv;
  nanUV(4, 1) = std::nan("");
  const omtparam::Status nan = omtparam::RasterizeDisk(nanUV, disk.F, 16, &raster);
  EXPECT_EQ(nan.Code, omtparam::StatusCode::NonFiniteCoordinates);
  EXPECT_NE(nan.Message.find("NaN"), std::string::npos);
  // Zero-area triangles cover nothing; an empty mesh gives an uncovered disk.
  Eigen::MatrixXd flat = uv;
  flat.col(1).setZero();
  ASSERT_TRUE(omtparam::RasterizeDisk(flat, disk.F, 16, &raster).Ok());
  EXPECT_EQ(omtparam::CountPixels(raster).Surface, 0);
  ASSERT_TRUE(omtparam::RasterizeDisk(uv, Eigen::MatrixXi(0, 3), 16, &raster).Ok());
  const omtparam::DiskRasterCounts empty = omtparam::CountPixels(raster);
  EXPECT_EQ(empty.Surface, 0);
  EXPECT_GT(empty.Uncovered, 0);
  EXPECT_EQ(omtparam::NearestPixel(raster, 1.5, 0.0), -1);
  EXPECT_EQ(omtparam::NearestPixel(raster, std::nan(""), 0.0), -1);
  EXPECT_EQ(omtparam::NearestPixel(raster, 1.0, 1.0), raster.NumberOfPixels() - 1);
  EXPECT_EQ(omtparam::NearestPixel(raster, -1.0, -1.0), 0);
}

} // namespace
