// SPDX-License-Identifier: GPL-3.0-or-later
#include "MeshFileIO.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCommand.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkFloatArray.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace omtparam_io
{
namespace
{
/// Collects the error text a VTK reader or writer reports instead of printing it.
class ErrorCollector : public vtkCommand
{
public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    if (this->Message.empty() && callData)
    {
      this->Message = static_cast<const char*>(callData);
      // Keep the first line: VTK prefixes file and line information.
      this->Message.erase(
        std::remove(this->Message.begin(), this->Message.end(), '\r'), this->Message.end());
      const auto newline = this->Message.find_last_of('\n', this->Message.size() - 2);
      if (newline != std::string::npos)
      {
        this->Message = this->Message.substr(newline + 1);
      }
      while (!this->Message.empty() && std::isspace(this->Message.back()))
      {
        this->Message.pop_back();
      }
    }
  }
  std::string Message;
};

/// Runs a VTK reader and returns its poly data output, or nullptr with the error.
template <typename Reader>
vtkSmartPointer<vtkPolyData> RunReader(Reader* reader, const std::string& path, std::string* error)
{
  vtkNew<ErrorCollector> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->AddObserver(vtkCommand::WarningEvent, errors);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* output = reader->GetOutput();
  if (!errors->Message.empty() || !output || reader->GetErrorCode() != 0)
  {
    *error = "cannot read " + path + ": " +
      (errors->Message.empty() ? std::string("unreadable file") : errors->Message);
    return nullptr;
  }
  return output;
}

/// Object File Format: "OFF", counts, vertices, then "n i0 i1 ..." faces.
vtkSmartPointer<vtkPolyData> ReadOFF(const std::string& path, std::string* error)
{
  std::ifstream in(path);
  std::string line;
  auto nextLine = [&](std::istringstream& tokens)
  {
    while (std::getline(in, line))
    {
      const auto hash = line.find('#');
      if (hash != std::string::npos)
      {
        line.erase(hash);
      }
      if (line.find_first_not_of(" \t\r") != std::string::npos)
      {
        tokens.clear();
        tokens.str(line);
        return true;
      }
    }
    return false;
  };
  std::istringstream tokens;
  if (!nextLine(tokens))
  {
    *error = "cannot read " + path + ": empty OFF file";
    return nullptr;
  }
  std::string header;
  tokens >> header;
  if (header.size() < 3 || header.compare(header.size() - 3, 3, "OFF") != 0)
  {
    *error = "cannot read " + path + ": no OFF header";
    return nullptr;
  }
  long long numberOfVertices = -1, numberOfFaces = -1;
  if (!(tokens >> numberOfVertices) && !(nextLine(tokens) && tokens >> numberOfVertices))
  {
    *error = "cannot read " + path + ": missing vertex and face counts";
    return nullptr;
  }
  tokens >> numberOfFaces;
  if (numberOfVertices < 0 || numberOfFaces < 0)
  {
    *error = "cannot read " + path + ": bad vertex or face count";
    return nullptr;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numberOfVertices);
  for (long long i = 0; i < numberOfVertices; ++i)
  {
    double p[3];
    if (!nextLine(tokens) || !(tokens >> p[0] >> p[1] >> p[2]))
    {
      *error = "cannot read " + path + ": vertex " + std::to_string(i) + " is malformed";
      return nullptr;
    }
    points->SetPoint(i, p);
  }
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> ids;
  for (long long f = 0; f < numberOfFaces; ++f)
  {
    long long n = 0;
    if (!nextLine(tokens) || !(tokens >> n) || n < 1)
    {
      *error = "cannot read " + path + ": face " + std::to_string(f) + " is malformed";
      return nullptr;
    }
    ids.resize(n);
    for (auto& id : ids)
    {
      if (!(tokens >> id) || id < 0 || id >= numberOfVertices)
      {
        *error = "cannot read " + path + ": face " + std::to_string(f) + " has a bad vertex index";
        return nullptr;
      }
    }
    polys->InsertNextCell(n, ids.data());
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(polys);
  return surface;
}

/// True when the file starts with FreeSurfer's triangle-surface magic 0xFFFFFE.
bool IsFreeSurferSurface(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[3] = { 0, 0, 0 };
  in.read(reinterpret_cast<char*>(magic), 3);
  return in && magic[0] == 0xFF && magic[1] == 0xFF && magic[2] == 0xFE;
}

std::uint32_t ReadBigEndian32(std::istream& in)
{
  unsigned char b[4] = { 0, 0, 0, 0 };
  in.read(reinterpret_cast<char*>(b), 4);
  return (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) |
    std::uint32_t(b[3]);
}

/// FreeSurfer binary triangle surface (lh.pial, lh.white, ...): magic, two
/// text lines, big-endian vertex and face counts, float32 xyz, int32 faces.
vtkSmartPointer<vtkPolyData> ReadFreeSurfer(const std::string& path, std::string* error)
{
  std::ifstream in(path, std::ios::binary);
  in.ignore(3);
  // The creator line ends with two newlines.
  char c = 0, previous = 0;
  while (in.get(c) && !(c == '\n' && previous == '\n'))
  {
    previous = c;
  }
  const std::uint32_t numberOfVertices = ReadBigEndian32(in);
  const std::uint32_t numberOfFaces = ReadBigEndian32(in);
  if (!in || numberOfVertices > (1u << 28) || numberOfFaces > (1u << 29))
  {
    *error = "cannot read " + path + ": truncated FreeSurfer surface header";
    return nullptr;
  }
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(numberOfVertices);
  for (std::uint32_t i = 0; i < numberOfVertices; ++i)
  {
    float p[3];
    for (float& x : p)
    {
      const std::uint32_t bits = ReadBigEndian32(in);
      static_assert(sizeof(float) == 4, "float32 expected");
      std::memcpy(&x, &bits, 4);
    }
    points->SetPoint(i, p[0], p[1], p[2]);
  }
  vtkNew<vtkCellArray> polys;
  for (std::uint32_t f = 0; f < numberOfFaces; ++f)
  {
    vtkIdType ids[3];
    for (vtkIdType& id : ids)
    {
      id = static_cast<vtkIdType>(ReadBigEndian32(in));
      if (id >= static_cast<vtkIdType>(numberOfVertices))
      {
        *error = "cannot read " + path + ": face " + std::to_string(f) + " has a bad vertex index";
        return nullptr;
      }
    }
    polys->InsertNextCell(3, ids);
  }
  if (!in)
  {
    *error = "cannot read " + path + ": truncated FreeSurfer surface";
    return nullptr;
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(polys);
  return surface;
}
} // namespace

const char* ReadableExtensions()
{
  return ".vtp .vtk .ply .obj .stl .off, FreeSurfer surfaces (lh.pial, ...)";
}

std::string Extension(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  std::string ext = path.substr(dot);
  std::transform(
    ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return ext;
}

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path, std::string* error)
{
  std::ifstream probe(path, std::ios::binary);
  if (!probe)
  {
    *error = "cannot open " + path + ": no such readable file";
    return nullptr;
  }
  probe.close();
  const std::string ext = Extension(path);
  if (ext == ".vtp")
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    // The XML parser reports through its own object: ask first.
    if (!reader->CanReadFile(path.c_str()))
    {
      *error = "cannot read " + path + ": not a VTK XML PolyData file";
      return nullptr;
    }
    return RunReader(reader.Get(), path, error);
  }
  if (ext == ".vtk")
  {
    vtkNew<vtkGenericDataObjectReader> reader;
    vtkNew<ErrorCollector> errors;
    reader->AddObserver(vtkCommand::ErrorEvent, errors);
    reader->SetFileName(path.c_str());
    reader->Update();
    if (!errors->Message.empty())
    {
      *error = "cannot read " + path + ": " + errors->Message;
      return nullptr;
    }
    if (auto* polyData = vtkPolyData::SafeDownCast(reader->GetOutput()))
    {
      return polyData;
    }
    if (auto* dataSet = vtkDataSet::SafeDownCast(reader->GetOutput()))
    {
      // Unstructured grids of triangles (some segmentation tools write them).
      vtkNew<vtkDataSetSurfaceFilter> surface;
      surface->SetInputData(dataSet);
      surface->Update();
      return surface->GetOutput();
    }
    *error = "cannot read " + path + ": not a legacy VTK data set";
    return nullptr;
  }
  if (ext == ".ply")
  {
    vtkNew<vtkPLYReader> reader;
    if (!vtkPLYReader::CanReadFile(path.c_str()))
    {
      *error = "cannot read " + path + ": not a PLY file";
      return nullptr;
    }
    return RunReader(reader.Get(), path, error);
  }
  if (ext == ".obj")
  {
    vtkNew<vtkOBJReader> reader;
    return RunReader(reader.Get(), path, error);
  }
  if (ext == ".stl")
  {
    vtkNew<vtkSTLReader> reader;
    reader->MergingOn(); // STL is a triangle soup: weld it
    return RunReader(reader.Get(), path, error);
  }
  if (ext == ".off")
  {
    return ReadOFF(path, error);
  }
  if (IsFreeSurferSurface(path))
  {
    return ReadFreeSurfer(path, error);
  }
  *error = "cannot read " + path + ": unknown file type '" + ext +
    "' (readable: " + ReadableExtensions() + ")";
  return nullptr;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const omtparam::TriangleMesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.V.rows());
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i)
  {
    points->SetPoint(i, mesh.V(i, 0), mesh.V.cols() > 1 ? mesh.V(i, 1) : 0.0,
      mesh.V.cols() > 2 ? mesh.V(i, 2) : 0.0);
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(mesh.F.rows(), 3 * mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
  {
    const vtkIdType ids[3] = { mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2) };
    polys->InsertNextCell(3, ids);
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(polys);
  return surface;
}

bool ToTriangleMesh(vtkPolyData* surface, omtparam::TriangleMesh* mesh)
{
  mesh->V.resize(surface->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    mesh->V.row(i) << p[0], p[1], p[2];
  }
  vtkCellArray* polys = surface->GetPolys();
  mesh->F.resize(polys->GetNumberOfCells(), 3);
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  Eigen::Index f = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++f)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    it->GetCurrentCell(npts, pts);
    if (npts != 3)
    {
      return false;
    }
    mesh->F.row(f) << static_cast<int>(pts[0]), static_cast<int>(pts[1]), static_cast<int>(pts[2]);
  }
  return true;
}

