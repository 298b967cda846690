add_library(fb_planners reeds_shepp_planner.cpp reeds_shepp_distance.cpp path_tracker.cpp ompl_controller.cpp)
target_include_directories(fb_planners PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb_planners PUBLIC fb_world PRIVATE fb_ompl fb_warnings)
