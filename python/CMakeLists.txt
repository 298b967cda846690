# The Python module formation_bench (SPEC section 12): the C++ extension _core and the pure-Python
# package beside it, laid out as build/python/formation_bench/ so that PYTHONPATH=build/python
# imports it. Built against Debian's python3 (/usr/bin/python3 by default), whose python3-numpy,
# python3-pytest and python3-torch the tests and the example use.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(FB_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
pybind11_add_module(fb_python_core MODULE module.cpp env_core.cpp bind_maps.cpp bind_envs.cpp bind_models.cpp bind_bench.cpp)
set_target_properties(fb_python_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${FB_PYTHON_DIR}/formation_bench)
target_include_directories(fb_python_core PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fb_python_core PRIVATE fb_eval fb_learning fb_world fb_warnings)

# The package's Python files, copied next to the extension on every build.
file(GLOB FB_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/formation_bench/*.py)
foreach(src ${FB_PY_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${FB_PYTHON_DIR}/formation_bench/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${FB_PYTHON_DIR}/formation_bench/${name}
                     DEPENDS ${src})
  list(APPEND FB_PY_COPIES ${FB_PYTHON_DIR}/formation_bench/${name})
endforeach()
add_custom_target(fb_python_package ALL DEPENDS ${FB_PY_COPIES})
add_dependencies(fb_python_core fb_python_package)
set(FB_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
set(FB_PYTHON_DIR ${FB_PYTHON_DIR} PARENT_SCOPE)
