# SPDX-License-Identifier: GPL-3.0-or-later
"""Flat map of the mean curvature of a colon segment (pvpython example).

A colon segment from CT is an open tube: two boundary loops. The pipeline

    reader -> Curvature (Mean) -> Ricci Flow Circle Domain -> OMT Area Preserving
           -> Parameterization Resample

maps it area-preservingly onto the unit disk with one hole and resamples the
mean curvature onto a square image of the disk, where equal areas of mucosa get
equal numbers of pixels. The image is saved as .vti (every point array, plus
SurfacePosition, vtkValidPointMask, PixelRegion and TriangleId) and as a PNG
coloured by mean curvature (diverging map, holes grey, outside the disk
transparent). No rendering is needed, so this runs headless.

usage: pvpython flatmap_colon.py --plugin BUILD/lib/paraview-plugins/OMTParam/OMTParam.so
           [--mesh MESH.vtp] [--resolution N] [--output PREFIX]
The plugin path can also come from the OMTPARAM_PLUGIN environment variable.
"""
import argparse
import os
import sys
import time

import numpy as np
from paraview import servermanager
from paraview.simple import Curvature, LoadPlugin, SaveData, XMLPolyDataReader
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter

HERE = os.path.dirname(os.path.abspath(__file__))
REPOSITORY = os.path.normpath(os.path.join(HERE, "..", ".."))
DEFAULT_MESH = os.path.normpath(os.path.join(
    REPOSITORY, "..", "shared", "data", "meshes", "colon_descending_gca00060.vtp"))


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", default=os.environ.get("OMTPARAM_PLUGIN"),
                        help="path of OMTParam.so (default: $OMTPARAM_PLUGIN)")
    parser.add_argument("--mesh", default=DEFAULT_MESH, help="colon segment (.vtp)")
    parser.add_argument("--resolution", type=int, default=1024, help="pixels per side")
    parser.add_argument("--output", default="colon_flatmap",
                        help="output prefix: PREFIX.vti and PREFIX.png")
    arguments = parser.parse_args()
    if not arguments.plugin:
        parser.error("give --plugin PATH/OMTParam.so or set OMTPARAM_PLUGIN")
    return arguments


def load_plugin(path):
    """Loads the OMTParam plugin; adds the resample proxy from its XML when this
    build of the plugin does not define it yet."""
    LoadPlugin(path, remote=False, ns=globals())
    if "ParameterizationResample" not in globals():
        LoadPlugin(os.path.join(REPOSITORY, "ParaViewPlugin", "OMTParamResample.xml"),
                   remote=False, ns=globals())
    for name in ("RicciFlowCircleDomain", "OMTAreaPreserving", "ParameterizationResample"):
        if name not in globals():
            sys.exit(f"the plugin {path} does not provide the {name} filter")


def check_status(proxy, label):
    """Exits with the filter's one-line message when it failed."""
    proxy.UpdatePropertyInformation()
    status = proxy.GetProperty("StatusInfo").GetData()
    if status != 0:
        message = proxy.GetProperty("StatusMessageInfo").GetData()
        sys.exit(f"{label} failed (status {status}): {message}")


def diverging_rgba(values, valid, inside_disk):
    """Blue-white-red colours for values symmetric around 0 (clipped at the 98th
    percentile of |value| on the surface); holes grey, outside the disk transparent."""
    limit = np.percentile(np.abs(values[valid]), 98) if valid.any() else 1.0
    limit = limit if limit > 0 else 1.0
    t = np.clip(values / limit, -1.0, 1.0)
    blue = np.array([59, 76, 192], dtype=float)
    white = np.array([221, 221, 221], dtype=float)
    red = np.array([180, 4, 38], dtype=float)
    weight = np.abs(t)[:, None]
    rgb = np.where(t[:, None] < 0, white + (blue - white) * weight, white + (red - white) * weight)
    rgba = np.zeros((values.size, 4), dtype=np.uint8)
    rgba[:, :3] = np.round(rgb).astype(np.uint8)
    rgba[:, 3] = 255
    rgba[~valid & inside_disk] = (128, 128, 128, 255)
    rgba[~inside_disk] = (255, 255, 255, 0)
    return rgba, limit


def write_png(image, array_name, path):
    """Colours one point array of the flat map and writes it as a PNG."""
    point_data = image.GetPointData()
    values = numpy_support.vtk_to_numpy(point_data.GetArray(array_name)).astype(float)
    mask = numpy_support.vtk_to_numpy(point_data.GetArray("vtkValidPointMask")) == 1
    region = numpy_support.vtk_to_numpy(point_data.GetArray("PixelRegion"))
    rgba, limit = diverging_rgba(values, mask, region != 0)
    picture = vtkImageData()
    picture.SetDimensions(image.GetDimensions())
    colours = numpy_support.numpy_to_vtk(rgba, deep=True)
    colours.SetName("RGBA")
    picture.GetPointData().SetScalars(colours)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(picture)
    writer.Write()
    return limit


def main():
    arguments = parse_arguments()
    load_plugin(arguments.plugin)
    start = time.time()

    reader = XMLPolyDataReader(FileName=[arguments.mesh])
    # Mean curvature of the 3-D surface (point array Mean_Curvature).
    curvature = Curvature(Input=reader)
    curvature.CurvatureType = "Mean"
    # Conformal map onto a circle domain, then the area-preserving map.
    conformal = RicciFlowCircleDomain(Input=curvature)  # noqa: F821 (made by LoadPlugin)
    conformal.UpdatePipeline()
    check_status(conformal, "Ricci Flow Circle Domain")
    area = OMTAreaPreserving(Input=conformal)  # noqa: F821
    # Long colon segments compress one end of the conformal annulus strongly;
    # on this one the transport reaches ~3e-8 rather than the default 1e-8,
    # which is far below what a picture can show.
    area.Tolerance = 1e-7
    area.UpdatePipeline()
    check_status(area, "OMT Area Preserving")
    # The flat map: every point array resampled onto an image of the unit disk.
    flat = ParameterizationResample(Input=area)  # noqa: F821
    flat.Resolution = arguments.resolution
    flat.UpdatePipeline()
    check_status(flat, "Parameterization Resample")
    seconds = time.time() - start

    SaveData(arguments.output + ".vti", proxy=flat)
    image = servermanager.Fetch(flat)
    limit = write_png(image, "Mean_Curvature", arguments.output + ".png")

    field = image.GetFieldData()
    surface = field.GetArray("SurfacePixels").GetValue(0)
    uncovered = field.GetArray("UncoveredPixels").GetValue(0)
    print(f"{os.path.basename(arguments.mesh)}: {reader.GetDataInformation().GetNumberOfCells()} "
          f"triangles -> {arguments.resolution}^2 flat map in {seconds:.1f} s")
    print(f"  surface pixels {int(surface)}, hole/gap pixels {int(uncovered)} "
          f"({uncovered / (surface + uncovered):.1%} of the disk)")
    print(f"  mean curvature colour range +-{limit:.4g}")
    print(f"  wrote {arguments.output}.vti and {arguments.output}.png")


if __name__ == "__main__":
    main()
