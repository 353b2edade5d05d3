# SPDX-License-Identifier: GPL-3.0-or-later
"""`import omtparam` from the system Python and run both filters in a VTK pipeline.

usage: TestPythonWrapping.py DATA_DIR   (PYTHONPATH must name the omtparam package folder)
"""
import os
import sys

import omtparam
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

data_dir = sys.argv[1]
failures = []
checks = 0


def check(condition, what):
    global checks
    checks += 1
    if not condition:
        failures.append(what)
        print("FAIL:", what)


reader = vtkXMLPolyDataReader()
reader.SetFileName(os.path.join(data_dir, "colon_tube.vtp"))
conformal = omtparam.vtkRicciFlowCircleDomain()
conformal.SetInputConnection(reader.GetOutputPort())
conformal.SetSchemeToVertexScaling()
check(conformal.GetScheme() == omtparam.vtkRicciFlowCircleDomain.VERTEX_SCALING, "scheme setter")
area = omtparam.vtkOMTAreaPreserving()
area.SetInputConnection(conformal.GetOutputPort())
area.SetHoleScale(0, 2.0)
check(area.GetNumberOfHoleScales() == 1 and area.GetHoleScale(0) == 2.0, "hole scales")
area.Update()
out = area.GetOutput()
check(area.GetStatus() == 0, f"status {area.GetStatus()}: {area.GetStatusMessage()}")
check(out.GetNumberOfPoints() == reader.GetOutput().GetNumberOfPoints(), "same points")
labels = out.GetPointData().GetArray("BoundaryLoop")
check(labels is not None and labels.GetRange() == (-1.0, 1.0), "boundary labels -1..1")

# A bad input: empty output, an input-defect status and a one-line message.
bad = vtkXMLPolyDataReader()
bad.SetFileName(os.path.join(data_dir, "bad_torus.vtp"))
rejected = omtparam.vtkRicciFlowCircleDomain()
rejected.SetInputConnection(bad.GetOutputPort())
rejected.GlobalWarningDisplayOff()
rejected.Update()
check(rejected.GetStatus() == omtparam.vtkParameterizationFilter.StatusNoBoundary,
      f"torus status {rejected.GetStatus()}")
check(rejected.GetStatusIsInputDefect(), "torus is an input defect")
check("\n" not in rejected.GetStatusMessage() and "genus 1" in rejected.GetStatusMessage(),
      rejected.GetStatusMessage())
check(rejected.GetOutput().GetNumberOfPoints() == 0, "empty output")

tcoords = out.GetPointData().GetTCoords()
check(tcoords is not None and tcoords.GetName() == "TCoords", "area-preserving TCoords")
check(out.GetPointData().GetArray("ConformalTCoords") is not None, "ConformalTCoords kept")
check(out.GetFieldData().GetArray("AreaRatioStd").GetValue(0) <= 0.04, "area-ratio std <= 0.04")
check(out.GetFieldData().GetArray("InvertedFaces").GetValue(0) == 0, "no inverted face")
board = omtparam.vtkNumberedCheckerboardSource()
board.Update()
check(board.GetOutput().GetDimensions() == (512, 512, 1), "checkerboard 8 x 64 pixels")

print(f"{checks - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
