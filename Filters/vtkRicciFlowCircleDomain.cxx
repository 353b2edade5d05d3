// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkRicciFlowCircleDomain.h"

#include "vtkParameterizationInput.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkRicciFlowCircleDomain);

vtkRicciFlowCircleDomain::vtkRicciFlowCircleDomain()
{
  this->SetConformalFactorArrayName("ConformalFactor");
}

vtkRicciFlowCircleDomain::~vtkRicciFlowCircleDomain()
{
  this->SetConformalFactorArrayName(nullptr);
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
    return 1;
  }
  this->UpdateProgress(0.05);

  // The Ricci-flow solver is not part of this build yet: the input has been
  // validated and is passed through with its boundary labels, nothing else.
  this->CopyInputToOutput(prepared, output);
  this->Succeed();
  vtkWarningMacro(<< "input validated (" << prepared.Loops.size()
                  << " boundary loops); the Ricci-flow solver is not available in this build, "
                     "so the geometry is passed through without texture coordinates");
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
  os << indent << "ConformalFactorArrayName: "
     << (this->ConformalFactorArrayName ? this->ConformalFactorArrayName : "(none)") << "\n";
}
