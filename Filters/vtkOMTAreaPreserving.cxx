// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkOMTAreaPreserving.h"

#include "vtkParameterizationInput.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRicciFlowCircleDomain.h"
#include "vtkStringArray.h"

#include "AreaPreservingMap.h"
#include "BijectiveDiskMap.h"
#include "RicciFlow.h"

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkOMTAreaPreserving);

vtkOMTAreaPreserving::vtkOMTAreaPreserving()
{
  this->SetConformalTCoordsArrayName("ConformalTCoords");
  // Importance: the first input array, point or cell data, chosen by the user.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS, vtkDataSetAttributes::SCALARS);
}

vtkOMTAreaPreserving::~vtkOMTAreaPreserving()
{
  this->SetConformalTCoordsArrayName(nullptr);
}

void vtkOMTAreaPreserving::SetNumberOfHoleScales(int n)
{
  n = n < 0 ? 0 : n;
  if (static_cast<int>(this->HoleScales.size()) != n)
  {
    this->HoleScales.resize(n, 1.0);
    this->Modified();
  }
}

void vtkOMTAreaPreserving::SetHoleScale(int hole, double scale)
{
  if (hole < 0)
  {
    vtkErrorMacro(<< "hole index must be >= 0, got " << hole);
    return;
  }
  scale = scale < 1e-6 ? 1e-6 : (scale > 1e6 ? 1e6 : scale);
  if (hole >= static_cast<int>(this->HoleScales.size()))
  {
    this->HoleScales.resize(hole + 1, 1.0);
  }
  if (this->HoleScales[hole] != scale)
  {
    this->HoleScales[hole] = scale;
    this->Modified();
  }
}

double vtkOMTAreaPreserving::GetHoleScale(int hole) const
{
  return (hole >= 0 && hole < static_cast<int>(this->HoleScales.size())) ? this->HoleScales[hole]
                                                                         : 1.0;
}

void vtkOMTAreaPreserving::RemoveAllHoleScales()
{
  if (!this->HoleScales.empty())
  {
    this->HoleScales.clear();
    this->Modified();
  }
}

namespace
{
/// Puts the loop whose points carry BoundaryLoop label 0 first, so that the
/// OMT stage uses the exterior loop stage 1 chose. Returns false when the
/// labels do not match the loops.
bool OrderLoopsByLabels(vtkParameterizationInput& prepared, vtkDataArray* labels)
{
  for (size_t l = 0; l < prepared.Loops.size(); ++l)
  {
    const vtkIdType point = prepared.MeshToInputPoint[prepared.Loops[l].front()];
    if (labels->GetComponent(point, 0) == 0.0)
    {
      std::swap(prepared.Loops[0], prepared.Loops[l]);
      // Inner loops keep the order of the topology, as in stage 1.
      std::sort(prepared.Loops.begin() + 1, prepared.Loops.end(),
        [](const std::vector<int>& a, const std::vector<int>& b) { return a.front() < b.front(); });
      return true;
    }
  }
  return false;
}

/// Vertex factors of the target areas from a point or cell importance array:
/// a cell value multiplies the area its face contributes to its three vertices.
bool ImportanceFactors(const vtkParameterizationInput& prepared, vtkDataArray* array,
  bool isCellArray, Eigen::VectorXd* factors, std::string* error)
{
  const Eigen::Index numberOfVertices = prepared.Mesh.V.rows();
  auto valid = [](double value) { return std::isfinite(value) && value > 0.0; };
  if (!isCellArray)
  {
    factors->resize(numberOfVertices);
    for (Eigen::Index v = 0; v < numberOfVertices; ++v)
    {
      const double value = array->GetComponent(prepared.MeshToInputPoint[v], 0);
      if (!valid(value))
      {
        *error = std::string("importance array ") + array->GetName() +
          " has a value that is not a positive number at point " +
          std::to_string(prepared.MeshToInputPoint[v]) + ": use values > 0";
        return false;
      }
      (*factors)(v) = value;
    }
    return true;
  }
  if (array->GetNumberOfTuples() != prepared.Mesh.F.rows())
  {
    *error = std::string("importance cell array ") + array->GetName() +
      " does not have one value per triangle (polygons were triangulated): use a point array";
    return false;
  }
  const Eigen::VectorXd faceAreas = omtparam::FaceAreas(prepared.Mesh.V, prepared.Mesh.F);
  Eigen::VectorXd weighted = Eigen::VectorXd::Zero(numberOfVertices);
  Eigen::VectorXd plain = Eigen::VectorXd::Zero(numberOfVertices);
  for (Eigen::Index f = 0; f < prepared.Mesh.F.rows(); ++f)
  {
    const double value = array->GetComponent(f, 0);
    if (!valid(value))
    {
      *error = std::string("importance array ") + array->GetName() +
        " has a value that is not a positive number at cell " + std::to_string(f) +
        ": use values > 0";
      return false;
    }
    for (int k = 0; k < 3; ++k)
    {
      weighted(prepared.Mesh.F(f, k)) += value * faceAreas(f);
      plain(prepared.Mesh.F(f, k)) += faceAreas(f);
    }
  }
  *factors = (plain.array() > 0.0).select(weighted.array() / plain.array(), 1.0);
  return true;
}
} // namespace

