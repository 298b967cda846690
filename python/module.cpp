// formation_bench._core: the pybind11 face of the C++ libraries (SPEC section 12). It adds no
// physics: environments are EnvCore and VectorCore (python/env_core.hpp), the rest calls the
// world, learning and eval layers. The Python package (formation_bench/) adds the spaces.
#include <pybind11/pybind11.h>
#include <pybind11/stl/filesystem.h>

#include <cstdint>
#include <stdexcept>

#include "learning/model_file.hpp"
#include "python/bindings.hpp"
#include "world/formation_env.hpp"
#include "world/map.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace fb::py_bind {

fs::path& dataDir() {
  static fs::path d = "data";
  return d;
}

py::tuple pose(const Pose2& p) { return py::make_tuple(p.x, p.y, p.theta); }

int64_t integer(py::handle h, const char* what) {
  if (PyBool_Check(h.ptr()) || !PyIndex_Check(h.ptr()))
    throw py::type_error(std::string(what) + " must be an integer, got " + std::string(py::str(h.get_type().attr("__name__"))));
  try {
    return h.cast<int64_t>();
  } catch (const py::cast_error&) {
    throw py::value_error(std::string(what) + " is out of range");
  }
}

int smallInteger(py::handle h, const char* what) {
  const int64_t v = integer(h, what);
  if (v < INT32_MIN || v > INT32_MAX) throw py::value_error(std::string(what) + " is out of range, got " + std::to_string(v));
  return static_cast<int>(v);
}

}  // namespace fb::py_bind

PYBIND11_MODULE(_core, m) {
  using namespace fb::py_bind;
  m.doc() = "formation-bench: the C++ world and bench (see the formation_bench package)";
  // Bad input of every kind (a map, a model file, a setting) is a ValueError with the C++ line.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const fb::MapError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const fb::ModelError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const fb::StartError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.def("set_data_dir", [](const fs::path& d) { dataDir() = d; },
        "sets the folder of maps/, models/, controllers/ and conditions/");
  m.def("data_dir", [] { return dataDir(); }, "the folder of maps/, models/, controllers/ and conditions/");
  bindMaps(m);
  bindEnvs(m);
  bindModels(m);
  bindBench(m);
}
