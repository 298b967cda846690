cmake_minimum_required(VERSION 3.22)
project(formation_bench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(FB_WERROR "Treat warnings as errors" ON)
option(FB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FB_BUILD_BENCH "Build the Google Benchmark programs" ON)

# --- third-party packages, all from Debian 12 -------------------------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# Debian ships Bullet twice; the float64 build gives the collision queries double precision.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(yaml-cpp REQUIRED)
find_package(Torch REQUIRED)
find_package(Threads REQUIRED)

add_library(fb_warnings INTERFACE)
target_compile_options(fb_warnings INTERFACE -Wall -Wextra $<$<BOOL:${FB_WERROR}>:-Werror>)

add_library(fb_ompl INTERFACE)
target_include_directories(fb_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(fb_ompl INTERFACE ${OMPL_LIBRARIES})

# --- one library per layer ---------------------------------------------------------------------
add_subdirectory(collision)
add_subdirectory(world)
add_subdirectory(learning)
add_subdirectory(baselines)
add_subdirectory(planners)
add_subdirectory(eval)
add_subdirectory(apps)

if(FB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
