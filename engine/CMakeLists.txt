# claydem_engine: configuration loading and validation, protocols, output writers.
add_library(claydem_engine
  config/yaml_diagnostics.cpp
  config/config_sections.cpp
  config/pair_config.cpp
  output/atomic_file.cpp
  pair_sweep.cpp
)
target_include_directories(claydem_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(claydem_engine PUBLIC claydem_physics claydem_geometry yaml-cpp OpenMP::OpenMP_CXX claydem_flags)
