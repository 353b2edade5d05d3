// SPDX-License-Identifier: GPL-3.0-or-later
// Status codes returned by every algorithm in the OMTParam core (in the spirit
// of CGAL's Surface_mesh_parameterization Error_code): an enum that a program
// can branch on, plus a one-line message that a person can act on.
#ifndef OMTParam_Core_OMTStatus_h
#define OMTParam_Core_OMTStatus_h

#include <string>
#include <utility>

namespace omtparam
{

enum class StatusCode
{
  Ok = 0,
  // Input defects found by the validator (the CLI exits with 2).
  EmptyInput,
  NonFiniteCoordinates,
  InvalidCellIndices,
  RepeatedVertexInFace,
  DuplicateFaces,
  MultipleComponents,
  NonManifoldEdges,
  NonManifoldVertices,
  InconsistentOrientation,
  NonZeroGenus,
  NoBoundary,
  InvalidParameter,
  // Solver outcomes (the CLI exits with 1).
  NotConverged,
  NumericalFailure,
  Aborted
};

/// Short stable name of a code, e.g. "NonManifoldEdges".
const char* StatusCodeName(StatusCode code);

/// True for codes that describe a defect of the user's input (as opposed to a
/// solver failure).
bool IsInputDefect(StatusCode code);

/// Result of a core algorithm: a code and, unless Ok, a one-line message that
/// names the defect with its count and says what to do about it.
struct Status
{
  StatusCode Code = StatusCode::Ok;
  std::string Message;

  Status() = default;
  Status(StatusCode code, std::string message)
    : Code(code)
    , Message(std::move(message))
  {
  }

  bool Ok() const { return this->Code == StatusCode::Ok; }
  static Status Success() { return Status(); }
};

} // namespace omtparam

#endif
