# Unit tests mirror the library tree (tests/unit/{geometry,physics,engine}).
# Each *_test.cpp is its own executable so that one failing kernel is named by ctest.
include(GoogleTest)
file(GLOB_RECURSE CLAYDEM_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
foreach(src IN LISTS CLAYDEM_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE claydem_engine GTest::gtest GTest::gtest_main claydem_flags)
  target_compile_definitions(${name} PRIVATE
    CLAYDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CLAYDEM_CLI_PATH="$<TARGET_FILE:claydem>")
  if(name MATCHES "^cli_")
    add_dependencies(${name} claydem)  # these tests run the command line
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()
add_test(NAME PairReference.IndependentPythonImplementation COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference/test_pair_reference.py $<TARGET_FILE:claydem>)
set_tests_properties(PairReference.IndependentPythonImplementation PROPERTIES TIMEOUT 300)
# Rows exactly at a switch angle: "exceeds" (SPEC 6) and "below" (SPEC 8) must hold whatever
# the round-off in theta.
add_test(NAME PairReference.SwitchAnglesExactly COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference/test_pair_reference.py $<TARGET_FILE:claydem> --boundary)
set_tests_properties(PairReference.SwitchAnglesExactly PROPERTIES TIMEOUT 300)
add_test(NAME PlotRun.SyntheticCurve COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference/test_plot_run.py ${PROJECT_SOURCE_DIR}/tools/plot/plot_run.py)
set_tests_properties(PlotRun.SyntheticCurve PROPERTIES TIMEOUT 300)
# SPEC 10's knob test: halving and doubling artificial parameters, skipping and resuming runs.
add_test(NAME KnobSweep.SmallSweepEndToEnd COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference/test_knob_sweep.py $<TARGET_FILE:claydem>)
set_tests_properties(KnobSweep.SmallSweepEndToEnd PROPERTIES TIMEOUT 300)
# Depth profiles of a state: exact slab volumes, fabric, bad input (issue 11).
add_test(NAME DepthProfile.SlabsOfAState COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference/test_depth_profile.py ${PROJECT_SOURCE_DIR}/tools/analysis/depth_profile.py)
set_tests_properties(DepthProfile.SlabsOfAState PROPERTIES TIMEOUT 300)
# claydem sweep through a real single-node Slurm (issue 11): submit, follow, cancel, resume.
# Skipped (77) without root or Slurm, except under CLAYDEM_REQUIRE_SLURM=1 (.ci/run).
add_test(NAME SweepSlurm.TinySweepThroughSlurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep/test_sweep_slurm.sh $<TARGET_FILE:claydem> ${PROJECT_SOURCE_DIR})
set_tests_properties(SweepSlurm.TinySweepThroughSlurm PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
# The paper's figures from a sweep folder: grouping, seed means, formats, bad input (issue 11).
add_test(NAME PlotSweep.SyntheticSweep COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference/test_plot_sweep.py ${PROJECT_SOURCE_DIR}/tools/plot/plot_sweep.py)
set_tests_properties(PlotSweep.SyntheticSweep PROPERTIES TIMEOUT 300)