int vtkOMTAreaPreserving::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();

  vtkParameterizationInput prepared;
  if (!this->PrepareInput(input, prepared))
  {
    return 1; // the output stays empty
  }
  this->UpdateProgress(0.02);

  // The conformal map: the ConformalTCoords array, or the TCoords of a
  // vtkRicciFlowCircleDomain output; otherwise stage 1 runs here.
  vtkPointData* inputPoints = input->GetPointData();
  vtkDataArray* conformal = inputPoints->GetArray(this->ConformalTCoordsArrayName);
  if (!conformal && input->GetFieldData()->GetAbstractArray("RicciFlowScheme"))
  {
    conformal = inputPoints->GetTCoords();
  }
  vtkSmartPointer<vtkPolyData> stage1;
  double progressBegin = 0.05;
  if (!conformal || conformal->GetNumberOfComponents() != 2)
  {
    vtkLogF(INFO,
      "%s: the input has no circle-domain map (%s); running Ricci Flow Circle Domain "
      "with default settings first",
      this->GetClassName(), this->ConformalTCoordsArrayName);
    vtkNew<vtkRicciFlowCircleDomain> ricci;
    ricci->SetExteriorBoundary(this->ExteriorBoundary);
    stage1 = vtkSmartPointer<vtkPolyData>::New();
    if (!ricci->ComputeMap(prepared, stage1, 0.05, 0.5, this))
    {
      this->Fail(output, ricci->GetStatus(), ricci->GetStatusMessage());
      return 1;
    }
    conformal = stage1->GetPointData()->GetTCoords();
    progressBegin = 0.5;
  }
  else if (vtkDataArray* labels = inputPoints->GetArray(this->BoundaryLoopArrayName))
  {
    if (!OrderLoopsByLabels(prepared, labels))
    {
      this->Fail(output, StatusInvalidParameter,
        std::string("the ") + this->BoundaryLoopArrayName +
          " array labels no boundary loop 0: rerun Ricci Flow Circle Domain");
      return 1;
    }
  }

  const Eigen::Index numberOfVertices = prepared.Mesh.V.rows();
  Eigen::MatrixXd conformalUV(numberOfVertices, 2);
  for (Eigen::Index v = 0; v < numberOfVertices; ++v)
  {
    const vtkIdType point = prepared.MeshToInputPoint[v];
    conformalUV(v, 0) = conformal->GetComponent(point, 0);
    conformalUV(v, 1) = conformal->GetComponent(point, 1);
    if (!std::isfinite(conformalUV(v, 0)) || !std::isfinite(conformalUV(v, 1)) ||
      conformalUV.row(v).norm() > 1.0 + 1e-6)
    {
      this->Fail(output, StatusInvalidParameter,
        std::string("the conformal map ") + conformal->GetName() +
          " is not in the unit disk at point " + std::to_string(point) +
          ": run Ricci Flow Circle Domain first");
      return 1;
    }
  }

  // Where the conformal map collapses faces below double precision, or
  // shrinks a disk round its tip beyond what the transport can start from
  // (long tubes closed at one end), the sites come from another start with the
  // same exterior loop (ComputeTransportStart); the conformal map is kept.
  omtparam::TransportStart start;
  {
    const omtparam::Status status =
      omtparam::ComputeTransportStart(prepared.Mesh, prepared.Loops, 0, conformalUV, &start);
    if (!status.Ok())
    {
      this->Fail(output, static_cast<int>(status.Code), status.Message);
      return 1;
    }
  }
  if (start.Kind == omtparam::TransportStartKind::BijectiveDiskMap)
  {
    vtkWarningMacro(<< "the conformal map collapses " << start.CollapsedFaces
                    << " faces (below double precision) or has faces at " << start.SmallestAreaRatio
                    << " of their area share: the transport starts from a bijective disk map "
                       "with the same exterior loop instead");
  }
  else if (start.Kind == omtparam::TransportStartKind::RadialAreaStart)
  {
    vtkDebugMacro(<< "the conformal map has faces at " << start.SmallestAreaRatio
                  << " of their area share: the sites are spread radially by area first");
  }
  const Eigen::MatrixXd& startUV = start.UV;
  const std::vector<Eigen::Vector2d>& holeCenters = start.HoleCenters;
  const std::vector<double>& holeRadii = start.HoleRadii;
  std::vector<double> holeScales;
  for (size_t l = 1; l < prepared.Loops.size(); ++l)
  {
    holeScales.push_back(this->HoleAreaScale * this->GetHoleScale(static_cast<int>(l) - 1));
  }

  Eigen::VectorXd importance;
  if (this->UseImportanceArray)
  {
    int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkDataArray* array = this->GetInputArrayToProcess(0, input, association);
    if (!array)
    {
      this->Fail(output, StatusInvalidParameter,
        "UseImportanceArray is on but no importance array is selected: select a point or cell "
        "array");
      return 1;
    }
    std::string error;
    if (!ImportanceFactors(prepared, array, association == vtkDataObject::FIELD_ASSOCIATION_CELLS,
          &importance, &error))
    {
      this->Fail(output, StatusInvalidParameter, error);
      return 1;
    }
  }

  omtparam::OMTOptions options;
  options.Tolerance = this->Tolerance;
  options.MaximumIterations = this->MaximumIterations;
  options.Progress = MakeProgressCallback(this, progressBegin, 0.98);
  omtparam::AreaPreservingResult result;
  const omtparam::Status status = omtparam::ComputeAreaPreservingMap(prepared.Mesh, startUV,
    prepared.Loops, 0, holeCenters, holeRadii, importance, holeScales, options, &result,
    /*correctCentroidBias=*/this->FaceAreaRefinementSteps == 0, this->FaceAreaRefinementSteps);
  if (!status.Ok())
  {
    this->Fail(output, static_cast<int>(status.Code), status.Message);
    return 1;
  }

  if (result.InvertedFaces > 0)
  {
    // Not silent: a map that is not bijective everywhere must say so.
    vtkWarningMacro(<< result.InvertedFaces
                    << " faces are inverted in the area-preserving map: the map is not "
                       "bijective there");
  }
  // A hole of non-positive area is the one overlap the face orientations
  // cannot show: every face positive, yet faces lie over each other round it.
  const int invertedHoles = static_cast<int>(std::count_if(
    result.HoleAreas.begin(), result.HoleAreas.end(), [](double area) { return !(area > 0.0); }));
  if (invertedHoles > 0)
  {
    vtkWarningMacro(<< invertedHoles
                    << " holes have non-positive area in the area-preserving map: the faces "
                       "round them overlap, the map is not bijective there");
  }
  this->CopyInputToOutput(prepared, output);
  if (stage1)
  {
    // Keep what stage 1 computed (conformal factor, circle domain, statistics).
    output->GetPointData()->PassData(stage1->GetPointData());
    output->GetFieldData()->PassData(stage1->GetFieldData());
  }
  output->GetPointData()->RemoveArray(this->ConformalTCoordsArrayName);
  output->GetPointData()->AddArray(
    ScatterToInputPoints(prepared, conformalUV, this->ConformalTCoordsArrayName));
  AttachParameterization(prepared, result.UV, this->TCoordsArrayName, this->AreaDistortionArrayName,
    this->AngleDistortionArrayName, this->OutputFlattened, output);
  AddFieldValue(output, "OMTStartCollapsedFaces", start.CollapsedFaces);
  {
    vtkNew<vtkStringArray> kind;
    kind->SetName("OMTStart");
    kind->InsertNextValue(omtparam::TransportStartName(start.Kind));
    output->GetFieldData()->AddArray(kind);
  }
  AddFieldValue(output, "OMTIterations", result.Iterations);
  AddFieldValue(output, "OMTReferenceIterations", result.ReferenceIterations);
  AddFieldValue(output, "OMTMaxRelativeAreaError", result.MaxRelativeAreaError);
  AddFieldValue(output, "OMTSeconds", result.Seconds);
  AddFieldValue(output, "AreaRatioMax", result.AreaRatioMax);
  AddFieldValue(output, "AreaRatioMean", result.AreaRatioMean);
  AddFieldValue(output, "AreaRatioStd", result.AreaRatioStd);
  AddFieldValue(output, "AreaRatioWithin10Percent", result.FractionWithin10Percent);
  AddFieldValue(output, "InvertedFaces", result.InvertedFaces);
  AddFieldValue(output, "InvertedHoles", invertedHoles);
  AddFieldValue(output, "HoleOutlineLargestTurn", result.HoleOutlineLargestTurn);
  AddFieldValue(output, "HoleOutlineSharpTurnFraction", result.HoleOutlineSharpTurnFraction);
  AddFieldValue(output, "EnlargedHoles", result.EnlargedHoles);
  AddFieldValue(output, "OMTRefinementSteps", result.RefinementSteps);
  AddFieldValue(output, "OMTBiasCorrectionSkipped", result.BiasCorrectionSkipped ? 1.0 : 0.0);
  this->Succeed();
  this->UpdateProgress(1.0);
  return 1;
}

void vtkOMTAreaPreserving::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "FaceAreaRefinementSteps: " << this->FaceAreaRefinementSteps << "\n";
  os << indent << "HoleAreaScale: " << this->HoleAreaScale << "\n";
  os << indent << "HoleScales:";
  for (double scale : this->HoleScales)
  {
    os << " " << scale;
  }
  os << "\n";
  os << indent << "UseImportanceArray: " << (this->UseImportanceArray ? "On" : "Off") << "\n";
  os << indent << "ConformalTCoordsArrayName: "
     << (this->ConformalTCoordsArrayName ? this->ConformalTCoordsArrayName : "(none)") << "\n";
}
