// Tests of the Q-network, the agent's TD targets and updates (the LibTorch path; the native one:
// test_native_update.cpp) and the action tables.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "world/action_table.hpp"
#include "learning/dqn_agent.hpp"
#include "learning/q_network.hpp"
#include "learning/replay.hpp"
#include "learning/trainer.hpp"

namespace fb {
namespace {

TEST(QNetwork, DuelingCombinationIsEq5AndSizeMatchesThePaper) {
  torch::manual_seed(0);
  QNetwork net(QNetworkOptions{});
  EXPECT_EQ(parameterCount(net), 232105);  // "about 232k"
  torch::Tensor x = torch::randn({5, 108});
  torch::NoGradGuard g;
  torch::nn::Sequential trunk, value, adv;
  for (auto& c : net->named_children()) {
    if (c.key() == "trunk") trunk = std::dynamic_pointer_cast<torch::nn::SequentialImpl>(c.value());
    if (c.key() == "value") value = std::dynamic_pointer_cast<torch::nn::SequentialImpl>(c.value());
    if (c.key() == "advantage") adv = std::dynamic_pointer_cast<torch::nn::SequentialImpl>(c.value());
  }
  ASSERT_TRUE(trunk && value && adv);
  const torch::Tensor f = trunk->forward(x), v = value->forward(f), a = adv->forward(f);
  const torch::Tensor q = net->forward(x);
  EXPECT_TRUE(torch::allclose(q, v + a - a.mean(1, true), 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(q.mean(1, true), v, 1e-5, 1e-5));  // mean advantage is removed
  QNetworkOptions single;
  single.dueling = false;
  QNetwork s(single);
  EXPECT_EQ(s->forward(x).size(1), 40);
  EXPECT_LT(parameterCount(s), parameterCount(net));
}

/// A network small enough to check targets by hand: 4 inputs, widths 8, 3 actions.
QNetworkOptions tinyNet() {
  QNetworkOptions o;
  o.inputs = 4, o.hidden = 8, o.head = 8, o.actions = 3;
  return o;
}

/// Before an update: the online network's Q of each sample's action, and the target network's
/// largest Q at the next state (eq. 6's bootstrap).
std::pair<torch::Tensor, torch::Tensor> chosenQAndNextMax(DqnAgent& agent, const ReplayBatch& b) {
  torch::NoGradGuard g;
  return {agent.online()->forward(b.obs).gather(1, b.actions).squeeze(1),
          std::get<0>(agent.target()->forward(b.next_obs).max(1))};
}

TEST(Agent, TerminationsCutTheBootstrapTruncationsKeepIt) {
  torch::manual_seed(1);
  const QNetworkOptions o = tinyNet();
  AgentSettings s;
  s.gamma = 0.9;
  s.double_dqn = false;  // eq. 6's plain max
  DqnAgent agent(o, s);
  ReplayBatch b;
  b.obs = torch::randn({2, 4});
  b.next_obs = torch::randn({2, 4});
  b.actions = torch::tensor({{1}, {2}}, torch::kInt64);
  b.rewards = torch::tensor({1.0f, 1.0f});
  b.terminated = torch::tensor({1.0f, 0.0f});
  b.weights = torch::ones({2});
  const auto [q, next_max] = chosenQAndNextMax(agent, b);
  const UpdateStats st = agent.update(b);
  EXPECT_NEAR(st.td_abs[0], std::abs(1.0f - q[0].item<float>()), 1e-5);  // no bootstrap
  EXPECT_NEAR(st.td_abs[1], std::abs(1.0f + 0.9f * next_max[1].item<float>() - q[1].item<float>()), 1e-5);
}

TEST(Agent, DoubleDqnTargetTakesTheOnlineArgmaxAndTheTargetValue) {
  torch::manual_seed(2);
  QNetworkOptions o;
  o.inputs = 4, o.hidden = 8, o.head = 8, o.actions = 5;
  AgentSettings s;
  ASSERT_TRUE(s.double_dqn) << "the agent's default is the trainer's (every shipped model used it)";
  EXPECT_EQ(TrainSettings{}.double_dqn, s.double_dqn);
  s.gamma = 0.8;
  DqnAgent agent(o, s);
  // Make the two networks disagree so the online argmax is not the target's argmax.
  polyakUpdate(agent.online(), agent.target(), 1.0);
  {
    torch::NoGradGuard g;
    for (auto& p : agent.target()->parameters()) p.add_(torch::randn_like(p));
  }
  ReplayBatch b;
  b.obs = torch::randn({6, 4});
  b.next_obs = torch::randn({6, 4});
  b.actions = torch::randint(0, 5, {6, 1}, torch::kInt64);
  b.rewards = torch::randn({6});
  b.terminated = torch::zeros({6});
  b.weights = torch::ones({6});
  torch::Tensor q, online_next, target_next;
  {
    torch::NoGradGuard g;
    q = agent.online()->forward(b.obs).gather(1, b.actions).squeeze(1);
    online_next = agent.online()->forward(b.next_obs);
    target_next = agent.target()->forward(b.next_obs);
  }
  const UpdateStats st = agent.update(b);
  int disagree = 0;
  for (int i = 0; i < 6; ++i) {
    const int64_t a = online_next[i].argmax().item<int64_t>();
    disagree += a != target_next[i].argmax().item<int64_t>();
    const float y = b.rewards[i].item<float>() + 0.8f * target_next[i][a].item<float>();
    EXPECT_NEAR(st.td_abs[i], std::abs(y - q[i].item<float>()), 1e-4) << i;
  }
  EXPECT_GT(disagree, 0) << "the test needs rows where double DQN and the plain max differ";
}

TEST(Agent, PolyakMovesTheTargetByTau) {
  QNetworkOptions o;
  o.inputs = 2, o.hidden = 4, o.head = 4, o.actions = 2;
  QNetwork a(o), b(o);
  torch::NoGradGuard g;
  for (auto& p : a->parameters()) p.fill_(1.0);
  for (auto& p : b->parameters()) p.fill_(0.0);
  polyakUpdate(a, b, 0.005);
  for (auto& p : b->parameters()) EXPECT_NEAR(p.mean().item<float>(), 0.005f, 1e-7);
}

TEST(Agent, NStepTargetsBootstrapWithGammaToTheSteps) {
  torch::manual_seed(4);
  const QNetworkOptions o = tinyNet();
  AgentSettings s;
  s.gamma = 0.9;
  s.double_dqn = false;
  s.n_step = true;
  DqnAgent agent(o, s);
  ReplayBatch b;
  b.obs = torch::randn({3, 4});
  b.next_obs = torch::randn({3, 4});
  b.actions = torch::tensor({{0}, {1}, {2}}, torch::kInt64);
  b.rewards = torch::tensor({1.0f, 2.0f, 3.0f});
  b.terminated = torch::tensor({0.0f, 0.0f, 1.0f});
  b.steps = torch::tensor({3.0f, 1.0f, 2.0f});
  b.weights = torch::ones({3});
  const auto [q, next_max] = chosenQAndNextMax(agent, b);
  const UpdateStats st = agent.update(b);
  EXPECT_NEAR(st.td_abs[0], std::abs(1.0f + 0.729f * next_max[0].item<float>() - q[0].item<float>()), 1e-5);
  EXPECT_NEAR(st.td_abs[1], std::abs(2.0f + 0.9f * next_max[1].item<float>() - q[1].item<float>()), 1e-5);
  EXPECT_NEAR(st.td_abs[2], std::abs(3.0f - q[2].item<float>()), 1e-5);  // terminal: no bootstrap
}

TEST(Agent, HuberDeltaSetsWhereTheLossTurnsLinear) {
  for (double delta : {1.0, 2.0, 10.0}) {
    torch::manual_seed(2);
    const QNetworkOptions o = tinyNet();
    AgentSettings s;
    s.huber_delta = delta;
    DqnAgent agent(o, s);
    ReplayBatch b;
    b.obs = torch::randn({1, 4});
    b.next_obs = torch::randn({1, 4});
    b.actions = torch::tensor({{1}}, torch::kInt64);
    b.terminated = torch::ones({1});  // the target is the reward
    b.weights = torch::ones({1});
    float q = 0;
    {
      torch::NoGradGuard g;
      q = agent.online()->forward(b.obs)[0][1].item<float>();
    }
    b.rewards = torch::tensor({q + 3.0f});  // |TD| = 3
    const double want = 3.0 < delta ? 0.5 * 9.0 : delta * (3.0 - 0.5 * delta);
    EXPECT_NEAR(agent.update(b).loss, want, 1e-4) << "delta " << delta;
  }
}

TEST(Agent, LearningRateSetsTheStepSize) {
  torch::manual_seed(3);
  const QNetworkOptions o = tinyNet();
  DqnAgent agent(o, AgentSettings{});
  ReplayBatch b;
  b.obs = torch::randn({4, 4});
  b.next_obs = torch::randn({4, 4});
  b.actions = torch::tensor({{0}, {1}, {2}, {1}}, torch::kInt64);
  b.rewards = torch::tensor({1.0f, -1.0f, 5.0f, 0.0f});
  b.terminated = torch::zeros({4});
  b.weights = torch::ones({4});
  auto weights = [&] {
    std::vector<torch::Tensor> w;
    for (const auto& p : agent.online()->parameters()) w.push_back(p.detach().clone());
    return w;
  };
  auto moved = [&](const std::vector<torch::Tensor>& before) {
    double d = 0;
    const auto now = agent.online()->parameters();
    for (size_t i = 0; i < now.size(); ++i) d = std::max(d, (now[i] - before[i]).abs().max().item<double>());
    return d;
  };
  agent.setLearningRate(0.0);
  auto before = weights();
  agent.update(b);
  EXPECT_EQ(moved(before), 0.0);
  agent.setLearningRate(1e-3);
  before = weights();
  agent.update(b);
  EXPECT_GT(moved(before), 1e-5);  // Adam's first steps move every touched weight by about lr
  EXPECT_LT(moved(before), 1.1e-3);
}

TEST(Actions, GoldenRatioAndEvenTables) {
  const ActionTable g = goldenRatioActions();
  ASSERT_EQ(g.size(), 40);
  const double phi = (1 + std::sqrt(5.0)) / 2;
  EXPECT_DOUBLE_EQ(g.actions[0].v, 0.0);
  EXPECT_NEAR(g.actions[8].v, 0.5 / (phi * phi * phi), 1e-12);
  EXPECT_NEAR(g.actions[39].v, 0.5, 1e-12);
  EXPECT_NEAR(g.actions[0].w, -1.0, 1e-12);
  EXPECT_NEAR(g.actions[4].w, 1 / (phi * phi * phi), 1e-12);  // 0.236
  EXPECT_NEAR(g.actions[5].w, 1 / (phi * phi), 1e-12);
  const ActionTable e = evenlySpacedActions();
  ASSERT_EQ(e.size(), 40);
  EXPECT_NEAR(e.actions[8].v, 0.125, 1e-12);
  EXPECT_NEAR(e.actions[1].w - e.actions[0].w, 2.0 / 7, 1e-12);
  EXPECT_THROW(actionTable("odd"), std::invalid_argument);
}

TEST(Actions, CappedSpeedLowersOnlyTheFasterActions) {
  const ActionTable g = goldenRatioActions();
  const ActionTable c = actionTable("golden@0.4");
  EXPECT_EQ(c.name, "golden@0.4");
  ASSERT_EQ(c.size(), g.size());
  int lowered = 0;
  for (int i = 0; i < g.size(); ++i) {
    EXPECT_EQ(c.actions[i].w, g.actions[i].w) << i;
    EXPECT_EQ(c.actions[i].v, std::min(g.actions[i].v, 0.4)) << i;
    lowered += c.actions[i].v != g.actions[i].v;
  }
  EXPECT_EQ(lowered, 8);  // the 0.5 m/s row; 0.309 m/s is below the cap
  EXPECT_DOUBLE_EQ(topSpeed(g), 0.5);
  EXPECT_DOUBLE_EQ(topSpeed(c), 0.4);
  EXPECT_EQ(cappedSpeed(g, 0.5).name, "golden");  // lowers nothing: the paper's table
  EXPECT_EQ(actionTable("even@0.3").actions[39].v, 0.3);
  for (const char* bad : {"golden@0.5", "golden@0", "golden@-1", "golden@nan", "golden@0.4x", "golden@", "odd@0.4"})
    EXPECT_THROW(actionTable(bad), std::invalid_argument) << bad;
  TrainSettings s;
  s.max_speed = 0.4;
  EXPECT_EQ(designFor(s).actions.name, "golden@0.4");
  s.ablation = "no-golden-ratio";
  EXPECT_EQ(designFor(s).actions.name, "even@0.4");
}

}  // namespace
}  // namespace fb
