// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkParameterizationFilter.h"

#include "vtkParameterizationInput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributesFieldList.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <numeric>
#include <set>
#include <vector>

static_assert(
  static_cast<int>(omtparam::StatusCode::Aborted) == vtkParameterizationFilter::StatusAborted,
  "vtkParameterizationFilter::StatusCodes must mirror omtparam::StatusCode");

namespace
{
// Tag of the messages that hand every process its part of the result.
constexpr int ResultTag = 928417;

// The triangles the serial filter would use: polygons and strips
// triangulated, vertex and line cells dropped. Point ids are kept.
vtkSmartPointer<vtkPolyData> LocalTriangles(vtkPolyData* input, bool* converted)
{
  auto piece = vtkSmartPointer<vtkPolyData>::New();
  *converted = false;
  if (!input)
  {
    return piece;
  }
  const bool triangles = input->GetNumberOfVerts() == 0 && input->GetNumberOfLines() == 0 &&
    input->GetNumberOfStrips() == 0 &&
    (input->GetNumberOfPolys() == 0 || input->GetPolys()->IsHomogeneous() == 3);
  if (triangles)
  {
    piece->ShallowCopy(input);
    return piece;
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->SetInputData(input);
  triangulate->Update();
  piece->ShallowCopy(triangulate->GetOutput());
  *converted = true;
  return piece;
}

// Exact identity of a point: its global id, or the bits of its coordinates
// (bits rather than values so that the order is strict even for NaN).
using PointKey = std::array<std::uint64_t, 4>;

PointKey KeyOf(vtkPolyData* piece, vtkDataArray* globalIds, vtkIdType point)
{
  PointKey key{};
  if (globalIds)
  {
    key[0] = 1;
    key[1] = static_cast<std::uint64_t>(static_cast<long long>(globalIds->GetTuple1(point)));
    return key;
  }
  double x[3];
  piece->GetPoint(point, x);
  for (int k = 0; k < 3; ++k)
  {
    std::memcpy(&key[k + 1], &x[k], sizeof(double));
  }
  return key;
}

// The union of the pieces: merged points and cells, and where every local
// point and cell of every piece went.
struct MergedSurface
{
  vtkSmartPointer<vtkPolyData> Surface;
  std::vector<std::vector<vtkIdType>> PointOf; // [piece][local point] -> merged point
  std::vector<std::vector<vtkIdType>> CellOf;  // [piece][local cell] -> merged cell
};

// Sorts merged items (each given by a representative piece and local id) by
// the global id array of their representative, ties keeping the merge order,
// and renumbers the [piece][local] -> merged maps to match.
void SortByGlobalIds(std::vector<std::pair<int, vtkIdType>>* items,
  const std::vector<vtkDataArray*>& globalIds, std::vector<std::vector<vtkIdType>>* maps)
{
  std::vector<vtkIdType> order(items->size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&](vtkIdType a, vtkIdType b)
    {
      return globalIds[(*items)[a].first]->GetTuple1((*items)[a].second) <
        globalIds[(*items)[b].first]->GetTuple1((*items)[b].second);
    });
  std::vector<vtkIdType> newId(order.size());
  std::vector<std::pair<int, vtkIdType>> sorted(order.size());
  for (size_t k = 0; k < order.size(); ++k)
  {
    newId[order[k]] = static_cast<vtkIdType>(k);
    sorted[k] = (*items)[order[k]];
  }
  items->swap(sorted);
  for (auto& map : *maps)
  {
    for (vtkIdType& id : map)
    {
      id = newId[id];
    }
  }
}

MergedSurface MergePieces(const std::vector<vtkSmartPointer<vtkPolyData>>& pieces)
{
  const int numberOfPieces = static_cast<int>(pieces.size());
  std::vector<int> used; // pieces with points, in process order
  for (int p = 0; p < numberOfPieces; ++p)
  {
    if (pieces[p]->GetNumberOfPoints() > 0)
    {
      used.push_back(p);
    }
  }
  bool pointIds = !used.empty();
  bool cellIds = !used.empty();
  std::vector<vtkDataArray*> pointGlobalIds(numberOfPieces, nullptr);
  std::vector<vtkDataArray*> cellGlobalIds(numberOfPieces, nullptr);
  for (int p : used)
  {
    pointGlobalIds[p] = pieces[p]->GetPointData()->GetGlobalIds();
    cellGlobalIds[p] = pieces[p]->GetCellData()->GetGlobalIds();
    pointIds = pointIds && pointGlobalIds[p];
    cellIds = cellIds && (cellGlobalIds[p] || pieces[p]->GetNumberOfCells() == 0);
  }

  MergedSurface merged;
  merged.PointOf.resize(numberOfPieces);
  merged.CellOf.resize(numberOfPieces);

  // Points: a key seen in an earlier piece is that piece's point; within one
  // piece coincident points stay distinct, as in a serial run.
  std::map<PointKey, std::vector<vtkIdType>> pointsByKey;
  std::vector<std::pair<int, vtkIdType>> pointSource;
  for (int p : used)
  {
    vtkPolyData* piece = pieces[p];
    std::set<vtkIdType> taken;
    merged.PointOf[p].resize(piece->GetNumberOfPoints());
    for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
    {
      std::vector<vtkIdType>& candidates =
        pointsByKey[KeyOf(piece, pointIds ? pointGlobalIds[p] : nullptr, i)];
      vtkIdType id = -1;
      for (vtkIdType candidate : candidates)
      {
        if (taken.insert(candidate).second)
        {
          id = candidate;
          break;
        }
      }
      if (id < 0)
      {
        id = static_cast<vtkIdType>(pointSource.size());
        pointSource.emplace_back(p, i);
        candidates.push_back(id);
        taken.insert(id);
      }
      merged.PointOf[p][i] = id;
    }
  }
  if (pointIds)
  {
    SortByGlobalIds(&pointSource, pointGlobalIds, &merged.PointOf);
  }

  // Cells: a triangle that an earlier piece already holds with the same
  // points (a ghost or duplicated boundary cell) is that piece's cell.
  std::map<std::array<vtkIdType, 3>, std::pair<int, vtkIdType>> cellsByPoints;
  std::vector<std::pair<int, vtkIdType>> cellSource;
  for (int p : used)
  {
    vtkPolyData* piece = pieces[p];
    vtkCellArray* polys = piece->GetPolys();
    merged.CellOf[p].resize(piece->GetNumberOfCells());
    vtkNew<vtkIdList> cell;
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
    {
      polys->GetCellAtId(c, cell);
      std::array<vtkIdType, 3> corners;
      for (int k = 0; k < 3; ++k)
      {
        corners[k] = merged.PointOf[p][cell->GetId(k)];
      }
      std::sort(corners.begin(), corners.end());
      auto found = cellsByPoints.find(corners);
      if (found != cellsByPoints.end() && found->second.first != p)
      {
        merged.CellOf[p][c] = found->second.second;
        continue;
      }
      const vtkIdType id = static_cast<vtkIdType>(cellSource.size());
      cellSource.emplace_back(p, c);
      cellsByPoints.emplace(corners, std::make_pair(p, id));
      merged.CellOf[p][c] = id;
    }
  }
  if (cellIds)
  {
    SortByGlobalIds(&cellSource, cellGlobalIds, &merged.CellOf);
  }

  // The surface, with the point and cell arrays that every piece has.
  merged.Surface = vtkSmartPointer<vtkPolyData>::New();
  if (used.empty())
  {
    return merged;
  }
  vtkNew<vtkPoints> points;
  points->SetDataType(pieces[used[0]]->GetPoints()->GetDataType());
  points->SetNumberOfPoints(static_cast<vtkIdType>(pointSource.size()));
  vtkDataSetAttributes::FieldList pointFields(static_cast<int>(used.size()));
  vtkDataSetAttributes::FieldList cellFields(static_cast<int>(used.size()));
  std::vector<int> fieldIndex(numberOfPieces, -1);
  for (size_t u = 0; u < used.size(); ++u)
  {
    fieldIndex[used[u]] = static_cast<int>(u);
    if (u == 0)
    {
      pointFields.InitializeFieldList(pieces[used[u]]->GetPointData());
      cellFields.InitializeFieldList(pieces[used[u]]->GetCellData());
    }
    else
    {
      pointFields.IntersectFieldList(pieces[used[u]]->GetPointData());
      cellFields.IntersectFieldList(pieces[used[u]]->GetCellData());
    }
  }
  vtkPointData* pointData = merged.Surface->GetPointData();
  pointData->SetCopyGlobalIds(1, vtkDataSetAttributes::COPYTUPLE);
  pointData->SetCopyPedigreeIds(1, vtkDataSetAttributes::COPYTUPLE);
  pointData->CopyAllocate(pointFields, points->GetNumberOfPoints());
  for (vtkIdType m = 0; m < points->GetNumberOfPoints(); ++m)
  {
    const auto& source = pointSource[m];
    vtkPolyData* piece = pieces[source.first];
    points->SetPoint(m, piece->GetPoint(source.second));
    pointData->CopyData(
      pointFields, piece->GetPointData(), fieldIndex[source.first], source.second, m);
  }
  merged.Surface->SetPoints(points);

  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(cellSource.size()), 3 * cellSource.size());
  vtkCellData* cellData = merged.Surface->GetCellData();
  cellData->SetCopyGlobalIds(1, vtkDataSetAttributes::COPYTUPLE);
  cellData->SetCopyPedigreeIds(1, vtkDataSetAttributes::COPYTUPLE);
  cellData->CopyAllocate(cellFields, static_cast<vtkIdType>(cellSource.size()));
  vtkNew<vtkIdList> cell;
  for (vtkIdType m = 0; m < static_cast<vtkIdType>(cellSource.size()); ++m)
  {
    const auto& source = cellSource[m];
    vtkPolyData* piece = pieces[source.first];
    piece->GetPolys()->GetCellAtId(source.second, cell);
    vtkIdType corners[3];
    for (int k = 0; k < 3; ++k)
    {
      corners[k] = merged.PointOf[source.first][cell->GetId(k)];
    }
    polys->InsertNextCell(3, corners);
    cellData->CopyData(
      cellFields, piece->GetCellData(), fieldIndex[source.first], source.second, m);
  }
  merged.Surface->SetPolys(polys);
  // Ghost flags describe the distribution, not the surface.
  pointData->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  cellData->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  merged.Surface->GetFieldData()->PassData(pieces[used[0]]->GetFieldData());
  return merged;
}

