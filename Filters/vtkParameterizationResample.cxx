// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkParameterizationResample.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCharArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "DiskResampling.h"

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkParameterizationResample);

namespace
{
/// Rows (or pixels, times the resolution) per vtkSMPTools task.
constexpr vtkIdType RowGrain = 8;

/// The surface as the core sees it: every input point, the triangles, and
/// for each triangle its input cell id.
struct SurfaceMap
{
  Eigen::MatrixXd UV; ///< #points by 2
  Eigen::MatrixXd V;  ///< #points by 3
  Eigen::MatrixXi F;  ///< #triangles by 3
  vtkIdType FirstTriangleCell = 0;
  vtkIdType IgnoredCells = 0;
  vtkIdType TCoordsOutsideSquare = 0;
};

/// Fills `map` from the input; on failure returns the status code and sets `error`.
int ConvertInput(vtkPolyData* input, const char* tcoordsName, SurfaceMap* map, std::string* error)
{
  using Self = vtkParameterizationResample;
  if (input && input->GetNumberOfStrips() > 0)
  {
    *error = std::to_string(input->GetNumberOfStrips()) +
      " triangle strips in the input: apply vtkTriangleFilter (Triangulate) first";
    return Self::StatusNonTriangles;
  }
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfPolys() == 0)
  {
    *error = "the input has no triangles: give a triangulated surface with texture coordinates";
    return Self::StatusEmptyInput;
  }
  if (input->GetNumberOfPoints() > std::numeric_limits<int>::max())
  {
    *error = "the input has more than 2^31 points: decimate it first";
    return Self::StatusEmptyInput;
  }

  vtkPointData* pointData = input->GetPointData();
  const bool named = tcoordsName && tcoordsName[0] != '\0';
  vtkDataArray* tcoords = named ? pointData->GetArray(tcoordsName) : pointData->GetTCoords();
  if (!tcoords)
  {
    *error = named ? std::string("no point array named ") + tcoordsName +
        " for the texture coordinates: name an existing array or leave the name empty"
                   : std::string("the input has no active texture coordinates: apply OMT Area "
                                 "Preserving first, or name the array with TCoordsArrayName");
    return Self::StatusNoTCoords;
  }
  if (tcoords->GetNumberOfComponents() < 2)
  {
    *error = std::string("texture coordinates ") + (tcoords->GetName() ? tcoords->GetName() : "") +
      " have " + std::to_string(tcoords->GetNumberOfComponents()) +
      " component: need 2 (u, v) in the unit disk";
    return Self::StatusNoTCoords;
  }

  vtkCellArray* polys = input->GetPolys();
  vtkIdType nonTriangles = 0;
  map->F.resize(polys->GetNumberOfCells(), 3);
  {
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    vtkIdType c = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      if (n != 3)
      {
        ++nonTriangles;
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        map->F(c, k) = static_cast<int>(ids[k]);
      }
    }
  }
  if (nonTriangles > 0)
  {
    *error = std::to_string(nonTriangles) +
      " polygons are not triangles: apply vtkTriangleFilter (Triangulate) first";
    return Self::StatusNonTriangles;
  }
  map->FirstTriangleCell = input->GetNumberOfVerts() + input->GetNumberOfLines();
  map->IgnoredCells = map->FirstTriangleCell;

  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  map->UV.resize(numberOfPoints, 2);
  map->V.resize(numberOfPoints, 3);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    map->UV(i, 0) = tcoords->GetComponent(i, 0);
    map->UV(i, 1) = tcoords->GetComponent(i, 1);
    double p[3];
    input->GetPoint(i, p);
    map->V.row(i) << p[0], p[1], p[2];
  }
  // Only the corners of triangles matter: unused points may hold anything.
  std::vector<char> used(numberOfPoints, 0);
  for (Eigen::Index t = 0; t < map->F.rows(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      used[map->F(t, k)] = 1;
    }
  }
  vtkIdType badTCoords = 0, badPoints = 0;
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    if (!used[i])
    {
      continue;
    }
    if (!std::isfinite(map->UV(i, 0)) || !std::isfinite(map->UV(i, 1)))
    {
      ++badTCoords;
    }
    else if (std::abs(map->UV(i, 0)) > 1.0 + 1e-9 || std::abs(map->UV(i, 1)) > 1.0 + 1e-9)
    {
      ++map->TCoordsOutsideSquare;
    }
    if (!map->V.row(i).allFinite())
    {
      ++badPoints;
    }
  }
  if (badTCoords > 0)
  {
    *error = std::to_string(badTCoords) + " points of triangles have NaN or infinite texture " +
      "coordinates: recompute the parameterization";
    return Self::StatusNonFiniteTCoords;
  }
  if (badPoints > 0)
  {
    *error = std::to_string(badPoints) +
      " points of triangles have NaN or infinite coordinates: remove them first";
    return Self::StatusNonFinitePoints;
  }
  return Self::StatusOk;
}

