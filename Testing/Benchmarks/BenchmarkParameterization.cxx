// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of the whole parameterization (not a test): for every mesh of a
// folder (default ../shared/data/meshes, bad/ skipped) it runs stage 1 (Ricci
// flow onto a circle domain) and stage 2 (OMT area-preserving map), and, on
// the same triangles in the same process, CGAL's Discrete_authalic and
// Iterative_authalic (15 iterations) parameterizers with a circular border on
// the exterior loop (inner loops left free, as CGAL treats them). It prints a
// Markdown table, one row per mesh and method, with the distortion figures of
// Distortion.h and the roundness of every loop in stage 1.
//
//   BenchmarkParameterization [FOLDER] [--markdown FILE] [--scheme vertex-scaling|circle-packing]
//                             [--only SUBSTRING] [--no-cgal] [--cgal-iterations N]
//                             [--refinement-steps N (default 10; 0 = OMT placement alone)]
#include "AreaPreservingMap.h"
#include "BijectiveDiskMap.h"
#include "Distortion.h"
#include "MeshFileIO.h"
#include "RicciFlow.h"
#include "vtkParameterizationInput.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_authalic_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_parameterization/Iterative_authalic_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace
{
using namespace omtparam;
using namespace omtparam_io;
namespace fs = std::filesystem;
using CgalKernel = CGAL::Simple_cartesian<double>;
using CgalMesh = CGAL::Surface_mesh<CgalKernel::Point_3>;
namespace SMP = CGAL::Surface_mesh_parameterization;
using CircularBorder = SMP::Circular_border_arc_length_parameterizer_3<CgalMesh>;

struct Options
{
  std::string Folder = "../shared/data/meshes";
  std::string Markdown;
  std::string Only;
  ConformalScheme Scheme = ConformalScheme::VertexScaling;
  bool Cgal = true;
  unsigned CgalIterations = 15;
  int RefinementSteps = 10;
};

/// One table row: a method on a mesh.
struct Row
{
  std::string Mesh;
  int Faces = 0;
  int Loops = 0;
  std::string Method;
  std::string Stage1; // "scheme, steps, seconds" or "-"
  std::string Stage2; // "steps, seconds" or "-"
  double Seconds = 0.0;
  std::string Note; // failure message or speed ratio
  bool HasStatistics = false;
  DistortionStatistics Distortion;
  std::string Roundness;
};

double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string Fixed(double value, int digits)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

std::string Scientific(double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.1e", value);
  return buffer;
}

std::string Header()
{
  return "| mesh | faces | loops | method | stage 1: scheme, Newton, s | stage 2: Newton, s | "
         "total s | area ratio max | mean | std | within ±10 % | angle error ° | inverted | "
         "loop roundness (stage 1) | note |\n"
         "|---|---:|---:|---|---|---|---:|---:|---:|---:|---:|---:|---:|---|---|\n";
}

std::string Format(const Row& row)
{
  std::ostringstream s;
  s << "| " << row.Mesh << " | " << row.Faces << " | " << row.Loops << " | " << row.Method << " | "
    << row.Stage1 << " | " << row.Stage2 << " | " << Fixed(row.Seconds, 2) << " | ";
  if (row.HasStatistics)
  {
    const AreaRatioStatistics& a = row.Distortion.Area;
    s << Fixed(a.Max, 2) << " | " << Fixed(a.Mean, 3) << " | " << Fixed(a.Std, 4) << " | "
      << Fixed(100.0 * a.FractionWithin10Percent, 1) << " % | "
      << Fixed(row.Distortion.MeanAngleErrorDegrees, 2) << " | " << a.InvertedFaces << " | ";
  }
  else
  {
    s << "- | - | - | - | - | - | ";
  }
  s << (row.Roundness.empty() ? "-" : row.Roundness) << " | " << row.Note << " |\n";
  return s.str();
}

/// CGAL's fixed-border authalic parameterizers on the same triangles, circular
/// border on `exterior`; the other loops are left free (CGAL's only option).
template <class Parameterizer>
Row RunCgal(
  const TriangleMesh& mesh, const std::vector<int>& exterior, const char* name, unsigned iterations)
{
  Row row;
  row.Method = name;
  row.Stage1 = "-";
  row.Stage2 = "-";
  CgalMesh sm;
  std::vector<CgalMesh::Vertex_index> vertices;
  vertices.reserve(static_cast<std::size_t>(mesh.NumberOfVertices()));
  for (int k = 0; k < mesh.NumberOfVertices(); ++k)
  {
    vertices.push_back(
      sm.add_vertex(CgalKernel::Point_3(mesh.V(k, 0), mesh.V(k, 1), mesh.V(k, 2))));
  }
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    if (sm.add_face(vertices[mesh.F(f, 0)], vertices[mesh.F(f, 1)], vertices[mesh.F(f, 2)]) ==
      CgalMesh::null_face())
    {
      row.Note = "n/a: CGAL::Surface_mesh rejected face " + std::to_string(f);
      return row;
    }
  }
  // A border halfedge on the exterior loop.
  CgalMesh::Halfedge_index border;
  for (CgalMesh::Halfedge_index h : sm.halfedges_around_target(sm.halfedge(vertices[exterior[0]])))
  {
    if (sm.is_border(h))
    {
      border = h;
    }
    if (sm.is_border(sm.opposite(h)))
    {
      border = sm.opposite(h);
    }
  }
  if (border == CgalMesh::null_halfedge())
  {
    row.Note = "n/a: no border halfedge at the exterior loop";
    return row;
  }
  auto uvmap = sm.add_property_map<CgalMesh::Vertex_index, CgalKernel::Point_2>("v:uv").first;
  // CGAL 5.5's Iterative_authalic traces its iterations on std::cout: silence it.
  std::ostringstream trace;
  std::streambuf* const console = std::cout.rdbuf(trace.rdbuf());
  const auto start = std::chrono::steady_clock::now();
  SMP::Error_code code;
  if constexpr (std::is_same_v<Parameterizer,
                  SMP::Iterative_authalic_parameterizer_3<CgalMesh, CircularBorder>>)
  {
    Parameterizer parameterizer;
    code = parameterizer.parameterize(sm, border, uvmap, iterations);
  }
  else
  {
    (void)iterations;
    code = SMP::parameterize(sm, Parameterizer(), border, uvmap);
  }
  row.Seconds = Since(start);
  std::cout.rdbuf(console);
  if (code != SMP::OK)
  {
    row.Note = std::string("CGAL error: ") + SMP::get_error_message(code);
    return row;
  }
  Eigen::MatrixXd UV(mesh.NumberOfVertices(), 2);
  for (int k = 0; k < mesh.NumberOfVertices(); ++k)
  {
    const CgalKernel::Point_2 p = get(uvmap, vertices[k]);
    UV(k, 0) = p.x();
    UV(k, 1) = p.y();
  }
  ComputeDistortion(mesh.V, UV, mesh.F, &row.Distortion);
  row.HasStatistics = true;
  return row;
}