// Piece `p` of the global result: the piece's own points (in its order) and
// cells, with the result's arrays, its ghost flags and the result's field data.
vtkSmartPointer<vtkPolyData> PieceOfResult(
  vtkPolyData* result, vtkPolyData* piece, const MergedSurface& merged, int p)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  const vtkIdType numberOfPoints = static_cast<vtkIdType>(merged.PointOf[p].size());
  const vtkIdType numberOfCells = static_cast<vtkIdType>(merged.CellOf[p].size());
  out->GetFieldData()->PassData(result->GetFieldData());
  if (numberOfPoints == 0)
  {
    return out;
  }
  vtkNew<vtkPoints> points;
  points->SetDataType(result->GetPoints()->GetDataType());
  points->SetNumberOfPoints(numberOfPoints);
  vtkPointData* pointData = out->GetPointData();
  pointData->SetCopyGlobalIds(1, vtkDataSetAttributes::COPYTUPLE);
  pointData->SetCopyPedigreeIds(1, vtkDataSetAttributes::COPYTUPLE);
  pointData->CopyAllocate(result->GetPointData(), numberOfPoints);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    const vtkIdType m = merged.PointOf[p][i];
    points->SetPoint(i, result->GetPoint(m));
    pointData->CopyData(result->GetPointData(), m, i);
  }
  out->SetPoints(points);
  vtkCellData* cellData = out->GetCellData();
  cellData->SetCopyGlobalIds(1, vtkDataSetAttributes::COPYTUPLE);
  cellData->SetCopyPedigreeIds(1, vtkDataSetAttributes::COPYTUPLE);
  cellData->CopyAllocate(result->GetCellData(), numberOfCells);
  vtkNew<vtkCellArray> polys;
  polys->DeepCopy(piece->GetPolys());
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    cellData->CopyData(result->GetCellData(), merged.CellOf[p][c], c);
  }
  out->SetPolys(polys);
  const char* ghostName = vtkDataSetAttributes::GhostArrayName();
  if (vtkAbstractArray* ghosts = piece->GetPointData()->GetAbstractArray(ghostName))
  {
    pointData->AddArray(ghosts);
  }
  if (vtkAbstractArray* ghosts = piece->GetCellData()->GetAbstractArray(ghostName))
  {
    cellData->AddArray(ghosts);
  }
  return out;
}
} // namespace

