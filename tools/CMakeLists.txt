add_executable(claydem cli/main.cpp cli/arguments.cpp cli/pair_command.cpp cli/run_command.cpp
  cli/status_command.cpp cli/sweep_command.cpp cli/sweep_runner.cpp)
target_include_directories(claydem PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(claydem PRIVATE claydem_engine claydem_flags)

if(CLAYDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
