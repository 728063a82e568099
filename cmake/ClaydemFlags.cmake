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
if(CLAYDEM_SANITIZE)
  target_compile_options(claydem_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(claydem_flags INTERFACE -fsanitize=address,undefined)
endif()
target_compile_definitions(claydem_flags INTERFACE
  CLAYDEM_VERSION="${PROJECT_VERSION}"
  $<$<CONFIG:Debug>:CLAYDEM_ENABLE_ASSERTS=1>)
