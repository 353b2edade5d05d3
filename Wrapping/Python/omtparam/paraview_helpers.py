# SPDX-License-Identifier: GPL-3.0-or-later
"""ParaView helpers for OMTParam: the numbered checkerboard and the disk view in one call.

For pvpython and the Python shell of the ParaView GUI (with the OMTParam plugin
loaded and the build's or install's ``dist-packages`` on ``PYTHONPATH``)::

    from paraview.simple import *
    from omtparam import paraview_helpers as omt
    LoadPlugin(".../OMTParam.so", remote=False, ns=globals())
    area = OMTAreaPreserving(Input=RicciFlowCircleDomain(Input=XMLPolyDataReader(FileName=[...])))
    surface = omt.apply_checkerboard(area)             # the 3-D surface, textured through the map
    disk = omt.show_disk(area, CreateRenderView())     # the flat map in the unit disk, textured

OMTParam's maps lie in the unit disk [-1, 1]^2 (point array ``TCoords``) while
a texture image covers [0, 1]^2, and ParaView 5.11 has no texture transform on
its representations. ``apply_checkerboard`` therefore puts a Programmable
Filter after the proxy that writes ``TCoords01 = (TCoords + 1) / 2`` as the active texture
coordinates, shows that filter instead of the proxy and gives it the
checkerboard of ``vtkNumberedCheckerboardSource`` (written once as a PNG into a
cache folder). ``show_disk`` puts a Calculator that moves every point to
(u, v, 0) and textures that. Every other array is passed through, so the
results can still be coloured by ``AreaDistortion``.

This module imports neither ParaView nor VTK at import time: the functions
import what they need (paraview.simple; the VTK module only to draw the PNG the
first time). The package's ``__init__`` does load the wrapped VTK module, which
is cheap and needs no display.
"""
import os
import tempfile

__all__ = [
    "TEXTURE_ARRAY",
    "apply_checkerboard",
    "checkerboard_png",
    "checkerboard_texture",
    "flatten",
    "set_disk_camera",
    "show_disk",
    "unit_square_tcoords",
]

#: Name of the [0, 1]^2 texture-coordinate array made by :func:`unit_square_tcoords`.
TEXTURE_ARRAY = "TCoords01"

# Texture proxies already made in this session, by PNG path.
_textures = {}


def _cache_directory():
    """Folder for the generated checkerboard PNGs: $OMTPARAM_CACHE_DIR, else a
    per-user folder in the temporary directory."""
    directory = os.environ.get("OMTPARAM_CACHE_DIR")
    if not directory:
        user = str(os.getuid()) if hasattr(os, "getuid") else os.environ.get("USERNAME", "user")
        directory = os.path.join(tempfile.gettempdir(), "omtparam-" + user)
    os.makedirs(directory, exist_ok=True)
    return directory


def checkerboard_png(squares=8, square_size=64, numbers=True, directory=None):
    """Path of a PNG of the numbered checkerboard (``squares`` x ``squares``
    squares of ``square_size`` pixels), written by vtkNumberedCheckerboardSource
    on first use and reused afterwards. The image is the same on every machine."""
    squares = int(squares)
    square_size = int(square_size)
    if not 1 <= squares <= 64:
        raise ValueError(f"squares must be in 1..64, got {squares}")
    if not 8 <= square_size <= 1024:
        raise ValueError(f"square_size must be in 8..1024, got {square_size}")
    directory = directory or _cache_directory()
    name = f"checkerboard_{squares}x{squares}_{square_size}px{'' if numbers else '_plain'}.png"
    path = os.path.join(directory, name)
    if os.path.isfile(path):
        return path
    try:
        from omtparam import vtkNumberedCheckerboardSource
    except ImportError as error:  # pragma: no cover - depends on the environment
        raise ImportError(
            "the OMTParam VTK module is needed to draw the checkerboard: put the build's or the "
            "install's lib/python3/dist-packages on PYTHONPATH (" + str(error) + ")") from error
    from vtkmodules.vtkIOImage import vtkPNGWriter

    source = vtkNumberedCheckerboardSource()
    source.SetNumberOfSquares(squares)
    source.SetSquareSize(square_size)
    source.SetDrawNumbers(bool(numbers))
    writer = vtkPNGWriter()
    # Written under a unique name and renamed, so that concurrent runs never
    # read a half-written file.
    handle, scratch = tempfile.mkstemp(suffix=".png", dir=directory)
    os.close(handle)
    writer.SetFileName(scratch)
    writer.SetInputConnection(source.GetOutputPort())
    writer.Write()
    if writer.GetErrorCode() != 0 or os.path.getsize(scratch) == 0:
        os.remove(scratch)
        raise RuntimeError(f"could not write the checkerboard PNG in {directory}")
    os.chmod(scratch, 0o644)
    os.replace(scratch, path)
    return path


def checkerboard_texture(squares=8, square_size=64, numbers=True):
    """A ParaView texture proxy of the numbered checkerboard (one per image)."""
    from paraview.simple import CreateTexture

    path = checkerboard_png(squares, square_size, numbers)
    texture = _textures.get(path)
    if texture is None:
        texture = CreateTexture(path)
        _textures[path] = texture
    return texture


