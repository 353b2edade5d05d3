// SPDX-License-Identifier: GPL-3.0-or-later
#include "DiskResampling.h"

#include "Threads.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

namespace omtparam
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

/// Sign of the orientation of (a, b, p): +1 when p lies left of a -> b, -1
/// right, 0 on the line. Exact: a floating-point filter (Shewchuk's orient2d
/// bound) decides almost every case, CGAL's exact predicate the rest. The
/// result is exactly antisymmetric in (a, b), which makes shared edges
/// consistent between their two triangles.
int Orientation(double ax, double ay, double bx, double by, double px, double py)
{
  const double detLeft = (ax - px) * (by - py);
  const double detRight = (ay - py) * (bx - px);
  const double det = detLeft - detRight;
  constexpr double epsilon = std::numeric_limits<double>::epsilon() / 2.0; // 2^-53
  constexpr double errorBound = (3.0 + 16.0 * epsilon) * epsilon;
  const double bound = errorBound * (std::abs(detLeft) + std::abs(detRight));
  if (det > bound)
  {
    return 1;
  }
  if (-det > bound)
  {
    return -1;
  }
  switch (
    CGAL::orientation(Kernel::Point_2(ax, ay), Kernel::Point_2(bx, by), Kernel::Point_2(px, py)))
  {
    case CGAL::LEFT_TURN:
      return 1;
    case CGAL::RIGHT_TURN:
      return -1;
    default:
      return 0;
  }
}

/// Top-left fill rule (in image-row order, rows of increasing y): a centre on
/// an edge belongs to the triangle for which the edge, traversed
/// counter-clockwise, goes towards decreasing y, or runs along +x when
/// horizontal. For the reversed edge exactly the opposite holds, so a centre
/// on a shared edge belongs to exactly one of its two triangles.
bool OwnsEdge(double dx, double dy)
{
  return dy < 0.0 || (dy == 0.0 && dx > 0.0);
}

/// Index of the first pixel centre >= lo and of the last <= hi along one axis
/// (empty when first > last), with the centres computed as the rasteriser does.
void CentreSpan(double lo, double hi, int n, int* first, int* last)
{
  auto centre = [n](int k) { return -1.0 + (2.0 * k + 1.0) / n; };
  const double scaledLo = std::floor((lo + 1.0) * 0.5 * n - 0.5);
  const double scaledHi = std::floor((hi + 1.0) * 0.5 * n - 0.5);
  if (scaledHi < -1.0 || scaledLo > n)
  {
    *first = 0;
    *last = -1;
    return;
  }
  int a = static_cast<int>(std::max(scaledLo, 0.0));
  int b = static_cast<int>(std::min(scaledHi + 1.0, static_cast<double>(n - 1)));
  while (a > 0 && centre(a - 1) >= lo)
  {
    --a;
  }
  while (a < n && centre(a) < lo)
  {
    ++a;
  }
  while (b < n - 1 && centre(b + 1) <= hi)
  {
    ++b;
  }
  while (b >= 0 && centre(b) > hi)
  {
    --b;
  }
  *first = a;
  *last = b;
}

/// Runs body(begin, end) over [0, count) in chunks of `chunk`, on `threads`
/// std::threads that take chunks in turn.
template <typename Body>
void ParallelChunks(Eigen::Index count, Eigen::Index chunk, int threads, const Body& body)
{
  const Eigen::Index chunks = (count + chunk - 1) / chunk;
  if (threads <= 0)
  {
    threads = static_cast<int>(HardwareThreads());
  }
  threads = static_cast<int>(std::min<Eigen::Index>(threads, chunks));
  std::atomic<Eigen::Index> next(0);
  auto work = [&]()
  {
    for (Eigen::Index c = next++; c < chunks; c = next++)
    {
      body(c * chunk, std::min(count, (c + 1) * chunk));
    }
  };
  if (threads <= 1)
  {
    work();
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (int t = 1; t < threads; ++t)
  {
    pool.emplace_back(work);
  }
  work();
  for (std::thread& thread : pool)
  {
    thread.join();
  }
}
} // namespace

