// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkOMTAreaPreserving.h"

#include "vtkParameterizationInput.h"

#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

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

int vtkOMTAreaPreserving::RequestData(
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

  // The OMT solver is not part of this build yet: the input has been
  // validated and is passed through with its boundary labels, nothing else.
  this->CopyInputToOutput(prepared, output);
  this->Succeed();
  vtkWarningMacro(<< "input validated (" << prepared.Loops.size()
                  << " boundary loops); the optimal-transport solver is not available in this "
                     "build, so the geometry is passed through without texture coordinates");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkOMTAreaPreserving::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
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
