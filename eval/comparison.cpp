#include "eval/comparison.hpp"

#include <sstream>
#include <stdexcept>

#include "eval/difficulty.hpp"
#include "eval/presets.hpp"
#include "world/conditions.hpp"

namespace fb {

namespace fs = std::filesystem;

void validate(const CompareRequest& r) {
  auto fail = [](const std::string& m) { throw std::invalid_argument(m); };
  if (r.controllers.empty()) fail("controllers is empty");
  if (r.maps.empty()) fail("maps is empty");
  if (r.episodes < 1 || r.episodes > 1000000) fail("episodes must be in [1, 1000000]");
  if (r.seed > uint64_t(INT64_MAX)) fail("seed must be non-negative");
  if (r.delay != -1 && (r.delay < 0 || r.delay > 100)) fail("delay must be in [0, 100]");
  for (int d : r.delays)
    if (d < 0 || d > 100) fail("delays takes integers in [0, 100], got '" + std::to_string(d) + "'");
  if (r.threads < 1 || r.threads > 256) fail("threads must be in [1, 256]");
  if (r.trajectories < 0 || r.trajectories > 20) fail("trajectories must be in [0, 20]");
  FormationSettings f;
  f.followers = r.followers;
  f.shape = parseFormation(r.formation);
  validate(f);
}

ComparePlan planComparison(const CompareRequest& r, const ControllerRegistry& registry, const fs::path& data_dir) {
  validate(r);
  ComparePlan p;
  p.request = r;
  p.sweep = !r.delays.empty();
  try {
    p.env.conditions = loadConditions(r.conditions, data_dir);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("conditions: ") + e.what());
  }
  // A delay given (or swept) is the true one; otherwise the conditions draw it (nominal: 4).
  p.fixed_delay = p.sweep || r.delay >= 0 || p.env.conditions.delay_min < 0;
  const int nominal_delay = p.env.follower.delay_decisions;
  p.delays = p.sweep ? r.delays : std::vector<int>{r.delay >= 0 ? r.delay : nominal_delay};
  p.ctx.model_path = r.model.empty() ? data_dir / "models" / "leader.pt" : fs::path(r.model);
  for (const auto& text : r.controllers)
    for (const auto& s : parseControllerList(text))
      p.specs.push_back(resolvePreset(s, registry, data_dir / "controllers", data_dir.parent_path()));
  if (p.specs.empty()) throw std::invalid_argument("controllers is empty");
  for (const auto& s : p.specs) p.params.push_back(registry.effectiveParams(s));
  // The model of every learned controller, loaded (and so checked) once before any episode.
  p.models.resize(p.specs.size());
  p.model_paths.resize(p.specs.size());
  for (size_t c = 0; c < p.specs.size(); ++c)
    if (p.specs[c].name == "dqn") {
      p.model_paths[c] = dqnModelPath(p.params[c], p.ctx);
      p.models[c] = loadModel(p.model_paths[c]).info;
    }
  for (const auto& s : p.specs) registry.create(s, p.ctx);
  for (const auto& m : r.maps) p.map_sets.push_back(resolveMapSet(m, data_dir));
  p.env.collision_backend = r.backend;
  p.env.follower_collisions = !r.leader_only;
  p.env.formation.followers = r.followers;
  p.env.formation.shape = parseFormation(r.formation);
  validate(p.env);
  for (const auto& set : p.map_sets) {
    checkStarts(set, p.env, p.seed());
    p.descriptors.push_back(describeEpisodes(set, r.episodes, p.seed(), r.threads));  // refuses a map without a path
  }
  return p;
}

namespace {

/// The summary of one run, labelled and with the compare command that reproduces it.
RunSummary describeRun(const ComparePlan& p, size_t c, const MapSet& set, int d, const std::vector<EpisodeResult>& res) {
  const CompareRequest& r = p.request;
  RunSummary s = summarize(res);
  s.label = p.specs[c].text;
  s.controller = p.specs[c].name;
  s.params = p.params[c];
  s.maps = set.name;
  s.seed = p.seed();
  s.delay = d;
  s.fixed_delay = p.fixed_delay;
  s.conditions = p.env.conditions.name;
  s.leader_only = r.leader_only;
  s.formation = p.env.formation;
  if (p.specs[c].name == "dqn") {
    s.learned = true;
    s.model = p.model_paths[c].string();
    s.model_hash = p.models[c].hash;
    s.ablations = p.models[c].ablations;
  }
  std::ostringstream cmd;
  cmd << "compare --controllers " << p.specs[c].text << " --maps " << set.name << " --episodes " << r.episodes
      << " --seed " << p.seed();
  if (p.fixed_delay) cmd << " --delay " << d;
  if (r.conditions != "nominal") cmd << " --conditions " << r.conditions;
  if (s.learned && !r.model.empty() && p.params[c].at("model").empty()) cmd << " --model " << r.model;
  if (r.backend != "bullet") cmd << " --backend " << r.backend;
  if (r.leader_only) cmd << " --leader-only";
  if (p.env.formation.several())
    cmd << " --followers " << r.followers << " --formation " << formationName(p.env.formation.shape);
  s.command = cmd.str();
  return s;
}

}  // namespace

Comparison runComparison(const ComparePlan& p, const ControllerRegistry& registry, const ProgressFactory& progress) {
  Comparison out;
  for (size_t m = 0; m < p.map_sets.size(); ++m) {
    const MapSet& set = p.map_sets[m];
    for (int d : p.delays)
      for (size_t c = 0; c < p.specs.size(); ++c) {
        EvalOptions o;
        o.episodes = p.request.episodes;
        o.seed = p.seed();
        o.delay = d;
        o.fixed_delay = p.fixed_delay;
        o.threads = p.request.threads;
        o.env = p.env;
        o.record_trajectories = p.request.trajectories;
        o.record_formation_series = p.sweep;
        if (progress) o.progress = progress(p.specs[c].text + " on " + set.name + " (delay " + std::to_string(d) + ")");
        std::vector<EpisodeResult> res = runEpisodes(registry, p.specs[c], p.ctx, set, o);
        attachDescriptors(res, p.descriptors[m], p.env.v_max_mps);
        out.runs.push_back(describeRun(p, c, set, d, res));
        out.episodes.push_back(std::move(res));
      }
  }
  out.paired = pairedRecords(out.runs, out.episodes);
  return out;
}

}  // namespace fb
