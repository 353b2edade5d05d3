// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkRicciFlowCircleDomain.h"

#include "vtkParameterizationInput.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include "RicciFlow.h"

vtkStandardNewMacro(vtkRicciFlowCircleDomain);

vtkRicciFlowCircleDomain::vtkRicciFlowCircleDomain()
{
  this->SetConformalFactorArrayName("ConformalFactor");
}

vtkRicciFlowCircleDomain::~vtkRicciFlowCircleDomain()
{
  this->SetConformalFactorArrayName(nullptr);
}

bool vtkRicciFlowCircleDomain::ComputeMap(vtkParameterizationInput& prepared, vtkPolyData* output,
  double progressBegin, double progressEnd, vtkAlgorithm* reporter)
{
  omtparam::RicciFlowOptions options;
  options.Scheme = this->Scheme == VERTEX_SCALING ? omtparam::ConformalScheme::VertexScaling
                                                  : omtparam::ConformalScheme::CirclePacking;
  options.CurvatureTolerance = this->CurvatureTolerance;
  options.RoundnessTolerance = this->RoundnessTolerance;
  options.MaximumNewtonIterations = this->MaximumIterations;
  options.HarmonicInterior = this->HarmonicInterior != 0;
  options.ExteriorLoop = 0; // prepared.Loops lists the exterior loop first
  auto progress = MakeProgressCallback(reporter, progressBegin, progressEnd);
  options.Progress = [&progress](double fraction, const char*) { return progress(fraction); };

  omtparam::RicciFlowResult result;
  const omtparam::Status status =
    omtparam::ComputeCircleDomainMap(prepared.Mesh, prepared.Loops, options, &result);
  if (!status.Ok())
  {
    this->Fail(output, static_cast<int>(status.Code), status.Message);
    return false;
  }

  if (result.CollapsedFaces > 0)
  {
    // Not silent: a map that is not bijective everywhere must say so.
    vtkWarningMacro(<< result.CollapsedFaces << " faces (" << result.InvertedFaces
                    << " of them inverted) are collapsed in the conformal map: its conformal "
                       "factor spans "
                    << result.ConformalFactor.maxCoeff() - result.ConformalFactor.minCoeff()
                    << ", beyond double precision, so it is not bijective there; the "
                       "area-preserving stage starts from a bijective map instead");
  }
  this->CopyInputToOutput(prepared, output);
  AttachParameterization(prepared, result.UV, this->TCoordsArrayName, this->AreaDistortionArrayName,
    this->AngleDistortionArrayName, this->OutputFlattened, output);
  output->GetPointData()->AddArray(
    ScatterToInputPoints(prepared, result.ConformalFactor, this->ConformalFactorArrayName));

  // The circle domain: hole k (BoundaryLoop label k) is HoleCenters/HoleRadii tuple k-1.
  vtkNew<vtkDoubleArray> centers;
  centers->SetName("HoleCenters");
  centers->SetNumberOfComponents(2);
  vtkNew<vtkDoubleArray> radii;
  radii->SetName("HoleRadii");
  for (size_t h = 0; h < result.HoleRadii.size(); ++h)
  {
    centers->InsertNextTuple2(result.HoleCenters[h].x(), result.HoleCenters[h].y());
    radii->InsertNextValue(result.HoleRadii[h]);
  }
  if (!result.HoleRadii.empty())
  {
    // A disk has no hole: empty arrays would make ParaView drop the field data.
    output->GetFieldData()->AddArray(centers);
    output->GetFieldData()->AddArray(radii);
  }
  vtkNew<vtkStringArray> scheme;
  scheme->SetName("RicciFlowScheme");
  scheme->InsertNextValue(omtparam::ConformalSchemeName(options.Scheme));
  output->GetFieldData()->AddArray(scheme);
  AddFieldValue(output, "RicciFlowIterations", result.NewtonIterations);
  AddFieldValue(output, "RicciFlowOuterIterations", result.OuterIterations);
  AddFieldValue(output, "RicciFlowEdgeFlips", result.EdgeFlips);
  AddFieldValue(output, "RicciFlowCurvatureError", result.CurvatureError);
  AddFieldValue(output, "RicciFlowRoundness", result.Roundness);
  AddFieldValue(output, "RicciFlowHarmonicInterior", result.HarmonicInterior ? 1 : 0);
  AddFieldValue(output, "RicciFlowInvertedFaces", result.InvertedFaces);
  AddFieldValue(output, "RicciFlowCollapsedFaces", result.CollapsedFaces);
  // Input point id of the tip put at the origin (long tubes closed at one end), or -1.
  AddFieldValue(output, "RicciFlowCentrePoint",
    result.CentreVertex >= 0
      ? static_cast<double>(prepared.MeshToInputPoint[static_cast<size_t>(result.CentreVertex)])
      : -1.0);
  AddFieldValue(output, "RicciFlowSeconds", result.Seconds);
  return true;
}

int vtkRicciFlowCircleDomain::RequestData(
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
  this->UpdateProgress(0.05);
  if (this->ComputeMap(prepared, output, 0.05, 1.0, this))
  {
    this->Succeed();
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRicciFlowCircleDomain::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scheme: " << (this->Scheme == CIRCLE_PACKING ? "CirclePacking" : "VertexScaling")
     << "\n";
  os << indent << "CurvatureTolerance: " << this->CurvatureTolerance << "\n";
  os << indent << "RoundnessTolerance: " << this->RoundnessTolerance << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "HarmonicInterior: " << (this->HarmonicInterior ? "On" : "Off") << "\n";
  os << indent << "ConformalFactorArrayName: "
     << (this->ConformalFactorArrayName ? this->ConformalFactorArrayName : "(none)") << "\n";
}
