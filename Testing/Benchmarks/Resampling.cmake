# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark of the flat-map resampling (a program, not a test): core
# rasteriser + interpolation and the vtkParameterizationResample filter,
# 1024^2 pixels from a 100k-face surface. Include from Testing/Benchmarks.
add_executable(BenchmarkResampling "${CMAKE_CURRENT_LIST_DIR}/BenchmarkResampling.cxx")
target_link_libraries(BenchmarkResampling PRIVATE
  OMTParam::Filters OMTParamIO OMTParamTestSupport OMTParamCore)
