# SPDX-License-Identifier: GPL-3.0-or-later
# The OMTParam VTK module: thin adapters over the algorithm core in Core/.
set(classes
  vtkParameterizationFilter
  vtkRicciFlowCircleDomain
  vtkOMTAreaPreserving
  vtkNumberedCheckerboardSource
  vtkParameterizationResample)

vtk_module_add_module(OMTParam::Filters
  CLASSES ${classes}
  SOURCES vtkParameterizationInput.cxx
  PRIVATE_HEADERS vtkParameterizationInput.h)
# The core (and with it Eigen and CGAL) stays a private dependency.
vtk_module_link(OMTParam::Filters PRIVATE OMTParamCore)
