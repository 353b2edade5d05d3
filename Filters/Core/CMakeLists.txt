# SPDX-License-Identifier: GPL-3.0-or-later
# The VTK-free algorithm core. Its headers are private: the VTK module links it
# privately, so neither Eigen nor CGAL reach a public (wrapped) header.
file(GLOB omtparam_core_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
add_library(OMTParamCore STATIC ${omtparam_core_sources})
target_include_directories(OMTParamCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(OMTParamCore PUBLIC Eigen3::Eigen CGAL::CGAL)
target_compile_features(OMTParamCore PUBLIC cxx_std_17)
if(METIS_INCLUDE_DIR AND METIS_LIBRARY)
  target_compile_definitions(OMTParamCore PRIVATE OMTPARAM_HAS_METIS)
  target_include_directories(OMTParamCore PRIVATE "${METIS_INCLUDE_DIR}")
  target_link_libraries(OMTParamCore PUBLIC "${METIS_LIBRARY}")
endif()
