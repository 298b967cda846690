#include "learning/n_step.hpp"

#include "world/formation_env.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fb {

NStepQueue::NStepQueue(int n, double gamma) : n_(n), gamma_(gamma) {
  if (n < 1) throw std::invalid_argument("n-step returns need n >= 1");
}

NStepQueue::Ready NStepQueue::take(bool terminated) {
  Ready r;
  double sum = 0.0, discount = 1.0;
  for (const Step& s : q_) sum += discount * s.reward, discount *= gamma_;
  r.obs = std::move(q_.front().obs);
  r.action = q_.front().action;
  r.reward = static_cast<float>(sum);
  r.terminated = terminated;
  r.steps = static_cast<int>(q_.size());
  q_.pop_front();
  return r;
}

void NStepQueue::push(const float* obs, int dim, int action, double reward, bool ended, bool terminated,
                      std::vector<Ready>& out) {
  q_.push_back({std::vector<float>(obs, obs + dim), action, reward});
  if (ended) {
    while (!q_.empty()) out.push_back(take(terminated));
  } else if (static_cast<int>(q_.size()) == n_) {
    out.push_back(take(false));
  }
}

std::vector<double> NStepQueue::state() const {
  std::vector<double> s{static_cast<double>(q_.size())};
  for (const Step& st : q_) {
    s.push_back(st.action);
    s.push_back(st.reward);
    s.insert(s.end(), st.obs.begin(), st.obs.end());
  }
  return s;
}

void NStepQueue::restore(const std::vector<double>& s, int dim, int actions) {
  const size_t n = !s.empty() && isWholeIn(s[0], 0, n_ - 1) ? static_cast<size_t>(s[0]) : 0;
  if (s.empty() || s[0] != static_cast<double>(n) || s.size() != 1 + n * (2 + dim))
    throw std::invalid_argument("checkpoint: an n-step queue of " + std::to_string(s.size()) + " numbers does not fit n = " +
                                std::to_string(n_));
  for (size_t i = 0, k = 1; i < n; ++i, k += 2 + dim)
    if (!isWholeIn(s[k], 0, actions - 1) || !std::isfinite(s[k + 1]))
      throw std::invalid_argument("checkpoint: a queued n-step transition has an action out of range or a reward that is not finite");
  q_.clear();
  for (size_t i = 0, k = 1; i < n; ++i, k += 2 + dim)
    q_.push_back({std::vector<float>(s.begin() + k + 2, s.begin() + k + 2 + dim), static_cast<int>(s[k]), s[k + 1]});
}

}  // namespace fb
