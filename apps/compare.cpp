// compare: runs leader controllers over the same episodes and scores them with one evaluator
// (SPEC sections 6-7): prints the table, writes summary.json, episodes.csv and the figures.
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <functional>
#include <memory>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>
#include <set>
#include <thread>

#include "apps/cli.hpp"
#include "eval/comparison.hpp"
#include "eval/difficulty.hpp"
#include "eval/evaluator.hpp"
#include "eval/figures.hpp"
#include "eval/ompl_log.hpp"
#include "eval/presets.hpp"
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
    // the range is validate(CompareRequest)'s, which names the same value
    if (used != t.size()) throw fb::cli::UsageError("--delays takes integers in [0, 100], got '" + t + "'");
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

using fb::figureLabel;

/// The command line as given.
struct Args {
  std::string controllers = "dqn,apf,ompl", maps = "hard", delays_text, model, out = "results", backend = "bullet";
  std::string ompl_log, sqlite, conditions = "nominal", formation = "chain";
  int episodes = 500, delay = -1, threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int trajectories = 3, followers = 1;
  int64_t seed = 1;
  bool quiet = false, leader_only = false, list = false;
};

Args parseArgs(int argc, char** argv, const fb::ControllerRegistry& registry) {
  namespace po = fb::cli::po;
  Args a;
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("controllers", po::value<std::string>(&a.controllers)->default_value(a.controllers), "comma-separated controllers or presets, each NAME or NAME:key=value,key=value (a preset: data/controllers/NAME.yaml or a path to a .yaml file)")
      ("maps", po::value<std::string>(&a.maps)->default_value(a.maps), "easy|medium|hard|generalization (or paper)|varied|suite|FILE|DIR, or several separated by commas")
      ("episodes", po::value<int>(&a.episodes)->default_value(a.episodes), "episodes per controller and map set")
      ("seed", po::value<int64_t>(&a.seed)->default_value(a.seed), "seed of the episodes (starts, generalization maps)")
      ("delay", po::value<int>(&a.delay), "the follower's true delay [decisions of 0.2 s] (default: the conditions' draw; nominal 4); leaders assume the nominal")
      ("conditions", po::value<std::string>(&a.conditions)->default_value(a.conditions), "condition set: nominal|realistic|harsh (data/conditions/NAME.yaml) or a .yaml file: the follower's true parameters and the noise, drawn per episode")
      ("delays", po::value<std::string>(&a.delays_text), "delay sweep, e.g. 0,2,4,6,8 (writes formation_error.png/.svg)")
      ("model", po::value<std::string>(&a.model), "leader model for dqn (default: data/models/leader.pt)")
      ("out", po::value<std::string>(&a.out)->default_value(a.out), "output folder")
      ("threads", po::value<int>(&a.threads)->default_value(a.threads), "worker threads (results do not depend on it)")
      ("backend", po::value<std::string>(&a.backend)->default_value(a.backend), "collision backend of the world: bullet|fcl")
      ("trajectories", po::value<int>(&a.trajectories)->default_value(a.trajectories), "episodes drawn per run in trajectories.png")
      ("ompl-log", po::value<std::string>(&a.ompl_log), "also write OMPL benchmark logs (one .log per map set and delay) into this folder, for ompl_benchmark_statistics and Planner Arena")
      ("sqlite", po::value<std::string>(&a.sqlite), "also write the benchmark database (as ompl_benchmark_statistics makes it from the logs) to this file")
      ("followers", po::value<int>(&a.followers)->default_value(a.followers), "followers in the formation, 1 to 4")
      ("formation", po::value<std::string>(&a.formation)->default_value(a.formation), "chain (each follows the one ahead) or wedge (each holds a slot in the leader's frame)")
      ("leader-only", po::bool_switch(&a.leader_only), "score the leader by itself: follower and pair collisions do not end episodes")
      ("quiet", po::bool_switch(&a.quiet), "no progress on stderr")
      ("list-controllers", po::bool_switch(&a.list), "list every controller and preset (data/controllers/) with a one-line description");
  fb::cli::parse(argc, argv, desc,
                 "usage: compare --controllers dqn,apf,ompl [--maps easy|medium|hard|generalization|varied|suite|FILE|DIR] [--episodes 500]\n"
                 "               [--seed 1] [--delay 4 | --delays 0,2,4,6,8] [--model FILE] [--out DIR]\n\ncontrollers:\n" +
                     registry.describe());
  if (a.seed < 0) throw fb::cli::UsageError("--seed must be non-negative");
  return a;
}

using Plan = fb::ComparePlan;

