#pragma once
// n-step returns (Sutton 1988; Rainbow, Hessel et al. 2018): one environment's one-step
// transitions turned into transitions that carry the discounted sum of up to n rewards and
// bootstrap from the state n steps later. The bootstrap's discount is gamma^steps, so an
// episode's last transitions, which see fewer than n rewards, stay exact (a time-limit
// truncation bootstraps from its last state with gamma^k; a termination does not bootstrap).
// With n = 1 every step comes out at once, unchanged.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

namespace fb {

class NStepQueue {
 public:
  /// A transition ready for replay; its next state is the observation after the step that
  /// completed it (the caller's).
  struct Ready {
    std::vector<float> obs;
    int action = 0;
    float reward = 0.0f;   ///< sum_{k < steps} gamma^k r_k
    bool terminated = false;
    int steps = 1;         ///< rewards summed: the bootstrap discount is gamma^steps
  };

  NStepQueue(int n, double gamma);
  /// Adds one step of the environment (the state it left, its action and reward, whether the
  /// episode ended and whether by a termination) and appends the transitions it completes to
  /// `out`, oldest first: one once n steps are queued, all of them when the episode ends.
  void push(const float* obs, int dim, int action, double reward, bool ended, bool terminated,
            std::vector<Ready>& out);
  size_t pending() const { return q_.size(); }

  /// The queued steps as numbers, for a checkpoint; restore() takes them back.
  std::vector<double> state() const;
  /// Throws std::invalid_argument when `state` is not one of state()'s for this `dim`.
  void restore(const std::vector<double>& state, int dim, int actions);

 private:
  struct Step {
    std::vector<float> obs;
    int action;
    double reward;
  };
  Ready take(bool terminated);  ///< the front step with the rewards queued behind it
  int n_;
  double gamma_;
  std::deque<Step> q_;
};

}  // namespace fb
