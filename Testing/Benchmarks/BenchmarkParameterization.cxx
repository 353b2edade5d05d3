// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of the whole parameterization (not a test). Two modes.
//
// Meshes: for every mesh of the given folders (default ../shared/data/meshes;
// sub-folders such as bad/ and files named bad_* skipped) it runs stage 1
// (Ricci flow onto a circle domain) and stage 2 (OMT area-preserving map),
// and, on the same triangles in the same process, CGAL's Discrete_conformal_map,
// Discrete_authalic and Iterative_authalic (15 iterations) parameterizers with a
// circular border on the exterior loop (inner loops left free, as CGAL treats
// them). It prints a Markdown table, one row per mesh and method, with the
// distortion figures of Distortion.h and the roundness of every loop in stage
// 1; with --figures it draws, per mesh, the histograms of the per-face area
// ratio of every method (a VTK chart, PNG; needs a display: xvfb-run -a).
// Every method's seconds are the median of its repeated runs (up to 5, or
// --timed-runs N, while they take under 2 s in all: MedianOfTimedRuns), ours
// and CGAL's alike.
//
// Scaling: --scaling MESH refines MESH by Loop subdivision (levels of
// --levels, each x4 faces) and runs the pipeline on each level in its own
// process (the program re-executes itself with --scaling-run FILE) so that
// the peak resident memory of each size is its own; it prints a table of
// seconds per phase, Newton steps, peak memory and the fitted growth exponents.
//
//   BenchmarkParameterization [FOLDER...] [--markdown FILE] [--figures DIR]
//                             [--scheme vertex-scaling|circle-packing]
//                             [--only SUBSTRING] [--no-cgal] [--cgal-iterations N]
//                             [--refinement-steps N (default 10; 0 = OMT placement alone)]
//                             [--timed-runs N (default 5)]
//   BenchmarkParameterization --scaling MESH [--levels 0,1,2,3] [--work DIR] [--markdown FILE]
//                             [--scheme ...] [--refinement-steps N]
//   BenchmarkParameterization [FOLDER...] --ordering-comparison [--repeat N] [--only SUBSTRING]
//                             (stage 2 with AMD against the default ordering, see CompareStageTwo)
//   BenchmarkParameterization [FOLDER...] --split-comparison [--repeat N] [--only SUBSTRING]
//                             (stage 2 with whole-mesh refinement passes against the default
//                             passes in two halves, see CompareStageTwo)
#include "AreaPreservingMap.h"
#include "BijectiveDiskMap.h"
#include "Distortion.h"
#include "MeshFileIO.h"
#include "ProcessMemory.h"
#include "RicciFlow.h"
#include "SparseSolver.h"
#include "vtkParameterizationInput.h"

#include "vtkAxis.h"
#include "vtkChartMatrix.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPlot.h"
#include "vtkRenderWindow.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkVector.h"
#include "vtkWindowToImageFilter.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_authalic_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_parameterization/Iterative_authalic_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <unistd.h>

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

/// Two settings of stage 2 that CompareStageTwo runs against each other.
enum class Comparison
{
  None,
  /// The refinement's factorizations ordered by AMD, then by nested dissection (the default).
  Ordering,
  /// The refinement's passes over the whole mesh, then in two halves (the default).
  Split
};

struct Options
{
  std::vector<std::string> Folders;
  std::string Markdown;
  std::string Figures;
  std::string Only;
  ConformalScheme Scheme = ConformalScheme::VertexScaling;
  bool Cgal = true;
  unsigned CgalIterations = 15;
  int RefinementSteps = 10;
  // Most timed runs per method and mesh (MedianOfTimedRuns).
  int TimedRuns = 5;
  // Comparison of two stage-2 settings (CompareStageTwo), repeated A B B A.
  Comparison Compare = Comparison::None;
  int ComparisonRepeats = 2;
  // Scaling mode.
  std::string ScalingMesh;
  std::string ScalingRun;
  std::vector<int> Levels{ 0, 1, 2, 3 };
  std::string Work;
  // Trace the phases on stderr as they end (scaling runs: a run stopped at the
  // deadline still tells how far it got).
  bool Trace = false;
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

/// Seconds and counts of one run of our pipeline, phase by phase.
struct Phases
{
  double Read = 0.0;
  double Validation = 0.0; // conversion, topology, validation, loops
  double Stage1 = 0.0;     // Ricci flow (RicciFlowResult::Seconds)
  int Stage1Newton = 0;
  int Stage1Factorizations = 0;
  double TransportStart = 0.0; // ComputeTransportStart (a bijective map where needed)
  double Stage2 = 0.0;         // AreaPreservingResult::Seconds
  double Stage2Solver = 0.0;   // its OMT solves (transport and reference)
  int Stage2Newton = 0;
  int Stage2ReferenceNewton = 0;
  int RefinementSteps = 0;
  double Output = 0.0; // arrays attached and the .vtp written
  double Total = 0.0;  // validation + both stages (no file I/O)
  // Peak resident memory (KiB) reached by the end of each phase, so that the
  // phase that sets the peak can be told.
  long PeakAfterRead = 0;
  long PeakAfterValidation = 0;
  long PeakAfterStage1 = 0;
  long PeakAfterStage2 = 0;
  long PeakAfterOutput = 0;
};

/// A "Key:  N kB" line of /proc/self/status, in KiB (0 where absent: not Linux).
long ProcessStatusKiB(const std::string& key)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind(key, 0) == 0)
    {
      return std::atol(line.c_str() + key.size());
    }
  }
  return 0;
}

