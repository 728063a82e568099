# claydem_geometry: polygons, prisms, mass properties, clipping, pair frames, Bullet adapters.
# The only target that includes Bullet (PRIVATE): public headers use Eigen types only.
add_library(claydem_geometry
  convex_polygon.cpp
  prism.cpp
  templates.cpp
  population.cpp
  polygon_clip.cpp
  pair_frame.cpp
  bands.cpp
  bullet_hull.cpp
  prism_distance.cpp
  contact_region.cpp
  aabb_tree.cpp
)
target_include_directories(claydem_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(claydem_geometry PUBLIC Eigen3::Eigen claydem_flags PRIVATE PkgConfig::BULLET)
