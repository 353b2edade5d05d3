# SPDX-License-Identifier: GPL-3.0-or-later
paraview_add_plugin(OMTParam
  VERSION "${PROJECT_VERSION}"
  MODULES OMTParam::Filters
  SERVER_MANAGER_XML OMTParamFilters.xml OMTParamResample.xml
  XML_DOCUMENTATION OFF)
