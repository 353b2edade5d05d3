// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkNumberedCheckerboardSource
 * @brief   RGB checkerboard image whose squares carry their numbers, for reading a map square by
 * square
 *
 * vtkNumberedCheckerboardSource makes the texture of the paper's Fig. 4: an
 * image of NumberOfSquares x NumberOfSquares squares in two alternating
 * colours, each labelled with its number (1 at the lower left, row by row),
 * so that a square on the textured 3-D surface can be found in the disk.
 * The digits are drawn from a built-in bitmap font, so the image is the same
 * on every machine (regression images depend on it).
 *
 * The image covers texture coordinates [0, 1]^2. OMTParam's maps lie in the
 * unit disk [-1, 1]^2: use vtkTexture's transform (scale 0.5, translate 0.5)
 * or the TCoords01 helper of the Python package to apply it.
 */
#ifndef vtkNumberedCheckerboardSource_h
#define vtkNumberedCheckerboardSource_h

#include "OMTParamFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class OMTPARAMFILTERS_EXPORT vtkNumberedCheckerboardSource : public vtkImageAlgorithm
{
public:
  static vtkNumberedCheckerboardSource* New();
  vtkTypeMacro(vtkNumberedCheckerboardSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Squares along each side. Default 8.
   */
  vtkSetClampMacro(NumberOfSquares, int, 1, 64);
  vtkGetMacro(NumberOfSquares, int);
  ///@}

  ///@{
  /**
   * Side of a square in pixels. Default 64.
   */
  vtkSetClampMacro(SquareSize, int, 8, 1024);
  vtkGetMacro(SquareSize, int);
  ///@}

  ///@{
  /**
   * The two colours (RGB in [0, 1]). Defaults: light grey and a dark blue.
   */
  vtkSetVector3Macro(FirstColor, double);
  vtkGetVector3Macro(FirstColor, double);
  vtkSetVector3Macro(SecondColor, double);
  vtkGetVector3Macro(SecondColor, double);
  ///@}

  ///@{
  /**
   * Draw each square's number. Default on.
   */
  vtkSetMacro(DrawNumbers, bool);
  vtkGetMacro(DrawNumbers, bool);
  vtkBooleanMacro(DrawNumbers, bool);
  ///@}

protected:
  vtkNumberedCheckerboardSource();
  ~vtkNumberedCheckerboardSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ExecuteDataWithInformation(vtkDataObject* output, vtkInformation* outInfo) override;

  int NumberOfSquares = 8;
  int SquareSize = 64;
  double FirstColor[3] = { 0.92, 0.92, 0.88 };
  double SecondColor[3] = { 0.16, 0.29, 0.55 };
  bool DrawNumbers = true;

private:
  vtkNumberedCheckerboardSource(const vtkNumberedCheckerboardSource&) = delete;
  void operator=(const vtkNumberedCheckerboardSource&) = delete;
};

#endif