Status DiskRasterizer::Prepare(const Eigen::MatrixXd& uv, const Eigen::MatrixXi& f, int resolution)
{
  this->UV = nullptr;
  this->F = nullptr;
  this->N = 0;
  if (resolution < 1 || resolution > MaximumDiskResolution)
  {
    return Status(StatusCode::InvalidParameter,
      "resolution " + std::to_string(resolution) + " is out of range: use 1 to " +
        std::to_string(MaximumDiskResolution) + " pixels per side");
  }
  if (uv.cols() < 2)
  {
    return Status(StatusCode::InvalidParameter,
      "the map has " + std::to_string(uv.cols()) + " coordinates per vertex: need 2 (u, v)");
  }
  if (f.rows() > 0 && f.cols() != 3)
  {
    return Status(StatusCode::InvalidCellIndices,
      "faces have " + std::to_string(f.cols()) + " corners: need triangles");
  }
  const Eigen::Index numberOfFaces = f.rows();
  const Eigen::Index numberOfVertices = uv.rows();
  Eigen::Index badIndices = 0, nonFinite = 0;
  for (Eigen::Index t = 0; t < numberOfFaces; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int v = f(t, k);
      if (v < 0 || v >= numberOfVertices)
      {
        ++badIndices;
      }
      else if (!std::isfinite(uv(v, 0)) || !std::isfinite(uv(v, 1)))
      {
        ++nonFinite;
      }
    }
  }
  if (badIndices > 0)
  {
    return Status(StatusCode::InvalidCellIndices,
      std::to_string(badIndices) + " triangle corners index no vertex of the map (" +
        std::to_string(numberOfVertices) + " vertices): fix the connectivity");
  }
  if (nonFinite > 0)
  {
    return Status(StatusCode::NonFiniteCoordinates,
      std::to_string(nonFinite) +
        " triangle corners have a NaN or infinite map coordinate: recompute the map");
  }

  this->UV = &uv;
  this->F = &f;
  this->N = resolution;
  // About 128 bands: enough to balance the threads, few enough that a
  // triangle usually lies in one band.
  this->BandHeight = std::max(1, (resolution + 127) / 128);
  const int numberOfBands = (resolution + this->BandHeight - 1) / this->BandHeight;

  this->RowMin.assign(numberOfFaces, 0);
  this->RowMax.assign(numberOfFaces, -1);
  this->ColumnMin.assign(numberOfFaces, 0);
  this->ColumnMax.assign(numberOfFaces, -1);
  std::vector<Eigen::Index> counts(numberOfBands + 1, 0);
  for (Eigen::Index t = 0; t < numberOfFaces; ++t)
  {
    const double ax = uv(f(t, 0), 0), ay = uv(f(t, 0), 1);
    const double bx = uv(f(t, 1), 0), by = uv(f(t, 1), 1);
    const double cx = uv(f(t, 2), 0), cy = uv(f(t, 2), 1);
    if (Orientation(ax, ay, bx, by, cx, cy) == 0)
    {
      continue; // zero area: covers no centre
    }
    CentreSpan(std::min({ ax, bx, cx }), std::max({ ax, bx, cx }), resolution, &this->ColumnMin[t],
      &this->ColumnMax[t]);
    CentreSpan(std::min({ ay, by, cy }), std::max({ ay, by, cy }), resolution, &this->RowMin[t],
      &this->RowMax[t]);
    if (this->ColumnMin[t] > this->ColumnMax[t] || this->RowMin[t] > this->RowMax[t])
    {
      this->RowMin[t] = 0;
      this->RowMax[t] = -1;
      continue;
    }
    for (int b = this->RowMin[t] / this->BandHeight; b <= this->RowMax[t] / this->BandHeight; ++b)
    {
      ++counts[b + 1];
    }
  }
  for (int b = 0; b < numberOfBands; ++b)
  {
    counts[b + 1] += counts[b];
  }
  this->BandStart = counts;
  this->BandTriangles.resize(counts[numberOfBands]);
  for (Eigen::Index t = 0; t < numberOfFaces; ++t)
  {
    if (this->RowMin[t] > this->RowMax[t])
    {
      continue;
    }
    for (int b = this->RowMin[t] / this->BandHeight; b <= this->RowMax[t] / this->BandHeight; ++b)
    {
      this->BandTriangles[counts[b]++] = static_cast<int>(t);
    }
  }
  return Status::Success();
}

void DiskRasterizer::Allocate(DiskRaster* raster) const
{
  const Eigen::Index pixels = static_cast<Eigen::Index>(this->N) * this->N;
  raster->Resolution = this->N;
  raster->Triangle.resize(pixels);
  raster->Barycentric.resize(pixels, 3);
  raster->Region.resize(pixels);
  raster->Coverage.resize(pixels);
}