std::vector<Row> RunMesh(const fs::path& path, const Options& options)
{
  std::vector<Row> rows;
  Row ours;
  ours.Mesh = path.stem().string();
  ours.Method = "OMTParam";
  ours.Stage1 = "-";
  ours.Stage2 = "-";
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = ReadSurface(path.string(), &error);
  if (!surface)
  {
    ours.Note = "read failed: " + error;
    rows.push_back(ours);
    return rows;
  }
  vtkParameterizationInput prepared;
  Status status = PrepareParameterizationInput(surface, -1, &prepared);
  if (!status.Ok())
  {
    ours.Note = "invalid input: " + status.Message;
    rows.push_back(ours);
    return rows;
  }
  const TriangleMesh& mesh = prepared.Mesh;
  const std::vector<std::vector<int>>& loops = prepared.Loops; // exterior first
  ours.Faces = mesh.NumberOfFaces();
  ours.Loops = static_cast<int>(loops.size());

  const auto start = std::chrono::steady_clock::now();
  RicciFlowOptions flowOptions;
  flowOptions.Scheme = options.Scheme;
  flowOptions.ExteriorLoop = 0;
  RicciFlowResult flow;
  status = ComputeCircleDomainMap(mesh, loops, flowOptions, &flow);
  ours.Stage1 = std::string(ConformalSchemeName(options.Scheme)) + ", " +
    std::to_string(flow.NewtonIterations) + ", " + Fixed(flow.Seconds, 2);
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    ours.Roundness += (l ? " / " : "") + Scientific(LoopRoundness(flow.UV, loops[l]));
  }
  if (!status.Ok())
  {
    ours.Seconds = Since(start);
    ours.Note = "stage 1 failed: " + status.Message;
    rows.push_back(ours);
    return rows;
  }
  // As vtkOMTAreaPreserving: where the conformal map collapses faces below
  // double precision, the transport starts from a bijective disk map with the
  // same exterior loop, its holes sized by their polygons' areas.
  Eigen::MatrixXd startUV = flow.UV;
  std::vector<Eigen::Vector2d> holeCenters = flow.HoleCenters;
  std::vector<double> holeRadii = flow.HoleRadii;
  const int collapsed = CountCollapsedFaces(flow.UV, mesh.F);
  if (collapsed > 0)
  {
    status = ComputeBijectiveDiskMap(mesh, loops, flow.UV, &startUV, &holeCenters);
    if (!status.Ok())
    {
      ours.Seconds = Since(start);
      ours.Note = "bijective start failed: " + status.Message;
      rows.push_back(ours);
      return rows;
    }
    holeRadii.clear();
    for (std::size_t l = 0; l < loops.size(); ++l)
    {
      if (static_cast<int>(l) == flow.ExteriorLoop)
      {
        continue;
      }
      double area = 0.0;
      for (std::size_t k = 0; k < loops[l].size(); ++k)
      {
        const int a = loops[l][k], b = loops[l][(k + 1) % loops[l].size()];
        area += startUV(a, 0) * startUV(b, 1) - startUV(b, 0) * startUV(a, 1);
      }
      holeRadii.push_back(std::sqrt(std::abs(0.5 * area) / 3.14159265358979323846));
    }
  }
  AreaPreservingResult map;
  status = ComputeAreaPreservingMap(mesh, startUV, loops, flow.ExteriorLoop, holeCenters, holeRadii,
    Eigen::VectorXd(), {}, OMTOptions(), &map, true, options.RefinementSteps);
  ours.Seconds = Since(start);
  ours.Stage2 = std::to_string(map.Iterations) + ", " + Fixed(map.Seconds, 2);
  if (!status.Ok())
  {
    ours.Note = "stage 2 failed: " + status.Message;
    rows.push_back(ours);
    return rows;
  }
  ComputeDistortion(mesh.V, map.UV, mesh.F, &ours.Distortion);
  ours.HasStatistics = true;
  ours.Note = std::to_string(map.RefinementSteps) + " face-area refinement steps";
  if (collapsed > 0)
  {
    ours.Note += ", started from the bijective disk map (" + std::to_string(collapsed) +
      " collapsed conformal faces)";
  }
  if (map.BiasCorrectionSkipped)
  {
    ours.Note += ", bias correction skipped";
  }
  rows.push_back(ours);

  if (options.Cgal)
  {
    using Discrete = SMP::Discrete_authalic_parameterizer_3<CgalMesh, CircularBorder>;
    using Iterative = SMP::Iterative_authalic_parameterizer_3<CgalMesh, CircularBorder>;
    const std::string holes = loops.size() > 1 ? ", holes free" : "";
    rows.push_back(
      RunCgal<Discrete>(mesh, loops[0], "CGAL Discrete_authalic", options.CgalIterations));
    rows.push_back(
      RunCgal<Iterative>(mesh, loops[0], "CGAL Iterative_authalic", options.CgalIterations));
    rows.back().Method += " (" + std::to_string(options.CgalIterations) + " it.)";
    for (std::size_t r = 1; r < rows.size(); ++r)
    {
      rows[r].Mesh = ours.Mesh;
      rows[r].Faces = ours.Faces;
      rows[r].Loops = ours.Loops;
      rows[r].Method += holes;
      if (rows[r].Note.empty() && ours.Seconds > 0.0)
      {
        rows[r].Note = "time " + Fixed(rows[r].Seconds / ours.Seconds, 2) + " x ours";
      }
    }
  }
  return rows;
}