vtkParameterizationFilter::vtkParameterizationFilter()
{
  this->SetTCoordsArrayName("TCoords");
  this->SetBoundaryLoopArrayName("BoundaryLoop");
  this->SetAreaDistortionArrayName("AreaDistortion");
  this->SetAngleDistortionArrayName("AngleDistortion");
}

vtkParameterizationFilter::~vtkParameterizationFilter()
{
  this->SetTCoordsArrayName(nullptr);
  this->SetBoundaryLoopArrayName(nullptr);
  this->SetAreaDistortionArrayName(nullptr);
  this->SetAngleDistortionArrayName(nullptr);
}

bool vtkParameterizationFilter::GetStatusIsInputDefect() const
{
  return omtparam::IsInputDefect(static_cast<omtparam::StatusCode>(this->Status));
}

int vtkParameterizationFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

vtkTypeBool vtkParameterizationFilter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    const int numberOfPieces =
      outInfo && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
      ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
      : 1;
    vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
    if (numberOfPieces > 1 && controller && controller->GetNumberOfProcesses() > 1)
    {
      return this->RequestDistributedData(request, inputVector, outputVector, controller);
    }
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkParameterizationFilter::RequestDistributedData(vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector,
  vtkMultiProcessController* controller)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  const int rank = controller->GetLocalProcessId();
  const int numberOfProcesses = controller->GetNumberOfProcesses();

  bool converted = false;
  vtkSmartPointer<vtkPolyData> piece =
    LocalTriangles(vtkPolyData::GetData(inputVector[0]), &converted);
  if (converted)
  {
    vtkWarningMacro(<< "polygons and triangle strips of this piece were triangulated and vertex "
                       "and line cells ignored");
  }

  // Every process sends its piece; only process 0 receives.
  std::vector<vtkSmartPointer<vtkDataObject>> received;
  controller->Gather(piece, received, 0);

  int status = StatusOk;
  std::string message;
  MergedSurface merged;
  vtkSmartPointer<vtkPolyData> result;
  std::vector<vtkSmartPointer<vtkPolyData>> pieces;
  if (rank == 0)
  {
    for (int p = 0; p < numberOfProcesses; ++p)
    {
      vtkPolyData* polyData =
        p < static_cast<int>(received.size()) ? vtkPolyData::SafeDownCast(received[p]) : nullptr;
      pieces.emplace_back(polyData ? polyData : vtkSmartPointer<vtkPolyData>::New().GetPointer());
    }
    pieces[0] = piece; // the local piece need not travel
    merged = MergePieces(pieces);

    // The subclass's RequestData on the merged surface, as in a serial run.
    vtkNew<vtkInformation> mergedInInfo;
    mergedInInfo->Set(vtkDataObject::DATA_OBJECT(), merged.Surface);
    vtkNew<vtkInformationVector> mergedInVector;
    mergedInVector->Append(mergedInInfo);
    vtkInformationVector* mergedInputs[1] = { mergedInVector };
    result = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkInformation> resultInfo;
    resultInfo->Set(vtkDataObject::DATA_OBJECT(), result);
    vtkNew<vtkInformationVector> resultVector;
    resultVector->Append(resultInfo);
    this->RequestData(request, mergedInputs, resultVector);
    status = this->Status;
    message = this->StatusMessage;
    if (status == StatusOk &&
      (result->GetNumberOfPoints() != merged.Surface->GetNumberOfPoints() ||
        result->GetNumberOfCells() != merged.Surface->GetNumberOfCells()))
    {
      status = StatusNumericalFailure;
      message = "the gathered surface's result does not match its points and cells: run the "
                "filter on one process";
      vtkErrorMacro(<< message);
    }
  }

  // The outcome reaches every process before any further message, so that all
  // take the same branch.
  int header[2] = { status, static_cast<int>(message.size()) };
  controller->Broadcast(header, 2, 0);
  status = header[0];
  message.resize(static_cast<size_t>(header[1]));
  if (header[1] > 0)
  {
    controller->Broadcast(&message[0], header[1], 0);
  }
  if (status != StatusOk)
  {
    if (rank == 0)
    {
      output->Initialize(); // RequestData already reported the error
    }
    else
    {
      this->Fail(output, status, message);
    }
    return 1;
  }

  if (rank == 0)
  {
    for (int p = 1; p < numberOfProcesses; ++p)
    {
      controller->Send(PieceOfResult(result, pieces[p], merged, p), p, ResultTag);
    }
    output->ShallowCopy(PieceOfResult(result, pieces[0], merged, 0));
  }
  else
  {
    vtkNew<vtkPolyData> mine;
    controller->Receive(mine, 0, ResultTag);
    output->ShallowCopy(mine);
  }
  this->Succeed();
  return 1;
}

