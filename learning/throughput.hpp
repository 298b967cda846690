#pragma once
// train_leader's throughput log, throughput.csv: every 30 s of training (and when a session
// ends) the rates over the interval since the last row. Wall-clock figures depend on the
// machine, so they live here and not in training.csv, which an interrupted and resumed run
// reproduces byte for byte.
//   updates_per_s, decisions_per_s      per second of wall time (what the run achieves)
//   learner_updates_per_busy_s          per second the learner spent in its jobs (comparable with
//                                       BM_DqnUpdate at the same threads)
//   actor_decisions_per_busy_s          per second the actor spent stepping and choosing
//   learner_busy, actor_busy            the shares of wall time each was busy
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace fb {

struct ThroughputCounters {
  double wall_s = 0;           ///< training time over all sessions
  int64_t episodes = 0, updates = 0, decisions = 0;
  double learner_busy_s = 0;   ///< time in the learner's jobs (its thread)
  double actor_busy_s = 0;     ///< time in the actor's steps (the main thread)
};

class ThroughputLog {
 public:
  static constexpr double kIntervalS = 30.0;
  static constexpr const char* kHeader =
      "wall_s,episode,updates,decisions,updates_per_s,decisions_per_s,learner_updates_per_busy_s,"
      "actor_decisions_per_busy_s,learner_busy,actor_busy";
  /// Opens `path` (appending on a resumed run); `start`: the counters as this session begins.
  void open(const std::filesystem::path& path, bool append, const ThroughputCounters& start);
  /// Writes a row when kIntervalS has passed since the last one (or `force`).
  void sample(const ThroughputCounters& now, bool force = false);
  /// The wall rates of the last row (0 before the first).
  double updatesPerSecond() const { return updates_per_s_; }
  double decisionsPerSecond() const { return decisions_per_s_; }

 private:
  std::ofstream out_;
  ThroughputCounters last_;
  double updates_per_s_ = 0, decisions_per_s_ = 0;
};

}  // namespace fb
