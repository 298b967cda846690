#pragma once
// The parts of the _core module, one function per subject (module.cpp calls them in order).
#include <filesystem>

#include <pybind11/pybind11.h>

#include "world/robots.hpp"

namespace fb::py_bind {

/// The data folder the package found (set_data_dir).
std::filesystem::path& dataDir();
/// (x, y, theta).
pybind11::tuple pose(const Pose2& p);
/// An integer argument: a Python int or a numpy integer, never a bool or a float (TypeError);
/// one beyond 64 bits is a ValueError.
int64_t integer(pybind11::handle h, const char* what);
/// The same for a setting held in an int: a value beyond its range is a ValueError, never wrapped.
int smallInteger(pybind11::handle h, const char* what);

void bindMaps(pybind11::module_& m);    ///< Map, load_map, parse_map, make_map, describe_map
void bindEnvs(pybind11::module_& m);    ///< EnvCore, VectorCore
void bindModels(pybind11::module_& m);  ///< Model, save_model
void bindBench(pybind11::module_& m);   ///< compare_json, episodes

}  // namespace fb::py_bind