bool vtkParameterizationFilter::PrepareInput(vtkPolyData* input, vtkParameterizationInput& prepared)
{
  const omtparam::Status status =
    PrepareParameterizationInput(input, this->ExteriorBoundary, &prepared);
  for (const std::string& warning : prepared.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (!status.Ok())
  {
    this->Status = static_cast<int>(status.Code);
    this->StatusMessage = status.Message;
    vtkErrorMacro(<< status.Message);
    return false;
  }
  return true;
}

void vtkParameterizationFilter::Fail(vtkPolyData* output, int status, const std::string& message)
{
  this->Status = status;
  this->StatusMessage = message;
  vtkErrorMacro(<< message);
  output->Initialize();
}

void vtkParameterizationFilter::Succeed()
{
  this->Status = StatusOk;
  this->StatusMessage.clear();
}

void vtkParameterizationFilter::CopyInputToOutput(
  const vtkParameterizationInput& prepared, vtkPolyData* output)
{
  output->CopyStructure(prepared.Triangles);
  output->GetPointData()->PassData(prepared.Triangles->GetPointData());
  output->GetCellData()->PassData(prepared.Triangles->GetCellData());
  output->GetFieldData()->PassData(prepared.Triangles->GetFieldData());

  // Boundary labels: 0 exterior, k >= 1 inner loops, -1 interior, -2 unused points.
  vtkNew<vtkIntArray> labels;
  labels->SetName(this->BoundaryLoopArrayName);
  labels->SetNumberOfValues(prepared.Triangles->GetNumberOfPoints());
  for (vtkIdType i = 0; i < labels->GetNumberOfValues(); ++i)
  {
    labels->SetValue(i, prepared.InputToMeshPoint[i] < 0 ? -2 : -1);
  }
  for (int l = 0; l < static_cast<int>(prepared.Loops.size()); ++l)
  {
    for (int v : prepared.Loops[l])
    {
      labels->SetValue(prepared.MeshToInputPoint[v], l);
    }
  }
  output->GetPointData()->AddArray(labels);
}

void vtkParameterizationFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputFlattened: " << (this->OutputFlattened ? "On" : "Off") << "\n";
  os << indent << "ExteriorBoundary: " << this->ExteriorBoundary << "\n";
  os << indent
     << "TCoordsArrayName: " << (this->TCoordsArrayName ? this->TCoordsArrayName : "(none)")
     << "\n";
  os << indent << "BoundaryLoopArrayName: "
     << (this->BoundaryLoopArrayName ? this->BoundaryLoopArrayName : "(none)") << "\n";
  os << indent << "AreaDistortionArrayName: "
     << (this->AreaDistortionArrayName ? this->AreaDistortionArrayName : "(none)") << "\n";
  os << indent << "AngleDistortionArrayName: "
     << (this->AngleDistortionArrayName ? this->AngleDistortionArrayName : "(none)") << "\n";
  os << indent << "Status: " << this->Status << "\n";
  os << indent << "StatusMessage: " << this->StatusMessage << "\n";
}
