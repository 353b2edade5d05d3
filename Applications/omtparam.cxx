// SPDX-License-Identifier: GPL-3.0-or-later
// omtparam: area-preserving parameterization of a poly-annulus surface from
// the shell. Reads a surface, runs vtkRicciFlowCircleDomain (and, unless
// --conformal-only, vtkOMTAreaPreserving), writes the result as .vtp, and
// optionally a JSON report and a PNG picture.
//
// Exit codes: 0 success; 2 invalid input or arguments (one "error:" line on
// stderr naming the defect); 1 the solver failed.
#include "MeshFileIO.h"
#include "ProcessMemory.h"
#include "Screenshot.h"

#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkOMTAreaPreserving.h"
#include "vtkParameterizationResample.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRicciFlowCircleDomain.h"
#include "vtkStringArray.h"
#include "vtkXMLImageDataWriter.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
constexpr int ExitSuccess = 0;
constexpr int ExitSolverFailed = 1;
constexpr int ExitInvalidInput = 2;

const char* const Usage = R"(usage: omtparam INPUT [options]

Area-preserving parameterization of a genus-0 triangle surface with one or
more boundary loops (a "poly-annulus": disk, annulus, disk with holes) onto the
unit disk: discrete surface Ricci flow onto a circle domain, then optimal mass
transport on the disk (Su et al., CAGD 2016).

INPUT                  surface file: .vtp .vtk .ply .obj .stl .off or a
                       FreeSurfer surface (lh.pial, ...)
options:
  -o, --output FILE    write the result here (.vtp; .vtk and .ply also work);
                       default: INPUT's name with the suffix "_omt.vtp" in the
                       current folder
  --conformal-only     stop after the conformal (Ricci flow) stage
  --exterior-boundary N
                       boundary loop that becomes the unit circle, in the order
                       of the loops' smallest point id (default: the longest)
  --scheme NAME        conformal scheme of stage 1: circle-packing (the
                       paper's) or vertex-scaling (default: the filter's,
                       see the user guide)
  --no-harmonic-interior
                       keep the flow's own interior points instead of the
                       harmonic map with the circle boundary held (stage 1)
  --curvature-tolerance X
                       stage 1 stops when the largest curvature error (radians)
                       is below X (default 1e-9)
  --tolerance X        stage 2 stops when the largest relative cell-area error
                       is below X (default 1e-8)
  --hole-scale S       every hole takes S times its circle-domain share of the
                       disk (default 1)
  --hole-scales S1,S2,...
                       per-hole factors on top of --hole-scale, for inner loops
                       1, 2, ... (BoundaryLoop labels)
  --importance ARRAY   a point or cell array of INPUT whose positive values
                       multiply the target area of their region
  --report FILE.json   write a JSON report: mesh, status, warnings, solver
                       statistics, seconds
  --flatmap FILE.vti   also resample every point array of the result onto an
                       image of the unit disk (area-preserving flat map, with
                       a mask and the 3-D position of each pixel)
  --resolution N       pixels along each side of the flat map (default 512)
  --screenshot FILE.png
                       write a picture of the surface and its map (needs a
                       display: run under xvfb-run -a on a headless machine)
  -v, --verbose        say what happens, stage by stage
  -h, --help           show this help and exit
  --version            print the version and exit

exit codes: 0 success; 2 invalid input or arguments (one line on stderr that
begins "error:" and names the defect); 1 the solver failed.
)";

struct Options
{
  std::string Input;
  std::string Output;
  std::string Report;
  std::string Screenshot;
  std::string FlatMap;
  int Resolution = 512;
  bool ConformalOnly = false;
  bool Verbose = false;
  int ExteriorBoundary = -1;
  int Scheme = -1; // -1: the filter's default
  bool HarmonicInterior = true;
  double CurvatureTolerance = 1e-9;
  double Tolerance = 1e-8;
  double HoleScale = 1.0;
  std::vector<double> HoleScales;
  std::string Importance;
};

/// Parses a positive finite number; false on anything else.
bool ParsePositive(const std::string& text, double* value)
{
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(*value) && *value > 0.0;
}