/// Peak resident memory of the process so far, in KiB.
long PeakResidentKiB()
{
  return ProcessStatusKiB("VmHWM:");
}

double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The median of `values` (the mean of the middle two for an even count).
double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// Timed runs of a method on a mesh: repeated while its runs so far took
/// less than TimedRunsSeconds in all, at most Options::TimedRuns (default 5,
/// --timed-runs), and the median taken. A single run of a small mesh
/// (colon_splenic: ~0.03 s) is mostly the process's first touch of its code
/// and memory, and varies by 10-20 % from run to run; a 100k-face mesh runs
/// once.
constexpr double TimedRunsSeconds = 2.0;

/// The median seconds of `first` (the first run's) and the repetitions of
/// `run` (which returns its seconds), by the rule above, at most `maximumRuns`
/// in all; `runs` their number.
template <typename Run>
double MedianOfTimedRuns(double first, const Run& run, int maximumRuns, int* runs)
{
  std::vector<double> seconds{ first };
  double total = first;
  while (total < TimedRunsSeconds && static_cast<int>(seconds.size()) < maximumRuns)
  {
    seconds.push_back(run());
    total += seconds.back();
  }
  *runs = static_cast<int>(seconds.size());
  return Median(seconds);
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
  // Four decimals under 0.1 s: colon_splenic's 0.023 s would round by 2 %.
  const int digits = row.Seconds < 0.1 ? 4 : (row.Seconds < 1.0 ? 3 : 2);
  s << "| " << row.Mesh << " | " << row.Faces << " | " << row.Loops << " | " << row.Method << " | "
    << row.Stage1 << " | " << row.Stage2 << " | " << Fixed(row.Seconds, digits) << " | ";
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

/// CGAL's fixed-border parameterizers on the same triangles, circular border
/// on `exterior`; the other loops are left free (CGAL's only option).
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

/// Both stages on a prepared mesh, as vtkOMTAreaPreserving runs them. Fills
/// `conformal` (the stage-1 row), `ours` (the stage-2 row), the phase times and
/// the final map; false when a stage failed (the row's note says why).
bool RunPipeline(const vtkParameterizationInput& prepared, const Options& options, Row* conformal,
  Row* ours, Phases* phases, Eigen::MatrixXd* finalUV)
{
  const TriangleMesh& mesh = prepared.Mesh;
  const std::vector<std::vector<int>>& loops = prepared.Loops; // exterior first
  const auto start = std::chrono::steady_clock::now();
  RicciFlowOptions flowOptions;
  flowOptions.Scheme = options.Scheme;
  flowOptions.ExteriorLoop = 0;
  RicciFlowResult flow;
  Status status = ComputeCircleDomainMap(mesh, loops, flowOptions, &flow);
  phases->Stage1 = flow.Seconds;
  phases->Stage1Newton = flow.NewtonIterations;
  phases->Stage1Factorizations = flow.Factorizations;
  phases->PeakAfterStage1 = PeakResidentKiB();
  if (options.Trace)
  {
    std::cerr << "trace: stage 1 done: " << flow.NewtonIterations << " Newton steps, "
              << Fixed(flow.Seconds, 2) << " s, peak " << phases->PeakAfterStage1 / 1024 << " MiB"
              << std::endl;
  }
  ours->Stage1 = std::string(ConformalSchemeName(options.Scheme)) + ", " +
    std::to_string(flow.NewtonIterations) + ", " + Fixed(flow.Seconds, 2);
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    ours->Roundness += (l ? " / " : "") + Scientific(LoopRoundness(flow.UV, loops[l]));
  }
  conformal->Stage1 = ours->Stage1;
  conformal->Roundness = ours->Roundness;
  conformal->Seconds = flow.Seconds;
  if (!status.Ok())
  {
    ours->Seconds = Since(start);
    ours->Note = "stage 1 failed: " + status.Message;
    return false;
  }
  // The conformal row's statistics are the benchmark's, not the pipeline's:
  // computed after the clock stops.
  auto conformalStatistics = [&]()
  {
    ComputeDistortion(mesh.V, flow.UV, mesh.F, &conformal->Distortion);
    conformal->HasStatistics = true;
  };
  // As vtkOMTAreaPreserving: the sites from ComputeTransportStart.
  TransportStart startMap;
  {
    const auto startStart = std::chrono::steady_clock::now();
    status = ComputeTransportStart(mesh, loops, flow.ExteriorLoop, flow.UV, &startMap);
    phases->TransportStart = Since(startStart);
    if (!status.Ok())
    {
      ours->Seconds = Since(start);
      conformalStatistics();
      ours->Note = "transport start failed: " + status.Message;
      return false;
    }
  }
  const Eigen::MatrixXd& startUV = startMap.UV;
  const std::vector<Eigen::Vector2d>& holeCenters = startMap.HoleCenters;
  const std::vector<double>& holeRadii = startMap.HoleRadii;
  AreaPreservingResult map;
  OMTOptions omtOptions;
  if (options.Trace)
  {
    const auto stage2Start = std::chrono::steady_clock::now();
    omtOptions.Progress = [stage2Start](double fraction)
    {
      std::cerr << "trace: stage 2 at " << Fixed(Since(stage2Start), 1)
                << " s: OMT Newton step, progress " << Fixed(fraction, 3) << std::endl;
      return true;
    };
  }
  status = ComputeAreaPreservingMap(mesh, startUV, loops, flow.ExteriorLoop, holeCenters, holeRadii,
    Eigen::VectorXd(), {}, omtOptions, &map, options.RefinementSteps == 0, options.RefinementSteps);
  ours->Seconds = Since(start);
  conformalStatistics();
  phases->Stage2 = map.Seconds;
  phases->Stage2Solver = map.SolverSeconds;
  phases->Stage2Newton = map.Iterations;
  phases->Stage2ReferenceNewton = map.ReferenceIterations;
  phases->RefinementSteps = map.RefinementSteps;
  phases->PeakAfterStage2 = PeakResidentKiB();
  ours->Stage2 = std::to_string(map.Iterations) + ", " + Fixed(map.Seconds, 2);
  if (!status.Ok())
  {
    ours->Note = "stage 2 failed: " + status.Message;
    return false;
  }
  ComputeDistortion(mesh.V, map.UV, mesh.F, &ours->Distortion);
  ours->HasStatistics = true;
  ours->Note = std::to_string(map.RefinementSteps) + " face-area refinement steps";
  if (startMap.Kind != TransportStartKind::ConformalMap)
  {
    ours->Note += std::string(", sites from ") + TransportStartName(startMap.Kind) +
      " (conformal map: " + std::to_string(startMap.CollapsedFaces) +
      " collapsed faces, smallest area ratio " + Scientific(startMap.SmallestAreaRatio) + ")";
  }
  if (map.BiasCorrectionSkipped)
  {
    ours->Note += ", bias correction skipped";
  }
  *finalUV = map.UV;
  return true;
}

