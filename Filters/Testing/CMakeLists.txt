# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the VTK adapters, the command-line tool, the Python wrapping and the
# ParaView plugin.
include(GoogleTest)

file(GLOB omtparam_filter_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Cxx/Test*.cxx")
add_executable(OMTParamFilterTests ${omtparam_filter_tests})
target_link_libraries(OMTParamFilterTests PRIVATE
  OMTParam::Filters OMTParamIO OMTParamTestSupport GTest::gtest GTest::gtest_main)
# The adapter's private input bridge is tested directly.
target_include_directories(OMTParamFilterTests PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
target_compile_definitions(OMTParamFilterTests PRIVATE
  "OMTPARAM_DATA_BUILD_DIR=\"${OMTPARAM_DATA_BUILD_DIR}\"")
add_dependencies(OMTParamFilterTests omtparam_data)
gtest_discover_tests(OMTParamFilterTests
  TEST_PREFIX "Filters."
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 900)

# The command-line tool: exit codes and messages on good and bad files.
find_program(OMTPARAM_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT OMTPARAM_SYSTEM_PYTHON)
  find_program(OMTPARAM_SYSTEM_PYTHON NAMES python3)
endif()
add_test(NAME CLI.ExitCodes
  COMMAND "${OMTPARAM_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestCommandLine.py"
    "$<TARGET_FILE:omtparam>" "${OMTPARAM_DATA_BUILD_DIR}" "${OMTPARAM_SHARED_MESHES_DIR}")
set_tests_properties(CLI.ExitCodes PROPERTIES TIMEOUT 900)

# Python wrapping: `import omtparam` from the system interpreter.
if(OMTPARAM_PYTHON_BUILD_DIR)
  add_test(NAME Python.ImportAndRun
    COMMAND "${OMTPARAM_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPythonWrapping.py"
      "${OMTPARAM_DATA_BUILD_DIR}")
  set_tests_properties(Python.ImportAndRun PROPERTIES
    ENVIRONMENT "PYTHONPATH=${OMTPARAM_PYTHON_BUILD_DIR}" TIMEOUT 300)
endif()

# ParaView: pvpython loads the plugin and creates both filter proxies.
if(OMTPARAM_USE_PARAVIEW)
  find_program(OMTPARAM_PVPYTHON NAMES pvpython)
  if(OMTPARAM_PVPYTHON)
    add_test(NAME ParaView.LoadPlugin
      COMMAND "${OMTPARAM_PVPYTHON}" --force-offscreen-rendering
        "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestParaViewPlugin.py"
        "${OMTPARAM_PLUGIN_BUILD_DIR}/OMTParam.so" "${OMTPARAM_DATA_BUILD_DIR}")
    set_tests_properties(ParaView.LoadPlugin PROPERTIES
      ENVIRONMENT "PYTHONPATH=${OMTPARAM_PYTHON_BUILD_DIR}" TIMEOUT 300)
  endif()
endif()

# `cmake --install` gives a usable Python package and plugin: install into a
# scratch prefix and run the Python and pvpython tests from there.
if(OMTPARAM_PYTHON_BUILD_DIR AND OMTPARAM_USE_PARAVIEW AND OMTPARAM_PVPYTHON)
  add_test(NAME Install.PythonAndPlugin
    COMMAND "${CMAKE_COMMAND}"
      "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
      "-DPREFIX=${CMAKE_BINARY_DIR}/Testing/install-prefix"
      "-DPYTHON=${OMTPARAM_SYSTEM_PYTHON}"
      "-DPVPYTHON=${OMTPARAM_PVPYTHON}"
      "-DTEST_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Python"
      "-DDATA_DIR=${OMTPARAM_DATA_BUILD_DIR}"
      "-DLIBDIR=${CMAKE_INSTALL_LIBDIR}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/TestInstall.cmake")
  set_tests_properties(Install.PythonAndPlugin PROPERTIES TIMEOUT 600 RUN_SERIAL ON)
endif()

# The documented pvpython flat-map example runs as written (colon segment ->
# mean-curvature flat map, .vti and .png) at a small resolution.
if(OMTPARAM_USE_PARAVIEW AND OMTPARAM_PVPYTHON AND EXISTS "${OMTPARAM_SHARED_MESHES_DIR}")
  add_test(NAME Examples.FlatMapColon
    COMMAND "${OMTPARAM_PVPYTHON}" --force-offscreen-rendering
      "${PROJECT_SOURCE_DIR}/Documentation/examples/flatmap_colon.py"
      --plugin "${OMTPARAM_PLUGIN_BUILD_DIR}/OMTParam.so"
      --mesh "${OMTPARAM_SHARED_MESHES_DIR}/colon_descending_gca00060.vtp"
      --resolution 128 --output "${CMAKE_CURRENT_BINARY_DIR}/flatmap_colon")
  set_tests_properties(Examples.FlatMapColon PROPERTIES TIMEOUT 600)
endif()
