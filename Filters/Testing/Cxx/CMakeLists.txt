# SPDX-License-Identifier: GPL-3.0-or-later
# C++ regression images of the textured map, through VTK's test machinery
# (vtk_add_test_cxx, vtkRegressionTestImage) as ParaView's VTK installs it.
# The baselines are Filters/Testing/Data/Baseline/<test>.png; the tests need
# an X display (the suite runs under xvfb-run).
if(NOT COMMAND vtk_add_test_cxx)
  include("${VTK_DIR}/vtkModuleTesting.cmake")
endif()

# vtk_add_test_cxx reads the module under test and its test settings from
# these variables, which vtk_module_build sets only for VTK's own modules.
set(_vtk_build_test OMTParam::Filters)
set(_vtk_build_TEST_DATA_TARGET OMTParamImageTestData)
set(_vtk_build_TEST_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(_vtk_build_test_labels OMTParam)
# The baselines are plain files in the source tree, nothing is downloaded; an
# object store must still be named.
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
set_property(GLOBAL PROPERTY "_vtk_module_OMTParam::Filters_test_depends"
  VTK::TestingRendering VTK::RenderingOpenGL2 VTK::RenderingCore VTK::InteractionStyle
  VTK::IOXML VTK::IOImage VTK::ImagingCore)

set(ImageColonTube_ARGS --mesh "${OMTPARAM_DATA_BUILD_DIR}/colon_tube.vtp")
set(ImageDisk_ARGS --mesh "${OMTPARAM_DATA_BUILD_DIR}/disk.vtp")
# The real face; skipped (and the output says so) without the shared meshes.
set(ImageFaceThreeHoles_ARGS
  --mesh "${OMTPARAM_SHARED_MESHES_DIR}/face_alex_3holes.vtp" --skip-if-missing)
set(ImagePerturbedMapFails_ARGS --mesh "${OMTPARAM_DATA_BUILD_DIR}/colon_tube.vtp"
  --baseline "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline/ImageColonTube.png")

set(omtparam_cxx_image_tests "")
vtk_add_test_cxx(OMTParamImageTests omtparam_cxx_image_tests NO_DATA
  ImageColonTube.cxx
  ImageDisk.cxx
  ImageFaceThreeHoles.cxx
  ImagePerturbedMapFails.cxx,NO_VALID)
vtk_test_cxx_executable(OMTParamImageTests omtparam_cxx_image_tests RENDERING_FACTORY)
ExternalData_Add_Target(OMTParamImageTestData)
add_dependencies(OMTParamImageTests omtparam_data)

foreach(test IN ITEMS ImageColonTube ImageDisk ImageFaceThreeHoles ImagePerturbedMapFails)
  set_tests_properties("OMTParam::FiltersCxx-${test}" PROPERTIES TIMEOUT 180)
endforeach()
