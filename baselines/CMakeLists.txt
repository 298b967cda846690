add_library(fb_baselines apf_controller.cpp)
target_include_directories(fb_baselines PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb_baselines PUBLIC fb_world PRIVATE fb_warnings)
