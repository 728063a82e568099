# Benchmarks: separate executables, never run by ctest (STYLE 8).
add_executable(bench_pair pair_bench.cpp)
target_link_libraries(bench_pair PRIVATE claydem_engine benchmark::benchmark claydem_flags)