void DiskRasterizer::RasterizeRows(int rowBegin, int rowEnd, DiskRaster* raster) const
{
  const int n = this->N;
  rowBegin = std::max(rowBegin, 0);
  rowEnd = std::min(rowEnd, n);
  if (!this->UV || rowBegin >= rowEnd)
  {
    return;
  }
  const Eigen::MatrixXd& uv = *this->UV;
  const Eigen::MatrixXi& f = *this->F;
  const Eigen::Index first = static_cast<Eigen::Index>(rowBegin) * n;
  const Eigen::Index last = static_cast<Eigen::Index>(rowEnd) * n;
  std::fill(raster->Triangle.begin() + first, raster->Triangle.begin() + last, -1);
  std::fill(raster->Coverage.begin() + first, raster->Coverage.begin() + last, 0);
  raster->Barycentric.middleRows(first, last - first).setZero();
  auto centre = [n](int k) { return -1.0 + (2.0 * k + 1.0) / n; };

  for (int band = rowBegin / this->BandHeight; band * this->BandHeight < rowEnd; ++band)
  {
    const int bandBegin = std::max(rowBegin, band * this->BandHeight);
    const int bandEnd = std::min(rowEnd, (band + 1) * this->BandHeight);
    for (Eigen::Index k = this->BandStart[band]; k < this->BandStart[band + 1]; ++k)
    {
      const int t = this->BandTriangles[k];
      // Corners in counter-clockwise order; corner[m] is the position in F's row.
      int corner[3] = { 0, 1, 2 };
      double x[3], y[3];
      for (int m = 0; m < 3; ++m)
      {
        x[m] = uv(f(t, m), 0);
        y[m] = uv(f(t, m), 1);
      }
      if (Orientation(x[0], y[0], x[1], y[1], x[2], y[2]) < 0)
      {
        std::swap(corner[1], corner[2]);
        std::swap(x[1], x[2]);
        std::swap(y[1], y[2]);
      }
      // Edge m is opposite corner m: from corner m+1 to corner m+2.
      bool owns[3];
      for (int m = 0; m < 3; ++m)
      {
        const int a = (m + 1) % 3, b = (m + 2) % 3;
        owns[m] = OwnsEdge(x[b] - x[a], y[b] - y[a]);
      }
      const int j0 = std::max(bandBegin, this->RowMin[t]);
      const int j1 = std::min(bandEnd - 1, this->RowMax[t]);
      for (int j = j0; j <= j1; ++j)
      {
        const double py = centre(j);
        for (int i = this->ColumnMin[t]; i <= this->ColumnMax[t]; ++i)
        {
          const double px = centre(i);
          bool inside = true;
          for (int m = 0; m < 3 && inside; ++m)
          {
            const int a = (m + 1) % 3, b = (m + 2) % 3;
            const int side = Orientation(x[a], y[a], x[b], y[b], px, py);
            inside = side > 0 || (side == 0 && owns[m]);
          }
          if (!inside)
          {
            continue;
          }
          const Eigen::Index p = static_cast<Eigen::Index>(j) * n + i;
          std::uint8_t& coverage = raster->Coverage[p];
          coverage = coverage == 255 ? coverage : static_cast<std::uint8_t>(coverage + 1);
          if (raster->Triangle[p] >= 0)
          {
            continue; // an overlapping map: the lowest triangle id stays
          }
          raster->Triangle[p] = t;
          // lambda_m = area of (p, edge m) / area of the triangle.
          double lambda[3], sum = 0.0;
          for (int m = 0; m < 3; ++m)
          {
            const int a = (m + 1) % 3, b = (m + 2) % 3;
            const double value = (x[a] - px) * (y[b] - py) - (y[a] - py) * (x[b] - px);
            lambda[m] = value > 0.0 ? value : 0.0;
            sum += lambda[m];
          }
          for (int m = 0; m < 3; ++m)
          {
            raster->Barycentric(p, corner[m]) = sum > 0.0 ? lambda[m] / sum : 1.0 / 3.0;
          }
        }
      }
    }
  }

  for (int j = rowBegin; j < rowEnd; ++j)
  {
    const double py = centre(j);
    for (int i = 0; i < n; ++i)
    {
      const Eigen::Index p = static_cast<Eigen::Index>(j) * n + i;
      const double px = centre(i);
      raster->Region[p] = raster->Triangle[p] >= 0
        ? PixelRegion::Surface
        : (px * px + py * py <= 1.0 ? PixelRegion::Uncovered : PixelRegion::OutsideDisk);
    }
  }
}

