// SPDX-License-Identifier: GPL-3.0-or-later
// The picture the command-line tool writes with --screenshot.
#ifndef OMTParam_Screenshot_h
#define OMTParam_Screenshot_h

#include "vtkPolyData.h"

#include <string>

namespace omtparam_io
{

/// Renders the surface (coloured by AreaDistortion when present, otherwise by
/// BoundaryLoop) and, when it has texture coordinates, the flat map beside it,
/// into a PNG. Needs a display (run under xvfb-run on a headless machine).
bool WriteScreenshot(vtkPolyData* surface, const std::string& path, std::string* error);

} // namespace omtparam_io

#endif
