# SPDX-License-Identifier: GPL-3.0-or-later
"""One mesh end to end in pvpython: both filters, the numbered checkerboard, screenshots.

    reader -> Ricci Flow Circle Domain -> OMT Area Preserving
           -> the 3-D surface textured with the numbered checkerboard through the map
           -> the same checkerboard on the area-preserving disk

Writes PREFIX_omt.vtp (the surface with every array of both stages),
PREFIX_surface.png (the 3-D surface, textured) and PREFIX_disk.png (the disk
view), and prints the map's statistics. Rendering needs a display: on a
machine without one run it under `xvfb-run -a`.

usage: pvpython one_mesh.py --plugin BUILD/lib/paraview-plugins/OMTParam/OMTParam.so
           --mesh MESH.vtp [--output PREFIX] [--size 600]
with BUILD/lib/python3/dist-packages on PYTHONPATH (for omtparam.paraview_helpers).
The plugin path can also come from the OMTPARAM_PLUGIN environment variable.
"""
import argparse
import os
import sys

from paraview.simple import (CreateRenderView, LoadPlugin, Render, SaveData, SaveScreenshot,
                             XMLPolyDataReader)

from omtparam import paraview_helpers as omt


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", default=os.environ.get("OMTPARAM_PLUGIN"),
                        help="path of OMTParam.so (default: $OMTPARAM_PLUGIN)")
    parser.add_argument("--mesh", required=True, help="surface with boundary loops (.vtp)")
    parser.add_argument("--output", default="one_mesh", help="output prefix")
    parser.add_argument("--size", type=int, default=600, help="screenshot side in pixels")
    arguments = parser.parse_args()
    if not arguments.plugin:
        parser.error("give --plugin PATH/OMTParam.so or set OMTPARAM_PLUGIN")
    LoadPlugin(arguments.plugin, remote=False, ns=globals())

    reader = XMLPolyDataReader(FileName=[arguments.mesh])
    conformal = RicciFlowCircleDomain(Input=reader)  # noqa: F821 (made by LoadPlugin)
    area = OMTAreaPreserving(Input=conformal)  # noqa: F821
    area.UpdatePipeline()
    area.UpdatePropertyInformation()
    status = area.GetProperty("StatusInfo").GetData()
    if status != 0:
        sys.exit(f"OMT Area Preserving failed (status {status}): "
                 f"{area.GetProperty('StatusMessageInfo').GetData()}")
    SaveData(arguments.output + "_omt.vtp", proxy=area)

    size = [arguments.size, arguments.size]
    surface_view = CreateRenderView()
    surface_view.ViewSize = size
    surface_view.OrientationAxesVisibility = 0
    omt.apply_checkerboard(area, surface_view)  # one call: texture through the map
    surface_view.ResetCamera(False)
    Render(surface_view)
    SaveScreenshot(arguments.output + "_surface.png", surface_view, ImageResolution=size)

    disk_view = CreateRenderView()
    disk_view.ViewSize = size
    disk_view.OrientationAxesVisibility = 0
    omt.show_disk(area, disk_view)  # one call: the flat map, same checkerboard
    Render(disk_view)
    SaveScreenshot(arguments.output + "_disk.png", disk_view, ImageResolution=size)

    field = area.FieldData

    def statistic(name):
        array = field[name]
        return array.GetRange(0)[0] if array is not None else float("nan")

    print(f"{os.path.basename(arguments.mesh)}: {area.GetDataInformation().GetNumberOfCells()} "
          f"triangles; area ratio std {statistic('AreaRatioStd'):.4g}, "
          f"inverted faces {statistic('InvertedFaces'):g}, "
          f"OMT iterations {statistic('OMTIterations'):g}")
    print(f"wrote {arguments.output}_omt.vtp, {arguments.output}_surface.png, "
          f"{arguments.output}_disk.png")


if __name__ == "__main__":
    main()
