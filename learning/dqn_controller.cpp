#include "learning/dqn_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace fb {

void limitReach(Observation& o, double reach) {
  const double e = std::hypot(o[0], o[1]);
  if (e > reach) {
    const double k = reach / e;
    o[0] = static_cast<float>(o[0] * k), o[1] = static_cast<float>(o[1] * k);
  }
  o[2] = static_cast<float>(std::min<double>(o[2], reach));
}

DqnController::DqnController(const std::filesystem::path& path, double reach_m) : DqnController(loadModel(path), reach_m) {}

DqnController::DqnController(const LoadedModel& m, double reach_m)
    : model_(std::make_shared<Shared>()), reach_m_(reach_m), stack_(m.info.stack, m.info.observation_size) {
  if (!(std::isfinite(reach_m) && reach_m >= 0)) throw std::invalid_argument("dqn: reach must be finite and non-negative");
  reach_ = reach_m / EnvSettings{}.position_scale_m;
  model_->info = m.info;
  QNetwork net(m.info.arch);
  QNetwork src = m.net;
  copyWeights(src, net);
  net->eval();
  model_->fast.load(net);
  q_.resize(static_cast<size_t>(model_->fast.actions()));
}

void DqnController::reset(const Map&, const Pose2&, uint64_t) { fresh_ = true; }

void DqnController::start(const EpisodeStart& st) {
  reset(*st.view.map, st.view.pose, st.seed);
  reach_ = reach_m_ / st.model.settings().position_scale_m;  // the units this world observes in
}

const Observation& DqnController::seen(const Observation& features) {
  if (reach_ <= 0.0) return features;
  seen_ = features;
  limitReach(seen_, reach_);
  return seen_;
}

void DqnController::observe(const LeaderView& view) {
  if (fresh_) {
    stack_.reset(seen(view.features));
    fresh_ = false;
  } else {
    stack_.push(seen(view.features));
  }
}

ControlOutput DqnController::command(const LeaderView& view) {
  observe(view);
  model_->fast.qValues(stack_.values().data(), 1, q_.data());
  const int greedy = static_cast<int>(std::max_element(q_.begin(), q_.end()) - q_.begin());  // the first maximum
  return {model_->info.actions.actions[greedy], ControlStatus::kOk};
}

std::vector<Command> DqnController::alternatives() const {
  std::vector<int> order(q_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return q_[a] > q_[b]; });  // greedy's first maximum first
  std::vector<Command> out;
  out.reserve(order.size());
  for (int a : order) out.push_back(model_->info.actions.actions[a]);
  return out;
}

}  // namespace fb
