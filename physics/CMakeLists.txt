# claydem_physics: units, the medium, interaction laws. Eigen and geometry's records only.
add_library(claydem_physics
  unit_parse.cpp
  poisson_boltzmann.cpp
  medium.cpp
  laws/double_layer.cpp
  laws/van_der_waals_midplane.cpp
  laws/van_der_waals_cuboid.cpp
  laws/rolling_contact.cpp
  laws/wall_contact.cpp
  pair_interaction.cpp
)
target_include_directories(claydem_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(claydem_physics PUBLIC claydem_geometry Eigen3::Eigen claydem_flags)
