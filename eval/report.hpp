#pragma once
// What `compare` prints and writes: the Table-2-like text table, summary.json
// (formation-bench-summary/1), episodes.csv.
#include <string>
#include <vector>

#include "eval/evaluator.hpp"

namespace fb {

inline constexpr const char* kSummaryFormat = "formation-bench-summary/1";

/// The text table, one row per run, in the paper's columns plus intervals and outcome split.
/// The table's "Maps" cell: the map set and the delay, or the condition set (and a fixed delay).
std::string mapsCell(const RunSummary& r);
std::string formatTable(const std::vector<RunSummary>& runs);
/// Paired comparison of two runs over the same episodes: counts of episodes only one succeeded,
/// McNemar's exact p-value, and the two runs' follower clearance and formation error on the
/// episodes both succeed in (a run's own means mix episodes that end at different times: a leader
/// that fails early is never measured on the hard part of a room).
struct PairedComparison {
  int a_only = 0, b_only = 0, both = 0, neither = 0;
  double p_value = 1.0;
  /// Means over the `both` episodes (0 when there are none): the follower's minimum clearance
  /// and the mean |d_pair - d_des| of run a and of run b.
  double both_follower_clear_a_m = 0.0, both_follower_clear_b_m = 0.0;
  double both_formation_err_a_m = 0.0, both_formation_err_b_m = 0.0;
};
PairedComparison pairedComparison(const std::vector<EpisodeResult>& a, const std::vector<EpisodeResult>& b);

/// One paired comparison as summary.json records it: two runs (by index) on the same episodes.
struct PairedRecord {
  size_t a = 0, b = 0;
  PairedComparison result;
};
/// Every pair of runs on the same map set and delay.
std::vector<PairedRecord> pairedRecords(const std::vector<RunSummary>& runs,
                                        const std::vector<std::vector<EpisodeResult>>& results);

/// summary.json text; `paired` lists the paired comparisons ("paired": [] when empty).
std::string summaryJson(const std::vector<RunSummary>& runs, const std::vector<PairedRecord>& paired = {});
/// episodes.csv text (header and one row per episode of every run).
std::string episodesCsv(const std::vector<RunSummary>& runs, const std::vector<std::vector<EpisodeResult>>& results);

/// JSON string literal.
std::string jsonString(const std::string& s);

}  // namespace fb
