// The environments from Python: EnvCore (Gymnasium's reset and step tuples) and VectorCore
// (numpy arrays for n worlds, stepped without the GIL). formation_bench.Env and VectorEnv add
// the spaces in Python.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "eval/figures.hpp"
#include "python/bindings.hpp"
#include "python/env_core.hpp"

namespace py = pybind11;

namespace fb::py_bind {

namespace {

using fb::pyenv::EnvConfig;
using fb::pyenv::EnvCore;
using fb::pyenv::VectorCore;

std::optional<uint64_t> optionalSeed(py::handle h, const char* what) {
  if (h.is_none()) return std::nullopt;
  const int64_t s = integer(h, what);
  if (s < 0) throw std::invalid_argument(std::string(what) + " must be a non-negative integer or None");
  return static_cast<uint64_t>(s);
}

EnvConfig config(py::handle maps, py::handle seed, py::handle delay, const std::string& conditions, py::handle followers,
                 const std::string& formation, const std::string& sensing, const std::string& guidance, const std::string& actions, py::handle stack,
                 const std::string& backend, py::handle max_decisions, double lookahead_m, double margin_m) {
  EnvConfig c;
  if (py::isinstance<py::str>(maps)) {
    c.maps = maps.cast<std::string>();
  } else if (py::isinstance<Map>(maps)) {
    c.map_list = {maps.cast<Map>()};
  } else if (py::isinstance<py::list>(maps) || py::isinstance<py::tuple>(maps)) {
    for (py::handle x : maps) {
      if (!py::isinstance<Map>(x)) throw py::type_error("maps must be a map set's name, a Map or a list of Maps");
      c.map_list.push_back(x.cast<Map>());
    }
    if (c.map_list.empty()) throw std::invalid_argument("maps is an empty list");
  } else {
    throw py::type_error("maps must be a map set's name, a Map or a list of Maps");
  }
  c.seed = optionalSeed(seed, "seed").value_or(0);
  c.delay = delay.is_none() ? -1 : smallInteger(delay, "delay");
  c.conditions = conditions;
  c.followers = smallInteger(followers, "followers");
  c.formation = formation;
  c.sensing = sensing, c.guidance = guidance, c.actions = actions, c.backend = backend;
  c.stack = smallInteger(stack, "stack");
  c.max_decisions = smallInteger(max_decisions, "max_decisions");
  c.guidance_lookahead_m = lookahead_m, c.guidance_margin_m = margin_m;
  return c;
}

/// reset()'s options: only "episode" (the episode index of the base seed).
std::optional<int> episodeOption(py::handle options) {
  if (options.is_none()) return std::nullopt;
  if (!py::isinstance<py::dict>(options)) throw py::type_error("options must be a dict or None");
  std::optional<int> episode;
  for (auto [k, v] : options.cast<py::dict>()) {
    const std::string key = py::str(k);
    if (key != "episode") throw std::invalid_argument("unknown reset option '" + key + "' (known: episode)");
    episode = smallInteger(v, "options['episode']");
  }
  return episode;
}

py::dict resetInfo(const EnvCore& e) {
  py::dict info;
  info["episode"] = e.episode();
  info["episode_seed"] = e.episodeSeed();
  info["map"] = e.world().map().name;
  return info;
}

py::dict terms(const RewardTerms& t) {
  py::dict d;
  d["progress"] = t.progress, d["orient"] = t.orient, d["velocity"] = t.velocity, d["smooth"] = t.smooth;
  d["formation"] = t.formation, d["align"] = t.align, d["lidar"] = t.lidar, d["follower_safety"] = t.follower_safety;
  d["leader_safety"] = t.leader_safety, d["pair"] = t.pair, d["gate_bonus"] = t.gate_bonus, d["terminal"] = t.terminal;
  return d;
}

py::array_t<float> vectorOf(const std::vector<float>& v) {
  py::array_t<float> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

/// The observation's bounds, repeated for each stacked frame.
py::array_t<float> stackedBounds(const EnvCore& e, bool low) {
  const ObservationBounds b = observationBounds(e.world().settings().sensing);
  std::vector<float> out;
  const std::vector<float>& one = low ? b.low : b.high;
  for (int k = 0; k < e.observationSize() / e.featureSize(); ++k) out.insert(out.end(), one.begin(), one.end());
  return vectorOf(out);
}

#define FB_ENV_ARGS                                                                                              \
  py::arg("maps") = "hard", py::arg("seed") = py::none(), py::arg("delay") = py::none(),                        \
  py::arg("conditions") = "nominal", py::arg("followers") = 1, py::arg("formation") = "chain",                 \
  py::arg("sensing") = "paper",                                                                                  \
  py::arg("guidance") = "gate", py::arg("actions") = "golden", py::arg("stack") = 1, py::arg("backend") = "bullet", \
  py::arg("max_decisions") = 400, py::arg("guidance_lookahead_m") = 1.5, py::arg("guidance_margin_m") = 0.1

void bindEnvCore(py::module_& m) {
  py::class_<EnvCore>(m, "EnvCore", "one world (formation_bench.Env adds the spaces)")
      .def(py::init([](py::handle maps, py::handle seed, py::handle delay, const std::string& conditions, py::handle followers,
                       const std::string& formation, const std::string& sensing, const std::string& guidance,
                       const std::string& actions,
                       py::handle stack, const std::string& backend, py::handle max_decisions, double lookahead_m,
                       double margin_m) {
             return new EnvCore(config(maps, seed, delay, conditions, followers, formation, sensing, guidance, actions, stack, backend,
                                       max_decisions, lookahead_m, margin_m),
                                dataDir());
           }),
           FB_ENV_ARGS)
      .def("reset", [](EnvCore& e, py::handle seed, py::handle options) {
             py::array_t<float> obs(e.observationSize());
             e.reset(optionalSeed(seed, "seed"), episodeOption(options), obs.mutable_data());
             return py::make_tuple(obs, resetInfo(e));
           }, py::arg("seed") = py::none(), py::arg("options") = py::none())
      .def("step", [](EnvCore& e, py::handle action) {
             const int64_t a = integer(action, "action");
             py::array_t<float> obs(e.observationSize());
             const EnvCore::Step s = e.step(a, obs.mutable_data());
             py::dict info;
             if (s.terminated || s.truncated) {
               info["outcome"] = outcomeName(s.outcome);
               info["decisions"] = e.world().decision();
               info["episode_return"] = e.episodeReturn();
             }
             return py::make_tuple(std::move(obs), s.reward, s.terminated, s.truncated, std::move(info));
           }, py::arg("action"))
      .def("render_rgb", [](const EnvCore& e, double px_per_m) {
             const Frame f = renderFrame(e.world().map(), e.leaderPath(), e.followerPath(), e.world().settings().robot_radius_m,
                                         px_per_m);
             py::array_t<uint8_t> img({f.height, f.width, 3});
             std::copy(f.rgb.begin(), f.rgb.end(), img.mutable_data());
             return img;
           }, py::arg("px_per_m") = 40.0)
      .def_property_readonly("observation_size", &EnvCore::observationSize)
      .def_property_readonly("feature_size", &EnvCore::featureSize)
      .def_property_readonly("n_actions", [](const EnvCore& e) { return e.actions().size(); })
      .def_property_readonly("action_table", [](const EnvCore& e) {
        py::list l;
        for (const Command& c : e.actions().actions) l.append(py::make_tuple(c.v, c.w));
        return l;
      }, "each action's (v [m/s], w [rad/s])")
      .def_property_readonly("observation_low", [](const EnvCore& e) { return stackedBounds(e, true); })
      .def_property_readonly("observation_high", [](const EnvCore& e) { return stackedBounds(e, false); })
      .def_property_readonly("episode", &EnvCore::episode)
      .def_property_readonly("episode_seed", &EnvCore::episodeSeed)
      .def_property_readonly("leader", [](const EnvCore& e) { return pose(e.world().leader()); }, "(x, y, theta) [m, rad]")
      .def_property_readonly("follower", [](const EnvCore& e) { return pose(e.world().follower()); }, "(x, y, theta) [m, rad]")
      .def_property_readonly("decision", [](const EnvCore& e) { return e.world().decision(); })
      .def_property_readonly("outcome", [](const EnvCore& e) { return outcomeName(e.world().outcome()); })
      .def_property_readonly("map", [](const EnvCore& e) { return e.world().map(); })
      .def_property_readonly("reward_terms", [](const EnvCore& e) { return terms(e.last().terms); },
                             "the last step's reward (eq. 8) term by term")
      .def_property_readonly("true_delay", [](const EnvCore& e) { return e.world().conditions().follower.delay_decisions; },
                             "the follower's true delay this episode [decisions] (what no leader is told)");
}

void bindVectorCore(py::module_& m) {
  py::class_<VectorCore>(m, "VectorCore", "n worlds stepped in C++ threads (formation_bench.VectorEnv adds the spaces)")
      .def(py::init([](py::handle n, py::handle threads, const std::string& autoreset, py::handle maps, py::handle seed,
                       py::handle delay, const std::string& conditions, py::handle followers, const std::string& formation,
                       const std::string& sensing, const std::string& guidance, const std::string& actions, py::handle stack, const std::string& backend,
                       py::handle max_decisions, double lookahead_m, double margin_m) {
             if (autoreset != "next_step" && autoreset != "same_step")
               throw std::invalid_argument("autoreset_mode must be next_step or same_step, got '" + autoreset + "'");
             const EnvConfig c =
                 config(maps, seed, delay, conditions, followers, formation, sensing, guidance, actions, stack, backend, max_decisions,
                        lookahead_m, margin_m);
             const int num = smallInteger(n, "num_envs"), t = smallInteger(threads, "threads");
             py::gil_scoped_release release;
             return new VectorCore(num, c, dataDir(), t,
                                   autoreset == "same_step" ? fb::pyenv::Autoreset::kSameStep : fb::pyenv::Autoreset::kNextStep);
           }),
           py::arg("num_envs"), py::arg("threads"), py::arg("autoreset_mode") = "next_step", FB_ENV_ARGS)
      .def("reset", [](VectorCore& v, py::handle seed, py::handle options) {
             if (!options.is_none() && !(py::isinstance<py::dict>(options) && options.cast<py::dict>().empty()))
               throw std::invalid_argument("VectorEnv.reset takes no options");
             const std::optional<uint64_t> s = optionalSeed(seed, "seed");
             py::array_t<float> obs({v.size(), v.env(0).observationSize()});
             float* o = obs.mutable_data();
             {
               py::gil_scoped_release release;
               v.reset(s, o);
             }
             py::dict info;
             return py::make_tuple(obs, info);
           }, py::arg("seed") = py::none(), py::arg("options") = py::none())
      .def("step", [](VectorCore& v, py::handle actions_h) {
             const py::ssize_t n = v.size(), d = v.env(0).observationSize();
             py::array_t<int64_t, py::array::c_style | py::array::forcecast> actions;
             try {
               actions = py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(actions_h);
             } catch (const py::error_already_set&) {
               actions = {};
             }
             if (!actions || actions.ndim() != 1 || actions.shape(0) != n) throw std::invalid_argument("actions must be an integer array of shape (" + std::to_string(n) + ",)");
             py::array_t<float> obs({n, d});
             py::array_t<double> reward(n);
             py::array_t<bool> term(n), trunc(n);
             py::array_t<int8_t> outcome(n);
             const bool same_step = v.autoreset() == fb::pyenv::Autoreset::kSameStep;
             // the ended worlds' last observations: only where same_step hands them back
             py::array_t<float> final_obs(same_step ? std::vector<py::ssize_t>{n, d} : std::vector<py::ssize_t>{0, d});
             py::array_t<bool> has_final(same_step ? n : 0);
             const VectorCore::Out out{obs.mutable_data(), reward.mutable_data(), term.mutable_data(), trunc.mutable_data(),
                                       outcome.mutable_data(), same_step ? final_obs.mutable_data() : nullptr,
                                       same_step ? has_final.mutable_data() : nullptr};
             const int64_t* a = actions.data();
             {
               py::gil_scoped_release release;
               v.step(a, out);
             }
             py::dict info;
             info["outcome"] = outcome;
             if (same_step) info["final_obs"] = final_obs, info["_final_obs"] = has_final;
             return py::make_tuple(obs, reward, term, trunc, info);
           }, py::arg("actions"))
      .def_property_readonly("num_envs", &VectorCore::size)
      .def("env", [](VectorCore& v, int i) -> EnvCore& {
             if (i < 0 || i >= v.size()) throw std::out_of_range("env index out of range");
             return v.env(i);
           }, py::return_value_policy::reference_internal, py::arg("index"), "world i (for its poses, map and render)");
  py::list names;
  names.append("running");
  for (Outcome o : kOutcomes) names.append(outcomeName(o));
  m.attr("OUTCOMES") = names;
}

}  // namespace

void bindEnvs(py::module_& m) {
  bindEnvCore(m);
  bindVectorCore(m);
}

}  // namespace fb::py_bind
