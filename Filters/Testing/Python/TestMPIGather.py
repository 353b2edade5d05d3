# SPDX-License-Identifier: GPL-3.0-or-later
"""The OMTParam filters on a surface split across MPI ranks.

usage: mpiexec -n 2 pvbatch --symmetric TestMPIGather.py PLUGIN.so MESH.vtp [--global-ids]
           [--shared-cells] [--bad BAD_MESH.vtp]

Every rank runs this script. The mesh is read, split across the ranks by
RedistributeDataSet and mapped by Ricci Flow Circle Domain and OMT Area
Preserving. Each rank checks that it holds a non-empty part, that it got its
own points and cells back, and that the gathered solve equals a serial run of
the same filters (plain VTK pipeline, one piece): same field statistics, TCoords
of the same points to 1e-6 and AreaDistortion of the same cells and the statistics to 1e-5. The exit code
of every rank is the verdict of all ranks.

Without --global-ids the pieces carry no ids and the filters merge the shared
points by their coordinates; with it GenerateGlobalIds numbers points and cells
(on rank 0, which reads the whole file, in the file's order) before the split,
the filters merge and order by these ids and the gathered surface is the
serial one, point for point (up to the solver's rounding). With --shared-cells
RedistributeDataSet gives the cells on the cut to every rank they touch: the
filters must merge those copies (else the gathered surface has duplicate faces)
and every copy gets the values of its cell.

With --bad, a mesh the filters reject is split the same way afterwards: every
rank must report the same failure status and message and produce an empty
output (and no rank may hang in a collective call).
"""
import math
import sys

from paraview.simple import (ExtractSurface, GenerateGlobalIds, LoadPlugin,
                             RedistributeDataSet, XMLPolyDataReader)
from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController

import omtparam

plugin, mesh = sys.argv[1:3]
global_ids = "--global-ids" in sys.argv[3:]
shared_cells = "--shared-cells" in sys.argv[3:]
bad_mesh = sys.argv[sys.argv.index("--bad") + 1] if "--bad" in sys.argv else None
controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
failures = []
checks = 0
# TCoords: the gathered surface numbers its points in another order than the
# serial one, so sums run in another order, and the refinement's held steps
# (AlgorithmNotes-OMT.md) amplify that rounding; measured up to 9.4e-8.
TCOORDS_TOLERANCE = 1e-6
CELL_TOLERANCE = 1e-5  # AreaDistortion: a ratio of small areas (measured 1.5e-6)
# Statistics (relative): the largest area ratio is one cell's AreaDistortion,
# so the same tolerance (measured 1.2e-6 on AreaRatioMax, 4e-7 on the std).
TOLERANCE = CELL_TOLERANCE
STATISTICS = ["AreaRatioMean", "AreaRatioStd", "AreaRatioMax", "InvertedFaces",
              "OMTIterations", "OMTMaxRelativeAreaError", "RicciFlowIterations",
              "RicciFlowCurvatureError"]


def check(condition, what):
    global checks
    checks += 1
    if not condition:
        failures.append(what)
        print(f"rank {rank} FAIL: {what}", flush=True)


def total(value):
    """Sum of `value` over all ranks."""
    send, receive = vtkIntArray(), vtkIntArray()
    send.InsertNextValue(int(value))
    receive.SetNumberOfValues(1)
    controller.AllReduce(send, receive, vtkCommunicator.SUM_OP)
    return receive.GetValue(0)


check(ranks >= 2, f"{ranks} MPI ranks (run under mpiexec -n 2 pvbatch --symmetric)")
LoadPlugin(plugin, remote=False, ns=globals())

# The split: the reader gives rank 0 the whole file; RedistributeDataSet
# spreads the cells over the ranks; ExtractSurface makes them triangles again.
reader = XMLPolyDataReader(FileName=[mesh])
source = GenerateGlobalIds(Input=reader) if global_ids else reader
redistributed = RedistributeDataSet(Input=source)
if shared_cells:
    redistributed.BoundaryMode = "Assign to all regions"
split = ExtractSurface(Input=redistributed)
conformal = RicciFlowCircleDomain(Input=split)  # noqa: F821 (made by LoadPlugin)
area = OMTAreaPreserving(Input=conformal)  # noqa: F821
area.UpdatePipeline()
piece = split.GetClientSideObject().GetOutputDataObject(0)
local = area.GetClientSideObject().GetOutputDataObject(0)
print(f"rank {rank}: {piece.GetNumberOfCells()} cells, {piece.GetNumberOfPoints()} points in, "
      f"{local.GetNumberOfCells()} cells, {local.GetNumberOfPoints()} points out", flush=True)
check(piece.GetNumberOfCells() > 0, "this rank holds a non-empty part of the surface")
check(local.GetNumberOfPoints() == piece.GetNumberOfPoints(), "own points back")
check(local.GetNumberOfCells() == piece.GetNumberOfCells(), "own cells back")
check((piece.GetPointData().GetGlobalIds() is not None) == global_ids,
      "point GlobalIds " + ("present" if global_ids else "absent"))
for i in range(min(local.GetNumberOfPoints(), piece.GetNumberOfPoints())):
    if local.GetPoint(i) != piece.GetPoint(i):
        check(False, f"point {i} moved")
        break
for c in range(min(local.GetNumberOfCells(), piece.GetNumberOfCells())):
    mine, given = local.GetCell(c).GetPointIds(), piece.GetCell(c).GetPointIds()
    if [mine.GetId(k) for k in range(mine.GetNumberOfIds())] != \
            [given.GetId(k) for k in range(given.GetNumberOfIds())]:
        check(False, f"cell {c} is not this rank's cell {c}")
        break

