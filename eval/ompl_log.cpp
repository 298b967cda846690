#include "eval/ompl_log.hpp"

#include <ompl/config.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <chrono>
#include <ctime>
#include <iomanip>
#include <map>
#include <sstream>
#include <thread>

#include "world/map.hpp"

namespace fb {
namespace {

/// One per-run property: its name and SQL type as the log declares it, and its value.
struct Property {
  const char* name;
  const char* type;
  std::string (*value)(const RunSummary&, const EpisodeResult&);
};


/// A value on one line with no "; " separators inside.
std::string field(std::string s) {
  for (char& c : s)
    if (c == ';' || c == '\n' || c == '\r') c = ',';
  return s;
}

int statusIndex(Outcome o) {
  for (size_t k = 0; k < kOutcomes.size(); ++k)
    if (kOutcomes[k] == o) return static_cast<int>(k);
  return -1;
}

/// The run properties, sorted by name as OMPL sorts them. `time` is the controller's compute
/// (planning plus every decision), the planner-benchmark meaning of time.
const std::vector<Property>& properties() {
  static const std::vector<Property> p{
      {"decision time mean", "REAL", [](const RunSummary&, const EpisodeResult& e) { return benchmarkNumber(e.decision_us_mean * 1e-6); }},
      {"decisions", "INTEGER", [](const RunSummary&, const EpisodeResult& e) { return std::to_string(e.decisions); }},
      {"episode", "INTEGER", [](const RunSummary&, const EpisodeResult& e) { return std::to_string(e.index); }},
      {"episode time", "REAL", [](const RunSummary&, const EpisodeResult& e) { return benchmarkNumber(e.time_s); }},
      {"failure", "VARCHAR(64)", [](const RunSummary&, const EpisodeResult& e) { return field(e.failure); }},
      {"final distance", "REAL", [](const RunSummary&, const EpisodeResult& e) { return benchmarkNumber(e.final_dist_m); }},
      {"follower buffer time", "REAL", [](const RunSummary&, const EpisodeResult& e) { return benchmarkNumber(e.follower_buffer_s); }},
      {"follower min clearance", "REAL", [](const RunSummary&, const EpisodeResult& e) { return benchmarkNumber(e.follower_min_clear_m); }},
      {"follower path length", "REAL", [](const RunSummary&, const EpisodeResult& e) { return benchmarkNumber(e.follower_path_m); }},
      {"formation error max", "REAL", [](const RunSummary&, const EpisodeResult& e) { return benchmarkNumber(e.formation_err_max_m); }},
      {"formation error mean", "REAL", [](const RunSummary&, const EpisodeResult& e) { return benchmarkNumber(e.formation_err_mean_m); }},
      {"leader min clearance", "REAL", [](const RunSummary&, const EpisodeResult& e) { return benchmarkNumber(e.leader_min_clear_m); }},
      {"map", "VARCHAR(512)", [](const RunSummary&, const EpisodeResult& e) { return field(e.map_name); }},
      {"planning time", "REAL", [](const RunSummary&, const EpisodeResult& e) { return benchmarkNumber(e.planning_s); }},
      {"plans", "INTEGER", [](const RunSummary&, const EpisodeResult& e) { return std::to_string(e.plans); }},
      {"seed", "INTEGER", [](const RunSummary&, const EpisodeResult& e) { return std::to_string(e.seed); }},
      {"solution length", "REAL", [](const RunSummary&, const EpisodeResult& e) { return benchmarkNumber(e.leader_path_m); }},
      {"solved", "BOOLEAN", [](const RunSummary&, const EpisodeResult& e) { return std::string(e.outcome == Outcome::kSuccess ? "1" : "0"); }},
      {"status", "ENUM", [](const RunSummary&, const EpisodeResult& e) { return std::to_string(statusIndex(e.outcome)); }},
      {"time", "REAL", [](const RunSummary&, const EpisodeResult& e) {
         return benchmarkNumber(e.planning_s + e.decision_us_mean * 1e-6 * e.decisions);
       }},
  };
  return p;
}

std::string hostName() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0 || !buf[0]) return "UNKNOWN";
  return buf;
}

std::string cpuInfo() {
  std::ostringstream os;
  os << "formation-bench " << std::thread::hardware_concurrency() << " hardware threads\n";
  return os.str();
}

std::string startTime(double wall_s) {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now()) -
                        static_cast<std::time_t>(wall_s);
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::ostringstream os;
  os << std::put_time(&tm, "%Y-%b-%d %H:%M:%S");
  return os.str();
}

BenchmarkExperiment::Planner plannerOf(const RunSummary& r, const std::vector<EpisodeResult>& res) {
  BenchmarkExperiment::Planner p;
  p.name = field(r.label);
  std::map<std::string, std::string> common(r.params.begin(), r.params.end());
  common.emplace("controller", r.controller);
  if (r.learned) common.emplace("model_hash", r.model_hash);
  for (const auto& [k, v] : common) p.common.emplace_back(field(k), field(v));
  for (const EpisodeResult& e : res) {
    std::vector<std::string> values;
    for (const Property& prop : properties()) values.push_back(prop.value(r, e));
    p.runs.push_back(std::move(values));
  }
  return p;
}

