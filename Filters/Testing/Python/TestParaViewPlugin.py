# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython loads the OMTParam plugin and creates and runs both filter proxies.

usage: pvpython TestParaViewPlugin.py PLUGIN.so DATA_DIR
"""
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, XMLPolyDataReader

plugin, data_dir = sys.argv[1:3]
failures = []
checks = 0


def check(condition, what):
    global checks
    checks += 1
    if not condition:
        failures.append(what)
        print("FAIL:", what)


LoadPlugin(plugin, remote=False, ns=globals())
check("RicciFlowCircleDomain" in globals(), "RicciFlowCircleDomain proxy after LoadPlugin")
check("OMTAreaPreserving" in globals(), "OMTAreaPreserving proxy after LoadPlugin")
check("ParameterizationResample" in globals(), "ParameterizationResample proxy after LoadPlugin")

reader = XMLPolyDataReader(FileName=[os.path.join(data_dir, "colon_tube.vtp")])
conformal = RicciFlowCircleDomain(Input=reader)  # noqa: F821 (made by LoadPlugin)
area = OMTAreaPreserving(Input=conformal)  # noqa: F821
# The proxies' defaults equal the C++ defaults.
check(conformal.Scheme == "Vertex scaling", f"Scheme default {conformal.Scheme}")
check(abs(conformal.CurvatureTolerance - 1e-9) < 1e-20, "CurvatureTolerance default")
check(conformal.ExteriorBoundary == -1, "ExteriorBoundary default")
check(abs(area.Tolerance - 1e-8) < 1e-20, "Tolerance default")
check(area.HoleAreaScale == 1.0, "HoleAreaScale default")
area.HoleScales = [2.0, 0.5]
area.UpdatePipeline()
info = area.GetDataInformation()
check(info.GetNumberOfPoints() == 3904, f"points {info.GetNumberOfPoints()}")
check(info.GetNumberOfCells() == 7680, f"cells {info.GetNumberOfCells()}")
check(area.GetPointDataInformation().GetArray("BoundaryLoop") is not None, "BoundaryLoop array")
check(area.GetProperty("StatusInfo") is not None, "status information property")
area.UpdatePropertyInformation()
check(area.GetProperty("StatusInfo").GetData() == 0, "status 0")
check(area.GetPointDataInformation().GetArray("TCoords") is not None, "TCoords array")
check(area.GetPointDataInformation().GetArray("ConformalTCoords") is not None, "ConformalTCoords")
check(area.GetCellDataInformation().GetArray("AreaDistortion") is not None, "AreaDistortion")

# The flat map of the result: an image of the disk.
flat = ParameterizationResample(Input=area)  # noqa: F821
flat.Resolution = 64
flat.UpdatePipeline()
check(flat.GetDataInformation().GetNumberOfPoints() == 64 * 64, "64^2 flat-map pixels")

# The menu category: both proxies are under Filters > Parameterization.
xml = servermanager.ProxyManager().SMProxyManager.GetProxyDefinitionManager()
for name in ("RicciFlowCircleDomain", "OMTAreaPreserving", "ParameterizationResample"):
    definition = xml.GetProxyDefinition("filters", name)
    hints = definition.FindNestedElementByName("Hints") if definition else None
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    check(menu is not None and menu.GetAttribute("category") == "Parameterization",
          f"{name} in the Parameterization menu")

print(f"{checks - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
