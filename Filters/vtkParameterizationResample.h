// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkParameterizationResample
 * @brief   resample the point data of a parameterized surface onto an image of the unit disk
 *
 * vtkParameterizationResample turns a surface with texture coordinates in the
 * unit disk (the output of vtkOMTAreaPreserving or vtkRicciFlowCircleDomain)
 * into a flat map: a Resolution x Resolution vtkImageData covering the square
 * [-1, 1]^2 (spacing 2/N, origin -1 + 1/N, so that pixel centres lie inside
 * the square), in which every pixel shows the surface point its centre maps
 * to. With an area-preserving map, equal areas of surface get equal numbers
 * of pixels ("virtual colon flattening", cortical flat maps).
 *
 * Every triangle is rasterised over the pixel centres it covers with exact
 * edge tests and the top-left fill rule, so each centre inside a
 * non-overlapping map belongs to exactly one triangle. The output point data:
 * - every point-data array of the input (any numeric type, any number of
 *   components), interpolated barycentrically in the covering triangle; float
 *   arrays stay float, all others become double; 0 on pixels without surface;
 * - the 3-D position of the surface point each pixel shows (PositionArrayName,
 *   3 doubles; 0 without surface), so any point of the flat map can be found
 *   on the surface;
 * - a validity mask (MaskArrayName, char: 1 surface, 0 elsewhere), the pixel
 *   region (RegionArrayName, int: 0 outside the unit disk, 1 surface, 2 inside
 *   the disk but not covered, i.e. a hole or a gap; a covered pixel is 1 even
 *   where the map pokes out of the disk) and the covering input cell
 *   (TriangleIdArrayName, vtkIdType, -1 without surface).
 * The active scalars of the input stay the active scalars of the output.
 * Field data: SurfacePixels, UncoveredPixels, OverlappingPixels (pixels
 * covered by more than one triangle, where the map folds; the lowest cell id
 * is shown, with a warning).
 *
 * The input must consist of triangles (run vtkTriangleFilter first
 * otherwise; vertex and line cells are ignored) with finite texture
 * coordinates and points. Otherwise the filter reports a one-line error
 * (vtkErrorMacro), records it in GetStatus() / GetStatusMessage() and
 * produces an empty image.
 *
 * @sa vtkOMTAreaPreserving vtkRicciFlowCircleDomain vtkProbeFilter
 */
#ifndef vtkParameterizationResample_h
#define vtkParameterizationResample_h

#include "OMTParamFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <string> // for std::string

class OMTPARAMFILTERS_EXPORT vtkParameterizationResample : public vtkImageAlgorithm
{
public:
  static vtkParameterizationResample* New();
  vtkTypeMacro(vtkParameterizationResample, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Outcome of the last execution.
   */
  enum StatusCodes
  {
    StatusOk = 0,
    StatusEmptyInput,       ///< no input, or no triangles
    StatusNoTCoords,        ///< the texture coordinates are missing or have < 2 components
    StatusNonTriangles,     ///< polygons other than triangles, or triangle strips
    StatusNonFiniteTCoords, ///< NaN or infinite texture coordinates on a triangle
    StatusNonFinitePoints,  ///< NaN or infinite point coordinates on a triangle
    StatusAborted           ///< the pipeline asked the filter to abort
  };

  ///@{
  /**
   * Number of pixels along each side of the image, 1 to 8192. Default 512.
   */
  vtkSetClampMacro(Resolution, int, 1, 8192);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /**
   * Name of the input point array of texture coordinates (the first two
   * components are used). Default empty: use the active TCoords of the input.
   */
  vtkSetStringMacro(TCoordsArrayName);
  vtkGetStringMacro(TCoordsArrayName);
  ///@}

  ///@{
  /**
   * Name of the output char array that is 1 on pixels showing the surface and
   * 0 elsewhere (as vtkProbeFilter's vtkValidPointMask). Default
   * "vtkValidPointMask".
   */
  vtkSetStringMacro(MaskArrayName);
  vtkGetStringMacro(MaskArrayName);
  ///@}

  ///@{
  /**
   * Name of the output int array of pixel regions: 0 outside the unit disk, 1
   * surface, 2 inside the disk but covered by no triangle (a hole or the gap
   * between a polygonal boundary and the circle). Default "PixelRegion".
   */
  vtkSetStringMacro(RegionArrayName);
  vtkGetStringMacro(RegionArrayName);
  ///@}

  ///@{
  /**
   * Name of the output array of the 3-D position of the surface point each
   * pixel shows (3 doubles, 0 on pixels without surface). Default
   * "SurfacePosition".
   */
  vtkSetStringMacro(PositionArrayName);
  vtkGetStringMacro(PositionArrayName);
  ///@}

  ///@{
  /**
   * Name of the output vtkIdType array of the input cell that covers each
   * pixel (-1 on pixels without surface). Default "TriangleId".
   */
  vtkSetStringMacro(TriangleIdArrayName);
  vtkGetStringMacro(TriangleIdArrayName);
  ///@}

  /**
   * Status code of the last execution (one of StatusCodes).
   */
  vtkGetMacro(Status, int);

  /**
   * One-line message of the last execution: empty on success, otherwise the
   * defect and what to do about it.
   */
  const char* GetStatusMessage() const { return this->StatusMessage.c_str(); }

protected:
  vtkParameterizationResample();
  ~vtkParameterizationResample() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Resolution = 512;
  char* TCoordsArrayName = nullptr;
  char* MaskArrayName = nullptr;
  char* RegionArrayName = nullptr;
  char* PositionArrayName = nullptr;
  char* TriangleIdArrayName = nullptr;

  int Status = StatusOk;
  std::string StatusMessage;

private:
  vtkParameterizationResample(const vtkParameterizationResample&) = delete;
  void operator=(const vtkParameterizationResample&) = delete;
};

#endif