/// The request of the command line, validated (as the Python module's compare() validates its own).
fb::CompareRequest request(const Args& a) {
  fb::CompareRequest r;
  r.controllers = {a.controllers};
  r.maps = splitList(a.maps);
  r.episodes = a.episodes;
  r.seed = static_cast<uint64_t>(a.seed);
  r.delay = a.delay;
  if (!a.delays_text.empty()) r.delays = parseDelays(a.delays_text);
  r.conditions = a.conditions;
  r.model = a.model;
  r.backend = a.backend;
  r.threads = a.threads;
  r.trajectories = a.trajectories;
  r.leader_only = a.leader_only;
  r.followers = a.followers;
  r.formation = a.formation;
  try {
    fb::validate(r);
  } catch (const std::invalid_argument& e) {
    throw fb::cli::UsageError(std::string("--") + e.what());
  }
  return r;
}

Plan makePlan(const Args& a, const fb::ControllerRegistry& registry, const char* argv0) {
  Plan p;
  try {
    p = fb::planComparison(request(a), registry, fb::findDataDir(argv0));
  } catch (const fb::cli::UsageError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    throw fb::cli::UsageError(m.rfind("conditions: ", 0) == 0 ? "--" + m : m);
  }
  checkWritable(a.out);
  if (!a.ompl_log.empty()) checkWritable(a.ompl_log);
  if (!a.sqlite.empty()) checkWritable(fs::absolute(a.sqlite).parent_path());
  return p;
}

/// Progress on stderr: at most once a second on a terminal, every 15 s in a log.
std::function<void(int, int)> progressPrinter(const std::string& what) {
  const bool tty = isatty(STDERR_FILENO);
  auto m = std::make_shared<std::mutex>();
  auto last = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  return [=](int done, int total) {
    std::lock_guard<std::mutex> l(*m);
    const auto now = std::chrono::steady_clock::now();
    if (done == total || now - *last > std::chrono::seconds(tty ? 1 : 15)) {
      *last = now;
      std::cerr << (tty ? "\r" : "") << "compare: " << what << ": " << done << "/" << total << " episodes"
                << (tty && done < total ? "" : "\n") << std::flush;
    }
  };
}

void printResults(const std::vector<fb::RunSummary>& runs, const std::vector<fb::PairedRecord>& paired, bool sweep) {
  std::cout << fb::formatTable(runs);
  if (!paired.empty()) {
    std::cout << "\npaired success (same episodes): A-only / B-only, McNemar exact p; on the episodes both succeed in,\n"
                 "A / B follower minimum clearance and formation error\n";
    for (const auto& r : paired) {
      const fb::PairedComparison& q = r.result;
      std::cout << "  " << runs[r.a].label << " vs " << runs[r.b].label << " on " << runs[r.a].maps;
      if (sweep) std::cout << " (delay " << runs[r.a].delay << ")";
      std::cout << ": " << q.a_only << " / " << q.b_only << ", p = " << q.p_value;
      if (q.both > 0)
        std::cout << "; both " << q.both << ": clearance " << q.both_follower_clear_a_m << " / " << q.both_follower_clear_b_m
                  << " m, formation error " << q.both_formation_err_a_m << " / " << q.both_formation_err_b_m << " m";
      std::cout << "\n";
    }
  }
  for (const auto& r : runs)
    if (r.planning_s.n > 0 && r.planning_s.mean > 0)
      std::cout << "planning time " << r.label << " on " << r.maps << ": " << r.planning_s.mean << " +- " << r.planning_s.std
                << " s per episode\n";
}

/// trajectories.png/.svg: one panel per run (the first delay of a sweep).
void writeTrajectories(const Plan& p, const std::vector<fb::RunSummary>& runs,
                       const std::vector<std::vector<fb::EpisodeResult>>& all, const fs::path& out) {
  std::vector<fb::TrajectoryPanel> panels;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (p.sweep && runs[i].delay != p.delays.front()) continue;
    fb::TrajectoryPanel panel;
    panel.title = figureLabel(p.specs[0]) + " - " + runs[i].maps;
    for (const auto& spec : p.specs)
      if (spec.text == runs[i].label) panel.title = figureLabel(spec) + " - " + runs[i].maps;
    panel.map = p.map_sets[0].map_for(0, fb::episodeSeed(p.seed(), 0));
    for (const auto& set : p.map_sets)
      if (set.name == runs[i].maps) panel.map = set.map_for(0, fb::episodeSeed(p.seed(), 0));
    for (const auto& e : all[i]) {
      if (e.leader_traj.empty() || e.map_name != all[i][0].map_name) continue;
      panel.leader.push_back(e.leader_traj);
      panel.follower.push_back(e.follower_traj);
      panel.other_followers.push_back(e.other_follower_trajs);
      panel.outcomes.push_back(fb::outcomeName(e.outcome));
    }
    panels.push_back(std::move(panel));
  }
  fb::writeTrajectoryFigure(panels, out / "trajectories");
}

