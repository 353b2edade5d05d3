# SPDX-License-Identifier: GPL-3.0-or-later
"""Show() colours the output of both filters by the cell array AreaDistortion.

usage: pvpython TestDefaultColoring.py PLUGIN.so MESH.vtp

The filters mark AreaDistortion as the active cell scalars of their output,
which is what ParaView colours by when a representation is first shown. Checks the representation's colour array and
that its colour map spans the data range (ParaView keeps one colour map per
array name: the range is checked for the first output shown, OMT Area
Preserving). Needs a display (the suite runs under xvfb-run).
"""
import os
import sys

from paraview.simple import CreateRenderView, LoadPlugin, Render, Show, XMLPolyDataReader

plugin, mesh = sys.argv[1:3]
failures = []


def check(condition, what):
    print(("ok: " if condition else "FAIL: ") + what, flush=True)
    if not condition:
        failures.append(what)


LoadPlugin(plugin, remote=False, ns=globals())
reader = XMLPolyDataReader(FileName=[mesh])
conformal = RicciFlowCircleDomain(Input=reader)  # noqa: F821 (made by LoadPlugin)
area = OMTAreaPreserving(Input=conformal)  # noqa: F821
view = CreateRenderView()
view.ViewSize = [200, 200]
for proxy, name in ((area, "OMT Area Preserving"), (conformal, "Ricci Flow Circle Domain")):
    display = Show(proxy, view)
    coloring = list(display.ColorArrayName)
    check(coloring == ["CELLS", "AreaDistortion"],
          f"{name}: Show() colours by {coloring} (expected CELLS AreaDistortion)")
    scalars = proxy.GetCellDataInformation().GetArray("AreaDistortion")
    check(scalars is not None, f"{name}: AreaDistortion cell array")
    if proxy is conformal:
        continue
    if scalars is not None and display.LookupTable is not None:
        low, high = scalars.GetRange(0)
        points = display.LookupTable.RGBPoints
        check(abs(points[0] - low) <= 1e-9 * max(1.0, abs(low)) and
              abs(points[-4] - high) <= 1e-9 * max(1.0, abs(high)) and low < high,
              f"{name}: colour map spans the AreaDistortion range [{low:.6g}, {high:.6g}] "
              f"(map [{points[0]:.6g}, {points[-4]:.6g}])")
    else:
        check(False, f"{name}: a lookup table for the colouring")
Render(view)
print(f"{len(failures)} failed")
# pvpython 5.11 on Mesa/Xvfb can raise a GLXBadContext X error while it tears
# the render view down at exit (see TestParaViewImages.py): skip teardown.
sys.stdout.flush()
sys.stderr.flush()
os._exit(1 if failures else 0)