int Usage(const char* program)
{
  std::cerr << "usage: " << program
            << " [FOLDER] [--markdown FILE] [--scheme vertex-scaling|circle-packing]"
               " [--only SUBSTRING] [--no-cgal] [--cgal-iterations N] [--refinement-steps N]\n";
  return 2;
}
} // namespace

int main(int argc, char* argv[])
{
  Options options;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    if (arg == "--markdown" && hasValue)
    {
      options.Markdown = argv[++i];
    }
    else if (arg == "--only" && hasValue)
    {
      options.Only = argv[++i];
    }
    else if (arg == "--scheme" && hasValue)
    {
      const std::string scheme = argv[++i];
      if (scheme == "vertex-scaling")
      {
        options.Scheme = ConformalScheme::VertexScaling;
      }
      else if (scheme == "circle-packing")
      {
        options.Scheme = ConformalScheme::CirclePacking;
      }
      else
      {
        return Usage(argv[0]);
      }
    }
    else if (arg == "--refinement-steps" && hasValue)
    {
      options.RefinementSteps = std::max(0, std::atoi(argv[++i]));
    }
    else if (arg == "--no-cgal")
    {
      options.Cgal = false;
    }
    else if (arg == "--cgal-iterations" && hasValue)
    {
      options.CgalIterations = static_cast<unsigned>(std::max(1, std::atoi(argv[++i])));
    }
    else if (!arg.empty() && arg[0] != '-')
    {
      options.Folder = arg;
    }
    else
    {
      return Usage(argv[0]);
    }
  }
  std::vector<fs::path> meshes;
  std::error_code code;
  for (const auto& entry : fs::directory_iterator(options.Folder, code))
  {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() &&
      std::string(ReadableExtensions()).find(Extension(name)) != std::string::npos &&
      !Extension(name).empty() &&
      (options.Only.empty() || name.find(options.Only) != std::string::npos))
    {
      meshes.push_back(entry.path());
    }
  }
  if (code)
  {
    std::cerr << "cannot list " << options.Folder << ": " << code.message() << "\n";
    return 2;
  }
  std::sort(meshes.begin(), meshes.end());
  std::string table = Header();
  std::cout << table << std::flush;
  for (const fs::path& path : meshes)
  {
    for (const Row& row : RunMesh(path, options))
    {
      const std::string line = Format(row);
      std::cout << line << std::flush;
      table += line;
    }
  }
  if (!options.Markdown.empty())
  {
    std::ofstream out(options.Markdown);
    out << table;
    if (!out)
    {
      std::cerr << "cannot write " << options.Markdown << "\n";
      return 1;
    }
  }
  return 0;
}