/// Reads and validates `path` into `prepared`; false (with `note`) on failure.
bool ReadAndPrepare(
  const fs::path& path, vtkParameterizationInput* prepared, std::string* note, Phases* phases)
{
  std::string error;
  auto start = std::chrono::steady_clock::now();
  vtkSmartPointer<vtkPolyData> surface = ReadSurface(path.string(), &error);
  phases->Read = Since(start);
  phases->PeakAfterRead = PeakResidentKiB();
  if (!surface)
  {
    *note = "read failed: " + error;
    return false;
  }
  start = std::chrono::steady_clock::now();
  const Status status = PrepareParameterizationInput(surface, -1, prepared);
  phases->Validation = Since(start);
  phases->PeakAfterValidation = PeakResidentKiB();
  if (!status.Ok())
  {
    *note = "invalid input: " + status.Message;
    return false;
  }
  return true;
}

/// Per-face area ratios of a method, for the histograms (empty: no figure).
struct Series
{
  std::string Name;
  Eigen::VectorXd Ratios;
  double Std = 0.0;
};

/// Histograms of log2(area ratio), one small chart per method side by side
/// (each with its own vertical scale: a concentrated map and a spread one
/// cannot share one), all on the same ratio axis from 1/8 to 8; ratios
/// outside fall into the end bins, inverted faces into the lowest.
bool WriteHistograms(const std::vector<Series>& series, const fs::path& file, std::string* error)
{
  constexpr int Bins = 72;
  constexpr double Low = -3.0, High = 3.0;
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  const int columns = static_cast<int>(series.size());
  view->GetRenderWindow()->SetSize(250 * columns, 260);
  view->GetRenderWindow()->SetMultiSamples(0);
  vtkNew<vtkChartMatrix> matrix;
  matrix->SetSize(vtkVector2i(columns, 1));
  matrix->SetGutter(vtkVector2f(30.0f, 30.0f));
  view->GetScene()->AddItem(matrix);
  vtkNew<vtkDoubleArray> ticks;
  vtkNew<vtkStringArray> labels;
  const char* tickLabels[] = { "1/8", "1/4", "1/2", "1", "2", "4", "8" };
  for (int t = 0; t < 7; ++t)
  {
    ticks->InsertNextValue(t - 3.0);
    labels->InsertNextValue(tickLabels[t]);
  }
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (int s = 0; s < columns; ++s)
  {
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> centers;
    centers->SetName("log2 ratio");
    vtkNew<vtkDoubleArray> share;
    share->SetName("% of faces");
    table->AddColumn(centers);
    table->AddColumn(share);
    table->SetNumberOfRows(Bins);
    std::vector<double> counts(Bins, 0.0);
    const Eigen::VectorXd& r = series[s].Ratios;
    for (Eigen::Index f = 0; f < r.size(); ++f)
    {
      const double x = r[f] > 0.0 ? std::log2(r[f]) : Low;
      const int b = static_cast<int>(std::floor((x - Low) / (High - Low) * Bins));
      counts[std::min(std::max(b, 0), Bins - 1)] += 1.0;
    }
    for (int b = 0; b < Bins; ++b)
    {
      table->SetValue(b, 0, Low + (b + 0.5) * (High - Low) / Bins);
      table->SetValue(b, 1, 100.0 * counts[b] / std::max<Eigen::Index>(1, r.size()));
    }
    tables.emplace_back(table);
    vtkChart* chart = matrix->GetChart(vtkVector2i(s, 0));
    vtkPlot* plot = chart->AddPlot(vtkChart::BAR);
    plot->SetInputData(table, 0, 1);
    const bool ourMap = series[s].Name.find("OMTParam") == 0;
    plot->SetColor(ourMap ? 200 : 40, ourMap ? 70 : 90, ourMap ? 40 : 180, 255);
    chart->SetTitle(series[s].Name + "\nstd " + Fixed(series[s].Std, 3));
    chart->GetTitleProperties()->SetFontSize(11);
    vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
    bottom->SetBehavior(vtkAxis::FIXED);
    bottom->SetRange(Low, High);
    bottom->SetCustomTickPositions(ticks, labels);
    bottom->SetTitle(s == 0 ? "area ratio (log scale)" : "");
    bottom->GetLabelProperties()->SetFontSize(10);
    bottom->GetTitleProperties()->SetFontSize(10);
    vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
    left->SetTitle(s == 0 ? "% of faces" : "");
    left->GetLabelProperties()->SetFontSize(10);
    left->GetTitleProperties()->SetFontSize(10);
  }
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(file.string().c_str());
  writer->SetCompressionLevel(9);
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    *error = "cannot write " + file.string();
    return false;
  }
  return true;
}

