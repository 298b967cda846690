#include "eval/evaluator.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <mutex>
#include <thread>
#include <unistd.h>

#include "eval/difficulty.hpp"
#include "world/seeding.hpp"
#include "world/map_generator.hpp"

namespace fb {

MapSet resolveMapSet(const std::string& spec, const std::filesystem::path& data_dir) {
  namespace fs = std::filesystem;
  MapSet set;
  set.name = spec;
  if (spec == "easy" || spec == "medium" || spec == "hard") {
    const fs::path file = data_dir / "maps" / (spec + ".yaml");
    auto map = std::make_shared<const Map>(fs::exists(file) ? loadMap(file) : buildRoom(fixedRoom(spec)));
    set.map_for = [map](int, uint64_t) { return *map; };
    set.fixed_maps = 1;
  } else if (spec == "suite" || spec == "clutter") {
    set = resolveMapSet((data_dir / "maps" / spec).string(), data_dir);
    set.name = spec;
  } else if (spec == "generalization" || spec == "paper") {
    set.map_for = [](int, uint64_t seed) { return generalizationMap(episodeMapSeed(seed, 0x6E6Full)); };
  } else if (spec == "varied") {
    set.map_for = [](int, uint64_t seed) { return variedMap(episodeMapSeed(seed, 0x7A61ull)); };
  } else if (fs::is_directory(spec)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(spec))
      if (e.path().extension() == ".yaml" || e.path().extension() == ".yml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw MapError(spec + ": no *.yaml map files in this folder");
    auto maps = std::make_shared<std::vector<Map>>();
    for (const auto& f : files) maps->push_back(loadMap(f));
    set.map_for = [maps](int i, uint64_t) { return (*maps)[i % maps->size()]; };
    set.fixed_maps = static_cast<int>(maps->size());
  } else if (fs::exists(spec)) {
    auto map = std::make_shared<const Map>(loadMap(spec));
    set.map_for = [map](int, uint64_t) { return *map; };
    set.fixed_maps = 1;
  } else {
    throw MapError(spec + ": no such map (give easy, medium, hard, generalization (or paper), varied, suite, clutter, a map file or a folder of maps)");
  }
  return set;
}

void checkStarts(const MapSet& set, const EnvSettings& settings, uint64_t seed) {
  FormationEnv env(settings);
  for (int i = 0; i < std::max(1, set.fixed_maps); ++i) {
    const uint64_t s = episodeSeed(seed, i);
    env.reset(set.map_for(i, s), s);
  }
}

std::string robotName(int robot) {
  if (robot < 0) return "map";
  return robot == 0 ? "leader" : "follower" + std::to_string(robot);
}

namespace {

/// Every follower's figures after a decision (or at the start, `decision_s` 0).
void trackFollowers(const FormationEnv& env, std::vector<FollowerRecord>& fs, std::vector<double>& err_sum,
                    double decision_s) {
  for (int k = 0; k < env.followerCount(); ++k) {
    FollowerRecord& f = fs[static_cast<size_t>(k)];
    f.min_clear_m = std::min(f.min_clear_m, env.followerClearance(k));
    if (decision_s <= 0) continue;
    const double err = env.formationError(k);
    err_sum[static_cast<size_t>(k)] += err;
    f.formation_err_max_m = std::max(f.formation_err_max_m, err);
    if (env.followerObstacleDistance(k) < env.settings().reward.follower_buffer_m) f.buffer_s += decision_s;
  }
}

/// The episode's follower columns from each follower's: the least clearance, the worst formation
/// error and buffer time; per follower too when there are several.
void settleFollowers(EpisodeResult& r, std::vector<FollowerRecord>& fs, const std::vector<double>& err_sum) {
  r.formation_err_mean_m = r.formation_err_max_m = r.follower_buffer_s = 0.0;
  r.follower_min_clear_m = fs[0].min_clear_m;
  for (size_t k = 0; k < fs.size(); ++k) {
    fs[k].formation_err_mean_m = err_sum[k] / r.decisions;
    r.formation_err_mean_m = std::max(r.formation_err_mean_m, fs[k].formation_err_mean_m);
    r.formation_err_max_m = std::max(r.formation_err_max_m, fs[k].formation_err_max_m);
    r.follower_min_clear_m = std::min(r.follower_min_clear_m, fs[k].min_clear_m);
    r.follower_buffer_s = std::max(r.follower_buffer_s, fs[k].buffer_s);
  }
  if (fs.size() > 1) r.followers = fs;
}

EpisodeResult runOne(Controller& ctrl, FormationEnv& env, const Map& map, int index, uint64_t seed,
                     const EvalOptions& o) {
  using Clock = std::chrono::steady_clock;
  EpisodeResult r;
  r.index = index;
  r.seed = seed;
  r.map_name = map.name;
  env.reset(map, seed);
  if (o.env.conditions.active()) r.true_follower = env.conditions().follower;
  const bool record = index < o.record_trajectories;
  startEpisode(ctrl, env, seed);
  const double decision_s = env.settings().substeps * env.settings().physics_dt_s;
  const size_t n = static_cast<size_t>(env.followerCount());
  std::vector<FollowerRecord> fs(n, FollowerRecord{env.settings().clearance_cap_m});
  std::vector<double> err_sum(n, 0.0);
  double us_sum = 0.0;
  r.leader_min_clear_m = env.leaderClearance();
  trackFollowers(env, fs, err_sum, 0.0);
  r.other_follower_trajs.resize(record ? n - 1 : 0);
  auto remember = [&] {
    if (!record) return;
    r.leader_traj.push_back(env.leader()), r.follower_traj.push_back(env.follower());
    for (size_t k = 1; k < n; ++k) r.other_follower_trajs[k - 1].push_back(env.follower(static_cast<int>(k)));
  };
  remember();
  StepResult step;
  do {
    const LeaderView view = env.view();
    const auto t0 = Clock::now();
    const ControlOutput out = ctrl.command(view);
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    us_sum += us;
    r.decision_us_max = std::max(r.decision_us_max, us);
    if (out.status != ControlStatus::kOk && r.failure.empty()) r.failure = controlStatusName(out.status);
    const Vec2 lp = env.leader().position();
    std::vector<Vec2> fp(n);
    for (size_t k = 0; k < n; ++k) fp[k] = env.follower(static_cast<int>(k)).position();
    step = env.step(out.command);
    ++r.decisions;
    r.leader_path_m += (env.leader().position() - lp).norm();
    for (size_t k = 0; k < n; ++k) fs[k].path_m += (env.follower(static_cast<int>(k)).position() - fp[k]).norm();
    r.leader_min_clear_m = std::min(r.leader_min_clear_m, env.leaderClearance());
    trackFollowers(env, fs, err_sum, decision_s);
    remember();
    if (o.record_formation_series) {
      double worst = 0.0;
      for (size_t k = 0; k < n; ++k) worst = std::max(worst, env.formationError(static_cast<int>(k)));
      r.formation_err_series.push_back(static_cast<float>(worst));
    }
  } while (!step.terminated && !step.truncated);
  r.outcome = step.outcome;
  r.time_s = r.decisions * decision_s;
  r.final_dist_m = (env.leader().position() - map.goal.position).norm();
  r.follower_path_m = fs[0].path_m;
  settleFollowers(r, fs, err_sum);
  if (n > 1 && env.collision().first >= 0)
    r.collision = robotName(env.collision().first) + "-" + robotName(env.collision().second);
  r.decision_us_mean = us_sum / r.decisions;
  const ControllerStats st = ctrl.stats();
  r.planning_s = st.planning_time_s;
  r.plans = st.plans;
  r.shielded = st.shielded;
  r.interventions = st.interventions;
  return r;
}

}  // namespace

std::vector<EpisodeResult> runEpisodes(const ControllerRegistry& registry, const ControllerSpec& spec,
                                       const ControllerContext& ctx, const MapSet& maps, const EvalOptions& o) {
  std::vector<EpisodeResult> results(o.episodes);
  std::atomic<int> next{0}, done{0};
  std::exception_ptr error;
  std::mutex m;
  auto worker = [&] {
    try {
      auto ctrl = registry.create(spec, ctx);
      EnvSettings es = o.env;
      if (const auto g = ctrl->guidance()) es.guidance = *g;  // what a learned leader was trained to observe
      if (const auto sn = ctrl->sensing()) es.sensing = *sn;
      FormationEnv env(es);
      if (o.fixed_delay) env.setFollowerDelay(o.delay);
      for (int i = next++; i < o.episodes; i = next++) {
        {
          std::lock_guard<std::mutex> l(m);
          if (error) return;
        }
        const uint64_t seed = episodeSeed(o.seed, i);
        results[i] = runOne(*ctrl, env, maps.map_for(i, seed), i, seed, o);
        const int d = ++done;
        if (o.progress) o.progress(d, o.episodes);
      }
    } catch (...) {
      std::lock_guard<std::mutex> l(m);
      if (!error) error = std::current_exception();
      next = o.episodes;
    }
  };
  const int n = std::max(1, std::min(o.threads, o.episodes));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return results;
}

namespace {

/// With several followers: each follower's means over the episodes, and the collisions by robots.
void summarizeFollowers(const std::vector<EpisodeResult>& results, RunSummary& s) {
  std::map<std::string, int> collisions;
  for (const auto& r : results) {
    if (!r.collision.empty()) ++collisions[r.collision];
    if (s.followers.size() < r.followers.size()) s.followers.resize(r.followers.size());
    for (size_t k = 0; k < r.followers.size(); ++k) {
      FollowerRecord& f = s.followers[k];
      const FollowerRecord& e = r.followers[k];
      f.min_clear_m += e.min_clear_m / results.size(), f.buffer_s += e.buffer_s / results.size();
      f.formation_err_mean_m += e.formation_err_mean_m / results.size();
      f.formation_err_max_m += e.formation_err_max_m / results.size(), f.path_m += e.path_m / results.size();
    }
  }
  s.collisions.assign(collisions.begin(), collisions.end());
}

}  // namespace

RunSummary summarize(const std::vector<EpisodeResult>& results) {
  RunSummary s;
  s.episodes = static_cast<int>(results.size());
  std::vector<double> time, fd, fe, fem, lp, fp, lc, fc, fb_s, us, plan, score;
  std::map<std::string, int> failures;
  for (const auto& r : results) {
    for (int k = 0; k < 5; ++k)
      if (r.outcome == kOutcomes[k]) ++s.counts[k];
    if (r.outcome == Outcome::kSuccess) time.push_back(r.time_s);
    fd.push_back(r.final_dist_m);
    fe.push_back(r.formation_err_mean_m);
    fem.push_back(r.formation_err_max_m);
    lp.push_back(r.leader_path_m);
    fp.push_back(r.follower_path_m);
    lc.push_back(r.leader_min_clear_m);
    fc.push_back(r.follower_min_clear_m);
    fb_s.push_back(r.follower_buffer_s);
    us.push_back(r.decision_us_mean);
    plan.push_back(r.planning_s);
    s.decision_us_max = std::max(s.decision_us_max, r.decision_us_max);
    s.shielded += r.shielded;
    s.interventions += r.interventions;
    if (!r.failure.empty()) ++failures[r.failure];
    if (std::isfinite(r.score)) score.push_back(r.score);
  }
  if (!score.empty()) s.score_mean = meanStd(score).mean;
  summarizeFollowers(results, s);
  s.by_difficulty = byDifficulty(results);
  for (int k = 0; k < 5; ++k) s.intervals[k] = wilsonInterval(s.counts[k], s.episodes);
  s.time_s = meanStd(time);
  s.final_dist_m = meanStd(fd);
  s.formation_err_m = meanStd(fe);
  s.formation_err_max_m = meanStd(fem);
  s.leader_path_m = meanStd(lp);
  s.follower_path_m = meanStd(fp);
  s.leader_min_clear_m = meanStd(lc);
  s.follower_min_clear_m = meanStd(fc);
  s.follower_buffer_s = meanStd(fb_s);
  s.decision_us = meanStd(us);
  s.planning_s = meanStd(plan);
  s.failures.assign(failures.begin(), failures.end());
  return s;
}

}  // namespace fb