Status RasterizeDisk(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F, int resolution,
  DiskRaster* raster, int threads)
{
  DiskRasterizer rasterizer;
  const Status status = rasterizer.Prepare(UV, F, resolution);
  if (!status.Ok())
  {
    return status;
  }
  rasterizer.Allocate(raster);
  // Chunks of 8 rows, taken in turn: the middle rows hold most triangles.
  ParallelChunks(resolution, 8, threads,
    [&](Eigen::Index begin, Eigen::Index end)
    { rasterizer.RasterizeRows(static_cast<int>(begin), static_cast<int>(end), raster); });
  return Status::Success();
}

DiskRasterCounts CountPixels(const DiskRaster& raster)
{
  DiskRasterCounts counts;
  for (Eigen::Index p = 0; p < raster.NumberOfPixels(); ++p)
  {
    switch (raster.Region[p])
    {
      case PixelRegion::OutsideDisk:
        ++counts.OutsideDisk;
        break;
      case PixelRegion::Surface:
        ++counts.Surface;
        break;
      case PixelRegion::Uncovered:
        ++counts.Uncovered;
        break;
    }
    counts.Overlapping += raster.Coverage[p] > 1 ? 1 : 0;
  }
  return counts;
}

void InterpolateAtPixels(const DiskRaster& raster, const Eigen::MatrixXi& F,
  const Eigen::MatrixXd& values, Eigen::Index pixelBegin, Eigen::Index pixelEnd, double* out,
  double fill)
{
  const Eigen::Index k = values.cols();
  for (Eigen::Index p = pixelBegin; p < pixelEnd; ++p, out += k)
  {
    const int t = raster.Triangle[p];
    if (t < 0)
    {
      std::fill(out, out + k, fill);
      continue;
    }
    const double l0 = raster.Barycentric(p, 0), l1 = raster.Barycentric(p, 1),
                 l2 = raster.Barycentric(p, 2);
    const int v0 = F(t, 0), v1 = F(t, 1), v2 = F(t, 2);
    for (Eigen::Index c = 0; c < k; ++c)
    {
      out[c] = l0 * values(v0, c) + l1 * values(v1, c) + l2 * values(v2, c);
    }
  }
}

PixelMatrix InterpolateAtPixels(const DiskRaster& raster, const Eigen::MatrixXi& F,
  const Eigen::MatrixXd& values, double fill, int threads)
{
  PixelMatrix image(raster.NumberOfPixels(), values.cols());
  if (values.cols() > 0)
  {
    ParallelChunks(raster.NumberOfPixels(), std::max<Eigen::Index>(raster.Resolution, 1) * 8,
      threads,
      [&](Eigen::Index begin, Eigen::Index end)
      { InterpolateAtPixels(raster, F, values, begin, end, image.row(begin).data(), fill); });
  }
  return image;
}

Eigen::Index NearestPixel(const DiskRaster& raster, double u, double v)
{
  if (!(u >= -1.0 && u <= 1.0 && v >= -1.0 && v <= 1.0) || raster.Resolution < 1)
  {
    return -1;
  }
  const int n = raster.Resolution;
  const int i = std::min(n - 1, static_cast<int>(std::floor((u + 1.0) * 0.5 * n)));
  const int j = std::min(n - 1, static_cast<int>(std::floor((v + 1.0) * 0.5 * n)));
  return static_cast<Eigen::Index>(j) * n + i;
}

PixelSample SamplePixel(
  const DiskRaster& raster, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, Eigen::Index pixel)
{
  PixelSample sample;
  if (pixel < 0 || pixel >= raster.NumberOfPixels())
  {
    return sample;
  }
  sample.Pixel = pixel;
  sample.Triangle = raster.Triangle[pixel];
  if (sample.Triangle < 0)
  {
    return sample;
  }
  sample.Barycentric = raster.Barycentric.row(pixel).transpose();
  const Eigen::Index dimension = std::min<Eigen::Index>(3, V.cols());
  for (int m = 0; m < 3; ++m)
  {
    for (Eigen::Index c = 0; c < dimension; ++c)
    {
      sample.Position(c) += sample.Barycentric(m) * V(F(sample.Triangle, m), c);
    }
  }
  return sample;
}

PixelSample LookUpPixel(
  const DiskRaster& raster, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double u, double v)
{
  return SamplePixel(raster, V, F, NearestPixel(raster, u, v));
}

} // namespace omtparam
