# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the build into PREFIX, then runs the Python-wrapping and plugin
# tests against the installed files only.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
  OUTPUT_QUIET RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
foreach(path "bin/omtparam" "${LIBDIR}/python3/dist-packages/omtparam/__init__.py"
    "${LIBDIR}/paraview-plugins/OMTParam/OMTParam.so")
  if(NOT EXISTS "${PREFIX}/${path}")
    message(FATAL_ERROR "not installed: ${path}")
  endif()
endforeach()
execute_process(COMMAND "${CMAKE_COMMAND}" -E env
    "PYTHONPATH=${PREFIX}/${LIBDIR}/python3/dist-packages"
    "${PYTHON}" "${TEST_DIR}/TestPythonWrapping.py" "${DATA_DIR}"
  RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "installed Python package failed: ${rc}")
endif()
execute_process(COMMAND "${PVPYTHON}" --force-offscreen-rendering
    "${TEST_DIR}/TestParaViewPlugin.py"
    "${PREFIX}/${LIBDIR}/paraview-plugins/OMTParam/OMTParam.so" "${DATA_DIR}"
  RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "installed plugin failed: ${rc}")
endif()
execute_process(COMMAND "${PREFIX}/bin/omtparam" --version RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "installed omtparam failed: ${rc}")
endif()
