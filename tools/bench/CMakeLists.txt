# Benchmarks: separate executables, never run by ctest (STYLE 8).
add_executable(bench_pair pair_bench.cpp)
target_link_libraries(bench_pair PRIVATE claydem_engine benchmark::benchmark claydem_flags)
add_executable(bench_distance distance_bench.cpp)
target_link_libraries(bench_distance PRIVATE claydem_engine benchmark::benchmark claydem_flags)

# A fixed workload for callgrind instruction counts (see the file's header).
add_executable(bench_pair_profile pair_profile.cpp)
target_link_libraries(bench_pair_profile PRIVATE claydem_engine claydem_flags)
