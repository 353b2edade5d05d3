# SPDX-License-Identifier: GPL-3.0-or-later
# The VTK side of the build: the VTK module, its Python wrapping, the ParaView
# plugin (when built against ParaView) and the command-line tool.
include(GNUInstallDirs)

if(OMTPARAM_USE_PARAVIEW)
  # Without COMPONENTS ParaView's config demands Qt5 (Debian pitfall).
  find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager)
endif()
# ParaView bundles its VTK; this finds that one when ParaView was found first.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersGeometry
  IOXML IOLegacy IOPLY IOGeometry ParallelCore
  OPTIONAL_COMPONENTS
  Python WrappingPythonCore RenderingCore RenderingOpenGL2 RenderingFreeType
  RenderingAnnotation RenderingContext2D RenderingContextOpenGL2
  InteractionStyle IOImage ChartsCore ViewsContext2D TestingRendering)
message(STATUS "OMTParam: VTK ${VTK_VERSION}${ParaView_VERSION_STRING}")

# RPATHs so that the plugin, the Python module and the CLI find libOMTParamFilters
# both in the build tree and after `cmake --install`.
set(CMAKE_INSTALL_RPATH
  "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../..;$ORIGIN/../../..")

set(omtparam_python_destination "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")

# The module is a shared library so that the plugin, Python and the tool share one copy.
set(BUILD_SHARED_LIBS ON)
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES OMTParam::Filters
  PROVIDES_MODULES omtparam_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${omtparam_modules}
  INSTALL_EXPORT OMTParam
  PACKAGE OMTParam
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/omtparam"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/omtparam"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  VERSION "${PROJECT_VERSION}"
  SOVERSION 0)

set(OMTPARAM_PYTHON_BUILD_DIR "")
if(TARGET VTK::WrappingPythonCore AND NOT OMTPARAM_SANITIZE)
  vtk_module_wrap_python(
    MODULES ${omtparam_modules}
    PYTHON_PACKAGE omtparam
    MODULE_DESTINATION "${omtparam_python_destination}"
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/omtparam"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    INSTALL_EXPORT OMTParamPython
    INSTALL_HEADERS OFF
    TARGET OMTParam::Python
    BUILD_STATIC OFF)
  set(OMTPARAM_PYTHON_BUILD_DIR "${CMAKE_BINARY_DIR}/${omtparam_python_destination}")
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Wrapping/Python/omtparam/__init__.py"
    "${OMTPARAM_PYTHON_BUILD_DIR}/omtparam/__init__.py" COPYONLY)
  install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/Wrapping/Python/omtparam/__init__.py"
    DESTINATION "${omtparam_python_destination}/omtparam")
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Wrapping/Python/omtparam/paraview_helpers.py"
    "${OMTPARAM_PYTHON_BUILD_DIR}/omtparam/paraview_helpers.py" COPYONLY)
  install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/Wrapping/Python/omtparam/paraview_helpers.py"
    DESTINATION "${omtparam_python_destination}/omtparam")
endif()

if(OMTPARAM_USE_PARAVIEW AND NOT OMTPARAM_SANITIZE)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPlugin/paraview.plugin"
    PROVIDES_PLUGINS omtparam_plugins
    ENABLE_BY_DEFAULT ON
    HIDE_PLUGINS_FROM_CACHE ON)
  paraview_plugin_build(
    PLUGINS ${omtparam_plugins}
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-plugins"
    TARGET OMTParam::Plugins
    INSTALL_EXPORT OMTParamPlugins
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/omtparam"
    ADD_INSTALL_RPATHS ON
    DISABLE_XML_DOCUMENTATION ON)
  set(OMTPARAM_PLUGIN_BUILD_DIR "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-plugins/OMTParam")
endif()

add_subdirectory(Applications)
add_subdirectory(Data)
if(BUILD_TESTING)
  add_subdirectory(Filters/Testing)
  if(NOT OMTPARAM_SANITIZE) # the sanitizer build runs tests, not benchmarks
    add_subdirectory(Testing/Benchmarks)
  endif()
  add_subdirectory(Testing/Fuzz)
endif()
