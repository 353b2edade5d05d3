// SPDX-License-Identifier: GPL-3.0-or-later
// Resampling of a surface onto an image of the unit disk ("flat maps"): every
// triangle of a planar map is rasterised over the pixel centres it covers, so
// that each pixel knows its covering triangle and barycentric coordinates;
// per-vertex attributes are then interpolated into the image and any pixel can
// be located on the 3-D surface.
//
// The image is Resolution x Resolution pixels covering the square [-1, 1]^2.
// Pixel (i, j) (column i, row j, both from 0) has its centre at
//   x_i = -1 + (2 i + 1) / N,  y_j = -1 + (2 j + 1) / N
// and index j N + i (rows of increasing y, the layout of a vtkImageData with
// origin (-1 + 1/N, -1 + 1/N) and spacing 2/N).
//
// Coverage is decided with exact orientation predicates (a floating-point
// filter, exact arithmetic when the filter cannot decide) and the top-left
// fill rule, so every pixel centre inside a non-overlapping map belongs to
// exactly one triangle, including centres exactly on edges and vertices.
// Triangles of either orientation are rasterised (a mirrored map works);
// zero-area triangles cover nothing. Where a folded map covers a centre more
// than once, the lowest triangle id wins and the overlap is counted.
#ifndef OMTParam_Core_DiskResampling_h
#define OMTParam_Core_DiskResampling_h