/// The mean formation error over time of one run's episodes (NaN where fewer than 5 remain).
fb::ErrorSeries meanErrorSeries(const fb::RunSummary& run, const std::vector<fb::EpisodeResult>& res) {
  fb::ErrorSeries s;
  s.label = "delay " + std::to_string(run.delay);
  size_t longest = 0;
  for (const auto& e : res) longest = std::max(longest, e.formation_err_series.size());
  for (size_t k = 0; k < longest; ++k) {
    double sum = 0;
    int n = 0;
    for (const auto& e : res)
      if (k < e.formation_err_series.size()) sum += e.formation_err_series[k], ++n;
    s.t_s.push_back(0.2 * (k + 1));
    s.mean.push_back(n >= 5 ? sum / n : std::nan(""));
  }
  return s;
}

/// delay_sweep*.png/.svg: success and mean formation error against the follower's true delay,
/// one line per controller, in two panels (leaders assume the nominal delay throughout).
void writeDelayPanels(const Args& a, const Plan& p, const std::vector<fb::RunSummary>& runs, const fb::MapSet& set,
                      const fs::path& stem) {
  fb::LinePanel success{"success", "success", {}, true}, error{"formation error", "mean |d_pair - d_des| [m]", {}, false};
  for (const auto& spec : p.specs) {
    fb::LineSeries s{figureLabel(spec), {}, {}, {}}, e{figureLabel(spec), {}, {}, {}};
    for (const auto& r : runs)
      if (r.label == spec.text && r.maps == set.name) {
        s.x.push_back(r.delay), s.y.push_back(r.rate(0));
        e.x.push_back(r.delay), e.y.push_back(r.formation_err_m.mean);
      }
    success.series.push_back(std::move(s));
    error.series.push_back(std::move(e));
  }
  fb::writeLineFigure({success, error},
                      "against the follower's true delay, leaders assuming " + std::to_string(p.env.follower.delay_decisions) +
                          " - " + set.name + " (" + std::to_string(a.episodes) + " episodes each)",
                      "the follower's true delay (decisions of 0.2 s)", stem);
}

/// formation_error.png/.svg, success_vs_delay*.png/.svg and delay_sweep*.png/.svg of a delay sweep.
void writeSweepFigures(const Args& a, const Plan& p, const std::vector<fb::RunSummary>& runs,
                       const std::vector<std::vector<fb::EpisodeResult>>& all, const fs::path& out) {
  std::vector<fb::ErrorPanel> ep;
  for (const auto& spec : p.specs)
    for (const auto& set : p.map_sets) {
      fb::ErrorPanel panel;
      panel.title = figureLabel(spec) + " - " + set.name;
      for (size_t i = 0; i < runs.size(); ++i)
        if (runs[i].label == spec.text && runs[i].maps == set.name) panel.series.push_back(meanErrorSeries(runs[i], all[i]));
      ep.push_back(std::move(panel));
    }
  fb::writeFormationErrorFigure(ep, out / "formation_error");
  for (const auto& set : p.map_sets) {
    std::vector<fb::SuccessCurve> curves;
    for (const auto& spec : p.specs) {
      fb::SuccessCurve c;
      c.label = figureLabel(spec);
      for (const auto& r : runs)
        if (r.label == spec.text && r.maps == set.name) {
          c.x.push_back(r.delay);
          c.success.push_back(r.rate(0));
          c.lo.push_back(r.intervals[0].lo);
          c.hi.push_back(r.intervals[0].hi);
        }
      curves.push_back(std::move(c));
    }
    const std::string stem = p.map_sets.size() == 1 ? "success_vs_delay" : "success_vs_delay_" + fb::safeName(set.name);
    fb::writeSuccessFigure(curves,
                           {"success against follower delay - " + set.name + " (" + std::to_string(a.episodes) + " episodes each)",
                            "follower delay (decisions of 0.2 s)", {}},
                           out / stem);
    writeDelayPanels(a, p, runs, set,
                     out / (p.map_sets.size() == 1 ? "delay_sweep" : "delay_sweep_" + fb::safeName(set.name)));
  }
}

/// ", chain of 3" with several followers, else nothing: what a figure's title adds.
std::string formationTitle(const fb::FormationSettings& f) {
  return f.several() ? std::string(", ") + fb::formationName(f.shape) + " of " + std::to_string(f.followers) : "";
}