BenchmarkExperiment experimentOf(const std::vector<RunSummary>& runs, const std::vector<std::vector<EpisodeResult>>& results,
                                 const std::vector<size_t>& which, const OmplLogContext& ctx) {
  const RunSummary& first = runs.at(which.at(0));
  BenchmarkExperiment e;
  std::ostringstream name;
  name << safeName(first.maps) << "_delay" << first.delay;
  e.name = name.str();
  e.host = hostName();
  e.date = ctx.start_time.empty() ? startTime(ctx.wall_s) : ctx.start_time;
  e.setup = field(ctx.command) + "\n";
  e.cpuinfo = cpuInfo();
  e.seed = std::to_string(first.seed);
  e.time_limit_s = ctx.episode_limit_s;
  e.total_s = ctx.wall_s;
  e.runs_per_planner = first.episodes;
  e.properties = {{"bench VARCHAR(128)", std::string("formation-bench ") + FB_VERSION},
                  {"maps VARCHAR(512)", field(first.maps)},
                  {"delay INTEGER", std::to_string(first.delay)},
                  {"episodes INTEGER", std::to_string(first.episodes)},
                  {"leader_only BOOLEAN", first.leader_only ? "1" : "0"}};
  for (const Property& p : properties()) e.run_properties.emplace_back(p.name, p.type);
  for (Outcome o : kOutcomes) e.status_values.push_back(outcomeName(o));
  for (size_t i : which) e.planners.push_back(plannerOf(runs[i], results[i]));
  return e;
}

}  // namespace

std::string benchmarkNumber(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

std::string omplVersion() {
  std::ostringstream os;
  os << OMPL_MAJOR_VERSION << "." << OMPL_MINOR_VERSION << "." << OMPL_PATCH_VERSION;
  return os.str();
}

std::string safeName(const std::string& s) {
  std::string out = s;
  for (char& ch : out)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-') ch = '_';
  return out;
}

std::vector<BenchmarkExperiment> benchmarkExperiments(const std::vector<RunSummary>& runs,
                                                      const std::vector<std::vector<EpisodeResult>>& results,
                                                      const OmplLogContext& ctx) {
  std::vector<std::pair<std::string, int>> keys;
  std::map<std::pair<std::string, int>, std::vector<size_t>> groups;
  for (size_t i = 0; i < runs.size(); ++i) {
    const auto key = std::make_pair(runs[i].maps, runs[i].delay);
    if (!groups.count(key)) keys.push_back(key);
    groups[key].push_back(i);
  }
  OmplLogContext fixed = ctx;
  if (fixed.start_time.empty()) fixed.start_time = startTime(ctx.wall_s);  // one date for all
  std::vector<BenchmarkExperiment> out;
  for (const auto& key : keys) out.push_back(experimentOf(runs, results, groups[key], fixed));
  return out;
}

std::string omplBenchmarkLog(const BenchmarkExperiment& e) {
  std::ostringstream out;
  out << "OMPL version " << omplVersion() << "\n";
  out << "Experiment " << e.name << "\n";
  out << e.properties.size() << " experiment properties\n";
  for (const auto& [k, v] : e.properties) out << k << " = " << v << "\n";
  out << "Running on " << e.host << "\n";
  out << "Starting at " << e.date << "\n";
  out << "<<<|\n" << e.setup << "|>>>\n";
  out << "<<<|\n" << e.cpuinfo << "|>>>\n";
  out << e.seed << " is the random seed\n";
  out << benchmarkNumber(e.time_limit_s) << " seconds per run\n";
  out << "0 MB per run\n";
  out << e.runs_per_planner << " runs per planner\n";
  out << benchmarkNumber(e.total_s) << " seconds spent to collect the data\n";
  out << "1 enum type\nstatus";
  for (const auto& v : e.status_values) out << "|" << v;
  out << "\n" << e.planners.size() << " planners\n";
  for (const auto& p : e.planners) {
    out << p.name << "\n" << p.common.size() << " common properties\n";
    for (const auto& [k, v] : p.common) out << k << " = " << v << "\n";
    out << e.run_properties.size() << " properties for each run\n";
    for (const auto& [name, type] : e.run_properties) out << name << " " << type << "\n";
    out << p.runs.size() << " runs\n";
    for (const auto& run : p.runs) {
      for (const auto& v : run) out << v << "; ";
      out << "\n";
    }
    out << ".\n";
  }
  return out.str();
}

std::vector<std::filesystem::path> writeOmplLogs(const std::filesystem::path& dir,
                                                 const std::vector<BenchmarkExperiment>& experiments) {
  std::vector<std::filesystem::path> written;
  for (const auto& e : experiments) {
    const auto path = dir / (e.name + ".log");
    writeFileAtomically(path, omplBenchmarkLog(e));
    written.push_back(path);
  }
  return written;
}

}  // namespace fb
