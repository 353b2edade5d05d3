# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmarks (programs, not tests): run by hand, results recorded in
# Documentation/benchmarks/. Needs the VTK side for reading the real meshes.
add_executable(BenchmarkParameterization BenchmarkParameterization.cxx)
# vtkParameterizationInput.h is a private header of the VTK module.
target_include_directories(BenchmarkParameterization PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
target_link_libraries(BenchmarkParameterization PRIVATE
  OMTParam::Filters OMTParamIO OMTParamCore Eigen3::Eigen CGAL::CGAL)
# CGAL's parameterizers use Eigen's sparse solvers only when told Eigen is there.
target_compile_definitions(BenchmarkParameterization PRIVATE CGAL_EIGEN3_ENABLED)
# Loop subdivision (scaling mode) and the histogram charts (--figures).
find_package(VTK REQUIRED COMPONENTS
  FiltersModeling ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2
  RenderingCore RenderingOpenGL2 RenderingFreeType IOImage)
set(omtparam_benchmark_vtk_modules
  VTK::FiltersModeling VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContext2D
  VTK::RenderingContextOpenGL2 VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::IOImage)
target_link_libraries(BenchmarkParameterization PRIVATE ${omtparam_benchmark_vtk_modules})
# The OpenGL and FreeType object factories register where the rendering code is.
vtk_module_autoinit(TARGETS BenchmarkParameterization MODULES ${omtparam_benchmark_vtk_modules})
include(${CMAKE_CURRENT_SOURCE_DIR}/Resampling.cmake)

# Stage 1 alone, both conformal schemes.
add_executable(BenchmarkRicciFlow BenchmarkRicciFlow.cxx)
target_include_directories(BenchmarkRicciFlow PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
target_link_libraries(BenchmarkRicciFlow PRIVATE OMTParam::Filters OMTParamIO OMTParamCore)
