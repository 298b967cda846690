// compare: runs leader controllers over the same episodes and scores them with one evaluator
// (SPEC sections 6-7): prints the table, writes summary.json, episodes.csv and the figures.
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "apps/cli.hpp"
#include "eval/evaluator.hpp"
#include "eval/figures.hpp"
#include "eval/ompl_log.hpp"
#include "eval/report.hpp"
#include "learning/dqn_controller.hpp"
#include "learning/runtime.hpp"
#include "world/map.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string t; std::getline(ss, t, ',');)
    if (!t.empty()) out.push_back(t);
  return out;
}

std::vector<int> parseDelays(const std::string& s) {
  std::vector<int> out;
  for (const auto& t : splitList(s)) {
    size_t used = 0;
    int d = -1;
    try {
      d = std::stoi(t, &used);
    } catch (...) {
      used = 0;
    }
    if (used != t.size() || d < 0 || d > 100) throw fb::cli::UsageError("--delays takes integers in [0, 100], got '" + t + "'");
    out.push_back(d);
  }
  if (out.empty()) throw fb::cli::UsageError("--delays is empty");
  return out;
}

/// Fails early (before any episode runs) when --out cannot be written.
void checkWritable(const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (!fs::is_directory(out)) throw fb::cli::UsageError(out.string() + ": cannot create the output folder");
  const fs::path probe = out / (".write-test-" + std::to_string(::getpid()));
  try {
    fb::writeFileAtomically(probe, "");
  } catch (const std::exception&) {
    throw fb::cli::UsageError(out.string() + ": the output folder is not writable");
  }
  fs::remove(probe);
}

}  // namespace

/// A controller's name in figures: a dqn's model by its file name, not its path.
std::string figureLabel(const fb::ControllerSpec& spec) {
  if (spec.name == "dqn" && spec.params.count("model"))
    return "dqn " + std::filesystem::path(spec.params.at("model")).stem().string();
  return spec.text;
}

