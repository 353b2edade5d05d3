// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkOMTAreaPreserving
 * @brief   area-preserving map of a poly-annulus onto the unit disk by semi-discrete optimal
 * transport
 *
 * vtkOMTAreaPreserving takes the output of vtkRicciFlowCircleDomain (a
 * surface with a conformal map onto a circle domain) and composes it with the
 * optimal mass transport map of the unit disk that makes every face's share
 * of the disk equal to its share of the 3-D surface area. This is stage 2 of
 * Su et al. (CAGD 2016). Given a surface without a conformal map, it runs
 * stage 1 with default settings first and says so.
 *
 * The target measure can be shaped: HoleAreaScale (and the per-hole
 * HoleScales) multiply the share of the disk the holes take; an importance
 * array (the input array to process, a point or cell array, enabled with
 * UseImportanceArray) multiplies the target area of its region.
 *
 * Output: the input geometry (or the flattened mesh) with the area-preserving
 * map as active TCoords, the conformal map as ConformalTCoords, the cell
 * arrays AreaDistortion and AngleDistortion and field statistics.
 *
 * @sa vtkRicciFlowCircleDomain vtkParameterizationFilter
 */
#ifndef vtkOMTAreaPreserving_h
#define vtkOMTAreaPreserving_h

#include "OMTParamFiltersModule.h" // for export macro
#include "vtkParameterizationFilter.h"

#include <vector> // for std::vector

class OMTPARAMFILTERS_EXPORT vtkOMTAreaPreserving : public vtkParameterizationFilter
{
public:
  static vtkOMTAreaPreserving* New();
  vtkTypeMacro(vtkOMTAreaPreserving, vtkParameterizationFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Newton stops when the largest relative cell-area error
   * max_i |area_i - target_i| / target_i is below this. Default 1e-8.
   */
  vtkSetClampMacro(Tolerance, double, 1e-14, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * Largest number of Newton steps. Default 100.
   */
  vtkSetClampMacro(MaximumIterations, int, 1, 100000);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /**
   * Levenberg-Marquardt steps, at most per pass, that fit every face's 2-D
   * area to its 3-D share after the transport map has placed the vertices at
   * their cells' centroids (0 = the paper's plain centroid map). The centroid
   * rule preserves the area of every vertex's cell but cannot give each face
   * its own area; one pass with the exterior loop fixed, then one with it
   * sliding along the circle, bring the per-face area-ratio std from ~0.1-0.3
   * to 0.002-0.028 on real meshes, never creating an inverted face; a pass
   * ends sooner once it no longer lowers the residuals. On meshes of 4,000
   * vertices or more both passes run in two halves of the disk on two
   * threads, then over the seam between them. Faces the
   * placement inverts are untangled whatever this value (see
   * Documentation/AlgorithmNotes-OMT.md). With 0 the centroids are corrected
   * for their discretisation bias by a second, reference transport; with
   * refinement that correction is skipped, because the refinement ends as
   * good or better without it and 15-45 % sooner. Default 10.
   */
  vtkSetClampMacro(FaceAreaRefinementSteps, int, 0, 1000);
  vtkGetMacro(FaceAreaRefinementSteps, int);
  ///@}

  ///@{
  /**
   * Factor on the share of the disk every hole takes, relative to its share
   * in the circle domain. Default 1. A hole whose circle-domain share is
   * below a tenth of the share of as many average vertices as its loop has
   * (a long tube's far end) starts from that floor instead (field data
   * EnlargedHoles counts them): smaller, the faces round it overlap.
   */
  vtkSetClampMacro(HoleAreaScale, double, 1e-6, 1e6);
  vtkGetMacro(HoleAreaScale, double);
  ///@}

  ///@{
  /**
   * Per-hole factors on top of HoleAreaScale, for inner loops 1, 2, ... in
   * the order of the BoundaryLoop labels; holes without an entry use 1.
   */
  void SetNumberOfHoleScales(int n);
  int GetNumberOfHoleScales() const { return static_cast<int>(this->HoleScales.size()); }
  void SetHoleScale(int hole, double scale);
  double GetHoleScale(int hole) const;
  void RemoveAllHoleScales();
  ///@}

  ///@{
  /**
   * When on, the input array to process (index 0; a point or cell array of
   * positive values) multiplies the target area of its region. Default off.
   */
  vtkSetMacro(UseImportanceArray, bool);
  vtkGetMacro(UseImportanceArray, bool);
  vtkBooleanMacro(UseImportanceArray, bool);
  ///@}

  ///@{
  /**
   * Name of the input point array that holds the conformal map (2
   * components); when absent, stage 1 runs first. Also the name under which
   * the conformal map is kept in the output. Default "ConformalTCoords"; the
   * active TCoords of a vtkRicciFlowCircleDomain output are used too.
   */
  vtkSetStringMacro(ConformalTCoordsArrayName);
  vtkGetStringMacro(ConformalTCoordsArrayName);
  ///@}

protected:
  vtkOMTAreaPreserving();
  ~vtkOMTAreaPreserving() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Tolerance = 1e-8;
  int MaximumIterations = 100;
  int FaceAreaRefinementSteps = 10;
  double HoleAreaScale = 1.0;
  std::vector<double> HoleScales;
  bool UseImportanceArray = false;
  char* ConformalTCoordsArrayName = nullptr;

private:
  vtkOMTAreaPreserving(const vtkOMTAreaPreserving&) = delete;
  void operator=(const vtkOMTAreaPreserving&) = delete;
};

#endif
