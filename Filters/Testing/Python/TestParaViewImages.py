# SPDX-License-Identifier: GPL-3.0-or-later
"""Regression images of the textured map in pvpython: the 3-D surface textured
with the numbered checkerboard through the area-preserving map, and the disk view.

usage: pvpython TestParaViewImages.py --plugin OMTParam.so --data DATA_DIR --mesh NAME
           --baseline BASELINE_DIR --output OUTPUT_DIR [--generate] [--perturb]

Renders NAME_surface.png and NAME_disk.png (300 x 300, fixed camera, no
anti-aliasing) into OUTPUT_DIR and compares them with BASELINE_DIR/NAME_*.png by
vtkImageDifference (thresholded error, as vtkTesting does). --generate writes the
baselines instead. --perturb rotates the map by 10 degrees before texturing and
succeeds only when the comparison of the textured surface FAILS: it shows the
threshold catches a wrong map. (The disk view shows the checkerboard straight
for any map, so it stays equal for a rotated map; it checks the disk outline,
the holes and the texture itself.)
Needs a display (the suite runs under xvfb-run).
"""
import argparse
import math
import os
import sys

from paraview.simple import (Calculator, CreateRenderView, LoadPlugin, Render, SaveScreenshot,
                             XMLPolyDataReader)
from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader

from omtparam import paraview_helpers as omt

SIZE = [300, 300]
# vtkImageDifference's thresholded error summed over the image (vtkTesting's
# classic default threshold is 10). Re-renders give 0; a 10-degree rotation of
# the map gives thousands.
THRESHOLD = 10.0
SURFACE_DIRECTIONS = {  # camera direction (from the focal point) and view-up per mesh
    "colon_tube": ([0.3, -1.0, 0.5], [0.0, 0.0, 1.0]),
    "circle_domain_3holes": ([0.0, -0.6, 1.0], [0.0, 1.0, 0.0]),
    "disk": ([0.0, -0.6, 1.0], [0.0, 1.0, 0.0]),
}


def make_view():
    view = CreateRenderView()
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    view.UseFXAA = 0
    view.Background = [0.32, 0.34, 0.43]
    view.UseColorPaletteForBackground = 0
    return view


def image_error(test, baseline):
    readers = []
    for path in (test, baseline):
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        readers.append(reader)
    if readers[0].GetOutput().GetDimensions() != readers[1].GetOutput().GetDimensions():
        return float("inf")
    difference = vtkImageDifference()
    difference.SetInputConnection(readers[0].GetOutputPort())
    difference.SetImageConnection(readers[1].GetOutputPort())
    difference.Update()
    return difference.GetThresholdedError()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--mesh", required=True, choices=sorted(SURFACE_DIRECTIONS))
    parser.add_argument("--baseline", required=True)
    parser.add_argument("--output", required=True)
    parser.add_argument("--generate", action="store_true")
    parser.add_argument("--perturb", action="store_true")
    arguments = parser.parse_args()
    LoadPlugin(arguments.plugin, remote=False, ns=globals())
    os.makedirs(arguments.output, exist_ok=True)

    reader = XMLPolyDataReader(FileName=[os.path.join(arguments.data, arguments.mesh + ".vtp")])
    area = OMTAreaPreserving(Input=RicciFlowCircleDomain(Input=reader))  # noqa: F821
    area.UpdatePipeline()
    area.UpdatePropertyInformation()
    if area.GetProperty("StatusInfo").GetData() != 0:
        sys.exit("OMT failed: " + area.GetProperty("StatusMessageInfo").GetData())
    mapped, tcoords = area, "TCoords"
    if arguments.perturb:
        angle = math.radians(10.0)
        c, s = math.cos(angle), math.sin(angle)
        mapped = Calculator(Input=area, AttributeType="Point Data", ResultArrayName="Rotated")
        mapped.Function = (f"({c}*TCoords_X-{s}*TCoords_Y)*iHat+({s}*TCoords_X+{c}*TCoords_Y)*jHat")
        tcoords = "Rotated"

    suffix = "_perturbed" if arguments.perturb else ""
    failures = 0
    for kind in ("surface", "disk"):
        # One view at a time: rendered, saved and compared before the next.
        view = make_view()
        if kind == "surface":
            omt.apply_checkerboard(mapped, view, tcoords=tcoords)
            direction, up = SURFACE_DIRECTIONS[arguments.mesh]
            view.CameraFocalPoint = [0.0, 0.0, 0.0]
            view.CameraPosition = direction
            view.CameraViewUp = up
            view.ResetCamera(False)
        else:
            omt.show_disk(mapped, view, tcoords=tcoords)
        Render(view)
        name = f"{arguments.mesh}_{kind}.png"
        baseline = os.path.join(arguments.baseline, name)
        target = baseline if arguments.generate else os.path.join(
            arguments.output, name.replace(".png", suffix + ".png"))
        SaveScreenshot(target, view, ImageResolution=SIZE)
        if arguments.generate:
            print(f"wrote baseline {target} ({os.path.getsize(target)} bytes)")
            continue
        error = image_error(target, baseline)
        matches = error <= THRESHOLD
        print(f"{name}: thresholded error {error:.1f} (threshold {THRESHOLD}) -> "
              f"{'match' if matches else 'MISMATCH'}")
        if arguments.perturb:
            # The disk view of a map shows the checkerboard straight whatever the
            # map is (only the holes move), so the textured 3-D surface is the
            # image that has to catch a wrong map.
            if kind == "surface":
                failures += matches
        else:
            failures += not matches
    if arguments.perturb:
        print("the perturbed map " + ("passed the comparison: threshold too loose" if failures
                                       else "fails the comparison, as it must"))
    return 1 if failures else 0


if __name__ == "__main__":
    code = main()
    # pvpython 5.11 on Mesa/Xvfb can raise a GLXBadContext X error while it
    # tears the render views down at exit, which would turn a decided result
    # into exit code 1: the images are written and compared, so skip teardown.
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