int main(int argc, char** argv) {
  fb::configureTorchRuntime();
  namespace po = fb::cli::po;
  return fb::cli::run("compare", [&] {
    std::string controllers = "dqn,apf,ompl", maps = "hard", delays_text, model, out = "results", backend = "bullet";
    std::string ompl_log;
    int episodes = 500, delay = 4, threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    int trajectories = 3;
    int64_t seed_arg = 1;
    bool quiet = false, leader_only = false;
    const fb::ControllerRegistry registry = fb::builtinControllers();
    po::options_description desc("Options");
    desc.add_options()("help,h", "show this help")
        ("controllers", po::value<std::string>(&controllers)->default_value(controllers), "comma-separated controllers, each NAME or NAME:key=value,key=value")
        ("maps", po::value<std::string>(&maps)->default_value(maps), "easy|medium|hard|generalization|varied|FILE|DIR, or several separated by commas")
        ("episodes", po::value<int>(&episodes)->default_value(episodes), "episodes per controller and map set")
        ("seed", po::value<int64_t>(&seed_arg)->default_value(seed_arg), "seed of the episodes (starts, generalization maps)")
        ("delay", po::value<int>(&delay)->default_value(delay), "follower delay [decisions of 0.2 s]")
        ("delays", po::value<std::string>(&delays_text), "delay sweep, e.g. 0,2,4,6,8 (writes formation_error.png/.svg)")
        ("model", po::value<std::string>(&model), "leader model for dqn (default: data/models/leader.pt)")
        ("out", po::value<std::string>(&out)->default_value(out), "output folder")
        ("threads", po::value<int>(&threads)->default_value(threads), "worker threads (results do not depend on it)")
        ("backend", po::value<std::string>(&backend)->default_value(backend), "collision backend of the world: bullet|fcl")
        ("trajectories", po::value<int>(&trajectories)->default_value(trajectories), "episodes drawn per run in trajectories.png")
        ("ompl-log", po::value<std::string>(&ompl_log), "also write OMPL benchmark logs (one .log per map set and delay) into this folder, for ompl_benchmark_statistics and Planner Arena")
        ("leader-only", po::bool_switch(&leader_only), "score the leader by itself: follower and pair collisions do not end episodes")
        ("quiet", po::bool_switch(&quiet), "no progress on stderr");
    fb::cli::parse(argc, argv, desc,
                   "usage: compare --controllers dqn,apf,ompl [--maps easy|medium|hard|generalization|FILE|DIR] [--episodes 500]\n"
                   "               [--seed 1] [--delay 4 | --delays 0,2,4,6,8] [--model FILE] [--out DIR]\n\ncontrollers:\n" +
                       registry.describe());
    if (seed_arg < 0) throw fb::cli::UsageError("--seed must be non-negative");
    const uint64_t seed = static_cast<uint64_t>(seed_arg);
    if (episodes < 1 || episodes > 1000000) throw fb::cli::UsageError("--episodes must be in [1, 1000000]");
    if (delay < 0 || delay > 100) throw fb::cli::UsageError("--delay must be in [0, 100]");
    if (threads < 1 || threads > 256) throw fb::cli::UsageError("--threads must be in [1, 256]");
    if (trajectories < 0 || trajectories > 20) throw fb::cli::UsageError("--trajectories must be in [0, 20]");
    const std::vector<int> delays = delays_text.empty() ? std::vector<int>{delay} : parseDelays(delays_text);
    const bool sweep = !delays_text.empty();

    const fs::path data_dir = fb::findDataDir(argv[0]);
    fb::ControllerContext ctx;
    ctx.model_path = model.empty() ? data_dir / "models" / "leader.pt" : fs::path(model);
    // Validate everything before running anything.
    const std::vector<fb::ControllerSpec> specs = fb::parseControllerList(controllers);
    std::vector<fb::Params> params;
    for (const auto& s : specs) params.push_back(registry.effectiveParams(s));
    // The model of every learned controller, loaded (and so checked) once before any episode.
    std::vector<fb::ModelInfo> models(specs.size());
    std::vector<fs::path> model_paths(specs.size());
    for (size_t c = 0; c < specs.size(); ++c)
      if (specs[c].name == "dqn") {
        model_paths[c] = fb::dqnModelPath(params[c], ctx);
        models[c] = fb::loadModel(model_paths[c]).info;
      }
    for (const auto& s : specs) registry.create(s, ctx);
    std::vector<fb::MapSet> map_sets;
    for (const auto& m : splitList(maps)) map_sets.push_back(fb::resolveMapSet(m, data_dir));
    if (map_sets.empty()) throw fb::cli::UsageError("--maps is empty");
    fb::EnvSettings env;
    env.collision_backend = backend;
    env.follower_collisions = !leader_only;
    fb::validate(env);
    for (const auto& set : map_sets) fb::checkStarts(set, env, seed);
    checkWritable(out);
    if (!ompl_log.empty()) checkWritable(ompl_log);

    std::vector<fb::RunSummary> runs;
    std::vector<std::vector<fb::EpisodeResult>> all;
    const bool tty = isatty(STDERR_FILENO);
    const auto t_start = std::chrono::steady_clock::now();
    for (const auto& set : map_sets) {
      for (int d : delays) {
        for (size_t c = 0; c < specs.size(); ++c) {
          fb::EvalOptions o;
          o.episodes = episodes;
          o.seed = seed;
          o.delay = d;
          o.threads = threads;
          o.env = env;
          o.record_trajectories = trajectories;
          o.record_formation_series = sweep;
          std::mutex pm;
          auto last = std::chrono::steady_clock::now();
          const std::string what = specs[c].text + " on " + set.name + " (delay " + std::to_string(d) + ")";
          if (!quiet) {
            o.progress = [&](int done, int total) {
              std::lock_guard<std::mutex> l(pm);
              const auto now = std::chrono::steady_clock::now();
              if (done == total || now - last > std::chrono::seconds(tty ? 1 : 15)) {
                last = now;
                std::cerr << (tty ? "\r" : "") << "compare: " << what << ": " << done << "/" << total << " episodes"
                          << (tty && done < total ? "" : "\n") << std::flush;
              }
            };
          }
          std::vector<fb::EpisodeResult> res = fb::runEpisodes(registry, specs[c], ctx, set, o);
          fb::RunSummary s = fb::summarize(res);
          s.label = specs[c].text;
          s.controller = specs[c].name;
          s.params = params[c];
          s.maps = set.name;
          s.seed = seed;
          s.delay = d;
          s.leader_only = leader_only;
          if (specs[c].name == "dqn") {
            s.learned = true;
            s.model = model_paths[c].string();
            s.model_hash = models[c].hash;
            s.ablations = models[c].ablations;
          }
          std::ostringstream cmd;
          cmd << "compare --controllers " << specs[c].text << " --maps " << set.name << " --episodes " << episodes
              << " --seed " << seed << " --delay " << d;
          if (s.learned && !model.empty() && params[c].at("model").empty()) cmd << " --model " << model;
          if (backend != "bullet") cmd << " --backend " << backend;
          if (leader_only) cmd << " --leader-only";
          s.command = cmd.str();
          runs.push_back(std::move(s));
          all.push_back(std::move(res));
        }
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

    std::cout << fb::formatTable(runs);
    // Paired comparisons between the controllers of each map set and delay.
    const std::vector<fb::PairedRecord> paired = fb::pairedRecords(runs, all);
    if (!paired.empty()) {
      std::cout << "\npaired success (same episodes): A-only / B-only, McNemar exact p\n";
      for (const auto& r : paired) {
        const fb::PairedComparison& p = r.result;
        std::cout << "  " << runs[r.a].label << " vs " << runs[r.b].label << " on " << runs[r.a].maps;
        if (sweep) std::cout << " (delay " << runs[r.a].delay << ")";
        std::cout << ": " << p.a_only << " / " << p.b_only << ", p = " << p.p_value << "\n";
      }
    }
    for (const auto& r : runs)
      if (r.planning_s.n > 0 && r.planning_s.mean > 0)
        std::cout << "planning time " << r.label << " on " << r.maps << ": " << r.planning_s.mean << " +- " << r.planning_s.std
                  << " s per episode\n";

    // Outputs: everything through temporary names and renames.
    fb::writeFileAtomically(fs::path(out) / "episodes.csv", fb::episodesCsv(runs, all));
    std::vector<fb::TrajectoryPanel> panels;
    for (size_t i = 0; i < runs.size(); ++i) {
      if (sweep && runs[i].delay != delays.front()) continue;
      fb::TrajectoryPanel p;
      p.title = figureLabel(specs[0]) + " - " + runs[i].maps;
      for (const auto& spec : specs)
        if (spec.text == runs[i].label) p.title = figureLabel(spec) + " - " + runs[i].maps;
      p.map = map_sets[0].map_for(0, fb::episodeSeed(seed, 0));
      for (const auto& set : map_sets)
        if (set.name == runs[i].maps) p.map = set.map_for(0, fb::episodeSeed(seed, 0));
      for (const auto& e : all[i]) {
        if (e.leader_traj.empty() || e.map_name != all[i][0].map_name) continue;
        p.leader.push_back(e.leader_traj);
        p.follower.push_back(e.follower_traj);
        p.outcomes.push_back(fb::outcomeName(e.outcome));
      }
      panels.push_back(std::move(p));
    }
    if (trajectories > 0) fb::writeTrajectoryFigure(panels, fs::path(out) / "trajectories");
    if (sweep) {
      std::vector<fb::ErrorPanel> ep;
      for (size_t c = 0; c < specs.size(); ++c) {
        for (const auto& set : map_sets) {
          fb::ErrorPanel panel;
          panel.title = specs[c].text + " - " + set.name;
          for (size_t i = 0; i < runs.size(); ++i) {
            if (runs[i].label != specs[c].text || runs[i].maps != set.name) continue;
            fb::ErrorSeries s;
            s.label = "delay " + std::to_string(runs[i].delay);
            size_t longest = 0;
            for (const auto& e : all[i]) longest = std::max(longest, e.formation_err_series.size());
            for (size_t k = 0; k < longest; ++k) {
              double sum = 0;
              int n = 0;
              for (const auto& e : all[i])
                if (k < e.formation_err_series.size()) sum += e.formation_err_series[k], ++n;
              s.t_s.push_back(0.2 * (k + 1));
              s.mean.push_back(n >= 5 ? sum / n : std::nan(""));
            }
            panel.series.push_back(std::move(s));
          }
          ep.push_back(std::move(panel));
        }
      }
      fb::writeFormationErrorFigure(ep, fs::path(out) / "formation_error");
      for (const auto& set : map_sets) {
        std::vector<fb::SweepSeries> sweep_series;
        for (const auto& spec : specs) {
          fb::SweepSeries ss;
          ss.label = figureLabel(spec);
          for (const auto& r : runs)
            if (r.label == spec.text && r.maps == set.name) {
              ss.delay.push_back(r.delay);
              ss.success.push_back(r.rate(0));
              ss.lo.push_back(r.intervals[0].lo);
              ss.hi.push_back(r.intervals[0].hi);
            }
          sweep_series.push_back(std::move(ss));
        }
        std::string safe = set.name;  // a map set may be a path
        for (char& ch : safe)
          if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-') ch = '_';
        const std::string stem = map_sets.size() == 1 ? "success_vs_delay" : "success_vs_delay_" + safe;
        fb::writeSuccessSweepFigure(sweep_series, "success against follower delay - " + set.name + " (" +
                                                      std::to_string(episodes) + " episodes each)",
                                    fs::path(out) / stem);
      }
    }
    fb::writeFileAtomically(fs::path(out) / "summary.json", fb::summaryJson(runs, paired));
    if (!ompl_log.empty()) {
      std::string line = "compare";
      for (int a = 1; a < argc; ++a) line += std::string(" ") + argv[a];
      fb::writeOmplLogs(ompl_log, runs, all, {line, wall, env.max_decisions * env.substeps * env.physics_dt_s});
    }
    std::cerr << "compare: " << runs.size() << " runs in " << static_cast<int>(wall) << " s; wrote " << out
              << "/{summary.json, episodes.csv, trajectories.png, trajectories.svg" << (sweep ? ", formation_error.{png,svg}, success_vs_delay*.{png,svg}" : "")
              << "}\n";
    return 0;
  });
}
