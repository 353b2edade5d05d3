// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkNumberedCheckerboardSource.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkNumberedCheckerboardSource);

namespace
{
/// 3 x 5 bitmap digits, one row of three bits per line, top line first.
constexpr unsigned char DigitFont[10][5] = {
  { 7, 5, 5, 5, 7 }, // 0
  { 2, 6, 2, 2, 7 }, // 1
  { 7, 1, 7, 4, 7 }, // 2
  { 7, 1, 7, 1, 7 }, // 3
  { 5, 5, 7, 1, 1 }, // 4
  { 7, 4, 7, 1, 7 }, // 5
  { 7, 4, 7, 5, 7 }, // 6
  { 7, 1, 2, 2, 2 }, // 7
  { 7, 5, 7, 5, 7 }, // 8
  { 7, 5, 7, 1, 7 }, // 9
};

/// True when pixel (x, y) of a square of side `size` (y up) is ink of `label`.
bool IsInk(const std::string& label, int x, int y, int size)
{
  // Digits of 3 x 5 cells with one blank cell between them, centred, about
  // half the square high.
  const int cell = std::max(1, size / 12);
  const int width = static_cast<int>(label.size()) * 4 * cell - cell;
  const int height = 5 * cell;
  const int left = (size - width) / 2;
  const int bottom = (size - height) / 2;
  const int cx = (x - left) / cell;
  const int cy = (bottom + height - 1 - y) / cell; // font rows run top down
  if (x < left || x >= left + width || y < bottom || y >= bottom + height)
  {
    return false;
  }
  const int digit = cx / 4;
  const int column = cx % 4;
  if (column == 3 || digit >= static_cast<int>(label.size()))
  {
    return false;
  }
  const unsigned char bits = DigitFont[label[digit] - '0'][cy];
  return (bits >> (2 - column)) & 1;
}
} // namespace

vtkNumberedCheckerboardSource::vtkNumberedCheckerboardSource()
{
  this->SetNumberOfInputPorts(0);
}

int vtkNumberedCheckerboardSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int side = this->NumberOfSquares * this->SquareSize;
  const int extent[6] = { 0, side - 1, 0, side - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  // One image covers texture coordinates [0, 1]^2.
  const double spacing[3] = { 1.0 / side, 1.0 / side, 1.0 };
  const double origin[3] = { 0.5 / side, 0.5 / side, 0.0 };
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

void vtkNumberedCheckerboardSource::ExecuteDataWithInformation(
  vtkDataObject* output, vtkInformation* outInfo)
{
  vtkImageData* image = this->AllocateOutputData(output, outInfo);
  auto* pixels = vtkArrayDownCast<vtkUnsignedCharArray>(image->GetPointData()->GetScalars());
  pixels->SetName("Checkerboard");
  const int size = this->SquareSize;
  const int side = this->NumberOfSquares * size;
  unsigned char colors[2][3];
  for (int c = 0; c < 3; ++c)
  {
    colors[0][c] = static_cast<unsigned char>(255.0 * std::clamp(this->FirstColor[c], 0.0, 1.0));
    colors[1][c] = static_cast<unsigned char>(255.0 * std::clamp(this->SecondColor[c], 0.0, 1.0));
  }
  for (int y = 0; y < side; ++y)
  {
    this->UpdateProgress(static_cast<double>(y) / side);
    for (int x = 0; x < side; ++x)
    {
      const int column = x / size, row = y / size;
      const int parity = (column + row) % 2;
      const std::string label = std::to_string(row * this->NumberOfSquares + column + 1);
      // Numbers in the other square's colour, so they read on both.
      const bool ink = this->DrawNumbers && IsInk(label, x % size, y % size, size);
      const unsigned char* rgb = colors[ink ? 1 - parity : parity];
      const vtkIdType id = static_cast<vtkIdType>(y) * side + x;
      for (int c = 0; c < 3; ++c)
      {
        pixels->SetTypedComponent(id, c, rgb[c]);
      }
    }
  }
}

void vtkNumberedCheckerboardSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSquares: " << this->NumberOfSquares << "\n";
  os << indent << "SquareSize: " << this->SquareSize << "\n";
  os << indent << "FirstColor: " << this->FirstColor[0] << " " << this->FirstColor[1] << " "
     << this->FirstColor[2] << "\n";
  os << indent << "SecondColor: " << this->SecondColor[0] << " " << this->SecondColor[1] << " "
     << this->SecondColor[2] << "\n";
  os << indent << "DrawNumbers: " << (this->DrawNumbers ? "On" : "Off") << "\n";
}