/// success_vs_difficulty*.png/.svg for each map set whose episodes span several difficulty bins
/// (the first delay of a sweep). Returns the stems written.
std::vector<std::string> writeDifficultyFigures(const Args& a, const Plan& p, const std::vector<fb::RunSummary>& runs,
                                                const fs::path& out) {
  std::vector<std::string> stems;
  for (const auto& set : p.map_sets) {
    std::vector<fb::SuccessCurve> curves;
    std::set<int> bins;
    for (size_t i = 0; i < runs.size(); ++i) {
      if (runs[i].maps != set.name || runs[i].delay != p.delays.front()) continue;
      fb::SuccessCurve c;
      c.label = figureLabel(p.specs[i % p.specs.size()]);
      for (const auto& b : runs[i].by_difficulty) {
        c.x.push_back(b.bin + 1);
        c.success.push_back(double(b.successes) / b.episodes);
        c.lo.push_back(b.interval.lo);
        c.hi.push_back(b.interval.hi);
        bins.insert(b.bin);
      }
      curves.push_back(std::move(c));
    }
    if (bins.size() < 2) continue;
    std::vector<std::pair<int, std::string>> ticks;
    for (int b = 0; b < fb::kDifficultyBins; ++b) ticks.push_back({b + 1, fb::difficultyBinLabel(b)});
    const std::string stem =
        p.map_sets.size() == 1 ? "success_vs_difficulty" : "success_vs_difficulty_" + fb::safeName(set.name);
    fb::writeSuccessFigure(curves,
                           {"success by map difficulty - " + set.name + formationTitle(p.env.formation) + " (" +
                                std::to_string(a.episodes) + " episodes each, delay " + std::to_string(p.delays.front()) + ")",
                            "difficulty bin (quintiles of the suite's difficulty index)", ticks},
                           out / stem);
    stems.push_back(stem);
  }
  return stems;
}

}  // namespace

int main(int argc, char** argv) {
  fb::configureTorchRuntime();
  return fb::cli::run("compare", [&] {
    const fb::ControllerRegistry registry = fb::builtinControllers();
    const Args a = parseArgs(argc, argv, registry);
    if (a.list) {
      std::cout << fb::listControllers(registry, fb::findDataDir(argv[0]) / "controllers");
      return 0;
    }
    const Plan p = makePlan(a, registry, argv[0]);  // validates everything before running anything

    const auto t_start = std::chrono::steady_clock::now();
    const fb::Comparison cmp = fb::runComparison(p, registry, a.quiet ? fb::ProgressFactory{} : progressPrinter);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    const std::vector<fb::RunSummary>& runs = cmp.runs;
    const std::vector<std::vector<fb::EpisodeResult>>& all = cmp.episodes;
    const std::vector<fb::PairedRecord>& paired = cmp.paired;
    printResults(runs, paired, p.sweep);

    // Outputs: everything through temporary names and renames.
    const fs::path out(a.out);
    fb::writeFileAtomically(out / "episodes.csv", fb::episodesCsv(runs, all));
    if (a.trajectories > 0) writeTrajectories(p, runs, all, out);
    if (p.sweep) writeSweepFigures(a, p, runs, all, out);
    const std::vector<std::string> difficulty_stems = writeDifficultyFigures(a, p, runs, out);
    fb::writeFileAtomically(out / "summary.json", fb::summaryJson(runs, paired));
    if (!a.ompl_log.empty() || !a.sqlite.empty()) {
      std::string line = "compare";
      for (int i = 1; i < argc; ++i) line += std::string(" ") + argv[i];
      const auto experiments = fb::benchmarkExperiments(
          runs, all, {line, wall, p.env.max_decisions * p.env.substeps * p.env.physics_dt_s, ""});
      if (!a.ompl_log.empty()) fb::writeOmplLogs(a.ompl_log, experiments);
      if (!a.sqlite.empty()) fb::writeBenchmarkDatabase(a.sqlite, experiments);
    }
    std::cerr << "compare: " << runs.size() << " runs in " << std::fixed << std::setprecision(1) << wall << " s; wrote " << a.out
              << "/{summary.json, episodes.csv, trajectories.png, trajectories.svg"
              << (p.sweep ? ", formation_error.{png,svg}, success_vs_delay*.{png,svg}, delay_sweep*.{png,svg}" : "")
              << (difficulty_stems.empty() ? "" : ", success_vs_difficulty*.{png,svg}") << "}\n";
    return 0;
  });
}
