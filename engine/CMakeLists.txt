# claydem_engine: configuration loading and validation, the assembly, the pair pipeline,
# the integrator, the protocols, observables and output writers.
add_library(claydem_engine
  config/yaml_diagnostics.cpp
  config/exact_text.cpp
  config/key_table.cpp
  config/config_sections.cpp
  config/pair_config.cpp
  config/scenario_config.cpp
  config/population_config.cpp
  observe/observables.cpp
  output/atomic_file.cpp
  output/state_files.cpp
  protocol/generation.cpp
  core/platelet_library.cpp
  core/body_state.cpp
  core/walls.cpp
  core/wall_contacts.cpp
  core/clusters.cpp
  core/rest_criteria.cpp
  core/simulation.cpp
  core/simulation_checkpoint.cpp
  core/relaxation/dynamic.cpp
  core/relaxation/capped.cpp
  core/relaxation/density_scaling.cpp
  core/relaxation/block.cpp
  core/relaxation/block_mass.cpp
  core/relaxation/approach_limiter.cpp
  core/relaxation/body_approach.cpp
  core/guards.cpp
  protocol/run_protocol.cpp
  protocol/run_recorder.cpp
  sweep/sweep_plan.cpp
  sweep/sweep_folder.cpp
  sweep/sweep_summary.cpp
  sweep/sweep_slurm.cpp
  protocol/top_wall_servo.cpp
  pair_sweep.cpp
  checkpoint/byte_stream.cpp
  checkpoint/checksum.cpp
  checkpoint/checkpoint.cpp
)
target_include_directories(claydem_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(claydem_engine PUBLIC claydem_physics claydem_geometry yaml-cpp OpenMP::OpenMP_CXX claydem_flags)
