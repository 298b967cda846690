add_library(fb_world
  map.cpp
  map_generator.cpp
  robots.cpp
  formation_env.cpp
  path_guide.cpp
  controller.cpp
  action_table.cpp
  seeding.cpp
  conditions.cpp
  data_dir.cpp
  prediction.cpp
  descriptors.cpp
  difficulty_norm.cpp
  suite_generator.cpp
  clutter_generator.cpp
  formation.cpp)
target_include_directories(fb_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb_world PUBLIC fb_collision yaml-cpp PRIVATE fb_warnings)
