# SPDX-License-Identifier: GPL-3.0-or-later
# Synthetic meshes the project makes itself (the demo's colon-like tube and the
# test shapes), generated at build time into <build>/Data.
add_executable(omtparam_generate_meshes GenerateMeshes.cxx)
target_link_libraries(omtparam_generate_meshes PRIVATE OMTParamTestSupport OMTParamIO)

set(OMTPARAM_DATA_BUILD_DIR "${CMAKE_BINARY_DIR}/Data" CACHE INTERNAL "")
set(omtparam_generated_meshes
  colon_tube.vtp disk.vtp annulus.vtp circle_domain_3holes.vtp cylinder.vtp
  bad_sphere_closed.vtp bad_torus.vtp bad_two_disks.vtp bad_nonmanifold_fan.vtp
  bad_pinched_disks.vtp bad_flipped_faces.vtp)
list(TRANSFORM omtparam_generated_meshes PREPEND "${OMTPARAM_DATA_BUILD_DIR}/"
  OUTPUT_VARIABLE omtparam_generated_paths)
add_custom_command(
  OUTPUT ${omtparam_generated_paths}
  COMMAND omtparam_generate_meshes "${OMTPARAM_DATA_BUILD_DIR}"
  DEPENDS omtparam_generate_meshes
  COMMENT "Generating the synthetic meshes in Data/")
add_custom_target(omtparam_data ALL DEPENDS ${omtparam_generated_paths})
