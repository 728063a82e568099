# Benchmarks: separate executables, never run by ctest (STYLE 8).
add_executable(bench_pair pair_bench.cpp)
target_link_libraries(bench_pair PRIVATE claydem_engine benchmark::benchmark claydem_flags)
add_executable(bench_distance distance_bench.cpp)
target_link_libraries(bench_distance PRIVATE claydem_engine benchmark::benchmark claydem_flags)

# A fixed workload for callgrind instruction counts (see the file's header).
add_executable(bench_pair_profile pair_profile.cpp)
target_link_libraries(bench_pair_profile PRIVATE claydem_engine claydem_flags)

# One engine step on settled assemblies (500, 2000, 8000 platelets; 1 and 2 threads). The
# state file: $CLAYDEM_BENCH_STATE, else scenarios/bench/settled-500.csv in the source tree.
add_executable(bench_engine engine_bench.cpp)
target_link_libraries(bench_engine PRIVATE claydem_engine benchmark::benchmark claydem_flags)
target_compile_definitions(bench_engine PRIVATE CLAYDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
