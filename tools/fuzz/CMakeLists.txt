# libFuzzer targets (docs/hardening.md), built with -DCLAYDEM_BUILD_FUZZ=ON and clang. The
# claydem libraries get coverage instrumentation from claydem_flags (cmake/ClaydemFlags.cmake);
# combine with -DCLAYDEM_SANITIZE=ON so that memory errors and undefined behaviour are found
# too (scripts/fuzz.sh does).
foreach(target IN ITEMS fuzz_scenario_yaml fuzz_pair_kernels)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE claydem_engine claydem_flags)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
