# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(OMTParam VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OMTPARAM_CORE_ONLY "Build only the VTK-free algorithm core and its tests" OFF)
option(OMTPARAM_USE_PARAVIEW
  "Build against ParaView (adds the plugin); OFF builds the VTK module alone against VTK >= 9.1" ON)
option(BUILD_TESTING "Build the tests" ON)
option(OMTPARAM_SANITIZE
  "Build with AddressSanitizer + UndefinedBehaviorSanitizer (C++ tests and the CLI only: no Python wrapping, no plugin)"
  OFF)
option(OMTPARAM_THREAD_SANITIZE
  "Build with ThreadSanitizer (meant with OMTPARAM_CORE_ONLY: the threaded core and its tests)" OFF)

set(OMTPARAM_SHARED_MESHES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data/meshes"
  CACHE PATH "Folder of real meshes used by the tests and benchmarks (absent: those tests say so)")

# Layout of the build tree: executables in bin/, libraries in lib/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

# Sanitizers on everything this project compiles (core, module, CLI, tests). The
# Python wrapping and the ParaView plugin are not built then: a sanitized shared
# library loaded into an uninstrumented python/pvpython would need LD_PRELOAD.
if(OMTPARAM_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "OMTPARAM_SANITIZE needs GCC or Clang")
  endif()
  set(omtparam_sanitize_flags
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${omtparam_sanitize_flags})
  add_link_options(-fsanitize=address,undefined)
  message(STATUS "OMTParam: AddressSanitizer + UndefinedBehaviorSanitizer build")
endif()
# ThreadSanitizer cannot be combined with AddressSanitizer. Uninstrumented
# libraries (METIS, GMP) are not checked inside, only the calls into them.
if(OMTPARAM_THREAD_SANITIZE)
  if(OMTPARAM_SANITIZE OR NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "OMTPARAM_THREAD_SANITIZE needs GCC or Clang and not OMTPARAM_SANITIZE")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  message(STATUS "OMTParam: ThreadSanitizer build")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
# METIS (Debian libmetis-dev): nested-dissection ordering of the face-area
# refinement's sparse Cholesky factorizations, stage 2 1.2-1.3x faster at 100k
# faces (Documentation/AlgorithmNotes-OMT.md). Without it they are ordered by AMD.
find_path(METIS_INCLUDE_DIR metis.h)
find_library(METIS_LIBRARY metis)
if(METIS_INCLUDE_DIR AND METIS_LIBRARY)
  message(STATUS "OMTParam: METIS ordering (${METIS_LIBRARY})")
else()
  message(STATUS "OMTParam: METIS not found, sparse Cholesky ordered by AMD")
endif()

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

# The algorithm core: pure C++17 on Eigen and CGAL, no VTK.
add_subdirectory(Filters/Core)
if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()

if(NOT OMTPARAM_CORE_ONLY)
  include(cmake/OMTParamVTK.cmake)
endif()