# The serial run of the same filters on the whole mesh.
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402

serial_reader = vtkXMLPolyDataReader()
serial_reader.SetFileName(mesh)
serial_conformal = omtparam.vtkRicciFlowCircleDomain()
serial_conformal.SetInputConnection(serial_reader.GetOutputPort())
serial_area = omtparam.vtkOMTAreaPreserving()
serial_area.SetInputConnection(serial_conformal.GetOutputPort())
serial_area.Update()
serial = serial_area.GetOutput()
check(serial_area.GetStatus() == 0, "serial run succeeds")
total_cells = total(local.GetNumberOfCells())
if shared_cells:
    check(total_cells > serial.GetNumberOfCells(),
          f"the ranks share cells ({total_cells} in all, {serial.GetNumberOfCells()} in the mesh)")
else:
    check(total_cells == serial.GetNumberOfCells(),
          f"the ranks' cells ({total_cells}) are the mesh's ({serial.GetNumberOfCells()})")

# Field statistics of the global solve on every rank.
for name in STATISTICS:
    mine, theirs = local.GetFieldData().GetArray(name), serial.GetFieldData().GetArray(name)
    check(theirs is not None, f"serial field {name}")
    check(mine is not None, f"field {name} on this rank")
    if mine is not None and theirs is not None:
        a, b = mine.GetTuple1(0), theirs.GetTuple1(0)
        check(abs(a - b) <= TOLERANCE * max(1.0, abs(b)), f"{name}: {a!r} vs serial {b!r}")

# Point and cell arrays of the same points and cells.
serial_index = {serial.GetPoint(i): i for i in range(serial.GetNumberOfPoints())}
tcoords, serial_tcoords = local.GetPointData().GetTCoords(), serial.GetPointData().GetTCoords()
check(tcoords is not None and tcoords.GetName() == "TCoords", "active TCoords on this rank")
worst = 0.0
matched = [serial_index.get(local.GetPoint(i), -1) for i in range(local.GetNumberOfPoints())]
check(all(j >= 0 for j in matched), "every point of this rank is a point of the mesh")
if tcoords is not None:
    for i, j in enumerate(matched):
        if j >= 0:
            a, b = tcoords.GetTuple2(i), serial_tcoords.GetTuple2(j)
            worst = max(worst, math.hypot(a[0] - b[0], a[1] - b[1]))
check(worst <= TCOORDS_TOLERANCE, f"TCoords equal the serial map (largest difference {worst:.3e})")
serial_cells = {}
for c in range(serial.GetNumberOfCells()):
    ids = serial.GetCell(c).GetPointIds()
    serial_cells[tuple(sorted(ids.GetId(k) for k in range(3)))] = c
distortion = local.GetCellData().GetArray("AreaDistortion")
scalars = local.GetCellData().GetScalars()
check(scalars is not None and scalars.GetName() == "AreaDistortion",
      "AreaDistortion stays the active cell scalars (ParaView colours by it)")
serial_distortion = serial.GetCellData().GetArray("AreaDistortion")
check(distortion is not None, "AreaDistortion on this rank")
worst_cell = 0.0
for c in range(local.GetNumberOfCells() if distortion is not None else 0):
    ids = local.GetCell(c).GetPointIds()
    key = tuple(sorted(matched[ids.GetId(k)] for k in range(3)))
    s = serial_cells.get(key)
    if s is None:
        check(False, f"cell {c} of this rank is no cell of the mesh")
        break
    worst_cell = max(worst_cell, abs(distortion.GetValue(c) - serial_distortion.GetValue(s)))
check(worst_cell <= CELL_TOLERANCE, f"AreaDistortion equals the serial one ({worst_cell:.3e})")
print(f"rank {rank}: TCoords difference {worst:.3e}, AreaDistortion difference "
      f"{worst_cell:.3e}", flush=True)

if bad_mesh:
    bad_reader = XMLPolyDataReader(FileName=[bad_mesh])
    bad_split = ExtractSurface(Input=RedistributeDataSet(Input=bad_reader))
    bad_area = OMTAreaPreserving(Input=bad_split)  # noqa: F821
    bad_area.UpdatePipeline()
    bad_area.UpdatePropertyInformation()
    status = bad_area.GetProperty("StatusInfo").GetData()
    message = bad_area.GetProperty("StatusMessageInfo").GetData()
    bad_piece = bad_split.GetClientSideObject().GetOutputDataObject(0)
    bad_output = bad_area.GetClientSideObject().GetOutputDataObject(0)
    print(f"rank {rank}: bad mesh piece of {bad_piece.GetNumberOfCells()} cells: status "
          f"{status}, {message!r}", flush=True)
    check(status != 0 and message != "", "the bad mesh fails on this rank with a message")
    check(bad_output.GetNumberOfPoints() == 0 and bad_output.GetNumberOfCells() == 0,
          "empty output for the bad mesh")
    check(total(status) == ranks * status, "the same failure status on every rank")
    check(total(len(message)) == ranks * len(message), "the same message on every rank")

failed = total(len(failures))
print(f"rank {rank}: {checks - len(failures)} passed, {len(failures)} failed here, "
      f"{failed} on all ranks", flush=True)
# A plain exit would skip MPI_Finalize (and make mpiexec fail): leave the
# script normally on success.
if failed:
    sys.exit(1)