/// Collects a filter's warnings and errors instead of VTK's multi-line print-out.
class MessageCollector : public vtkCommand
{
public:
  static MessageCollector* New() { return new MessageCollector; }
  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    std::string text = callData ? static_cast<const char*>(callData) : "";
    // VTK prefixes "ERROR: In file, line N\nclass (0x..): "; keep the message.
    const auto colon = text.find("): ");
    if (colon != std::string::npos)
    {
      text = text.substr(colon + 3);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
      text.pop_back();
    }
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(text);
  }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

/// A progress bar on stderr, shown only on a terminal and only once a stage
/// has run for more than a second.
class ProgressBar : public vtkCommand
{
public:
  static ProgressBar* New() { return new ProgressBar; }
  void Start(const std::string& stage)
  {
    this->Stage = stage;
    this->Begin = std::chrono::steady_clock::now();
    this->Shown = false;
  }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    const double fraction = callData ? *static_cast<double*>(callData) : 0.0;
    const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Begin).count();
    if (!this->Enabled || elapsed < 1.0)
    {
      return;
    }
    const int width = 30;
    const int filled = static_cast<int>(std::round(fraction * width));
    std::fprintf(stderr, "\r%-24s [%s%s] %3d%%", this->Stage.c_str(),
      std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(),
      static_cast<int>(std::round(100 * fraction)));
    std::fflush(stderr);
    this->Shown = true;
  }
  void Finish()
  {
    if (this->Shown)
    {
      std::fprintf(stderr, "\n");
    }
    this->Shown = false;
  }
  bool Enabled = false;

private:
  std::string Stage;
  std::chrono::steady_clock::time_point Begin;
  bool Shown = false;
};

int ArgumentError(const std::string& message)
{
  std::cerr << "error: " << message << " (see omtparam --help)\n";
  return ExitInvalidInput;
}

