#include "learning/diagnostics.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace fb {

void LearnerDiagnostics::add(const UpdateStats& st) {
  n_ += 1;
  loss_ += st.loss;
  q_ += st.mean_q;
  for (float t : st.td_abs) {
    td_ += t;
    td_max_ = std::max(td_max_, static_cast<double>(t));
  }
  td_n_ += static_cast<double>(st.td_abs.size());
  grad_ += st.grad_norm;
  grad_max_ = std::max(grad_max_, st.grad_norm);
}

std::string LearnerDiagnostics::closeInterval(int64_t episode, int64_t updates, int phase, double epsilon,
                                              double per_beta, int64_t replay_size, const GreedyRecord& hard,
                                              const GreedyRecord& family) {
  auto mean = [](double sum, double n) { return n > 0 ? sum / n : 0.0; };
  std::ostringstream os;
  os << std::setprecision(6) << episode << "," << updates << "," << mean(loss_, n_) << "," << mean(q_, n_) << ","
     << mean(td_, td_n_) << "," << td_max_ << "," << mean(grad_, n_) << "," << grad_max_ << "," << phase << ","
     << epsilon << "," << per_beta << "," << replay_size;
  for (const GreedyRecord* g : {&hard, &family}) {
    double total = 0;
    for (int k : g->outcomes) total += k;
    for (Outcome o : {Outcome::kLeaderCollision, Outcome::kFollowerCollision, Outcome::kPairCollision, Outcome::kTimeout})
      os << "," << mean(g->outcomes[static_cast<size_t>(o)], total);
  }
  for (const GreedyRecord* g : {&hard, &family})
    os << "," << mean(g->q_sum, double(g->decisions)) << "," << mean(g->return_sum, double(g->decisions));
  *this = LearnerDiagnostics{};
  return os.str();
}

std::vector<double> LearnerDiagnostics::state() const { return {n_, loss_, q_, td_, td_n_, td_max_, grad_, grad_max_}; }

void LearnerDiagnostics::restore(const std::vector<double>& s) {
  if (s.size() != 8) throw std::invalid_argument("checkpoint: diagnostics state of " + std::to_string(s.size()) + " numbers, not 8");
  n_ = s[0], loss_ = s[1], q_ = s[2], td_ = s[3], td_n_ = s[4], td_max_ = s[5], grad_ = s[6], grad_max_ = s[7];
}

}  // namespace fb
