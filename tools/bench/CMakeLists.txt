# Benchmarks: separate executables, never run by ctest (STYLE 8).
add_executable(bench_pair pair_bench.cpp)
target_link_libraries(bench_pair PRIVATE claydem_engine benchmark::benchmark claydem_flags)
add_executable(bench_distance distance_bench.cpp)
target_link_libraries(bench_distance PRIVATE claydem_engine benchmark::benchmark claydem_flags)