#include "OMTStatus.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace omtparam
{

/// What lies under a pixel centre.
enum class PixelRegion : std::int8_t
{
  OutsideDisk = 0, ///< outside the closed unit disk and covered by no triangle
  Surface = 1,     ///< covered by a triangle of the map
  Uncovered = 2    ///< inside the closed unit disk but covered by no triangle (hole or gap)
};

/// Per-pixel result of rasterising a map; arrays have Resolution^2 entries in
/// pixel index order j N + i.
struct DiskRaster
{
  int Resolution = 0;
  /// Covering triangle (row of F), -1 where none.
  std::vector<int> Triangle;
  /// Barycentric coordinates of the pixel centre in its triangle, with respect
  /// to the triangle's corners F(t, 0), F(t, 1), F(t, 2); non-negative, sum 1.
  /// Zero where no triangle covers the pixel.   N^2 by 3
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> Barycentric;
  /// PixelRegion of every pixel.
  std::vector<PixelRegion> Region;
  /// Number of triangles covering the centre (saturates at 255); 1 on the
  /// surface of a non-overlapping map.
  std::vector<std::uint8_t> Coverage;

  Eigen::Index NumberOfPixels() const
  {
    return static_cast<Eigen::Index>(this->Resolution) * this->Resolution;
  }
  /// Width of a pixel, 2 / N.
  double PixelSize() const { return 2.0 / this->Resolution; }
  /// Centre of column i (x) or row j (y).
  double PixelCentre(int index) const { return -1.0 + (2.0 * index + 1.0) / this->Resolution; }
};

/// Totals of a raster.
struct DiskRasterCounts
{
  Eigen::Index OutsideDisk = 0;
  Eigen::Index Surface = 0;
  Eigen::Index Uncovered = 0;
  /// Pixels covered by more than one triangle (a folded or overlapping map).
  Eigen::Index Overlapping = 0;
};

/// Rasterises a planar map in two passes that callers may run in parallel:
/// Prepare() checks the input and bins the triangles by bands of rows, then
/// RasterizeRows() fills any set of rows. Calls of RasterizeRows() on disjoint
/// row ranges are thread-safe, and the result does not depend on how the rows
/// are split among threads.
class DiskRasterizer
{
public:
  /// Checks the input and bins the triangles. UV and F are referenced, not
  /// copied: they must outlive the rasterizer.
  ///   UV  #V by 2 (or more; the first two columns are used) map positions
  ///   F   #F by 3 vertex indices into UV
  ///   resolution  N >= 1 pixels per side
  /// Fails with InvalidParameter (N < 1 or too large), InvalidCellIndices or
  /// NonFiniteCoordinates (a vertex of some triangle has a NaN or infinite
  /// position).
  Status Prepare(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F, int resolution);

  /// Sizes `raster` for the prepared resolution (contents unspecified until
  /// every row has been rasterised).
  void Allocate(DiskRaster* raster) const;

  /// Rasterises rows [rowBegin, rowEnd) of `raster` (allocated by Allocate()):
  /// Triangle, Barycentric, Region and Coverage of those rows.
  void RasterizeRows(int rowBegin, int rowEnd, DiskRaster* raster) const;

  int Resolution() const { return this->N; }

private:
  const Eigen::MatrixXd* UV = nullptr;
  const Eigen::MatrixXi* F = nullptr;
  int N = 0;
  int BandHeight = 8;
  /// Triangles whose row span meets band b: BandTriangles[BandStart[b] ..
  /// BandStart[b+1]), in increasing triangle id.
  std::vector<Eigen::Index> BandStart;
  std::vector<int> BandTriangles;
  /// Row span [RowMin, RowMax] of each triangle's pixel centres (empty: min > max).
  std::vector<int> RowMin, RowMax, ColumnMin, ColumnMax;
};

/// Rasterises a map onto an N x N image of [-1, 1]^2 (see DiskRasterizer),
/// rows spread over `threads` std::threads (0 = hardware concurrency).
Status RasterizeDisk(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& F, int resolution,
  DiskRaster* raster, int threads = 0);

/// Counts the pixels of each region and the overlapping ones.
DiskRasterCounts CountPixels(const DiskRaster& raster);

/// Barycentric interpolation of per-vertex attributes at pixels [pixelBegin,
/// pixelEnd): out[(p - pixelBegin) k + c] = sum_m lambda_m values(F(t, m), c)
/// for a covered pixel p with triangle t, `fill` elsewhere. Thread-safe.
///   values  #V by k attributes, out  (pixelEnd - pixelBegin) k doubles
void InterpolateAtPixels(const DiskRaster& raster, const Eigen::MatrixXi& F,
  const Eigen::MatrixXd& values, Eigen::Index pixelBegin, Eigen::Index pixelEnd, double* out,
  double fill = 0.0);

/// Pixel values, one row per pixel (row-major: a pixel's k values are contiguous).
using PixelMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The same over the whole image, rows spread over `threads` std::threads.
///   returns N^2 by k (row p = pixel p)
PixelMatrix InterpolateAtPixels(const DiskRaster& raster, const Eigen::MatrixXi& F,
  const Eigen::MatrixXd& values, double fill = 0.0, int threads = 0);

/// Index of the pixel whose square contains (u, v) (points on the square's
/// border go to the pixel above / to the right, clamped to the image); -1
/// when (u, v) is outside [-1, 1]^2 or not finite.
Eigen::Index NearestPixel(const DiskRaster& raster, double u, double v);

/// What a pixel shows of the surface.
struct PixelSample
{
  Eigen::Index Pixel = -1;
  int Triangle = -1;                                     ///< -1: the pixel shows no surface
  Eigen::Vector3d Barycentric = Eigen::Vector3d::Zero(); ///< in the triangle's corner order
  Eigen::Vector3d Position = Eigen::Vector3d::Zero();    ///< sum_m lambda_m V(F(t, m))
};

/// Nearest-pixel lookup: the pixel containing (u, v), its triangle, the
/// barycentric coordinates of its centre and the 3-D point it shows.
///   V  #V by 3 surface positions (same vertices as the map)
PixelSample LookUpPixel(
  const DiskRaster& raster, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double u, double v);

/// The same for a pixel index.
PixelSample SamplePixel(
  const DiskRaster& raster, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, Eigen::Index pixel);

/// Largest resolution Prepare() accepts (the image must stay indexable).
constexpr int MaximumDiskResolution = 32768;

} // namespace omtparam

#endif