def _representation(proxy, view):
    """The existing representation of proxy in view, or None (never creates one)."""
    from paraview import servermanager

    return servermanager.GetRepresentation(proxy, view)


_UNIT_SQUARE_SCRIPT = """
import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
source = self.GetInputDataObject(0, 0)
target = self.GetOutputDataObject(0)
target.ShallowCopy(source)
uv = source.GetPointData().GetArray({tcoords!r})
if uv is None:
    raise RuntimeError("no point array {tcoords} (the map in the unit disk)")
uv = vtk_to_numpy(uv).reshape(source.GetNumberOfPoints(), -1)[:, :2]
result = numpy_to_vtk(numpy.ascontiguousarray(uv * 0.5 + 0.5, dtype=numpy.float32), deep=1)
result.SetName({result!r})
target.GetPointData().AddArray(result)
target.GetPointData().SetTCoords(result)
"""


def unit_square_tcoords(proxy, tcoords="TCoords", result=TEXTURE_ARRAY):
    """Programmable filter after ``proxy`` whose active texture coordinates
    ``result`` (two components) are the map ``tcoords`` moved from the unit
    disk [-1, 1]^2 into [0, 1]^2. (A Calculator cannot do this: its result has
    three components, and ParaView 5.11 does not texture with those.)"""
    from paraview.simple import ProgrammableFilter

    texture_coordinates = ProgrammableFilter(Input=proxy)
    texture_coordinates.OutputDataSetType = "Same as Input"
    texture_coordinates.Script = _UNIT_SQUARE_SCRIPT.format(tcoords=tcoords, result=result)
    return texture_coordinates


def flatten(proxy, tcoords="TCoords"):
    """Calculator after ``proxy`` that moves every point to its place (u, v, 0)
    in the disk; the arrays (TCoords, AreaDistortion, ...) are kept."""
    from paraview.simple import Calculator

    calculator = Calculator(Input=proxy)
    calculator.AttributeType = "Point Data"
    calculator.CoordinateResults = 1
    calculator.Function = f"{tcoords}_X*iHat+{tcoords}_Y*jHat"
    return calculator


def apply_checkerboard(proxy, view=None, squares=8, tcoords="TCoords", square_size=64,
                       numbers=True, hide_input=True):
    """Shows ``proxy`` textured with the numbered checkerboard through its map.

    ``proxy`` is any pipeline object whose points carry the map ``tcoords`` in
    the unit disk (the output of OMT Area Preserving or Ricci Flow Circle
    Domain, also with Output Flattened). Adds a Programmable Filter that makes the
    [0, 1]^2 texture coordinates, shows it in ``view`` (the active render view
    when None) with the checkerboard texture, no colour array and white
    surface colour, and hides ``proxy`` in that view. Returns the
    filter's representation (its ``Input`` is the filter).
    """
    from paraview.simple import GetActiveViewOrCreate, Hide, Show

    if view is None:
        view = GetActiveViewOrCreate("RenderView")
    textured = unit_square_tcoords(proxy, tcoords)
    if hide_input and _representation(proxy, view) is not None:
        Hide(proxy, view)
    display = Show(textured, view)
    display.SetRepresentationType("Surface")
    display.ColorArrayName = ["POINTS", ""]
    display.DiffuseColor = [1.0, 1.0, 1.0]
    display.AmbientColor = [1.0, 1.0, 1.0]
    display.Texture = checkerboard_texture(squares, square_size, numbers)
    display.InterpolateTextures = 1
    return display


def set_disk_camera(view, margin=1.05):
    """Looks straight down on the unit disk (parallel projection, +y up)."""
    view.InteractionMode = "2D"
    view.CameraPosition = [0.0, 0.0, 5.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = margin


def show_disk(proxy, view=None, squares=8, tcoords="TCoords", texture=True, color_by=None,
              hide_input=True):
    """Shows the flat map of ``proxy`` in ``view``: every point at (u, v, 0) in
    the unit disk, looked at from above.

    With ``texture`` (default) the disk carries the same numbered checkerboard
    as :func:`apply_checkerboard`, so a square on the 3-D surface is found in
    the disk by its number. With ``texture=False`` the disk is coloured by the
    cell array ``color_by`` (e.g. "AreaDistortion") or plain. Returns the
    representation of the flattening Calculator.
    """
    from paraview.simple import ColorBy, GetActiveViewOrCreate, Hide, Show

    if view is None:
        view = GetActiveViewOrCreate("RenderView")
    if hide_input and _representation(proxy, view) is not None:
        Hide(proxy, view)
    flat = flatten(proxy, tcoords)
    if texture:
        display = apply_checkerboard(flat, view, squares, tcoords)
    else:
        display = Show(flat, view)
        display.SetRepresentationType("Surface")
        if color_by:
            ColorBy(display, ("CELLS", color_by))
            display.RescaleTransferFunctionToDataRange(True, False)
        else:
            display.ColorArrayName = ["POINTS", ""]
    set_disk_camera(view)
    return display