std::vector<Row> RunMesh(const fs::path& path, const Options& options, std::string* figureLink)
{
  std::vector<Row> rows;
  Row ours, conformal;
  ours.Mesh = conformal.Mesh = path.stem().string();
  ours.Method = "OMTParam";
  conformal.Method = "OMTParam stage 1 alone (conformal)";
  ours.Stage1 = ours.Stage2 = conformal.Stage1 = conformal.Stage2 = "-";
  vtkParameterizationInput prepared;
  Phases phases;
  if (!ReadAndPrepare(path, &prepared, &ours.Note, &phases))
  {
    rows.push_back(ours);
    return rows;
  }
  const TriangleMesh& mesh = prepared.Mesh;
  const std::vector<std::vector<int>>& loops = prepared.Loops; // exterior first
  ours.Faces = conformal.Faces = mesh.NumberOfFaces();
  ours.Loops = conformal.Loops = static_cast<int>(loops.size());
  // A failed stage leaves its note in `ours`; CGAL still runs on the mesh.
  Eigen::MatrixXd UV;
  if (RunPipeline(prepared, options, &conformal, &ours, &phases, &UV))
  {
    int runs = 1;
    const double first = ours.Seconds;
    ours.Seconds = MedianOfTimedRuns(
      first,
      [&]()
      {
        Row repeatedConformal, repeated;
        Phases repeatedPhases;
        Eigen::MatrixXd repeatedUV;
        RunPipeline(prepared, options, &repeatedConformal, &repeated, &repeatedPhases, &repeatedUV);
        return repeated.Seconds;
      },
      options.TimedRuns, &runs);
    if (runs > 1)
    {
      ours.Note +=
        "; median of " + std::to_string(runs) + " runs (first " + Fixed(first, 3) + " s)";
    }
  }
  rows.push_back(ours);
  if (conformal.HasStatistics)
  {
    rows.push_back(conformal);
  }

  if (options.Cgal)
  {
    using Conformal = SMP::Discrete_conformal_map_parameterizer_3<CgalMesh, CircularBorder>;
    using Discrete = SMP::Discrete_authalic_parameterizer_3<CgalMesh, CircularBorder>;
    using Iterative = SMP::Iterative_authalic_parameterizer_3<CgalMesh, CircularBorder>;
    const std::string holes = loops.size() > 1 ? ", holes free" : "";
    const std::size_t first = rows.size();
    // Each CGAL method timed as ours (MedianOfTimedRuns); its map is the same every run.
    auto timed = [&](auto run)
    {
      Row row = run();
      int runs = 1;
      row.Seconds = MedianOfTimedRuns(
        row.Seconds, [&]() { return run().Seconds; }, options.TimedRuns, &runs);
      return row;
    };
    rows.push_back(timed(
      [&]()
      {
        return RunCgal<Conformal>(
          mesh, loops[0], "CGAL Discrete_conformal_map", options.CgalIterations);
      }));
    rows.push_back(timed(
      [&]() {
        return RunCgal<Discrete>(mesh, loops[0], "CGAL Discrete_authalic", options.CgalIterations);
      }));
    rows.push_back(timed(
      [&]() {
        return RunCgal<Iterative>(
          mesh, loops[0], "CGAL Iterative_authalic", options.CgalIterations);
      }));
    rows.back().Method += " (" + std::to_string(options.CgalIterations) + " it.)";
    for (std::size_t r = first; r < rows.size(); ++r)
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
  if (!options.Figures.empty())
  {
    // Order of the paper's Fig. 8: conformal maps first, then the area-preserving ones.
    std::vector<Series> series;
    const char* order[] = { "OMTParam stage 1", "CGAL Discrete_conformal_map", "OMTParam",
      "CGAL Discrete_authalic", "CGAL Iterative_authalic" };
    for (const char* prefix : order)
    {
      for (const Row& row : rows)
      {
        const bool exact = std::string(prefix) == "OMTParam";
        if (row.HasStatistics && (exact ? row.Method == "OMTParam" : row.Method.find(prefix) == 0))
        {
          std::string name = row.Method;
          const std::size_t paren = name.find(" (");
          if (paren != std::string::npos && name.find("stage 1") != std::string::npos)
          {
            name = "OMTParam stage 1 (Ricci flow)";
          }
          else if (name == "OMTParam")
          {
            name = "OMTParam stages 1 + 2 (OMT)";
          }
          const std::size_t free = name.find(", holes free");
          if (free != std::string::npos)
          {
            name.erase(free);
          }
          series.push_back({ name, row.Distortion.Area.AreaRatio, row.Distortion.Area.Std });
        }
      }
    }
    const fs::path file = fs::path(options.Figures) / (ours.Mesh + ".png");
    std::string error;
    if (!series.empty())
    {
      if (WriteHistograms(series, file, &error))
      {
        *figureLink = file.string();
      }
      else
      {
        std::cerr << error << "\n";
      }
    }
  }
  return rows;
}

/// Child of the scaling mode: the pipeline on one file, one line "SCALING ..." on stdout.
int ScalingRun(Options options)
{
  options.Trace = true;
  // What the process holds before the mesh (code, VTK's libraries).
  const long baseline = ProcessStatusKiB("VmRSS:");
  const fs::path path = options.ScalingRun;
  vtkParameterizationInput prepared;
  Phases phases;
  Row ours, conformal;
  if (!ReadAndPrepare(path, &prepared, &ours.Note, &phases))
  {
    std::cerr << ours.Note << "\n";
    return 1;
  }
  Eigen::MatrixXd UV;
  const bool ok = RunPipeline(prepared, options, &conformal, &ours, &phases, &UV);
  phases.Total = phases.Validation + ours.Seconds;
  if (ok)
  {
    // Output as the filters produce it: arrays on a copy of the input, written as .vtp.
    const auto start = std::chrono::steady_clock::now();
    vtkNew<vtkPolyData> output;
    AttachParameterization(
      prepared, UV, "TCoords", "AreaDistortion", "AngleDistortion", false, output);
    // Into the temporary folder: the input's folder may be read-only.
    const fs::path written = fs::temp_directory_path() /
      (path.stem().string() + "_omt_" + std::to_string(getpid()) + ".vtp");
    std::string error;
    if (!WriteSurface(output, written.string(), &error))
    {
      std::cerr << error << "\n";
    }
    phases.Output = Since(start);
    phases.PeakAfterOutput = PeakResidentKiB();
    fs::remove(written);
  }
  const long peak = PeakResidentKiB();
  std::printf("SCALING %d %d %.3f %.3f %.3f %d %d %.3f %.3f %.3f %d %d %d %.3f %.3f %ld %.6g %d %d "
              "%ld %s %ld %ld %ld %ld %ld\n",
    prepared.Mesh.NumberOfFaces(), prepared.Mesh.NumberOfVertices(), phases.Read, phases.Validation,
    phases.Stage1, phases.Stage1Newton, phases.Stage1Factorizations, phases.TransportStart,
    phases.Stage2, phases.Stage2Solver, phases.Stage2Newton, phases.Stage2ReferenceNewton,
    phases.RefinementSteps, phases.Output, phases.Total, peak,
    ours.HasStatistics ? ours.Distortion.Area.Std : -1.0,
    ours.HasStatistics ? ours.Distortion.Area.InvertedFaces : -1, ok ? 1 : 0, baseline,
    ok ? "ok" : "failed", phases.PeakAfterRead, phases.PeakAfterValidation, phases.PeakAfterStage1,
    phases.PeakAfterStage2, phases.PeakAfterOutput);
  if (!ok)
  {
    std::cerr << ours.Note << "\n";
  }
  return ok ? 0 : 1;
}

/// Least-squares slope of log y against log x (the growth exponent).
double GrowthExponent(const std::vector<double>& x, const std::vector<double>& y)
{
  const std::size_t n = x.size();
  if (n < 2)
  {
    return std::nan("");
  }
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    mx += std::log(x[i]) / n;
    my += std::log(y[i]) / n;
  }
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
    sxx += (std::log(x[i]) - mx) * (std::log(x[i]) - mx);
  }
  return sxx > 0.0 ? sxy / sxx : std::nan("");
}

