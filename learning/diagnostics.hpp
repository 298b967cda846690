#pragma once
// What the learner did between two validations, logged to diagnostics.csv beside validation.csv:
// the evidence for finding why a policy that validated well collapses later (mean Q, TD errors,
// loss, gradient norm, the curriculum phase, epsilon and PER's beta around each check).
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "learning/dqn_agent.hpp"
#include "world/formation_env.hpp"

namespace fb {

/// Episodes per Outcome, indexed by the Outcome's value.
using OutcomeCounts = std::array<int, 6>;

/// What greedy validation episodes did: how they ended, and the network's forecast against what
/// followed: summed over decisions, max_a Q(s, a) and the discounted return from that decision to
/// the episode's end (a timeout's return stops at the time limit, so it reads low there).
struct GreedyRecord {
  OutcomeCounts outcomes{};
  double q_sum = 0.0, return_sum = 0.0;
  int64_t decisions = 0;
};

class LearnerDiagnostics {
 public:
  static constexpr const char* kHeader =
      "episode,updates,loss_mean,q_mean,td_abs_mean,td_abs_max,grad_norm_mean,grad_norm_max,phase,epsilon,per_beta,"
      "replay_size,hard_leader_collision,hard_follower_collision,hard_pair_collision,hard_timeout,"
      "family_leader_collision,family_follower_collision,family_pair_collision,family_timeout,"
      "hard_greedy_q,hard_greedy_return,family_greedy_q,family_greedy_return";

  /// Adds one update's statistics to the current interval.
  void add(const UpdateStats& st);
  /// The interval's line (after `episode` episodes, `updates` in all, with the failures of the
  /// validation that closes it on hard and on the family's set, as fractions, and each set's mean
  /// greedy Q against its mean discounted return), then a new interval.
  std::string closeInterval(int64_t episode, int64_t updates, int phase, double epsilon, double per_beta,
                            int64_t replay_size, const GreedyRecord& hard, const GreedyRecord& family);
  /// The running sums, for a checkpoint (so that a resumed run writes the same lines).
  std::vector<double> state() const;
  /// Throws std::invalid_argument when `state` is not one of state()'s.
  void restore(const std::vector<double>& state);

 private:
  double n_ = 0, loss_ = 0, q_ = 0, td_ = 0, td_n_ = 0, td_max_ = 0, grad_ = 0, grad_max_ = 0;
};

}  // namespace fb
