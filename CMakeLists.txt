cmake_minimum_required(VERSION 3.25)
project(claydem VERSION 0.1.0 LANGUAGES CXX)

option(CLAYDEM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CLAYDEM_BUILD_BENCH "Build the Google Benchmark executables" ON)
option(CLAYDEM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(CLAYDEM_WERROR "Treat warnings as errors" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ClaydemFlags)
include(ClaydemDependencies)

add_subdirectory(geometry)
add_subdirectory(physics)
add_subdirectory(engine)
add_subdirectory(tools)

if(CLAYDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
