#pragma once
// compare's runs in OMPL's benchmark log format, as ompl::tools::Benchmark::saveResultsToStream
// writes it, so that Debian's ompl_benchmark_statistics turns them into the SQLite database
// Planner Arena browses. One experiment per map set and delay (one .log file each), one planner
// block per controller (learned and APF leaders too), one run line per episode.
#include <filesystem>
#include <string>
#include <vector>

#include "eval/evaluator.hpp"

namespace fb {

/// What a log records besides the runs.
struct OmplLogContext {
  std::string command;         ///< the compare command line
  double wall_s = 0.0;         ///< time spent collecting the data
  double episode_limit_s = 80.0;  ///< the time limit of an episode ("seconds per run")
};

/// The OMPL library version Debian's headers leave empty in OMPL_VERSION ("1.5.2").
std::string omplVersion();

/// One experiment: the runs with indices `which` (same map set and delay).
std::string omplBenchmarkLog(const std::vector<RunSummary>& runs, const std::vector<std::vector<EpisodeResult>>& results,
                             const std::vector<size_t>& which, const OmplLogContext& ctx);

/// Writes one <maps>_delay<d>.log per map set and delay into `dir`; returns the files written.
std::vector<std::filesystem::path> writeOmplLogs(const std::filesystem::path& dir, const std::vector<RunSummary>& runs,
                                                 const std::vector<std::vector<EpisodeResult>>& results,
                                                 const OmplLogContext& ctx);

/// A file-name-safe form of a map set's name (a map set may be a path).
std::string safeName(const std::string& s);

}  // namespace fb
