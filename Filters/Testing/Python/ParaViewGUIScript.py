# SPDX-License-Identifier: GPL-3.0-or-later
"""Run by the real `paraview` GUI (paraview --script=THIS --exit) in the GUI smoke test.

The OMTParam plugin must have been loaded at start-up through PV_PLUGIN_PATH
(this script does not load it). Reads $OMTPARAM_GUI_MESH, applies Ricci Flow
Circle Domain and OMT Area Preserving, shows the surface textured with the
numbered checkerboard (omtparam.paraview_helpers) beside the area-preserving
disk coloured by AreaDistortion, and saves the layout as
$OMTPARAM_GUI_SCREENSHOT (640 x 480). Any failure leaves no screenshot.
"""
import os

import paraview.simple as simple

for name in ("RicciFlowCircleDomain", "OMTAreaPreserving", "ParameterizationResample"):
    if not hasattr(simple, name):
        raise RuntimeError(f"the {name} filter is missing: PV_PLUGIN_PATH did not load OMTParam")

from omtparam import paraview_helpers as omt  # noqa: E402

mesh = os.environ["OMTPARAM_GUI_MESH"]
screenshot = os.environ["OMTPARAM_GUI_SCREENSHOT"]

reader = simple.XMLPolyDataReader(FileName=[mesh])
conformal = simple.RicciFlowCircleDomain(Input=reader)
mapped = simple.OMTAreaPreserving(Input=conformal)
mapped.UpdatePipeline()
mapped.UpdatePropertyInformation()
status = mapped.GetProperty("StatusInfo").GetData()
if status != 0:
    raise RuntimeError("OMT Area Preserving failed: " + mapped.GetProperty("StatusMessageInfo").GetData())

layout = simple.GetLayout()
surface_view = simple.GetActiveViewOrCreate("RenderView")
surface_view.OrientationAxesVisibility = 0
omt.apply_checkerboard(mapped, surface_view)
surface_view.ResetCamera(False)
layout.SplitHorizontal(0, 0.5)
disk_view = simple.CreateView("RenderView")
simple.AssignViewToLayout(view=disk_view, layout=layout, hint=2)
disk_view.OrientationAxesVisibility = 0
omt.show_disk(mapped, disk_view, texture=False, color_by="AreaDistortion")
simple.Render(surface_view)
simple.Render(disk_view)
simple.SaveScreenshot(screenshot, layout, ImageResolution=[640, 480])
print("OMTParam GUI smoke test: wrote", screenshot, flush=True)