std::string JsonString(const std::string& text)
{
  std::string out = "\"";
  for (const char c : text)
  {
    switch (c)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
          out += buffer;
        }
        else
        {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string JsonNumber(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  std::ostringstream s;
  s.precision(12);
  s << value;
  return s.str();
}

/// The numeric and string field arrays of the result, as JSON members.
std::string FieldDataJson(vtkFieldData* fields)
{
  std::ostringstream out;
  bool first = true;
  for (int a = 0; fields && a < fields->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = fields->GetAbstractArray(a);
    if (!array || !array->GetName())
    {
      continue;
    }
    out << (first ? "" : ",\n") << "    " << JsonString(array->GetName()) << ": ";
    first = false;
    auto* data = vtkDataArray::SafeDownCast(array);
    const vtkIdType n = array->GetNumberOfValues();
    if (data && n == 1)
    {
      out << JsonNumber(data->GetTuple1(0));
    }
    else
    {
      out << "[";
      for (vtkIdType i = 0; i < n; ++i)
      {
        out << (i ? ", " : "")
            << (data ? JsonNumber(data->GetComponent(i / data->GetNumberOfComponents(),
                         static_cast<int>(i % data->GetNumberOfComponents())))
                     : JsonString(array->GetVariantValue(i).ToString()));
      }
      out << "]";
    }
  }
  return out.str();
}

struct RunSummary
{
  std::string Status = "ok";
  std::string Message;
  std::vector<std::string> Warnings;
  vtkIdType Points = 0;
  vtkIdType Faces = 0;
  int BoundaryLoops = 0;
  double Seconds = 0.0;
  std::vector<std::string> Stages;
};

bool WriteReport(const Options& options, const RunSummary& summary, vtkPolyData* result)
{
  std::ofstream out(options.Report);
  if (!out)
  {
    return false;
  }
  out << "{\n";
  out << "  \"input\": " << JsonString(options.Input) << ",\n";
  out << "  \"output\": " << (summary.Status == "ok" ? JsonString(options.Output) : "null")
      << ",\n";
  out << "  \"status\": " << JsonString(summary.Status) << ",\n";
  out << "  \"message\": " << JsonString(summary.Message) << ",\n";
  out << "  \"stages\": [";
  for (size_t i = 0; i < summary.Stages.size(); ++i)
  {
    out << (i ? ", " : "") << JsonString(summary.Stages[i]);
  }
  out << "],\n";
  out << "  \"warnings\": [";
  for (size_t i = 0; i < summary.Warnings.size(); ++i)
  {
    out << (i ? ", " : "") << JsonString(summary.Warnings[i]);
  }
  out << "],\n";
  out << "  \"mesh\": {\"points\": " << summary.Points << ", \"triangles\": " << summary.Faces
      << ", \"boundary_loops\": " << summary.BoundaryLoops << "},\n";
  out << "  \"statistics\": {\n"
      << (result ? FieldDataJson(result->GetFieldData()) : std::string()) << "\n  },\n";
  out << "  \"seconds\": " << JsonNumber(summary.Seconds) << "\n";
  out << "}\n";
  return static_cast<bool>(out);
}

std::string DefaultOutputName(const std::string& input)
{
  std::string name =
    input.substr(input.find_last_of('/') == std::string::npos ? 0 : input.find_last_of('/') + 1);
  const auto dot = name.find_last_of('.');
  if (dot != std::string::npos && dot > 0)
  {
    name.erase(dot);
  }
  return name + "_omt.vtp";
}

int ParseArguments(int argc, char* argv[], Options* options, bool* exitNow)
{
  *exitNow = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&](std::string* target)
    {
      if (i + 1 >= argc)
      {
        return false;
      }
      *target = argv[++i];
      return true;
    };
    if (arg == "-h" || arg == "--help")
    {
      std::cout << Usage;
      *exitNow = true;
      return ExitSuccess;
    }
    if (arg == "--version")
    {
      std::cout << "omtparam 0.1.0\n";
      *exitNow = true;
      return ExitSuccess;
    }
    if (arg == "-o" || arg == "--output")
    {
      if (!value(&options->Output))
      {
        return ArgumentError(arg + " needs a file name");
      }
    }
    else if (arg == "--report")
    {
      if (!value(&options->Report))
      {
        return ArgumentError("--report needs a file name");
      }
    }
    else if (arg == "--screenshot")
    {
      if (!value(&options->Screenshot))
      {
        return ArgumentError("--screenshot needs a file name");
      }
    }
    else if (arg == "--flatmap")
    {
      if (!value(&options->FlatMap) || omtparam_io::Extension(options->FlatMap) != ".vti")
      {
        return ArgumentError("--flatmap needs a file name ending in .vti");
      }
    }
    else if (arg == "--resolution")
    {
      std::string text;
      char* end = nullptr;
      if (!value(&text) || (options->Resolution = std::strtol(text.c_str(), &end, 10), *end) ||
        options->Resolution < 1 || options->Resolution > 8192)
      {
        return ArgumentError("--resolution needs an integer from 1 to 8192");
      }
    }
    else if (arg == "--exterior-boundary")
    {
      std::string text;
      char* end = nullptr;
      if (!value(&text) ||
        (options->ExteriorBoundary = std::strtol(text.c_str(), &end, 10), *end) ||
        options->ExteriorBoundary < -1)
      {
        return ArgumentError("--exterior-boundary needs an integer >= -1");
      }
    }
    else if (arg == "--scheme")
    {
      std::string text;
      if (!value(&text) || (text != "circle-packing" && text != "vertex-scaling"))
      {
        return ArgumentError("--scheme needs circle-packing or vertex-scaling");
      }
      options->Scheme = text == "circle-packing" ? vtkRicciFlowCircleDomain::CIRCLE_PACKING
                                                 : vtkRicciFlowCircleDomain::VERTEX_SCALING;
    }
    else if (arg == "--curvature-tolerance" || arg == "--tolerance" || arg == "--hole-scale")
    {
      std::string text;
      double number = 0.0;
      if (!value(&text) || !ParsePositive(text, &number))
      {
        return ArgumentError(arg + " needs a positive number");
      }
      (arg == "--tolerance"
          ? options->Tolerance
          : (arg == "--hole-scale" ? options->HoleScale : options->CurvatureTolerance)) = number;
    }
    else if (arg == "--hole-scales")
    {
      std::string text;
      if (!value(&text))
      {
        return ArgumentError("--hole-scales needs a comma-separated list of positive numbers");
      }
      std::stringstream list(text);
      std::string item;
      while (std::getline(list, item, ','))
      {
        double number = 0.0;
        if (!ParsePositive(item, &number))
        {
          return ArgumentError("--hole-scales needs a comma-separated list of positive numbers");
        }
        options->HoleScales.push_back(number);
      }
    }
    else if (arg == "--importance")
    {
      if (!value(&options->Importance))
      {
        return ArgumentError("--importance needs an array name");
      }
    }
    else if (arg == "--no-harmonic-interior")
    {
      options->HarmonicInterior = false;
    }
    else if (arg == "--conformal-only")
    {
      options->ConformalOnly = true;
    }
    else if (arg == "-v" || arg == "--verbose")
    {
      options->Verbose = true;
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      return ArgumentError("unknown option " + arg);
    }
    else if (options->Input.empty())
    {
      options->Input = arg;
    }
    else
    {
      return ArgumentError("more than one input file given (" + options->Input + ", " + arg + ")");
    }
  }
  if (options->Input.empty())
  {
    return ArgumentError("no input file given");
  }
  if (options->Output.empty())
  {
    options->Output = DefaultOutputName(options->Input);
  }
  const std::string ext = omtparam_io::Extension(options->Output);
  if (ext != ".vtp" && ext != ".vtk" && ext != ".ply")
  {
    return ArgumentError("output " + options->Output + " must end in .vtp, .vtk or .ply");
  }
  return ExitSuccess;
}
} // namespace

