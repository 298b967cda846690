// The bench from Python: compare() as the command runs it (eval/comparison.hpp), its summary as
// summary.json's text (the package parses it into dicts), and one controller's episodes with
// their trajectories.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "eval/registry.hpp"
#include "eval/comparison.hpp"
#include "eval/report.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;

namespace fb::py_bind {

namespace {

std::vector<std::string> names(py::handle h, const char* what) {
  if (py::isinstance<py::str>(h)) return {h.cast<std::string>()};
  std::vector<std::string> out;
  if (!py::isinstance<py::list>(h) && !py::isinstance<py::tuple>(h))
    throw py::type_error(std::string(what) + " must be a string or a list of strings");
  for (py::handle x : h) {
    if (!py::isinstance<py::str>(x)) throw py::type_error(std::string(what) + " must be a string or a list of strings");
    out.push_back(x.cast<std::string>());
  }
  return out;
}

CompareRequest request(py::handle controllers, py::handle maps, py::handle episodes, py::handle seed, py::handle delay,
                       py::handle delays, const std::string& conditions, py::handle model, py::handle threads,
                       const std::string& backend, bool leader_only, py::handle followers, const std::string& formation,
                       py::handle trajectories) {
  CompareRequest r;
  r.controllers = names(controllers, "controllers");
  r.maps = names(maps, "maps");
  r.episodes = smallInteger(episodes, "episodes");
  const int64_t s = integer(seed, "seed");
  if (s < 0) throw std::invalid_argument("seed must be non-negative");
  r.seed = static_cast<uint64_t>(s);
  r.delay = delay.is_none() ? -1 : smallInteger(delay, "delay");
  if (!delays.is_none())
    for (py::handle d : delays) r.delays.push_back(smallInteger(d, "delays"));
  r.conditions = conditions;
  if (!model.is_none()) r.model = model.cast<std::string>();
  r.threads = smallInteger(threads, "threads");
  r.backend = backend;
  r.leader_only = leader_only;
  r.followers = smallInteger(followers, "followers");
  r.formation = formation;
  r.trajectories = smallInteger(trajectories, "trajectories");
  return r;
}

Comparison run(const CompareRequest& r) {
  const ControllerRegistry registry = builtinControllers();
  const ComparePlan plan = planComparison(r, registry, dataDir());
  py::gil_scoped_release release;
  return runComparison(plan, registry);
}

py::array_t<double> poses(const std::vector<Pose2>& t) {
  py::array_t<double> a({py::ssize_t(t.size()), py::ssize_t(3)});
  double* d = a.mutable_data();
  for (size_t i = 0; i < t.size(); ++i) d[3 * i] = t[i].x, d[3 * i + 1] = t[i].y, d[3 * i + 2] = t[i].theta;
  return a;
}

py::dict episodeDict(const EpisodeResult& e) {
  py::dict d;
  d["index"] = e.index, d["seed"] = e.seed, d["map"] = e.map_name, d["outcome"] = outcomeName(e.outcome);
  d["failure"] = e.failure, d["decisions"] = e.decisions, d["time_s"] = e.time_s, d["final_dist_m"] = e.final_dist_m;
  d["leader_path_m"] = e.leader_path_m, d["follower_path_m"] = e.follower_path_m;
  d["formation_err_mean_m"] = e.formation_err_mean_m, d["formation_err_max_m"] = e.formation_err_max_m;
  d["leader_min_clear_m"] = e.leader_min_clear_m, d["follower_min_clear_m"] = e.follower_min_clear_m;
  d["follower_buffer_s"] = e.follower_buffer_s, d["shielded"] = e.shielded, d["interventions"] = e.interventions;
  if (!e.leader_traj.empty()) d["leader_traj"] = poses(e.leader_traj), d["follower_traj"] = poses(e.follower_traj);
  return d;
}

}  // namespace

#define FB_BENCH_ARGS                                                                                          \
  py::arg("maps") = "hard", py::arg("episodes") = 500, py::arg("seed") = 1, py::arg("delay") = py::none(),    \
  py::arg("delays") = py::none(), py::arg("conditions") = "nominal", py::arg("model") = py::none(),           \
  py::arg("threads") = 2, py::arg("backend") = "bullet", py::arg("leader_only") = false, py::arg("followers") = 1, \
  py::arg("formation") = "chain"

void bindBench(py::module_& m) {
  m.def("compare_json", [](py::handle controllers, py::handle maps, py::handle episodes, py::handle seed, py::handle delay,
                           py::handle delays, const std::string& conditions, py::handle model, py::handle threads,
                           const std::string& backend, bool leader_only, py::handle followers,
                           const std::string& formation) {
          const Comparison c = run(request(controllers, maps, episodes, seed, delay, delays, conditions, model, threads,
                                           backend, leader_only, followers, formation, py::int_(0)));
          return summaryJson(c.runs, c.paired);
        },
        py::arg("controllers"), FB_BENCH_ARGS, "compare's summary.json text");
  m.def("episodes", [](py::handle controller, py::handle maps, py::handle episodes, py::handle seed, py::handle delay,
                       py::handle delays, const std::string& conditions, py::handle model, py::handle threads,
                       const std::string& backend, bool leader_only, py::handle followers, const std::string& formation,
                       py::handle trajectories) {
          if (!py::isinstance<py::str>(controller)) throw py::type_error("controller must be a string");
          if (!py::isinstance<py::str>(maps)) throw py::type_error("maps must be a string");
          if (!delays.is_none()) throw std::invalid_argument("episodes() takes one delay, not delays");
          const Comparison c = run(request(controller, maps, episodes, seed, delay, delays, conditions, model, threads,
                                           backend, leader_only, followers, formation, trajectories));
          if (c.runs.size() != 1) throw std::invalid_argument("episodes() takes one controller");
          py::list out;
          for (const EpisodeResult& e : c.episodes[0]) out.append(episodeDict(e));
          return out;
        },
        py::arg("controller"), FB_BENCH_ARGS, py::arg("trajectories") = 0,
        "one controller's episodes as the evaluator scores them, the first `trajectories` with their poses");
}

}  // namespace fb::py_bind
