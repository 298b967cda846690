add_executable(make_maps make_maps.cpp)
target_link_libraries(make_maps PRIVATE fb_world Boost::program_options fb_warnings)
