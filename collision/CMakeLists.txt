add_library(fb_collision
  geometry.cpp
  collision_world.cpp
  bullet_world.cpp
  fcl_world.cpp)
target_include_directories(fb_collision PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb_collision
  PUBLIC Eigen3::Eigen
  PRIVATE fb_warnings PkgConfig::BULLET fcl)
