// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkRicciFlowCircleDomain
 * @brief   conformal map of a poly-annulus surface onto a circle domain by discrete Ricci flow
 *
 * vtkRicciFlowCircleDomain maps a genus-0 triangle surface with one or more
 * boundary loops conformally onto a circle domain: the unit disk with
 * circular holes. One loop (ExteriorBoundary; by default the longest in 3-D)
 * becomes the unit circle centred at the origin, every other loop a circle
 * inside it. This is stage 1 of Su et al., "Area-preserving mesh
 * parameterization for poly-annulus surfaces based on optimal mass
 * transportation" (CAGD 2016); chain vtkOMTAreaPreserving after it to remove
 * the area distortion.
 *
 * Output: the input geometry (or, with OutputFlattened, the points (u, v, 0))
 * with the point arrays TCoords (active texture coordinates), ConformalFactor
 * and BoundaryLoop, the cell arrays AreaDistortion and AngleDistortion, and
 * the field arrays HoleCenters, HoleRadii and the solver statistics.
 *
 * @sa vtkOMTAreaPreserving vtkParameterizationFilter
 */
#ifndef vtkRicciFlowCircleDomain_h
#define vtkRicciFlowCircleDomain_h

#include "OMTParamFiltersModule.h" // for export macro
#include "vtkParameterizationFilter.h"

class OMTPARAMFILTERS_EXPORT vtkRicciFlowCircleDomain : public vtkParameterizationFilter
{
public:
  static vtkRicciFlowCircleDomain* New();
  vtkTypeMacro(vtkRicciFlowCircleDomain, vtkParameterizationFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Schemes
  {
    CIRCLE_PACKING = 0, ///< the paper's circle packing metric with fixed intersection angles
    VERTEX_SCALING = 1  ///< discrete conformal equivalence (vertex scaling) with Delaunay flips
  };

  ///@{
  /**
   * Discrete conformal scheme: VERTEX_SCALING (default; Springborn,
   * Schroeder and Pinkall 2008, with intrinsic Delaunay flips) or
   * CIRCLE_PACKING (the paper's, eq. 6). Vertex scaling converges on every
   * real mesh we test; circle packing fails on meshes with very obtuse
   * triangles (see Documentation/AlgorithmNotes-RicciFlow.md).
   */
  vtkSetClampMacro(Scheme, int, CIRCLE_PACKING, VERTEX_SCALING);
  vtkGetMacro(Scheme, int);
  void SetSchemeToCirclePacking() { this->SetScheme(CIRCLE_PACKING); }
  void SetSchemeToVertexScaling() { this->SetScheme(VERTEX_SCALING); }
  ///@}

  ///@{
  /**
   * Newton stops when the largest |target curvature - curvature| over the
   * vertices is below this (radians). Default 1e-9.
   */
  vtkSetClampMacro(CurvatureTolerance, double, 1e-14, 1.0);
  vtkGetMacro(CurvatureTolerance, double);
  ///@}

  ///@{
  /**
   * The outer loop stops when every boundary loop is round to this: max
   * |distance to the fitted centre - radius| / radius. Default 1e-6.
   */
  vtkSetClampMacro(RoundnessTolerance, double, 1e-12, 1.0);
  vtkGetMacro(RoundnessTolerance, double);
  ///@}

  ///@{
  /**
   * Replace the interior points of the flow's layout by the harmonic map of
   * the surface (cotangent weights) with every boundary point held on its
   * circle: the least-squares conformal map for that circle domain. Kept only
   * where it inverts no more faces and lowers the mean corner-angle error
   * (field value RicciFlowHarmonicInterior says whether it was); measured
   * face_alex_3holes 1.38 -> 1.20 degrees, aphrodite_disk 1.26 -> 0.91.
   * Off: the pure discrete conformal map of the scheme. Default on.
   */
  vtkSetMacro(HarmonicInterior, vtkTypeBool);
  vtkGetMacro(HarmonicInterior, vtkTypeBool);
  vtkBooleanMacro(HarmonicInterior, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Largest number of Newton steps in all. Default 500.
   */
  vtkSetClampMacro(MaximumIterations, int, 1, 1000000);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /**
   * Name of the point array of discrete conformal factors u_i of the final
   * metric. Default "ConformalFactor".
   */
  vtkSetStringMacro(ConformalFactorArrayName);
  vtkGetStringMacro(ConformalFactorArrayName);
  ///@}

protected:
  vtkRicciFlowCircleDomain();
  ~vtkRicciFlowCircleDomain() override;

  /**
   * Runs the solver on validated input and fills `output` (or fails it).
   * Used by RequestData and by vtkOMTAreaPreserving when given a raw surface;
   * `reporter` is the algorithm whose progress is updated and whose
   * AbortExecute is polled at every Newton step (this filter, or the
   * vtkOMTAreaPreserving that runs it, so an abort of the pipeline reaches
   * stage 1 too).
   */
  bool ComputeMap(vtkParameterizationInput& prepared, vtkPolyData* output, double progressBegin,
    double progressEnd, vtkAlgorithm* reporter);
  friend class vtkOMTAreaPreserving;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Scheme = VERTEX_SCALING;
  double CurvatureTolerance = 1e-9;
  double RoundnessTolerance = 1e-6;
  int MaximumIterations = 500;
  vtkTypeBool HarmonicInterior = true;
  char* ConformalFactorArrayName = nullptr;

private:
  vtkRicciFlowCircleDomain(const vtkRicciFlowCircleDomain&) = delete;
  void operator=(const vtkRicciFlowCircleDomain&) = delete;
};

#endif
