// Leader models from Python: load one and act with it (the LibTorch-free greedy network the dqn
// controller uses), read its weights, and save a network trained in Python in the toolkit's
// model file format (learning/model_file.hpp), which `compare --controllers dqn:model=FILE` runs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>
#include <set>

#include "learning/greedy_network.hpp"
#include "learning/model_file.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace fb::py_bind {

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

struct Model {
  explicit Model(const fs::path& p) : loaded(loadModel(p)), fast(loaded.net) {}
  LoadedModel loaded;
  GreedyNetwork fast;
  /// `x` as rows of the network's input width: [inputs] (one row) or [n, inputs].
  FloatArray rows(py::handle x, py::ssize_t& n) const {
    FloatArray a = FloatArray::ensure(x);
    if (!a) throw py::type_error("the input must be a float array");
    const py::ssize_t w = fast.inputs();
    if (a.ndim() == 1 && a.shape(0) == w) n = 1;
    else if (a.ndim() == 2 && a.shape(1) == w) n = a.shape(0);
    else throw std::invalid_argument("the input must have shape (" + std::to_string(w) + ",) or (n, " + std::to_string(w) + ")");
    return a;
  }
};

py::dict info(const Model& m) {
  const ModelInfo& i = m.loaded.info;
  py::dict d;
  d["observation_size"] = i.observation_size, d["stack"] = i.stack, d["inputs"] = i.arch.inputs;
  d["actions"] = i.actions.name, d["n_actions"] = i.actions.size();
  d["hidden"] = i.arch.hidden, d["layers"] = i.arch.layers, d["head"] = i.arch.head, d["dueling"] = i.arch.dueling;
  d["sensing"] = sensingName(i.sensing), d["guidance"] = guidanceName(i.guidance.mode);
  d["ablations"] = i.ablations, d["settings"] = i.settings, d["hash"] = i.hash;
  return d;
}

py::dict envKwargs(const Model& m) {
  const ModelInfo& i = m.loaded.info;
  py::dict d;
  d["sensing"] = sensingName(i.sensing), d["guidance"] = guidanceName(i.guidance.mode);
  d["actions"] = i.actions.name, d["stack"] = i.stack;
  if (i.guidance.mode == Guidance::kPath)
    d["guidance_lookahead_m"] = i.guidance.lookahead_m, d["guidance_margin_m"] = i.guidance.margin_m;
  return d;
}

py::dict stateDict(const Model& m) {
  py::dict d;
  for (const auto& kv : m.loaded.net->named_parameters()) {
    const torch::Tensor t = kv.value().detach().contiguous().to(torch::kFloat32);
    std::vector<py::ssize_t> shape(t.sizes().begin(), t.sizes().end());
    py::array_t<float> a(shape);
    std::memcpy(a.mutable_data(), t.data_ptr<float>(), sizeof(float) * t.numel());
    d[py::str(kv.key())] = a;
  }
  return d;
}

/// Copies every parameter of `net` from `weights` (name -> array of its shape); extra or missing
/// names, or a wrong shape, are a ValueError naming them.
void loadWeights(QNetwork& net, const py::dict& weights) {
  torch::NoGradGuard g;
  std::set<std::string> expected;
  for (auto& kv : net->named_parameters()) {
    expected.insert(kv.key());
    if (!weights.contains(kv.key())) throw std::invalid_argument("state_dict has no '" + kv.key() + "'");
    FloatArray a = FloatArray::ensure(weights[py::str(kv.key())]);
    if (!a) throw py::type_error("state_dict['" + kv.key() + "'] is not a float array");
    std::vector<int64_t> shape(a.shape(), a.shape() + a.ndim());
    if (torch::IntArrayRef(shape) != kv.value().sizes())
      throw std::invalid_argument("state_dict['" + kv.key() + "'] has the wrong shape for this architecture");
    kv.value().copy_(torch::from_blob(const_cast<float*>(a.data()), shape, torch::kFloat32));
  }
  for (auto [k, v] : weights)
    if (!expected.count(py::str(k))) throw std::invalid_argument("state_dict has an unknown entry '" + std::string(py::str(k)) + "'");
}

std::string saveModelFile(const fs::path& path, const py::dict& weights, int stack, const std::string& actions,
                          const std::string& sensing, const std::string& guidance, int hidden, int layers, int head,
                          bool dueling, const std::map<std::string, std::string>& settings) {
  ModelInfo info;
  info.sensing = parseSensing(sensing);
  info.guidance.mode = parseGuidance(guidance);
  info.observation_size = observationSize(info.sensing);
  if (stack < 1 || stack > 16) throw std::invalid_argument("stack must be in [1, 16]");
  if (hidden < 1 || hidden > 4096 || head < 1 || head > 4096) throw std::invalid_argument("hidden and head must be in [1, 4096]");
  if (layers < 1 || layers > 16) throw std::invalid_argument("layers must be in [1, 16]");
  info.stack = stack;
  info.actions = actionTable(actions);
  info.arch = {int64_t{info.observation_size} * stack, hidden, layers, head, info.actions.size(), dueling};
  info.settings = settings;
  QNetwork net(info.arch);
  loadWeights(net, weights);
  saveModel(path, net, info);
  return loadModel(path).info.hash;  // read back: the file verifies itself
}

}  // namespace

void bindModels(py::module_& m) {
  py::class_<Model, std::shared_ptr<Model>>(m, "Model", "a leader model file, verified on loading; acts greedily")
      .def(py::init<const fs::path&>(), py::arg("path"))
      .def("q_values", [](Model& x, py::handle in) {
             py::ssize_t n = 0;
             const FloatArray a = x.rows(in, n);
             py::array_t<float> q({n, py::ssize_t(x.fast.actions())});
             x.fast.qValues(a.data(), static_cast<int>(n), q.mutable_data());
             if (a.ndim() == 1) q.resize({py::ssize_t(x.fast.actions())});
             return q;
           }, py::arg("x"), "Q-values of one input (inputs,) or a batch (n, inputs)")
      .def("act", [](Model& x, py::handle in) -> py::object {
             py::ssize_t n = 0;
             const FloatArray a = x.rows(in, n);
             const std::vector<int> g = x.fast.greedy(a.data(), static_cast<int>(n));
             if (a.ndim() == 1) return py::int_(g[0]);
             py::array_t<int64_t> out(n);
             std::copy(g.begin(), g.end(), out.mutable_data());
             return out;
           }, py::arg("x"), "the greedy action of one input (an int) or of a batch (an array)")
      .def_property_readonly("info", &info)
      .def("env_kwargs", &envKwargs, "the Env arguments under which this model observes as it was trained")
      .def("state_dict", &stateDict, "the weights by name, as the Python example's network names them");
  m.def("save_model", &saveModelFile, py::arg("path"), py::arg("state_dict"), py::arg("stack") = 1,
        py::arg("actions") = "golden", py::arg("sensing") = "paper", py::arg("guidance") = "gate", py::arg("hidden") = 256,
        py::arg("layers") = 3, py::arg("head") = 128, py::arg("dueling") = true,
        py::arg("settings") = std::map<std::string, std::string>{},
        "writes a network's weights (name -> array, the names of the paper's Dueling network) as a model file; "
        "returns its hash");
}

}  // namespace fb::py_bind
