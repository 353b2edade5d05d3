// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkParameterizationFilter
 * @brief   common base of the OMTParam filters: input validation, status, array names
 *
 * vtkParameterizationFilter holds what vtkRicciFlowCircleDomain and
 * vtkOMTAreaPreserving share: the check that the input is a poly-annulus (one
 * connected, manifold, consistently oriented genus-0 triangle surface with at
 * least one boundary loop), the outcome of the last execution as a status
 * code and a one-line message, the names of the arrays both filters emit and
 * the choice between the 3-D geometry and the flattened (u, v, 0) mesh.
 *
 * Polygons and triangle strips are triangulated (with a warning); vertex and
 * line cells are ignored (with a warning). Any other defect makes the filter
 * report a one-line error that names the defect and the remedy and produce an
 * empty output. The input is never modified.
 *
 * In a distributed pipeline (pvbatch or pvserver under mpiexec: the executive
 * asks for piece i of n > 1 and the global vtkMultiProcessController has more
 * than one process) the map is global, so the pieces are gathered on process 0:
 * points shared by several pieces are merged (by the point GlobalIds array when
 * every piece has one, otherwise by exact coordinates; cells that several
 * pieces hold, such as ghost cells, are merged by their points), the subclass
 * solves once on the whole surface, and every process gets back its own points
 * and cells with the arrays and field data of that global solution. Merged
 * points and cells are ordered by their GlobalIds when present, so that the
 * solve sees the surface of a serial run, point for point. Without GlobalIds
 * the merged points come in process order; the map is then that of a serial
 * run on the same surface up to what depends on point order (the rotation
 * that puts the exterior loop's lowest-numbered point on the positive x axis,
 * the numbering of the inner loops). On failure every process records the
 * same status and message, reports the error and produces an empty output.
 * Serial use (one piece, or no controller with several processes) is
 * unchanged.
 *
 * @sa vtkRicciFlowCircleDomain vtkOMTAreaPreserving
 */
#ifndef vtkParameterizationFilter_h
#define vtkParameterizationFilter_h

#include "OMTParamFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class vtkMultiProcessController;
struct vtkParameterizationInput;

class OMTPARAMFILTERS_EXPORT vtkParameterizationFilter : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkParameterizationFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Runs RequestData on the gathered surface when the request is for one of
   * several pieces in a multi-process run (see the class description);
   * otherwise as vtkPolyDataAlgorithm.
   */
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /**
   * Outcome of the last execution, mirroring the core's status codes.
   * Codes from StatusInvalidInputBegin to StatusInvalidInputEnd are defects of
   * the input; the others are solver outcomes.
   */
  enum StatusCodes
  {
    StatusOk = 0,
    StatusEmptyInput,
    StatusNonFiniteCoordinates,
    StatusInvalidCellIndices,
    StatusRepeatedVertexInFace,
    StatusDuplicateFaces,
    StatusMultipleComponents,
    StatusNonManifoldEdges,
    StatusNonManifoldVertices,
    StatusInconsistentOrientation,
    StatusNonZeroGenus,
    StatusNoBoundary,
    StatusInvalidParameter,
    StatusNotConverged,
    StatusNumericalFailure,
    StatusAborted
  };

  /**
   * Status code of the last execution (one of StatusCodes).
   */
  vtkGetMacro(Status, int);

  /**
   * One-line message of the last execution: empty on success, otherwise the
   * defect or solver failure and what to do about it.
   */
  const char* GetStatusMessage() const { return this->StatusMessage.c_str(); }

  /**
   * True when the last execution failed because of a defect of the input (as
   * opposed to a solver failure or an abort).
   */
  bool GetStatusIsInputDefect() const;

  ///@{
  /**
   * When on, the output points are the parameterization (u, v, 0) instead of
   * the input's 3-D points. Connectivity and point order are the same either
   * way. Default off.
   */
  vtkSetMacro(OutputFlattened, bool);
  vtkGetMacro(OutputFlattened, bool);
  vtkBooleanMacro(OutputFlattened, bool);
  ///@}

  ///@{
  /**
   * Name of the point array of texture coordinates (2 components, in the unit
   * disk), which becomes the active TCoords. Default "TCoords".
   */
  vtkSetStringMacro(TCoordsArrayName);
  vtkGetStringMacro(TCoordsArrayName);
  ///@}

  ///@{
  /**
   * Name of the point array that labels boundary loops: -1 interior, 0 the
   * exterior loop, k >= 1 the k-th inner loop, -2 points used by no
   * triangle. Default "BoundaryLoop".
   */
  vtkSetStringMacro(BoundaryLoopArrayName);
  vtkGetStringMacro(BoundaryLoopArrayName);
  ///@}

  ///@{
  /**
   * Name of the cell array of area distortion: (2-D area / total 2-D area) /
   * (3-D area / total 3-D area); 1 means the area is preserved. Default
   * "AreaDistortion".
   */
  vtkSetStringMacro(AreaDistortionArrayName);
  vtkGetStringMacro(AreaDistortionArrayName);
  ///@}

  ///@{
  /**
   * Name of the cell array of angle distortion: ratio of the singular values
   * of the face map, sigma_max / sigma_min; 1 means conformal. Default
   * "AngleDistortion".
   */
  vtkSetStringMacro(AngleDistortionArrayName);
  vtkGetStringMacro(AngleDistortionArrayName);
  ///@}

  ///@{
  /**
   * Index of the boundary loop that becomes the unit circle, counted in the
   * order of the loops' smallest point id; -1 (default) picks the loop that is
   * longest in 3-D.
   */
  vtkSetClampMacro(ExteriorBoundary, int, -1, VTK_INT_MAX);
  vtkGetMacro(ExteriorBoundary, int);
  ///@}

protected:
  vtkParameterizationFilter();
  ~vtkParameterizationFilter() override;

  /**
   * Converts and validates the input. On success fills `prepared` and returns
   * true; otherwise records the status, reports the error and returns false.
   */
  bool PrepareInput(vtkPolyData* input, vtkParameterizationInput& prepared);

  /**
   * Records a failure: status, one vtkErrorMacro line, empty output.
   */
  void Fail(vtkPolyData* output, int status, const std::string& message);

  /**
   * Records success and clears the message.
   */
  void Succeed();

  /**
   * Copies the (triangulated) input into the output and attaches the
   * BoundaryLoop point array.
   */
  void CopyInputToOutput(const vtkParameterizationInput& prepared, vtkPolyData* output);

  int FillInputPortInformation(int port, vtkInformation* info) override;

  /**
   * The distributed execution: gathers the pieces of all processes of
   * `controller` on process 0, runs RequestData there on the merged surface and
   * hands every process its own part of the result. Collective: every process
   * of `controller` must call it.
   */
  int RequestDistributedData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector, vtkMultiProcessController* controller);

  bool OutputFlattened = false;
  int ExteriorBoundary = -1;
  char* TCoordsArrayName = nullptr;
  char* BoundaryLoopArrayName = nullptr;
  char* AreaDistortionArrayName = nullptr;
  char* AngleDistortionArrayName = nullptr;

  int Status = StatusOk;
  std::string StatusMessage;

private:
  vtkParameterizationFilter(const vtkParameterizationFilter&) = delete;
  void operator=(const vtkParameterizationFilter&) = delete;
};

#endif
