// SPDX-License-Identifier: GPL-3.0-or-later
// Speed of the flat-map resampling: a colon-like tube of ~100k faces with an
// explicit map onto the annulus 0.2 <= r <= 1 (so no solver is involved),
// resampled at 1024^2 (and other resolutions) by the core (rasterise +
// interpolate the 3-D positions and one scalar) with 1 and 2 std::threads, and
// by vtkParameterizationResample (all arrays: positions, a double scalar, a
// float 3-vector, mask, region, triangle ids) with the SMP backend in use.
// Target (issue 7): 1024^2 pixels from a 100k-face surface in under 2 s on 2 cores.
//
// usage: BenchmarkResampling [resolution ...]      (default 512 1024 2048)
// Set VTK_SMP_BACKEND_IN_USE=STDThread (Debian's default backend is Sequential).
#include "DiskResampling.h"
#include "MeshFileIO.h"
#include "ProcessMemory.h"
#include "SyntheticMeshes.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkParameterizationResample.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

namespace
{
using omtparam::Pi;

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// Best of `repeats` runs of f, in seconds.
template <typename F>
double Best(int repeats, const F& f)
{
  double best = 1e300;
  for (int r = 0; r < repeats; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    f();
    best = std::min(best, Seconds(start));
  }
  return best;
}
} // namespace

int main(int argc, char* argv[])
{
  omtparam_io::KeepFreedMemory();
  std::vector<int> resolutions;
  for (int a = 1; a < argc; ++a)
  {
    resolutions.push_back(std::atoi(argv[a]));
  }
  if (resolutions.empty())
  {
    resolutions = { 512, 1024, 2048 };
  }

  omtparam::synthetic::ColonTubeParameters parameters;
  parameters.Around = 250;
  parameters.Along = 200;
  const omtparam::TriangleMesh tube = omtparam::synthetic::MakeColonTube(parameters);
  Eigen::MatrixXd uv(tube.V.rows(), 2);
  for (int i = 0; i <= parameters.Along; ++i)
  {
    for (int j = 0; j < parameters.Around; ++j)
    {
      const double r = std::sqrt(0.04 + 0.96 * i / parameters.Along);
      const double angle = 2.0 * Pi * j / parameters.Around;
      uv.row(i * parameters.Around + j) << r * std::cos(angle), r * std::sin(angle);
    }
  }
  Eigen::MatrixXd values(tube.V.rows(), 4);
  values.leftCols(3) = tube.V;
  values.col(3) = tube.V.col(2);

  auto input = omtparam_io::ToPolyData(tube);
  vtkNew<vtkDoubleArray> tcoords;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(uv.rows());
  vtkNew<vtkDoubleArray> scalar;
  scalar->SetName("Height");
  scalar->SetNumberOfTuples(uv.rows());
  vtkNew<vtkFloatArray> vectors;
  vectors->SetName("Normals3");
  vectors->SetNumberOfComponents(3);
  vectors->SetNumberOfTuples(uv.rows());
  for (Eigen::Index i = 0; i < uv.rows(); ++i)
  {
    tcoords->SetTuple2(i, uv(i, 0), uv(i, 1));
    scalar->SetValue(i, tube.V(i, 2));
    vectors->SetTuple3(i, tube.V(i, 0), tube.V(i, 1), 0.0);
  }
  input->GetPointData()->SetTCoords(tcoords);
  input->GetPointData()->SetScalars(scalar);
  input->GetPointData()->AddArray(vectors);

  std::printf("surface: colon tube, %lld vertices, %lld faces; hardware threads %u; VTK SMP "
              "backend %s (%d threads)\n",
    static_cast<long long>(tube.V.rows()), static_cast<long long>(tube.F.rows()),
    std::thread::hardware_concurrency(), vtkSMPTools::GetBackend(),
    vtkSMPTools::GetEstimatedNumberOfThreads());
  std::printf("%10s %14s %14s %14s %14s %14s %12s\n", "pixels", "raster 1 thr", "raster 2 thr",
    "interp 2 thr", "core total 2", "vtk filter", "surface px");
  for (int n : resolutions)
  {
    omtparam::DiskRaster raster;
    const double raster1 = Best(3, [&] { omtparam::RasterizeDisk(uv, tube.F, n, &raster, 1); });
    const double raster2 = Best(3, [&] { omtparam::RasterizeDisk(uv, tube.F, n, &raster, 2); });
    omtparam::PixelMatrix image;
    const double interp2 =
      Best(3, [&] { image = omtparam::InterpolateAtPixels(raster, tube.F, values, 0.0, 2); });
    const omtparam::DiskRasterCounts counts = omtparam::CountPixels(raster);

    vtkNew<vtkParameterizationResample> filter;
    filter->SetInputData(input);
    filter->SetResolution(n);
    const double vtk = Best(3,
      [&]
      {
        filter->Modified();
        filter->Update();
      });
    if (filter->GetStatus() != vtkParameterizationResample::StatusOk ||
      filter->GetOutput()->GetNumberOfPoints() != static_cast<vtkIdType>(n) * n)
    {
      std::printf("filter failed: %s\n", filter->GetStatusMessage());
      return 1;
    }
    std::printf("%5d^2    %12.3f s %12.3f s %12.3f s %12.3f s %12.3f s %12lld\n", n, raster1,
      raster2, interp2, raster2 + interp2, vtk, static_cast<long long>(counts.Surface));
    if (counts.Overlapping != 0)
    {
      std::printf(
        "unexpected: %lld overlapping pixels\n", static_cast<long long>(counts.Overlapping));
      return 1;
    }
  }
  return 0;
}
