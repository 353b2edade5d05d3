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

# ParaView: pvpython loads the plugin and creates both filter proxies. (Not in
# the sanitizer build, which builds neither the plugin nor the Python module.)
if(OMTPARAM_USE_PARAVIEW AND NOT OMTPARAM_SANITIZE)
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
if(OMTPARAM_USE_PARAVIEW AND NOT OMTPARAM_SANITIZE AND OMTPARAM_PVPYTHON AND EXISTS "${OMTPARAM_SHARED_MESHES_DIR}")
  add_test(NAME Examples.FlatMapColon
    COMMAND "${OMTPARAM_PVPYTHON}" --force-offscreen-rendering
      "${PROJECT_SOURCE_DIR}/Documentation/examples/flatmap_colon.py"
      --plugin "${OMTPARAM_PLUGIN_BUILD_DIR}/OMTParam.so"
      --mesh "${OMTPARAM_SHARED_MESHES_DIR}/colon_descending_gca00060.vtp"
      --resolution 128 --output "${CMAKE_CURRENT_BINARY_DIR}/flatmap_colon")
  set_tests_properties(Examples.FlatMapColon PROPERTIES TIMEOUT 600)
endif()

# The documented pvpython workflows (Documentation/examples), the regression
# images of the textured map and the GUI smoke test. Everything that renders
# needs an X display: the suite runs under xvfb-run (./Utilities/quickstart
# test); RunRendering.py repeats a start that could not open the display.
if(OMTPARAM_USE_PARAVIEW AND NOT OMTPARAM_SANITIZE AND OMTPARAM_PVPYTHON
   AND OMTPARAM_PYTHON_BUILD_DIR)
  set(omtparam_pv_environment
    "PYTHONPATH=${OMTPARAM_PYTHON_BUILD_DIR}"
    "OMTPARAM_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/texture-cache")
  set(omtparam_pv_tests "${CMAKE_CURRENT_SOURCE_DIR}/Python")
  # One mesh end to end: both filters, checkerboard, two screenshots.
  add_test(NAME Examples.OneMesh
    COMMAND "${OMTPARAM_SYSTEM_PYTHON}" "${omtparam_pv_tests}/TestExamples.py" one_mesh
      "${OMTPARAM_PVPYTHON}" "${OMTPARAM_PLUGIN_BUILD_DIR}/OMTParam.so"
      "${OMTPARAM_DATA_BUILD_DIR}/circle_domain_3holes.vtp"
      "${CMAKE_CURRENT_BINARY_DIR}/examples-one-mesh")
  # A folder of meshes: parameterized .vtp files and a CSV of the statistics.
  add_test(NAME Examples.Batch
    COMMAND "${OMTPARAM_SYSTEM_PYTHON}" "${omtparam_pv_tests}/TestExamples.py" batch
      "${OMTPARAM_PVPYTHON}" "${OMTPARAM_PLUGIN_BUILD_DIR}/OMTParam.so"
      "${OMTPARAM_DATA_BUILD_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/examples-batch")
  set_tests_properties(Examples.OneMesh Examples.Batch PROPERTIES
    ENVIRONMENT "${omtparam_pv_environment}" TIMEOUT 300)

  # Regression images against Filters/Testing/Data/Baseline (regenerate with
  # TestParaViewImages.py --generate), and the proof that the threshold
  # catches a wrong map: the map rotated by 10 degrees must fail.
  set(omtparam_image_command
    "${OMTPARAM_SYSTEM_PYTHON}" "${omtparam_pv_tests}/RunRendering.py" --
    "${OMTPARAM_PVPYTHON}" "${omtparam_pv_tests}/TestParaViewImages.py"
    --plugin "${OMTPARAM_PLUGIN_BUILD_DIR}/OMTParam.so" --data "${OMTPARAM_DATA_BUILD_DIR}"
    --baseline "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline"
    --output "${CMAKE_CURRENT_BINARY_DIR}/images")
  foreach(mesh IN ITEMS colon_tube circle_domain_3holes disk)
    add_test(NAME ParaView.Image.${mesh} COMMAND ${omtparam_image_command} --mesh ${mesh})
    list(APPEND omtparam_image_tests ParaView.Image.${mesh})
  endforeach()
  add_test(NAME ParaView.Image.PerturbedMapFails
    COMMAND ${omtparam_image_command} --mesh colon_tube --perturb)
  set_tests_properties(${omtparam_image_tests} ParaView.Image.PerturbedMapFails PROPERTIES
    ENVIRONMENT "${omtparam_pv_environment}" TIMEOUT 300)

  # Show() colours the filters' output by AreaDistortion (its active cell scalars).
  add_test(NAME ParaView.DefaultColoring
    COMMAND "${OMTPARAM_SYSTEM_PYTHON}" "${omtparam_pv_tests}/RunRendering.py" --
      "${OMTPARAM_PVPYTHON}" --force-offscreen-rendering
      "${omtparam_pv_tests}/TestDefaultColoring.py" "${OMTPARAM_PLUGIN_BUILD_DIR}/OMTParam.so"
      "${OMTPARAM_DATA_BUILD_DIR}/circle_domain_3holes.vtp")
  set_tests_properties(ParaView.DefaultColoring PROPERTIES
    ENVIRONMENT "${omtparam_pv_environment}" TIMEOUT 180)

  # Client-server: pvserver on a free localhost port, pvpython connects, loads
  # the plugin on the server, runs both filters there and checks the fetched
  # result; the driver always stops the server.
  find_program(OMTPARAM_PVSERVER NAMES pvserver)
  if(OMTPARAM_PVSERVER)
    set(omtparam_client_server_command
      "${OMTPARAM_SYSTEM_PYTHON}" "${omtparam_pv_tests}/TestClientServer.py"
      "${OMTPARAM_PVSERVER}" "${OMTPARAM_PVPYTHON}" "${OMTPARAM_PLUGIN_BUILD_DIR}/OMTParam.so"
      "${OMTPARAM_DATA_BUILD_DIR}/colon_tube.vtp")
    add_test(NAME ParaView.ClientServer COMMAND ${omtparam_client_server_command})
    set_tests_properties(ParaView.ClientServer PROPERTIES
      ENVIRONMENT "${omtparam_pv_environment}" TIMEOUT 180)
  endif()

  # MPI: a surface split over two pvbatch ranks is gathered for the global
  # solve and handed back (merged by coordinates, by GlobalIds, and with the
  # cells on the cut held by both ranks), a rejected
  # mesh fails on every rank, and the batch example spreads a folder of meshes
  # over the ranks (--symmetric) or runs every mesh through the distributed
  # pipeline. Needs mpiexec (Debian: openmpi-bin) and an MPI pvbatch.
  find_program(OMTPARAM_PVBATCH NAMES pvbatch)
  find_program(OMTPARAM_MPIEXEC NAMES mpiexec)
  if(OMTPARAM_PVBATCH AND OMTPARAM_MPIEXEC)
    set(omtparam_mpi_command "${OMTPARAM_MPIEXEC}" --allow-run-as-root --oversubscribe -n 2
      "${OMTPARAM_PVBATCH}" --symmetric --force-offscreen-rendering)
    add_test(NAME ParaView.MPI.Gather
      COMMAND ${omtparam_mpi_command} "${omtparam_pv_tests}/TestMPIGather.py"
        "${OMTPARAM_PLUGIN_BUILD_DIR}/OMTParam.so" "${OMTPARAM_DATA_BUILD_DIR}/colon_tube.vtp"
        --bad "${OMTPARAM_DATA_BUILD_DIR}/bad_torus.vtp")
    add_test(NAME ParaView.MPI.GatherGlobalIds
      COMMAND ${omtparam_mpi_command} "${omtparam_pv_tests}/TestMPIGather.py"
        "${OMTPARAM_PLUGIN_BUILD_DIR}/OMTParam.so"
        "${OMTPARAM_DATA_BUILD_DIR}/circle_domain_3holes.vtp" --global-ids)
    add_test(NAME ParaView.MPI.GatherSharedCells
      COMMAND ${omtparam_mpi_command} "${omtparam_pv_tests}/TestMPIGather.py"
        "${OMTPARAM_PLUGIN_BUILD_DIR}/OMTParam.so"
        "${OMTPARAM_DATA_BUILD_DIR}/circle_domain_3holes.vtp" --shared-cells --global-ids)
    add_test(NAME Examples.BatchMPI
      COMMAND "${OMTPARAM_SYSTEM_PYTHON}" "${omtparam_pv_tests}/TestExamples.py" batch_mpi
        "${OMTPARAM_PVBATCH}" "${OMTPARAM_PLUGIN_BUILD_DIR}/OMTParam.so"
        "${OMTPARAM_DATA_BUILD_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/examples-batch-mpi"
        "${OMTPARAM_MPIEXEC}")
    add_test(NAME Examples.BatchMPISplit
      COMMAND "${OMTPARAM_SYSTEM_PYTHON}" "${omtparam_pv_tests}/TestExamples.py" batch_mpi_split
        "${OMTPARAM_PVBATCH}" "${OMTPARAM_PLUGIN_BUILD_DIR}/OMTParam.so"
        "${OMTPARAM_DATA_BUILD_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/examples-batch-mpi-split"
        "${OMTPARAM_MPIEXEC}")
    set(omtparam_mpi_tests "")
    # pvserver on two ranks: the client's result goes through the gather.
    if(OMTPARAM_PVSERVER)
      add_test(NAME ParaView.MPI.ClientServer
        COMMAND ${omtparam_client_server_command} --mpiexec "${OMTPARAM_MPIEXEC}")
      list(APPEND omtparam_mpi_tests ParaView.MPI.ClientServer)
    endif()
    set_tests_properties(ParaView.MPI.Gather ParaView.MPI.GatherGlobalIds
      ParaView.MPI.GatherSharedCells Examples.BatchMPI Examples.BatchMPISplit
      ${omtparam_mpi_tests}
      PROPERTIES ENVIRONMENT "${omtparam_pv_environment}" TIMEOUT 180 PROCESSORS 2)
  else()
    message(STATUS "OMTParam: no mpiexec or pvbatch, the MPI tests are not added "
      "(Debian: openmpi-bin)")
  endif()

  # The real GUI: plugin through PV_PLUGIN_PATH, a script applies both filters
  # and saves a screenshot, which is checked.
  find_program(OMTPARAM_PARAVIEW NAMES paraview)
  if(OMTPARAM_PARAVIEW)
    add_test(NAME ParaView.GUISmoke
      COMMAND "${OMTPARAM_SYSTEM_PYTHON}" "${omtparam_pv_tests}/TestExamples.py" gui
        "${OMTPARAM_PARAVIEW}" "${OMTPARAM_PLUGIN_BUILD_DIR}/OMTParam.so"
        "${OMTPARAM_DATA_BUILD_DIR}/colon_tube.vtp" "${CMAKE_CURRENT_BINARY_DIR}/gui-smoke")
    set_tests_properties(ParaView.GUISmoke PROPERTIES
      ENVIRONMENT "${omtparam_pv_environment}" TIMEOUT 600)
  endif()
endif()

# C++ regression images of the textured map (vtk_add_test_cxx; Cxx/CMakeLists.txt).
if(NOT OMTPARAM_SANITIZE AND TARGET VTK::TestingRendering AND TARGET VTK::RenderingOpenGL2
   AND TARGET VTK::InteractionStyle AND TARGET VTK::IOImage)
  add_subdirectory(Cxx)
else()
  message(STATUS "OMTParam: no VTK::TestingRendering, the C++ image tests are not added")
endif()