std::string Quote(const std::string& text)
{
  std::string quoted = "'";
  for (char c : text)
  {
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return quoted + "'";
}

/// Parent of the scaling mode: refine, run each level in its own process, tabulate.
int Scaling(const Options& options, const char* self)
{
  const fs::path mesh = options.ScalingMesh;
  const fs::path work =
    options.Work.empty() ? fs::temp_directory_path() / "omtparam-scaling" : fs::path(options.Work);
  std::error_code code;
  fs::create_directories(work, code);
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = ReadSurface(mesh.string(), &error);
  if (!surface)
  {
    std::cerr << error << "\n";
    return 2;
  }
  const std::string header =
    "| level | faces | vertices | read s | validation s | stage 1 s | stage 1 Newton / "
    "factorizations | stage 2 s | stage 2 OMT solves s | stage 2 placement + refinement s | "
    "stage 2 Newton (+ reference) | output s | end to end s | peak MiB | of which before "
    "the mesh MiB | peak bytes / face | (peak - before) bytes / face | area ratio std | "
    "inverted | peak MiB after read / validation / stage 1 / stage 2 / output |\n"
    "|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|"
    "---|\n";
  std::string table = header;
  std::cout << table << std::flush;
  std::vector<double> faces, total, stage1, stage2, bytes;
  auto writeMarkdown = [&]()
  {
    if (options.Markdown.empty())
    {
      return;
    }
    std::ostringstream s;
    s << table << "\nGrowth exponents (least squares of log t on log faces, " << faces.size()
      << " sizes): end to end " << Fixed(GrowthExponent(faces, total), 2) << ", stage 1 "
      << Fixed(GrowthExponent(faces, stage1), 2) << ", stage 2 "
      << Fixed(GrowthExponent(faces, stage2), 2) << "\n";
    std::ofstream out(options.Markdown);
    out << s.str();
  };
  for (int level : options.Levels)
  {
    const fs::path file = work / (mesh.stem().string() + "_loop" + std::to_string(level) + ".vtp");
    if (!fs::exists(file))
    {
      vtkSmartPointer<vtkPolyData> refined = surface;
      if (level > 0)
      {
        vtkNew<vtkLoopSubdivisionFilter> loop;
        loop->SetInputData(surface);
        loop->SetNumberOfSubdivisions(level);
        loop->Update();
        refined = loop->GetOutput();
      }
      if (!WriteSurface(refined, file.string(), &error))
      {
        std::cerr << error << "\n";
        return 1;
      }
    }
    std::string command = Quote(self) + " --scaling-run " + Quote(file.string()) + " --scheme " +
      (options.Scheme == ConformalScheme::VertexScaling ? "vertex-scaling" : "circle-packing") +
      " --refinement-steps " + std::to_string(options.RefinementSteps);
    FILE* child = popen(command.c_str(), "r");
    if (!child)
    {
      std::cerr << "cannot run " << command << "\n";
      return 1;
    }
    std::string line, output;
    char buffer[4096];
    while (std::fgets(buffer, sizeof(buffer), child))
    {
      output += buffer;
    }
    pclose(child);
    std::istringstream lines(output);
    bool found = false;
    while (std::getline(lines, line))
    {
      if (line.rfind("SCALING ", 0) != 0)
      {
        continue;
      }
      found = true;
      std::istringstream in(line.substr(8));
      int f = 0, v = 0, n1 = 0, fact = 0, n2 = 0, n2ref = 0, refinement = 0, inverted = 0, ok = 0;
      double read = 0, validation = 0, s1 = 0, transportStart = 0, s2 = 0, solver = 0, out = 0,
             all = 0, std = 0;
      long peak = 0, baseline = 0, afterRead = 0, afterValidation = 0, afterStage1 = 0,
           afterStage2 = 0, afterOutput = 0;
      std::string state;
      in >> f >> v >> read >> validation >> s1 >> n1 >> fact >> transportStart >> s2 >> solver >>
        n2 >> n2ref >> refinement >> out >> all >> peak >> std >> inverted >> ok >> baseline >>
        state >> afterRead >> afterValidation >> afterStage1 >> afterStage2 >> afterOutput;
      const auto mib = [](long kib) { return Fixed(kib / 1024.0, 0); };
      const double endToEnd = read + all + out;
      std::ostringstream row;
      row << "| " << level << " | " << f << " | " << v << " | " << Fixed(read, 2) << " | "
          << Fixed(validation, 2) << " | " << Fixed(s1, 2) << " | " << n1 << " / " << fact << " | "
          << Fixed(s2, 2) << " | " << Fixed(solver, 2) << " | " << Fixed(s2 - solver, 2) << " | "
          << n2 << " (+ " << n2ref << "), " << refinement << " refinement steps | " << Fixed(out, 2)
          << " | " << Fixed(endToEnd, 2) << " | " << Fixed(peak / 1024.0, 0) << " | "
          << Fixed(baseline / 1024.0, 0) << " | " << Fixed(1024.0 * peak / std::max(1, f), 0)
          << " | " << Fixed(1024.0 * (peak - baseline) / std::max(1, f), 0) << " | "
          << (ok ? Fixed(std, 4) : std::string("failed")) << " | " << inverted << " | "
          << mib(afterRead) << " / " << mib(afterValidation) << " / " << mib(afterStage1) << " / "
          << mib(afterStage2) << " / " << mib(afterOutput) << " |\n";
      table += row.str();
      std::cout << row.str() << std::flush;
      if (ok)
      {
        faces.push_back(f);
        total.push_back(endToEnd);
        stage1.push_back(s1);
        stage2.push_back(s2);
        bytes.push_back(1024.0 * peak / f);
      }
    }
    if (!found)
    {
      table += "| " + std::to_string(level) + " | run failed (no result line) |\n";
      std::cerr << output;
    }
    writeMarkdown();
  }
  std::cout << "growth exponent: end to end " << Fixed(GrowthExponent(faces, total), 2)
            << ", stage 1 " << Fixed(GrowthExponent(faces, stage1), 2) << ", stage 2 "
            << Fixed(GrowthExponent(faces, stage2), 2) << "\n";
  writeMarkdown();
  return 0;
}

/// Stage-2 options of setting `which` (0 or 1) of a comparison; setting 1 is the default.
OMTOptions ComparedOptions(Comparison comparison, int which)
{
  OMTOptions omtOptions;
  if (comparison == Comparison::Ordering)
  {
    omtOptions.RefinementOrdering =
      which == 0 ? SparseOrdering::MinimumDegree : SparseOrdering::NestedDissection;
  }
  else if (comparison == Comparison::Split)
  {
    omtOptions.SplitRefinement = which == 1;
  }
  return omtOptions;
}

/// Header of a comparison table (ComparedOptions' settings 0 and 1).
std::string ComparisonHeader(Comparison comparison)
{
  std::string first = "whole-mesh passes", second = "two halves";
  if (comparison == Comparison::Ordering)
  {
    first = "AMD";
    second = SparseCholeskySolver::HasNestedDissection() ? "nested dissection"
                                                         : "nested dissection (AMD: no METIS)";
  }
  return "| mesh | faces | " + first + " s | " + second + " s | ratio | std, " + first +
    " | std, " + second + " | max, " + first + " | max, " + second +
    " | inverted | max distance of the maps |\n"
    "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|\n";
}

/// --ordering-comparison, --split-comparison: stage 1 once, then stage 2 (the
/// filter's settings) alternately with settings 0 and 1 of ComparedOptions,
/// `repeats` times each in A B B A ... order, so that both see the same
/// machine load. One Markdown row per mesh: median seconds of each, their
/// ratio, the area-ratio std and max of each and how far the two maps lie apart.
std::string CompareStageTwo(const fs::path& path, const Options& options)
{
  const std::string name = path.stem().string();
  vtkParameterizationInput prepared;
  std::string note;
  Phases phases;
  if (!ReadAndPrepare(path, &prepared, &note, &phases))
  {
    return "| " + name + " | " + note + " |\n";
  }
  const TriangleMesh& mesh = prepared.Mesh;
  RicciFlowOptions flowOptions;
  flowOptions.Scheme = options.Scheme;
  flowOptions.ExteriorLoop = 0;
  RicciFlowResult flow;
  TransportStart start;
  if (!ComputeCircleDomainMap(mesh, prepared.Loops, flowOptions, &flow).Ok() ||
    !ComputeTransportStart(mesh, prepared.Loops, flow.ExteriorLoop, flow.UV, &start).Ok())
  {
    return "| " + name + " | stage 1 or the transport start failed |\n";
  }
  std::vector<double> seconds[2];
  AreaPreservingResult maps[2];
  for (int r = 0; r < 2 * options.ComparisonRepeats; ++r)
  {
    const int which = (r % 4 == 0 || r % 4 == 3) ? 0 : 1;
    AreaPreservingResult map;
    if (!ComputeAreaPreservingMap(mesh, start.UV, prepared.Loops, flow.ExteriorLoop,
          start.HoleCenters, start.HoleRadii, Eigen::VectorXd(), {},
          ComparedOptions(options.Compare, which), &map, options.RefinementSteps == 0,
          options.RefinementSteps)
           .Ok())
    {
      return "| " + name + " | stage 2 failed |\n";
    }
    seconds[which].push_back(map.Seconds);
    maps[which] = std::move(map);
  }
  const double first = Median(seconds[0]), second = Median(seconds[1]);
  const double apart = (maps[0].UV - maps[1].UV).rowwise().norm().maxCoeff();
  return "| " + name + " | " + std::to_string(mesh.F.rows()) + " | " + Fixed(first, 2) + " | " +
    Fixed(second, 2) + " | " + Fixed(first / second, 2) + " | " + Fixed(maps[0].AreaRatioStd, 4) +
    " | " + Fixed(maps[1].AreaRatioStd, 4) + " | " + Fixed(maps[0].AreaRatioMax, 2) + " | " +
    Fixed(maps[1].AreaRatioMax, 2) + " | " + std::to_string(maps[0].InvertedFaces) + " / " +
    std::to_string(maps[1].InvertedFaces) + " | " + Scientific(apart) + " |\n";
}

int Usage(const char* program)
{
  std::cerr << "usage: " << program
            << " [FOLDER...] [--markdown FILE] [--figures DIR]"
               " [--scheme vertex-scaling|circle-packing] [--only SUBSTRING] [--no-cgal]"
               " [--cgal-iterations N] [--refinement-steps N] [--timed-runs N]\n"
               "       "
            << program
            << " [FOLDER...] --ordering-comparison|--split-comparison [--repeat N]"
               " [--only SUBSTRING]\n"
               "       "
            << program << " --scaling MESH [--levels 0,1,2,3] [--work DIR] [--markdown FILE]\n";
  return 2;
}
} // namespace

