#include "learning/dqn_controller.hpp"

namespace fb {

DqnController::DqnController(const std::filesystem::path& path) : DqnController(loadModel(path)) {}

DqnController::DqnController(const LoadedModel& m) : info_(m.info), net_(m.info.arch), stack_(m.info.stack, m.info.observation_size) {
  QNetwork src = m.net;
  copyWeights(src, net_);
  net_->eval();
  fast_.load(net_);
}

void DqnController::reset(const Map&, const Pose2&, uint64_t) { fresh_ = true; }

ControlOutput DqnController::command(const LeaderView& view) {
  if (fresh_) {
    stack_.reset(view.features);
    fresh_ = false;
  } else {
    stack_.push(view.features);
  }
  const int a = fast_.greedy(stack_.values().data());
  return {info_.actions.actions[a], ControlStatus::kOk};
}

}  // namespace fb
