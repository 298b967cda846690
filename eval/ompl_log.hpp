#pragma once
// compare's runs in OMPL's benchmark formats, so that motion-planning tools read them as they
// are: the log format of ompl::tools::Benchmark::saveResultsToStream (which Debian's
// ompl_benchmark_statistics turns into an SQLite database) and that database itself, written
// directly, as ompl_benchmark_statistics would write it from the logs. One experiment per map
// set and delay, one planner block per controller (learned and APF leaders too), one run per
// episode.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "eval/evaluator.hpp"

namespace fb {

/// What the logs record besides the runs.
struct OmplLogContext {
  std::string command;            ///< the compare command line
  double wall_s = 0.0;            ///< time spent collecting the data
  double episode_limit_s = 80.0;  ///< the time limit of an episode ("seconds per run")
  std::string start_time;         ///< "2026-Dec-14 17:24:46" (UTC); empty: now minus wall_s
};

/// One experiment as both formats hold it; every value is the text the log carries.
struct BenchmarkExperiment {
  struct Planner {
    std::string name;
    std::vector<std::pair<std::string, std::string>> common;  ///< sorted by name
    std::vector<std::vector<std::string>> runs;                ///< one value per property
  };
  std::string name, host, date, setup, cpuinfo, seed;
  double time_limit_s = 0, total_s = 0;
  int runs_per_planner = 0;
  std::vector<std::pair<std::string, std::string>> properties;  ///< "name TYPE" -> value
  std::vector<std::pair<std::string, std::string>> run_properties;  ///< name, SQL type
  std::vector<std::string> status_values;
  std::vector<Planner> planners;
};

/// The OMPL library version Debian's headers leave empty in OMPL_VERSION ("1.5.2").
std::string omplVersion();

/// The experiments of a compare: one per map set and delay, in the order the runs came.
std::vector<BenchmarkExperiment> benchmarkExperiments(const std::vector<RunSummary>& runs,
                                                      const std::vector<std::vector<EpisodeResult>>& results,
                                                      const OmplLogContext& ctx);

/// One experiment in the log format.
std::string omplBenchmarkLog(const BenchmarkExperiment& e);

/// Writes one <maps>_delay<d>.log per experiment into `dir`; returns the files written.
std::vector<std::filesystem::path> writeOmplLogs(const std::filesystem::path& dir,
                                                 const std::vector<BenchmarkExperiment>& experiments);

/// Writes the experiments into a new SQLite database at `path` (replacing it atomically), with
/// the tables, columns and values ompl_benchmark_statistics writes from the same logs.
void writeBenchmarkDatabase(const std::filesystem::path& path, const std::vector<BenchmarkExperiment>& experiments);

/// A number as both formats write it: 17 significant digits, "" when not finite.
std::string benchmarkNumber(double v);

/// A file-name-safe form of a map set's name (a map set may be a path).
std::string safeName(const std::string& s);

}  // namespace fb
