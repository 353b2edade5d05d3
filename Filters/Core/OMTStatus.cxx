// SPDX-License-Identifier: GPL-3.0-or-later
#include "OMTStatus.h"

namespace omtparam
{

const char* StatusCodeName(StatusCode code)
{
  switch (code)
  {
    case StatusCode::Ok:
      return "Ok";
    case StatusCode::EmptyInput:
      return "EmptyInput";
    case StatusCode::NonFiniteCoordinates:
      return "NonFiniteCoordinates";
    case StatusCode::InvalidCellIndices:
      return "InvalidCellIndices";
    case StatusCode::RepeatedVertexInFace:
      return "RepeatedVertexInFace";
    case StatusCode::DuplicateFaces:
      return "DuplicateFaces";
    case StatusCode::MultipleComponents:
      return "MultipleComponents";
    case StatusCode::NonManifoldEdges:
      return "NonManifoldEdges";
    case StatusCode::NonManifoldVertices:
      return "NonManifoldVertices";
    case StatusCode::InconsistentOrientation:
      return "InconsistentOrientation";
    case StatusCode::NonZeroGenus:
      return "NonZeroGenus";
    case StatusCode::NoBoundary:
      return "NoBoundary";
    case StatusCode::InvalidParameter:
      return "InvalidParameter";
    case StatusCode::NotConverged:
      return "NotConverged";
    case StatusCode::NumericalFailure:
      return "NumericalFailure";
    case StatusCode::Aborted:
      return "Aborted";
  }
  return "Unknown";
}

bool IsInputDefect(StatusCode code)
{
  switch (code)
  {
    case StatusCode::NotConverged:
    case StatusCode::NumericalFailure:
    case StatusCode::Aborted:
    case StatusCode::Ok:
      return false;
    default:
      return true;
  }
}

} // namespace omtparam
