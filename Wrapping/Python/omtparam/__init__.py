# SPDX-License-Identifier: GPL-3.0-or-later
"""OMTParam: area-preserving parameterization of poly-annulus surfaces.

The VTK filters ``vtkRicciFlowCircleDomain`` (conformal map onto a circle
domain by discrete surface Ricci flow) and ``vtkOMTAreaPreserving`` (area
correction by semi-discrete optimal mass transport on the unit disk), usable
in any VTK pipeline::

    import omtparam
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    reader = vtkXMLPolyDataReader(file_name="colon.vtp")
    conformal = omtparam.vtkRicciFlowCircleDomain()
    conformal.SetInputConnection(reader.GetOutputPort())
"""

# The VTK modules the wrapped classes derive from must be loaded first.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .OMTParamFilters import *  # noqa: F401,F403

__version__ = "0.1.0"