bool WriteSurface(vtkPolyData* surface, const std::string& path, std::string* error)
{
  const std::string ext = Extension(path);
  vtkNew<ErrorCollector> errors;
  int ok = 0;
  if (ext == ".vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->AddObserver(vtkCommand::ErrorEvent, errors);
    writer->SetInputData(surface);
    writer->SetFileName(path.c_str());
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToZLib();
    ok = writer->Write();
  }
  else if (ext == ".vtk")
  {
    vtkNew<vtkPolyDataWriter> writer;
    writer->AddObserver(vtkCommand::ErrorEvent, errors);
    writer->SetInputData(surface);
    writer->SetFileName(path.c_str());
    writer->SetFileTypeToBinary();
    ok = writer->Write();
  }
  else if (ext == ".ply")
  {
    // VTK 9.2's PLY writer reads texture coordinates as float (and crashes on
    // double): hand it a float copy.
    vtkNew<vtkPolyData> copy;
    copy->ShallowCopy(surface);
    if (vtkDataArray* tcoords = surface->GetPointData()->GetTCoords())
    {
      vtkNew<vtkFloatArray> floats;
      floats->DeepCopy(tcoords);
      floats->SetName(tcoords->GetName());
      copy->GetPointData()->SetTCoords(floats);
    }
    vtkNew<vtkPLYWriter> writer;
    writer->AddObserver(vtkCommand::ErrorEvent, errors);
    writer->SetInputData(copy);
    writer->SetFileName(path.c_str());
    ok = writer->Write();
  }
  else
  {
    *error =
      "cannot write " + path + ": unknown output type '" + ext + "' (use .vtp, .vtk or .ply)";
    return false;
  }
  if (!ok || !errors->Message.empty())
  {
    *error = "cannot write " + path + ": " +
      (errors->Message.empty() ? std::string("write failed") : errors->Message);
    return false;
  }
  return true;
}

} // namespace omtparam_io