/// Interpolates `values` (#points by k) into `output`, a k-component array of
/// N^2 tuples, as doubles or cast to the array's value type.
template <typename ValueType>
void InterpolateInto(const omtparam::DiskRaster& raster, const Eigen::MatrixXi& F,
  const Eigen::MatrixXd& values, ValueType* output)
{
  const vtkIdType n = raster.Resolution;
  const Eigen::Index k = values.cols();
  vtkSMPTools::For(0, n, RowGrain,
    [&](vtkIdType rowBegin, vtkIdType rowEnd)
    {
      const Eigen::Index begin = rowBegin * n, end = rowEnd * n;
      if constexpr (std::is_same<ValueType, double>::value)
      {
        omtparam::InterpolateAtPixels(raster, F, values, begin, end, output + begin * k);
      }
      else
      {
        std::vector<double> buffer((end - begin) * k);
        omtparam::InterpolateAtPixels(raster, F, values, begin, end, buffer.data());
        for (size_t m = 0; m < buffer.size(); ++m)
        {
          output[begin * k + m] = static_cast<ValueType>(buffer[m]);
        }
      }
    });
}

void AddFieldValue(vtkImageData* output, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  output->GetFieldData()->AddArray(array);
}
} // namespace

vtkParameterizationResample::vtkParameterizationResample()
{
  this->SetMaskArrayName("vtkValidPointMask");
  this->SetRegionArrayName("PixelRegion");
  this->SetPositionArrayName("SurfacePosition");
  this->SetTriangleIdArrayName("TriangleId");
}

vtkParameterizationResample::~vtkParameterizationResample()
{
  this->SetTCoordsArrayName(nullptr);
  this->SetMaskArrayName(nullptr);
  this->SetRegionArrayName(nullptr);
  this->SetPositionArrayName(nullptr);
  this->SetTriangleIdArrayName(nullptr);
}

int vtkParameterizationResample::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  return 0;
}

int vtkParameterizationResample::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int n = this->Resolution;
  const int extent[6] = { 0, n - 1, 0, n - 1, 0, 0 };
  const double spacing[3] = { 2.0 / n, 2.0 / n, 1.0 };
  const double origin[3] = { -1.0 + 1.0 / n, -1.0 + 1.0 / n, 0.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  return 1;
}

