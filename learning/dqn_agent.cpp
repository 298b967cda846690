#include "learning/dqn_agent.hpp"

namespace fb {

DqnAgent::DqnAgent(const QNetworkOptions& net, const AgentSettings& s)
    : s_(s), online_(net), target_(net), optim_(online_->parameters(), torch::optim::AdamOptions(s.lr)), native_(net, s.update_threads, s.gemm) {
  copyWeights(online_, target_);
  target_->eval();
}

UpdateStats DqnAgent::update(const ReplayBatch& b) {
  if (s_.learner == Learner::kNative) return native_.update(online_, target_, optim_, s_, b);
  return torchUpdate(b);
}

UpdateStats DqnAgent::torchUpdate(const ReplayBatch& b) {
  torch::Tensor target;
  {
    torch::NoGradGuard g;
    torch::Tensor next_q;
    if (s_.double_dqn) {
      const torch::Tensor a = online_->forward(b.next_obs).argmax(1, true);
      next_q = target_->forward(b.next_obs).gather(1, a).squeeze(1);
    } else {
      next_q = std::get<0>(target_->forward(b.next_obs).max(1));
    }
    if (s_.n_step) target = b.rewards + torch::pow(s_.gamma, b.steps) * (1.0 - b.terminated) * next_q;
    else target = b.rewards + s_.gamma * (1.0 - b.terminated) * next_q;  // one-step, as eq. 6
  }
  const torch::Tensor q = online_->forward(b.obs).gather(1, b.actions).squeeze(1);
  const torch::Tensor per_sample = s_.huber_delta == 1.0  // the paper's Smooth L1, bit for bit
                                       ? torch::smooth_l1_loss(q, target, torch::Reduction::None)
                                       : torch::huber_loss(q, target, torch::Reduction::None, s_.huber_delta);
  const torch::Tensor loss = (b.weights * per_sample).mean();
  optim_.zero_grad();
  loss.backward();
  const double grad_norm = torch::nn::utils::clip_grad_norm_(online_->parameters(), s_.grad_clip);
  optim_.step();
  polyakUpdate(online_, target_, s_.tau);

  UpdateStats st;
  st.grad_norm = grad_norm;
  st.loss = loss.item<double>();
  const torch::Tensor td = (target - q.detach()).abs().contiguous();
  st.mean_q = q.detach().mean().item<double>();
  st.td_abs.assign(td.data_ptr<float>(), td.data_ptr<float>() + td.numel());
  return st;
}

void DqnAgent::setLearningRate(double lr) {
  for (auto& g : optim_.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
}

std::vector<int> greedyActions(QNetwork& net, const torch::Tensor& obs) {
  torch::NoGradGuard g;
  const torch::Tensor a = net->forward(obs).argmax(1).contiguous();
  const int64_t* p = a.data_ptr<int64_t>();
  return std::vector<int>(p, p + a.numel());
}

std::vector<int> DqnAgent::greedy(const torch::Tensor& obs) { return greedyActions(online_, obs); }

}  // namespace fb
