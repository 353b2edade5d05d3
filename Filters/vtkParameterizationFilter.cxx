// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkParameterizationFilter.h"

#include "vtkParameterizationInput.h"

#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

static_assert(
  static_cast<int>(omtparam::StatusCode::Aborted) == vtkParameterizationFilter::StatusAborted,
  "vtkParameterizationFilter::StatusCodes must mirror omtparam::StatusCode");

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