int vtkParameterizationResample::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  this->Status = StatusOk;
  this->StatusMessage.clear();
  auto fail = [this, output](int status, const std::string& message)
  {
    this->Status = status;
    this->StatusMessage = message;
    vtkErrorMacro(<< message);
    output->Initialize();
    return 1;
  };

  SurfaceMap map;
  std::string error;
  const int status = ConvertInput(input, this->TCoordsArrayName, &map, &error);
  if (status != StatusOk)
  {
    return fail(status, error);
  }
  if (map.IgnoredCells > 0)
  {
    vtkWarningMacro(<< map.IgnoredCells << " vertex and line cells ignored: only triangles are "
                    << "resampled");
  }
  if (map.TCoordsOutsideSquare > 0)
  {
    vtkWarningMacro(<< map.TCoordsOutsideSquare << " points of triangles have texture coordinates "
                    << "outside [-1, 1]^2: that part of the surface is cut off the image");
  }
  this->UpdateProgress(0.05);

  // Rasterise: which triangle covers each pixel centre, and where in it.
  const int n = this->Resolution;
  omtparam::DiskRasterizer rasterizer;
  const omtparam::Status prepared = rasterizer.Prepare(map.UV, map.F, n);
  if (!prepared.Ok())
  {
    return fail(prepared.Code == omtparam::StatusCode::NonFiniteCoordinates ? StatusNonFiniteTCoords
                                                                            : StatusEmptyInput,
      prepared.Message);
  }
  omtparam::DiskRaster raster;
  rasterizer.Allocate(&raster);
  vtkSMPTools::For(0, n, RowGrain,
    [&](vtkIdType begin, vtkIdType end)
    { rasterizer.RasterizeRows(static_cast<int>(begin), static_cast<int>(end), &raster); });
  const omtparam::DiskRasterCounts counts = omtparam::CountPixels(raster);
  if (counts.Overlapping > 0)
  {
    vtkWarningMacro(<< counts.Overlapping << " pixels are covered by more than one triangle: the "
                    << "map folds over itself there (the lowest cell id is shown)");
  }
  this->UpdateProgress(0.4);
  if (this->GetAbortExecute())
  {
    return fail(StatusAborted, "aborted");
  }

  output->SetExtent(0, n - 1, 0, n - 1, 0, 0);
  output->SetSpacing(2.0 / n, 2.0 / n, 1.0);
  output->SetOrigin(-1.0 + 1.0 / n, -1.0 + 1.0 / n, 0.0);
  const vtkIdType pixels = static_cast<vtkIdType>(n) * n;
  vtkPointData* outPD = output->GetPointData();

  // Mask, region and covering cell.
  vtkNew<vtkCharArray> mask;
  mask->SetName(this->MaskArrayName);
  mask->SetNumberOfTuples(pixels);
  vtkNew<vtkIntArray> region;
  region->SetName(this->RegionArrayName);
  region->SetNumberOfTuples(pixels);
  vtkNew<vtkIdTypeArray> cells;
  cells->SetName(this->TriangleIdArrayName);
  cells->SetNumberOfTuples(pixels);
  {
    char* maskValues = mask->GetPointer(0);
    int* regionValues = region->GetPointer(0);
    vtkIdType* cellValues = cells->GetPointer(0);
    const vtkIdType first = map.FirstTriangleCell;
    vtkSMPTools::For(0, pixels, RowGrain * n,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType p = begin; p < end; ++p)
        {
          const int t = raster.Triangle[p];
          maskValues[p] = t >= 0 ? 1 : 0;
          regionValues[p] = static_cast<int>(raster.Region[p]);
          cellValues[p] = t >= 0 ? first + t : -1;
        }
      });
  }
  outPD->AddArray(mask);
  outPD->AddArray(region);
  outPD->AddArray(cells);

  vtkNew<vtkDoubleArray> positions;
  positions->SetName(this->PositionArrayName);
  positions->SetNumberOfComponents(3);
  positions->SetNumberOfTuples(pixels);
  InterpolateInto(raster, map.F, map.V, positions->GetPointer(0));
  outPD->AddArray(positions);
  this->UpdateProgress(0.5);

  // Every numeric point array of the input, except names taken by the above.
  const std::set<std::string> reserved = { this->MaskArrayName ? this->MaskArrayName : "",
    this->RegionArrayName ? this->RegionArrayName : "",
    this->PositionArrayName ? this->PositionArrayName : "",
    this->TriangleIdArrayName ? this->TriangleIdArrayName : "" };
  vtkPointData* inPD = input->GetPointData();
  const int numberOfArrays = inPD->GetNumberOfArrays();
  std::string skipped;
  for (int a = 0; a < numberOfArrays; ++a)
  {
    vtkDataArray* array = inPD->GetArray(a);
    if (!array)
    {
      continue; // not numeric: listed below
    }
    const std::string name = inPD->GetArrayName(a) && inPD->GetArrayName(a)[0] != '\0'
      ? inPD->GetArrayName(a)
      : "PointArray" + std::to_string(a);
    if (reserved.count(name) > 0 || outPD->HasArray(name.c_str()) ||
      array->GetNumberOfTuples() != input->GetNumberOfPoints() ||
      array->GetNumberOfComponents() < 1)
    {
      skipped += (skipped.empty() ? "" : ", ") + name;
      continue;
    }
    const int k = array->GetNumberOfComponents();
    Eigen::MatrixXd values(array->GetNumberOfTuples(), k);
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < k; ++c)
      {
        values(i, c) = array->GetComponent(i, c);
      }
    }
    vtkSmartPointer<vtkDataArray> resampled;
    if (array->GetDataType() == VTK_FLOAT)
    {
      auto floats = vtkSmartPointer<vtkFloatArray>::New();
      floats->SetNumberOfComponents(k);
      floats->SetNumberOfTuples(pixels);
      InterpolateInto(raster, map.F, values, floats->GetPointer(0));
      resampled = floats;
    }
    else
    {
      auto doubles = vtkSmartPointer<vtkDoubleArray>::New();
      doubles->SetNumberOfComponents(k);
      doubles->SetNumberOfTuples(pixels);
      InterpolateInto(raster, map.F, values, doubles->GetPointer(0));
      resampled = doubles;
    }
    resampled->SetName(name.c_str());
    for (int c = 0; c < k; ++c)
    {
      if (array->GetComponentName(c))
      {
        resampled->SetComponentName(c, array->GetComponentName(c));
      }
    }
    outPD->AddArray(resampled);
    if (array == inPD->GetScalars())
    {
      outPD->SetActiveScalars(name.c_str());
    }
    else if (array == inPD->GetVectors() && k == 3)
    {
      outPD->SetActiveVectors(name.c_str());
    }
    this->UpdateProgress(0.5 + 0.5 * (a + 1) / numberOfArrays);
    if (this->GetAbortExecute())
    {
      return fail(StatusAborted, "aborted");
    }
  }
  for (int a = 0; a < inPD->GetNumberOfArrays(); ++a)
  {
    if (!inPD->GetArray(a) && inPD->GetAbstractArray(a))
    {
      skipped += std::string(skipped.empty() ? "" : ", ") +
        (inPD->GetArrayName(a) ? inPD->GetArrayName(a) : "unnamed") + " (not numeric)";
    }
  }
  if (!skipped.empty())
  {
    vtkWarningMacro(<< "point arrays not resampled (name taken, wrong size or not numeric): "
                    << skipped);
  }

  AddFieldValue(output, "SurfacePixels", static_cast<double>(counts.Surface));
  AddFieldValue(output, "UncoveredPixels", static_cast<double>(counts.Uncovered));
  AddFieldValue(output, "OutsideDiskPixels", static_cast<double>(counts.OutsideDisk));
  AddFieldValue(output, "OverlappingPixels", static_cast<double>(counts.Overlapping));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkParameterizationResample::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto text = [](const char* value) { return value ? value : "(none)"; };
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "TCoordsArrayName: "
     << (this->TCoordsArrayName && this->TCoordsArrayName[0] ? this->TCoordsArrayName
                                                             : "(active TCoords)")
     << "\n";
  os << indent << "MaskArrayName: " << text(this->MaskArrayName) << "\n";
  os << indent << "RegionArrayName: " << text(this->RegionArrayName) << "\n";
  os << indent << "PositionArrayName: " << text(this->PositionArrayName) << "\n";
  os << indent << "TriangleIdArrayName: " << text(this->TriangleIdArrayName) << "\n";
  os << indent << "Status: " << this->Status << "\n";
  os << indent << "StatusMessage: " << this->StatusMessage << "\n";
}