int main(int argc, char* argv[])
{
  omtparam_io::KeepFreedMemory();
  Options options;
  bool exitNow = false;
  if (const int code = ParseArguments(argc, argv, &options, &exitNow); code != 0 || exitNow)
  {
    return code;
  }
  // Every VTK message reaches the user through the observers below, as one line.
  vtkObject::GlobalWarningDisplayOff();
  const auto begin = std::chrono::steady_clock::now();
  RunSummary summary;
  auto finish = [&](int code, vtkPolyData* result)
  {
    summary.Seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    for (const auto& warning : summary.Warnings)
    {
      std::cerr << "warning: " << warning << "\n";
    }
    if (code != ExitSuccess)
    {
      std::cerr << "error: " << summary.Message << "\n";
    }
    if (!options.Report.empty() && !WriteReport(options, summary, result))
    {
      std::cerr << "error: cannot write report " << options.Report << "\n";
      return code == ExitSuccess ? ExitSolverFailed : code;
    }
    return code;
  };

  std::string error;
  vtkSmartPointer<vtkPolyData> surface = omtparam_io::ReadSurface(options.Input, &error);
  if (!surface)
  {
    summary.Status = "InvalidInput";
    summary.Message = error;
    return finish(ExitInvalidInput, nullptr);
  }
  summary.Points = surface->GetNumberOfPoints();
  summary.Faces = surface->GetNumberOfPolys() + surface->GetNumberOfStrips();
  if (options.Verbose)
  {
    std::cerr << "read " << options.Input << ": " << summary.Points << " points, "
              << surface->GetNumberOfCells() << " cells\n";
  }

  vtkNew<MessageCollector> messages;
  vtkNew<ProgressBar> progress;
  progress->Enabled = isatty(STDERR_FILENO) != 0;

  vtkNew<vtkRicciFlowCircleDomain> conformal;
  conformal->SetInputData(surface);
  conformal->SetExteriorBoundary(options.ExteriorBoundary);
  if (options.Scheme >= 0)
  {
    conformal->SetScheme(options.Scheme);
  }
  conformal->SetCurvatureTolerance(options.CurvatureTolerance);
  conformal->SetHarmonicInterior(options.HarmonicInterior);
  vtkNew<vtkOMTAreaPreserving> areaPreserving;
  areaPreserving->SetInputConnection(conformal->GetOutputPort());
  areaPreserving->SetExteriorBoundary(options.ExteriorBoundary);
  areaPreserving->SetTolerance(options.Tolerance);
  areaPreserving->SetHoleAreaScale(options.HoleScale);
  for (size_t h = 0; h < options.HoleScales.size(); ++h)
  {
    areaPreserving->SetHoleScale(static_cast<int>(h), options.HoleScales[h]);
  }
  if (!options.Importance.empty())
  {
    const bool isPointArray = surface->GetPointData()->GetArray(options.Importance.c_str());
    const bool isCellArray = surface->GetCellData()->GetArray(options.Importance.c_str());
    if (!isPointArray && !isCellArray)
    {
      summary.Status = "InvalidInput";
      summary.Message = "--importance " + options.Importance + ": " + options.Input +
        " has no point or cell array of that name";
      return finish(ExitInvalidInput, nullptr);
    }
    areaPreserving->UseImportanceArrayOn();
    areaPreserving->SetInputArrayToProcess(0, 0, 0,
      isPointArray ? vtkDataObject::FIELD_ASSOCIATION_POINTS
                   : vtkDataObject::FIELD_ASSOCIATION_CELLS,
      options.Importance.c_str());
  }

  std::vector<vtkParameterizationFilter*> stages{ conformal };
  if (!options.ConformalOnly)
  {
    stages.push_back(areaPreserving);
  }
  vtkPolyData* result = nullptr;
  for (vtkParameterizationFilter* stage : stages)
  {
    stage->AddObserver(vtkCommand::ErrorEvent, messages);
    stage->AddObserver(vtkCommand::WarningEvent, messages);
    stage->AddObserver(vtkCommand::ProgressEvent, progress);
    summary.Stages.push_back(stage->GetClassName());
    progress->Start(stage->GetClassName());
    if (options.Verbose)
    {
      std::cerr << "running " << stage->GetClassName() << "\n";
    }
    stage->Update();
    progress->Finish();
    summary.Warnings.insert(
      summary.Warnings.end(), messages->Warnings.begin(), messages->Warnings.end());
    messages->Warnings.clear();
    if (stage->GetStatus() != vtkParameterizationFilter::StatusOk)
    {
      summary.Status = stage->GetStatusIsInputDefect() ? "InvalidInput" : "SolverFailed";
      summary.Message = stage->GetStatusMessage();
      return finish(stage->GetStatusIsInputDefect() ? ExitInvalidInput : ExitSolverFailed, nullptr);
    }
    result = stage->GetOutput();
  }

  if (auto* loops = vtkIntArray::SafeDownCast(result->GetPointData()->GetArray("BoundaryLoop")))
  {
    summary.BoundaryLoops = static_cast<int>(loops->GetRange()[1]) + 1;
  }
  summary.Faces = result->GetNumberOfPolys();
  if (!omtparam_io::WriteSurface(result, options.Output, &error))
  {
    summary.Status = "WriteFailed";
    summary.Message = error;
    return finish(ExitSolverFailed, result);
  }
  if (options.Verbose)
  {
    std::cerr << "wrote " << options.Output << "\n";
  }
  if (!options.FlatMap.empty())
  {
    vtkNew<vtkParameterizationResample> resample;
    resample->AddObserver(vtkCommand::ErrorEvent, messages);
    resample->AddObserver(vtkCommand::WarningEvent, messages);
    resample->SetInputData(result);
    resample->SetResolution(options.Resolution);
    resample->Update();
    summary.Warnings.insert(
      summary.Warnings.end(), messages->Warnings.begin(), messages->Warnings.end());
    messages->Warnings.clear();
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputConnection(resample->GetOutputPort());
    writer->SetFileName(options.FlatMap.c_str());
    writer->SetCompressorTypeToZLib();
    if (resample->GetStatus() != vtkParameterizationResample::StatusOk || !writer->Write())
    {
      summary.Status = "WriteFailed";
      summary.Message = resample->GetStatus() != vtkParameterizationResample::StatusOk
        ? std::string("flat map: ") + resample->GetStatusMessage()
        : "cannot write " + options.FlatMap;
      return finish(ExitSolverFailed, result);
    }
    if (options.Verbose)
    {
      std::cerr << "wrote " << options.FlatMap << " (" << options.Resolution << "^2 pixels)\n";
    }
  }
  if (!options.Screenshot.empty() &&
    !omtparam_io::WriteScreenshot(result, options.Screenshot, &error))
  {
    summary.Status = "WriteFailed";
    summary.Message = error;
    return finish(ExitSolverFailed, result);
  }
  return finish(ExitSuccess, result);
}
