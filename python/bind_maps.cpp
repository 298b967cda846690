// Maps from Python: load, parse, generate, describe, save (world/map.hpp, world/descriptors.hpp).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "python/bindings.hpp"
#include "world/clutter_generator.hpp"
#include "world/descriptors.hpp"
#include "world/map.hpp"
#include "world/map_generator.hpp"
#include "world/suite_generator.hpp"

namespace py = pybind11;

namespace fb::py_bind {

namespace {

py::tuple vec(const Vec2& v) { return py::make_tuple(v.x(), v.y()); }

Map makeMap(const std::string& family, py::handle seed_h) {
  const int64_t seed = integer(seed_h, "seed");
  if (seed < 0) throw std::invalid_argument("seed must be non-negative");
  const uint64_t s = static_cast<uint64_t>(seed);
  if (family == "paper" || family == "generalization") return generalizationMap(s);
  if (family == "varied") return variedMap(s);
  if (family == "suite") return suiteMap(s);
  if (family == "clutter") return clutterMap(s);
  if (family == "easy" || family == "medium" || family == "hard") return buildRoom(fixedRoom(family));
  throw std::invalid_argument("family must be paper (or generalization), varied, suite, clutter, easy, medium or hard, got '" +
                              family + "'");
}

py::dict describe(const Map& map) {
  const MapDescriptors d = describeMap(map);
  py::dict out;
  const auto metrics = d.metrics();
  for (size_t k = 0; k < metrics.size(); ++k) out[py::str(descriptorNames()[k])] = metrics[k];
  out["difficulty"] = d.difficulty;
  out["difficulty_bin"] = difficultyBinLabel(difficultyBin(d.difficulty));
  return out;
}

}  // namespace

void bindMaps(py::module_& m) {
  py::class_<Map>(m, "Map", "a scenario map (formation-bench-map/1): obstacles, gates, goal, start region")
      .def_readonly("name", &Map::name)
      .def_property_readonly("bounds", [](const Map& x) { return py::make_tuple(vec(x.bounds_min), vec(x.bounds_max)); },
                             "((x_min, y_min), (x_max, y_max)) [m]")
      .def_property_readonly("obstacles", [](const Map& x) {
        py::list l;
        for (const Box& b : x.obstacles) l.append(py::make_tuple(b.center.x(), b.center.y(), b.size.x(), b.size.y(), b.yaw_rad));
        return l;
      }, "boxes as (cx, cy, width, height, yaw) [m, rad]")
      .def_property_readonly("gates", [](const Map& x) {
        py::list l;
        for (const Gate& g : x.gates) l.append(py::make_tuple(g.name, vec(g.from), vec(g.to)));
        return l;
      }, "gates in order as (name, from, to)")
      .def_property_readonly("goal", [](const Map& x) { return py::make_tuple(vec(x.goal.position), x.goal.tolerance_m); },
                             "((x, y), tolerance) [m]")
      .def("to_yaml", &mapToYaml, "the map file's text")
      .def("save", [](const Map& x, const std::filesystem::path& p) { saveMap(x, p); }, py::arg("path"),
           "writes the map file atomically")
      .def("__repr__", [](const Map& x) {
        return "<formation_bench.Map '" + x.name + "' with " + std::to_string(x.obstacles.size()) + " obstacles, " +
               std::to_string(x.gates.size()) + " gates>";
      });
  m.def("load_map", [](const std::filesystem::path& p) { return loadMap(p); }, py::arg("path"),
        "loads and validates a map file (ValueError naming the file and the problem)");
  m.def("parse_map", [](const std::string& text) { return parseMap(text, "map text"); }, py::arg("text"),
        "parses and validates a map file's text");
  m.def("make_map", &makeMap, py::arg("family"), py::arg("seed") = 0,
        "the map of a family and seed, as make_maps writes it: paper, varied, suite, clutter (seed: the world's), or the fixed "
        "easy, medium, hard (seed ignored)");
  m.def("describe_map", &describe, py::arg("map"),
        "the suite's descriptors of a map (BARN's metrics along its reference path, its difficulty index and bin)");
}

}  // namespace fb::py_bind
