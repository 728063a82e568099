# Compiler flags shared by every claydem target, applied through claydem_flags.
add_library(claydem_flags INTERFACE)
target_compile_options(claydem_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # Deterministic floating point: no fused multiply-add contraction, so results do not
  # depend on which code path the compiler vectorises (SPEC 10: bitwise reproducibility).
  -ffp-contract=off)
if(CLAYDEM_WERROR)
  target_compile_options(claydem_flags INTERFACE -Werror)
endif()
# Sanitizers (docs/hardening.md). Every report is fatal (-fno-sanitize-recover=all), so a
# test that triggers one fails instead of printing a warning nobody reads.
if(CLAYDEM_SANITIZE AND CLAYDEM_SANITIZE_THREAD)
  message(FATAL_ERROR "CLAYDEM_SANITIZE (ASan+UBSan) and CLAYDEM_SANITIZE_THREAD (TSan) "
                      "cannot be combined: use two build directories (scripts/sanitize.sh)")
endif()
if(CLAYDEM_SANITIZE)
  target_compile_options(claydem_flags INTERFACE -fsanitize=address,undefined
                                                 -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(claydem_flags INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(CLAYDEM_SANITIZE_THREAD)
  # TSan only understands the OpenMP runtime's synchronisation if that runtime tells it
  # (LLVM's libomp with its Archer tool does; GCC's libgomp does not and gives false races).
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CLAYDEM_SANITIZE_THREAD needs clang and libomp "
                        "(configure with -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  target_compile_options(claydem_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(claydem_flags INTERFACE -fsanitize=thread)
endif()
if(CLAYDEM_BUILD_FUZZ)
  # Coverage instrumentation for libFuzzer in every claydem library; the fuzz executables
  # themselves link -fsanitize=fuzzer (tools/fuzz/CMakeLists.txt).
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CLAYDEM_BUILD_FUZZ needs clang (libFuzzer): "
                        "configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  target_compile_options(claydem_flags INTERFACE -fsanitize=fuzzer-no-link)
endif()
target_compile_definitions(claydem_flags INTERFACE
  CLAYDEM_VERSION="${PROJECT_VERSION}"
  $<$<CONFIG:Debug>:CLAYDEM_ENABLE_ASSERTS=1>)