int main(int argc, char* argv[])
{
  omtparam_io::KeepFreedMemory();
  Options options;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    if (arg == "--markdown" && hasValue)
    {
      options.Markdown = argv[++i];
    }
    else if (arg == "--figures" && hasValue)
    {
      options.Figures = argv[++i];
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
    else if (arg == "--ordering-comparison")
    {
      options.Compare = Comparison::Ordering;
    }
    else if (arg == "--split-comparison")
    {
      options.Compare = Comparison::Split;
    }
    else if (arg == "--repeat" && hasValue)
    {
      options.ComparisonRepeats = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--no-cgal")
    {
      options.Cgal = false;
    }
    else if (arg == "--timed-runs" && hasValue)
    {
      options.TimedRuns = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--cgal-iterations" && hasValue)
    {
      options.CgalIterations = static_cast<unsigned>(std::max(1, std::atoi(argv[++i])));
    }
    else if (arg == "--scaling" && hasValue)
    {
      options.ScalingMesh = argv[++i];
    }
    else if (arg == "--scaling-run" && hasValue)
    {
      options.ScalingRun = argv[++i];
    }
    else if (arg == "--work" && hasValue)
    {
      options.Work = argv[++i];
    }
    else if (arg == "--levels" && hasValue)
    {
      options.Levels.clear();
      std::istringstream list(argv[++i]);
      std::string item;
      while (std::getline(list, item, ','))
      {
        options.Levels.push_back(std::max(0, std::atoi(item.c_str())));
      }
    }
    else if (!arg.empty() && arg[0] != '-')
    {
      options.Folders.push_back(arg);
    }
    else
    {
      return Usage(argv[0]);
    }
  }
  if (!options.ScalingRun.empty())
  {
    return ScalingRun(options);
  }
  if (!options.ScalingMesh.empty())
  {
    return Scaling(options, argv[0]);
  }
  if (options.Folders.empty())
  {
    options.Folders.emplace_back("../shared/data/meshes");
  }
  if (!options.Figures.empty())
  {
    std::error_code code;
    fs::create_directories(options.Figures, code);
  }
  std::vector<fs::path> meshes;
  for (const std::string& folder : options.Folders)
  {
    std::error_code code;
    for (const auto& entry : fs::directory_iterator(folder, code))
    {
      const std::string name = entry.path().filename().string();
      // Files named bad_* are the synthetic invalid inputs (their real
      // counterparts sit in the sub-folder bad/, which is not listed).
      if (entry.is_regular_file() && name.rfind("bad_", 0) != 0 &&
        std::string(ReadableExtensions()).find(Extension(name)) != std::string::npos &&
        !Extension(name).empty() &&
        (options.Only.empty() || name.find(options.Only) != std::string::npos))
      {
        meshes.push_back(entry.path());
      }
    }
    if (code)
    {
      std::cerr << "cannot list " << folder << ": " << code.message() << "\n";
      return 2;
    }
  }
  std::sort(meshes.begin(), meshes.end(),
    [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
  if (options.Compare != Comparison::None)
  {
    std::string table = ComparisonHeader(options.Compare);
    std::cout << table << std::flush;
    for (const fs::path& path : meshes)
    {
      const std::string line = CompareStageTwo(path, options);
      std::cout << line << std::flush;
      table += line;
    }
    if (!options.Markdown.empty())
    {
      std::ofstream(options.Markdown) << table;
    }
    return 0;
  }
  std::string table = Header();
  std::vector<std::string> figures;
  std::cout << table << std::flush;
  for (const fs::path& path : meshes)
  {
    std::string figure;
    for (const Row& row : RunMesh(path, options, &figure))
    {
      const std::string line = Format(row);
      std::cout << line << std::flush;
      table += line;
    }
    if (!figure.empty())
    {
      figures.push_back(figure);
    }
  }
  if (!options.Markdown.empty())
  {
    std::ofstream out(options.Markdown);
    out << table;
    if (!figures.empty())
    {
      // Links relative to the table's folder, so the Markdown renders where it lies.
      const fs::path base = fs::absolute(options.Markdown).parent_path();
      out << "\n";
      for (const std::string& figure : figures)
      {
        const fs::path relative = fs::relative(fs::absolute(figure), base);
        out << "![" << fs::path(figure).stem().string() << "](" << relative.generic_string()
            << ")\n\n";
      }
    }
    if (!out)
    {
      std::cerr << "cannot write " << options.Markdown << "\n";
      return 1;
    }
  }
  return 0;
}
