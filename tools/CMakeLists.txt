add_executable(claydem cli/main.cpp cli/pair_command.cpp)
target_link_libraries(claydem PRIVATE claydem_engine claydem_flags)

if(CLAYDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
