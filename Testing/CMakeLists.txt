# SPDX-License-Identifier: GPL-3.0-or-later
include(GoogleTest)

# Synthetic meshes (disk, annulus, cylinder, colon-like tube, ...) shared by the
# tests, the benchmarks and the Data/ generator.
file(GLOB omtparam_support_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Support/*.cxx")
add_library(OMTParamTestSupport STATIC ${omtparam_support_sources})
target_include_directories(OMTParamTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Support")
target_link_libraries(OMTParamTestSupport PUBLIC OMTParamCore)
target_compile_definitions(OMTParamTestSupport PUBLIC
  "OMTPARAM_SHARED_MESHES_DIR=\"${OMTPARAM_SHARED_MESHES_DIR}\"")

# GoogleTest suites of the core: one executable, one ctest entry per test.
file(GLOB omtparam_core_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Core/Test*.cxx")
add_executable(OMTParamCoreTests ${omtparam_core_tests})
target_link_libraries(OMTParamCoreTests PRIVATE OMTParamTestSupport GTest::gtest GTest::gtest_main)
gtest_discover_tests(OMTParamCoreTests
  TEST_PREFIX "Core."
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600)
