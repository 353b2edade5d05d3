// SPDX-License-Identifier: GPL-3.0-or-later
// The picture the command-line tool writes with --screenshot (and the
// quick-start demo): the paper's Figs. 1, 2 and 8 in one image.
#ifndef OMTParam_Screenshot_h
#define OMTParam_Screenshot_h

#include "vtkPolyData.h"

#include <string>

namespace omtparam_io
{

/// Renders into a PNG: the 3-D surface textured with the numbered
/// checkerboard through its TCoords; the conformal disk (ConformalTCoords, or
/// the TCoords of a conformal-only result) and the area-preserving disk, both
/// coloured by their per-face area distortion; and the histograms of both
/// area distortions (a VTK chart). Without texture coordinates only the
/// surface is drawn, coloured by BoundaryLoop. Needs a display (xvfb-run -a
/// on a headless machine).
bool WriteScreenshot(vtkPolyData* surface, const std::string& path, std::string* error);

} // namespace omtparam_io

#endif
