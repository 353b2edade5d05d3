# SPDX-License-Identifier: GPL-3.0-or-later
"""Client side of the client-server test: connect to pvserver, load the plugin
on the server, run both filters there and check the fetched result.

usage: pvpython ClientServerScript.py PORT PLUGIN.so MESH.vtp [SERVER_RANKS]

The fetched map must be the one a serial run of the same filters in this
process gives (the omtparam Python package: PYTHONPATH must hold the build's
dist-packages): same field statistics and TCoords to 1e-9, and sane on its own
(AreaRatioStd < 0.1, no inverted face, TCoords in the unit disk).
"""
import math
import sys

import omtparam
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from paraview import servermanager
from paraview.simple import Connect, Disconnect, LoadPlugin, XMLPolyDataReader

port, plugin, mesh = int(sys.argv[1]), sys.argv[2], sys.argv[3]
server_ranks = int(sys.argv[4]) if len(sys.argv) > 4 else 1
failures = []
checks = 0


def check(condition, what):
    global checks
    checks += 1
    print(("ok: " if condition else "FAIL: ") + what, flush=True)
    if not condition:
        failures.append(what)


connection = Connect("localhost", port)
check(connection is not None and servermanager.ActiveConnection.IsRemote(),
      f"connected to a remote server on port {port}")
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
check(ranks == server_ranks, f"the server has {ranks} rank(s), expected {server_ranks}")
# The VTK classes live on the server; the proxy definitions reach the client.
LoadPlugin(plugin, remote=True, ns=globals())
check("OMTAreaPreserving" in globals(), "OMTAreaPreserving proxy after LoadPlugin(remote=True)")

reader = XMLPolyDataReader(FileName=[mesh])
conformal = RicciFlowCircleDomain(Input=reader)  # noqa: F821 (made by LoadPlugin)
area = OMTAreaPreserving(Input=conformal)  # noqa: F821
area.UpdatePipeline()
area.UpdatePropertyInformation()
conformal.UpdatePropertyInformation()
check(conformal.GetProperty("StatusInfo").GetData() == 0, "Ricci flow status 0 on the server")
check(area.GetProperty("StatusInfo").GetData() == 0,
      "OMT status 0 on the server: " + area.GetProperty("StatusMessageInfo").GetData())

result = servermanager.Fetch(area)
points = result.GetNumberOfPoints()
check(points > 0 and result.GetNumberOfCells() > 0,
      f"fetched {points} points, {result.GetNumberOfCells()} cells")
source = servermanager.Fetch(reader)
check(points == source.GetNumberOfPoints(), "as many points as the input")


def field(name):
    array = result.GetFieldData().GetArray(name)
    return array.GetValue(0) if array is not None and array.GetNumberOfTuples() else None


std, inverted = field("AreaRatioStd"), field("InvertedFaces")
check(std is not None and std < 0.1, f"AreaRatioStd {std} < 0.1")
check(inverted == 0, f"InvertedFaces {inverted} == 0")
tcoords = result.GetPointData().GetTCoords()
check(tcoords is not None and tcoords.GetNumberOfComponents() == 2, "active 2-D TCoords")
if tcoords is not None:
    radius = max(math.hypot(*tcoords.GetTuple2(i)) for i in range(points))
    check(radius <= 1.0 + 1e-9, f"TCoords inside the unit disk (max radius {radius:.12f})")
distortion = result.GetCellData().GetArray("AreaDistortion")
check(distortion is not None and distortion.GetNumberOfTuples() == result.GetNumberOfCells(),
      "AreaDistortion per cell")

# The same filters, serial and in this process.
local_reader = vtkXMLPolyDataReader()
local_reader.SetFileName(mesh)
local_conformal = omtparam.vtkRicciFlowCircleDomain()
local_conformal.SetInputConnection(local_reader.GetOutputPort())
local_area = omtparam.vtkOMTAreaPreserving()
local_area.SetInputConnection(local_conformal.GetOutputPort())
local_area.Update()
serial = local_area.GetOutput()
check(local_area.GetStatus() == 0 and serial.GetNumberOfPoints() == points,
      "the serial run in the client maps the same points")
for name in ("AreaRatioStd", "AreaRatioMax", "InvertedFaces", "OMTIterations"):
    theirs = serial.GetFieldData().GetArray(name)
    b = theirs.GetValue(0) if theirs is not None else None
    a = field(name)
    check(a is not None and b is not None and abs(a - b) <= 1e-9 * max(1.0, abs(b)),
          f"{name} {a} equals the serial {b}")
serial_tcoords = serial.GetPointData().GetTCoords()
if tcoords is not None and serial_tcoords is not None and serial.GetNumberOfPoints() == points:
    worst = max(math.hypot(tcoords.GetTuple2(i)[0] - serial_tcoords.GetTuple2(i)[0],
                           tcoords.GetTuple2(i)[1] - serial_tcoords.GetTuple2(i)[1])
                for i in range(points))
    check(worst <= 1e-9, f"TCoords equal the serial map (largest difference {worst:.3e})")

Disconnect()
print(f"{checks - len(failures)} passed, {len(failures)} failed", flush=True)
sys.exit(1 if failures else 0)
