# SPDX-License-Identifier: GPL-3.0-or-later
# Surface file reading and writing, shared by the tool, the tests and the benchmarks.
add_library(OMTParamIO STATIC MeshFileIO.cxx ProcessMemory.cxx Screenshot.cxx)
target_include_directories(OMTParamIO PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(OMTParamIO PUBLIC
  OMTParamCore OMTParam::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeometry
  VTK::IOXML VTK::IOLegacy VTK::IOPLY VTK::IOGeometry)
set(omtparam_rendering_modules)
foreach(module RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
    RenderingContext2D RenderingContextOpenGL2 ChartsCore InteractionStyle IOImage)
  if(TARGET VTK::${module})
    list(APPEND omtparam_rendering_modules VTK::${module})
  endif()
endforeach()
if(TARGET VTK::RenderingOpenGL2 AND TARGET VTK::IOImage)
  target_link_libraries(OMTParamIO PUBLIC ${omtparam_rendering_modules})
  target_compile_definitions(OMTParamIO PRIVATE OMTPARAM_HAVE_RENDERING=1)
  # The object factories (OpenGL, FreeType text) register where the rendering code is.
  vtk_module_autoinit(TARGETS OMTParamIO MODULES ${omtparam_rendering_modules})
endif()

# The command-line tool: omtparam INPUT [-o OUT.vtp] [--report R.json] ...
add_executable(omtparam omtparam.cxx)
target_link_libraries(omtparam PRIVATE OMTParam::Filters OMTParamIO)
install(TARGETS omtparam RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
