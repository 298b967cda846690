add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE fb_world benchmark::benchmark fb_warnings)
add_executable(bench_learning bench_learning.cpp)
target_link_libraries(bench_learning PRIVATE fb_learning benchmark::benchmark fb_warnings)
