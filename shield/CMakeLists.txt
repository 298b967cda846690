add_library(fb_shield follower_shield.cpp stall_recovery.cpp)
target_include_directories(fb_shield PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb_shield PUBLIC fb_world PRIVATE fb_warnings)
