// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of stage 1 alone (not a test): for every mesh of a folder
// (default ../shared/data/meshes, bad/ skipped) both conformal schemes of
// ComputeCircleDomainMap, one Markdown row each: faces, loops, scheme,
// converged, Newton steps, outer iterations, seconds, mean absolute
// corner-angle error in degrees (of the result and, from one more run with
// RicciFlowOptions::HarmonicInterior off, of the flow's own layout), whether
// the harmonic interior was kept, roundness, inverted and collapsed faces.
// Seconds: median of --repeat runs (default 1).
//
//   BenchmarkRicciFlow [FOLDER] [--markdown FILE] [--repeat N]
#include "Distortion.h"
#include "MeshFileIO.h"
#include "ProcessMemory.h"
#include "RicciFlow.h"
#include "vtkParameterizationInput.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;

std::string Format(double value, int precision, bool scientific = false)
{
  std::ostringstream out;
  out << (scientific ? std::scientific : std::fixed) << std::setprecision(precision) << value;
  return out.str();
}

/// One Markdown row for one scheme on one mesh.
std::string RunScheme(const std::string& name, const vtkParameterizationInput& prepared,
  omtparam::ConformalScheme scheme, int repeat)
{
  omtparam::RicciFlowOptions options;
  options.Scheme = scheme;
  options.ExteriorLoop = 0; // prepared.Loops lists the exterior loop first
  std::vector<double> seconds;
  omtparam::RicciFlowResult result;
  omtparam::Status status;
  for (int r = 0; r < repeat; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    result = omtparam::RicciFlowResult();
    status = omtparam::ComputeCircleDomainMap(prepared.Mesh, prepared.Loops, options, &result);
    seconds.push_back(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  std::ostringstream row;
  row << "| " << name << " | " << prepared.Mesh.F.rows() << " | " << prepared.Loops.size() << " | "
      << omtparam::ConformalSchemeName(scheme) << " | ";
  if (!status.Ok())
  {
    row << "no: " << status.Message << " | " << result.NewtonIterations << " | "
        << result.OuterIterations << " | " << Format(seconds[seconds.size() / 2], 2)
        << " | - | - | - | - | - | - |";
    return row.str();
  }
  omtparam::DistortionStatistics distortion, flowDistortion;
  omtparam::ComputeDistortion(prepared.Mesh.V, result.UV, prepared.Mesh.F, &distortion);
  omtparam::RicciFlowOptions flowOnly = options;
  flowOnly.HarmonicInterior = false;
  omtparam::RicciFlowResult flow;
  std::string flowError = "-";
  if (omtparam::ComputeCircleDomainMap(prepared.Mesh, prepared.Loops, flowOnly, &flow).Ok())
  {
    omtparam::ComputeDistortion(prepared.Mesh.V, flow.UV, prepared.Mesh.F, &flowDistortion);
    flowError = Format(flowDistortion.MeanAngleErrorDegrees, 3);
  }
  row << "yes | " << result.NewtonIterations << " | " << result.OuterIterations << " | "
      << Format(seconds[seconds.size() / 2], 2) << " | "
      << Format(distortion.MeanAngleErrorDegrees, 3) << " | " << flowError << " | "
      << (result.HarmonicInterior ? "yes" : "no") << " | " << Format(result.Roundness, 1, true)
      << " | " << result.InvertedFaces << " | " << result.CollapsedFaces << " |";
  return row.str();
}
} // namespace

int main(int argc, char* argv[])
{
  omtparam_io::KeepFreedMemory();
  std::string folder = "../shared/data/meshes";
  std::string markdown;
  int repeat = 1;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--markdown" && i + 1 < argc)
    {
      markdown = argv[++i];
    }
    else if (arg == "--repeat" && i + 1 < argc)
    {
      repeat = std::max(1, std::atoi(argv[++i]));
    }
    else if (!arg.empty() && arg[0] != '-')
    {
      folder = arg;
    }
    else
    {
      std::cerr << "usage: BenchmarkRicciFlow [FOLDER] [--markdown FILE] [--repeat N]\n";
      return 2;
    }
  }
  std::vector<fs::path> meshes;
  for (const auto& entry : fs::directory_iterator(folder))
  {
    if (entry.path().extension() == ".vtp")
    {
      meshes.push_back(entry.path());
    }
  }
  std::sort(meshes.begin(), meshes.end());
  std::ostringstream table;
  table
    << "| mesh | faces | loops | scheme | converged | Newton steps | outer iterations | seconds "
       "| mean angle error (deg) | flow only (deg) | harmonic interior | roundness | inverted "
       "| collapsed |\n"
    << "|---|---:|---:|---|---|---:|---:|---:|---:|---:|---|---:|---:|---:|\n";
  std::cout << table.str() << std::flush;
  for (const fs::path& path : meshes)
  {
    std::string error;
    auto surface = omtparam_io::ReadSurface(path.string(), &error);
    vtkParameterizationInput prepared;
    if (!surface || !PrepareParameterizationInput(surface, -1, &prepared).Ok())
    {
      continue;
    }
    for (auto scheme :
      { omtparam::ConformalScheme::VertexScaling, omtparam::ConformalScheme::CirclePacking })
    {
      const std::string row = RunScheme(path.stem().string(), prepared, scheme, repeat);
      std::cout << row << "\n" << std::flush;
      table << row << "\n";
    }
  }
  if (!markdown.empty())
  {
    std::ofstream(markdown) << table.str();
  }
  return 0;
}
