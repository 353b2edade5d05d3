# SPDX-License-Identifier: GPL-3.0-or-later
# The mutation fuzzer: valid small meshes damaged in fixed-seed random ways, run
# through both filters; every case must end in a valid map or a one-line error.
add_executable(OMTParamFuzzMutations FuzzMutations.cxx)
target_link_libraries(OMTParamFuzzMutations PRIVATE
  OMTParam::Filters OMTParamIO OMTParamTestSupport)
add_test(NAME Fuzz.Mutations COMMAND OMTParamFuzzMutations --cases 300 --seed 20261213 --strict)
set_tests_properties(Fuzz.Mutations PROPERTIES TIMEOUT 1800)
