#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numeric>
#include <set>
#include <sstream>

#include "learning/action_table.hpp"
#include "learning/curriculum.hpp"
#include "learning/dqn_agent.hpp"
#include "learning/dqn_controller.hpp"
#include "learning/frame_stack.hpp"
#include "learning/greedy_network.hpp"
#include "learning/model_file.hpp"
#include "learning/n_step.hpp"
#include "learning/q_network.hpp"
#include "learning/replay.hpp"
#include "learning/trainer.hpp"
#include "world/map_generator.hpp"
#include "world/seeding.hpp"
#include "world/suite_generator.hpp"

namespace fb {
namespace {

std::filesystem::path tempDir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("fb_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

TEST(SumTree, TotalsFindAndMin) {
  SumTree t(5);
  const double v[5] = {1.0, 2.0, 3.0, 4.0, 0.5};
  for (int i = 0; i < 5; ++i) t.set(i, v[i]);
  EXPECT_DOUBLE_EQ(t.total(), 10.5);
  EXPECT_DOUBLE_EQ(t.min(), 0.5);
  EXPECT_EQ(t.find(0.0), 0);
  EXPECT_EQ(t.find(0.999), 0);
  EXPECT_EQ(t.find(1.0), 1);
  EXPECT_EQ(t.find(2.999), 1);
  EXPECT_EQ(t.find(3.0), 2);
  EXPECT_EQ(t.find(9.999), 3);
  EXPECT_EQ(t.find(10.2), 4);
  t.set(4, 6.0);
  EXPECT_DOUBLE_EQ(t.total(), 16.0);
  EXPECT_DOUBLE_EQ(t.min(), 1.0);
}

TEST(PrioritizedReplay, SamplingFrequenciesFollowPriorities) {
  PrioritizedReplay r(8, 2, 0.6, 1e-6, 100.0);
  const float o[2] = {0, 0};
  for (int i = 0; i < 8; ++i) r.add(o, i, 0.0f, o, false);
  std::vector<int64_t> idx(8);
  std::vector<float> td(8);
  for (int i = 0; i < 8; ++i) idx[i] = i, td[i] = static_cast<float>(i + 1);  // |delta| = 1..8
  r.updatePriorities(idx, td);
  std::vector<double> expected(8);
  double z = 0;
  for (int i = 0; i < 8; ++i) z += expected[i] = std::pow(i + 1 + 1e-6, 0.6);
  std::mt19937_64 rng(11);
  std::vector<int> count(8, 0);
  const int rounds = 4000, batch = 16;
  for (int k = 0; k < rounds; ++k) {
    const ReplayBatch b = r.sample(batch, rng, 0.4);
    for (int64_t i : b.indices) ++count[i];
  }
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(count[i] / double(rounds * batch), expected[i] / z, 0.01) << i;
}

TEST(PrioritizedReplay, ImportanceWeightsAreHandComputed) {
  PrioritizedReplay r(4, 1, 1.0, 1e-9, 100.0);  // alpha 1: P(i) = p_i / sum
  const float o[1] = {0};
  for (int i = 0; i < 4; ++i) r.add(o, 0, 0.0f, o, false);
  r.updatePriorities({0, 1, 2, 3}, {1.0f, 1.0f, 1.0f, 5.0f});  // P = 1/8,1/8,1/8,5/8
  std::mt19937_64 rng(1);
  const ReplayBatch b = r.sample(64, rng, 0.5);
  // w_i = (N P_i)^-beta / max over the batch; the batch holds both kinds, and the largest weight
  // belongs to the smallest P (1/8).
  int rare = 0;
  for (int64_t i : b.indices) rare += i != 3;
  ASSERT_GT(rare, 0);
  for (int k = 0; k < 64; ++k) {
    const double p = b.indices[k] == 3 ? 5.0 / 8 : 1.0 / 8;
    const double w = std::pow(4 * p, -0.5) / std::pow(4 * (1.0 / 8), -0.5);
    EXPECT_NEAR(b.weights[k].item<float>(), w, 1e-5);
  }
}

TEST(PrioritizedReplay, NewTransitionsEnterAtTheMaxPriority) {
  PrioritizedReplay r(4, 1, 0.6);
  const float o[1] = {0};
  r.add(o, 0, 0.0f, o, false);
  EXPECT_DOUBLE_EQ(r.tree().get(0), 1.0);  // initial max priority 1
  r.updatePriorities({0}, {3.0f});  // clipped to 1
  EXPECT_NEAR(r.tree().get(0), std::pow(1.0 + 1e-6, 0.6), 1e-9);
  r.updatePriorities({0}, {0.75f});
  r.add(o, 0, 0.0f, o, false);
  EXPECT_NEAR(r.tree().get(1), std::pow(0.75 + 1e-6, 0.6), 1e-9);
  EXPECT_NEAR(r.maxPriority(), 0.75 + 1e-6, 1e-9);
  // The maximum is the one currently stored: once both drop, new transitions enter lower.
  r.updatePriorities({0, 1}, {0.5f, 0.25f});
  r.add(o, 0, 0.0f, o, false);
  EXPECT_NEAR(r.tree().get(2), std::pow(0.5 + 1e-6, 0.6), 1e-9);
}

TEST(PrioritizedReplay, DefaultTdCapOfOneFlattensLargeErrors) {
  // The trainer's default: |TD| capped at 1 before prioritising, so errors of 2 and 50 weigh
  // the same and only errors below 1 are told apart.
  PrioritizedReplay r(4, 1, 0.6);
  const float o[1] = {0};
  for (int i = 0; i < 4; ++i) r.add(o, 0, 0.0f, o, false);
  r.updatePriorities({0, 1, 2, 3}, {0.25f, 0.5f, 2.0f, 50.0f});
  const double p[4] = {std::pow(0.25 + 1e-6, 0.6), std::pow(0.5 + 1e-6, 0.6), std::pow(1.0 + 1e-6, 0.6),
                       std::pow(1.0 + 1e-6, 0.6)};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.tree().get(i), p[i], 1e-9) << i;
  const double z = p[0] + p[1] + p[2] + p[3];
  std::mt19937_64 rng(3);
  std::vector<int> count(4, 0);
  for (int k = 0; k < 4000; ++k)
    for (int64_t i : r.sample(8, rng, 1.0).indices) ++count[i];
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(count[i] / 32000.0, p[i] / z, 0.01) << i;
  // beta 1: w_i = (N P_i)^-1 / max_j (N P_j)^-1 = P_min / P_i over the batch.
  const ReplayBatch b = r.sample(64, rng, 1.0);
  double pmin = 1e9;
  for (int64_t i : b.indices) pmin = std::min(pmin, p[i]);
  for (int k = 0; k < 64; ++k) EXPECT_NEAR(b.weights[k].item<float>(), pmin / p[b.indices[k]], 1e-5);
}

TEST(UniformReplay, OverwritesOldestAndGathersRows) {
  UniformReplay r(3, 2);
  for (int i = 0; i < 5; ++i) {
    const float o[2] = {float(i), float(-i)}, n[2] = {float(i + 10), 0};
    r.add(o, i, float(i), n, i == 4);
  }
  EXPECT_EQ(r.size(), 3);
  std::mt19937_64 rng(0);
  const ReplayBatch b = r.sample(50, rng, 1.0);
  for (int k = 0; k < 50; ++k) {
    const float o0 = b.obs[k][0].item<float>();
    EXPECT_GE(o0, 2.0f);  // 0 and 1 were overwritten
    EXPECT_EQ(b.actions[k][0].item<int64_t>(), static_cast<int64_t>(o0));
    EXPECT_EQ(b.next_obs[k][0].item<float>(), o0 + 10);
    EXPECT_EQ(b.terminated[k].item<float>(), o0 == 4 ? 1.0f : 0.0f);
    EXPECT_EQ(b.weights[k].item<float>(), 1.0f);
  }
}

TEST(UniformReplay, KeepsEachTransitionsStepsThroughACheckpoint) {
  UniformReplay r(4, 2);
  const float o[2] = {1, 2}, n[2] = {3, 4};
  r.add(o, 0, 1.0f, n, false, 1);
  r.add(o, 1, 2.0f, n, true, 5);
  EXPECT_THROW(r.add(o, 1, 2.0f, n, false, 0), std::invalid_argument);
  std::stringstream buf;
  {
    torch::serialize::OutputArchive ar;
    r.save(ar);
    ar.save_to(buf);
  }
  UniformReplay back(4, 2);
  torch::serialize::InputArchive in;
  in.load_from(buf);
  back.load(in);
  std::mt19937_64 rng(1);
  const ReplayBatch b = back.sample(32, rng, 0.0);
  for (int k = 0; k < 32; ++k) {
    const int64_t i = b.indices[k];
    EXPECT_EQ(b.steps[k].item<float>(), i == 0 ? 1.0f : 5.0f);
    EXPECT_EQ(b.terminated[k].item<float>(), i == 0 ? 0.0f : 1.0f);
  }
}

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

/// Before an update: the online network's Q of each sample's action, and the target network's
/// largest Q at the next state (eq. 6's bootstrap).
std::pair<torch::Tensor, torch::Tensor> chosenQAndNextMax(DqnAgent& agent, const ReplayBatch& b) {
  torch::NoGradGuard g;
  return {agent.online()->forward(b.obs).gather(1, b.actions).squeeze(1),
          std::get<0>(agent.target()->forward(b.next_obs).max(1))};
}

TEST(Agent, TerminationsCutTheBootstrapTruncationsKeepIt) {
  torch::manual_seed(1);
  QNetworkOptions o;
  o.inputs = 4, o.hidden = 8, o.head = 8, o.actions = 3;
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

TEST(Trainer, TimeoutsAreStoredAsNonTerminal) {
  StepResult timeout;
  timeout.outcome = Outcome::kTimeout;
  timeout.truncated = true;
  EXPECT_FALSE(storedAsTerminal(timeout));
  StepResult crash;
  crash.outcome = Outcome::kLeaderCollision;
  crash.terminated = true;
  EXPECT_TRUE(storedAsTerminal(crash));
  // And the world reports a time limit as a truncation, not a termination.
  Map m;
  m.bounds_max = {10, 10};
  m.obstacles = {{{9.5, 9.5}, {0.2, 0.2}, 0.0}};
  m.goal = {{8.0, 8.0}, 0.3};
  EnvSettings es;
  es.max_decisions = 3;
  FormationEnv env(es);
  env.reset(m, {2, 2, 0}, {1.1, 2, 0});
  StepResult r;
  for (int k = 0; k < 3; ++k) r = env.step({0.0, 0.0});
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_FALSE(storedAsTerminal(r));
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

TEST(NStep, SumsDiscountedRewardsAndFlushesAtTheEpisodesEnd) {
  NStepQueue q(3, 0.5);
  std::vector<NStepQueue::Ready> out;
  auto push = [&](float o, double r, bool ended, bool term) { q.push(&o, 1, static_cast<int>(o), r, ended, term, out); };
  push(1, 1.0, false, false);
  push(2, 2.0, false, false);
  EXPECT_TRUE(out.empty());
  push(3, 3.0, false, false);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].obs[0], 1.0f);
  EXPECT_EQ(out[0].action, 1);
  EXPECT_FLOAT_EQ(out[0].reward, 1 + 0.5 * 2 + 0.25 * 3);
  EXPECT_EQ(out[0].steps, 3);
  EXPECT_FALSE(out[0].terminated);
  push(4, 4.0, false, false);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FLOAT_EQ(out[1].reward, 2 + 0.5 * 3 + 0.25 * 4);
  // a checkpoint between steps: a copy restored from the state continues the same way
  NStepQueue copy(3, 0.5);
  copy.restore(q.state(), 1);
  EXPECT_EQ(copy.pending(), 2u);
  push(5, 5.0, true, true);  // the episode ends: everything queued comes out, terminal
  ASSERT_EQ(out.size(), 5u);
  const double want[] = {3 + 0.5 * 4 + 0.25 * 5, 4 + 0.5 * 5, 5};
  for (int k = 0; k < 3; ++k) {
    EXPECT_FLOAT_EQ(out[2 + k].reward, want[k]);
    EXPECT_EQ(out[2 + k].steps, 3 - k);
    EXPECT_TRUE(out[2 + k].terminated);
  }
  EXPECT_EQ(q.pending(), 0u);
  std::vector<NStepQueue::Ready> out2;
  float five = 5;
  copy.push(&five, 1, 5, 5.0, true, false, out2);  // a truncation: bootstraps, with gamma^steps
  ASSERT_EQ(out2.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_FLOAT_EQ(out2[k].reward, want[k]);
    EXPECT_FALSE(out2[k].terminated);
  }
  EXPECT_THROW(copy.restore({5.0}, 1), std::invalid_argument);  // more queued than n - 1
  EXPECT_THROW(copy.restore({1.0, 0.0, 1.0}, 1), std::invalid_argument);  // a step without its observation
  EXPECT_THROW(NStepQueue(0, 0.9), std::invalid_argument);
}

TEST(NStep, OneStepPassesEveryStepThroughUnchanged) {
  NStepQueue q(1, 0.99);
  std::vector<NStepQueue::Ready> out;
  const float o[2] = {0.25f, -1.0f};
  q.push(o, 2, 7, 0.123456789, false, false, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].reward, static_cast<float>(0.123456789));
  EXPECT_EQ(out[0].steps, 1);
  EXPECT_EQ(out[0].obs, std::vector<float>(o, o + 2));
  EXPECT_EQ(q.pending(), 0u);
}

TEST(Agent, NStepTargetsBootstrapWithGammaToTheSteps) {
  torch::manual_seed(4);
  QNetworkOptions o;
  o.inputs = 4, o.hidden = 8, o.head = 8, o.actions = 3;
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
    QNetworkOptions o;
    o.inputs = 4, o.hidden = 8, o.head = 8, o.actions = 3;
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
  QNetworkOptions o;
  o.inputs = 4, o.hidden = 8, o.head = 8, o.actions = 3;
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

TEST(FrameStack, PadsWithTheFirstFrameAndKeepsOrder) {
  FrameStack fs(3);
  Observation a(36, 0.0f), b(36, 0.0f), c(36, 0.0f);
  a[0] = 1, b[0] = 2, c[0] = 3;
  fs.reset(a);
  EXPECT_EQ(fs.size(), 108);
  EXPECT_EQ(fs.values()[0], 1);
  EXPECT_EQ(fs.values()[36], 1);
  EXPECT_EQ(fs.values()[72], 1);
  fs.push(b);
  fs.push(c);
  EXPECT_EQ(fs.values()[0], 1);
  EXPECT_EQ(fs.values()[36], 2);
  EXPECT_EQ(fs.values()[72], 3);
  FrameStack one(1);
  one.reset(a);
  one.push(c);
  EXPECT_EQ(one.size(), 36);
  EXPECT_EQ(one.values()[0], 3);
  // Follower sensing's 57 features per frame; an observation of another size is refused.
  FrameStack wide(3, observationSize(Sensing::kFollower));
  EXPECT_EQ(wide.size(), 171);
  EXPECT_THROW(wide.reset(a), std::invalid_argument);
  Observation d(57, 0.0f);
  d[56] = 4;
  wide.reset(d);
  EXPECT_EQ(wide.values()[56], 4);
  EXPECT_EQ(wide.values()[113], 4);
  EXPECT_THROW(fs.push(d), std::invalid_argument);
}

TEST(Schedules, EpsilonBetaAndCurriculum) {
  TrainSettings s;
  EXPECT_DOUBLE_EQ(epsilonForEpisode(s, 0), 1.0);
  EXPECT_NEAR(epsilonForEpisode(s, 1000), std::pow(0.9997, 1000), 1e-12);
  EXPECT_DOUBLE_EQ(epsilonForEpisode(s, 30000), 0.02);
  EXPECT_DOUBLE_EQ(perBeta(s, 0.0), 0.4);
  EXPECT_NEAR(perBeta(s, 0.5), 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(perBeta(s, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(learningRate(s, 0.7), 5e-4);  // the paper's: constant
  TrainSettings anneal;
  anneal.lr_end = 1e-4;
  EXPECT_DOUBLE_EQ(learningRate(anneal, 0.0), 5e-4);
  EXPECT_NEAR(learningRate(anneal, 0.5), 3e-4, 1e-15);
  EXPECT_DOUBLE_EQ(learningRate(anneal, 3.0), 1e-4);
  anneal.lr_end = 1e-3;
  EXPECT_THROW(validate(anneal), std::invalid_argument);  // an "annealing" upward
  CurriculumSettings c;
  std::mt19937_64 rng(1);
  const EpisodeConfig p1 = curriculumEpisode(c, 9999, 40000, rng);
  EXPECT_EQ(p1.phase, 1);
  EXPECT_DOUBLE_EQ(p1.d_collision_m, 0.35);
  EXPECT_NEAR((p1.map.gates[0].to - p1.map.gates[0].from).norm(), 3.0, 1e-12);
  const EpisodeConfig mid = curriculumEpisode(c, 20000, 40000, rng);
  EXPECT_EQ(mid.phase, 2);
  EXPECT_NEAR(mid.progress, 0.5, 1e-12);
  EXPECT_NEAR(mid.d_collision_m, 0.425, 1e-12);
  EXPECT_NEAR((mid.map.gates[0].to - mid.map.gates[0].from).norm(), 2.5, 1e-9);
  EXPECT_NEAR((mid.map.gates[1].to - mid.map.gates[1].from).norm(), 1.5, 1e-9);
  const EpisodeConfig p3 = curriculumEpisode(c, 30000, 40000, rng);
  EXPECT_EQ(p3.phase, 3);
  EXPECT_DOUBLE_EQ(p3.d_collision_m, 0.5);
  EXPECT_NEAR((p3.map.gates[0].to - p3.map.gates[0].from).norm(), 2.0, 1e-9);
  // The paper's curriculum keeps the door in the right wall; varied layouts move it in phase 3.
  int moved_spec = 0, moved_varied = 0;
  CurriculumSettings v = c;
  v.family = CurriculumSettings::Family::kVaried;
  for (int i = 0; i < 200; ++i) {
    moved_spec += curriculumEpisode(c, 30000 + i, 40000, rng).map.goal.position.x() < 8.0;
    moved_varied += curriculumEpisode(v, 30000 + i, 40000, rng).map.goal.position.x() < 8.0;
  }
  EXPECT_EQ(moved_spec, 0);
  EXPECT_GT(moved_varied, 120);  // 3 of 4 doors are elsewhere under a random symmetry
  EXPECT_NEAR(curriculumEpisode(v, 0, 40000, rng).map.goal.position.x(), 8.7, 1e-12);  // phase 1 as the paper
  // The suite family: phase 3 in suite rooms of the training half, none of them a test room.
  CurriculumSettings su = c;
  su.family = curriculumFamily("suite");
  for (int i = 0; i < 5; ++i) {
    const EpisodeConfig e = curriculumEpisode(su, 30000 + i, 40000, rng);
    ASSERT_EQ(e.map.name.rfind("suite-", 0), 0u) << e.map.name;
    EXPECT_GE(std::stoull(e.map.name.substr(6)), uint64_t{1} << 63) << e.map.name;
  }
  EXPECT_EQ(curriculumEpisode(su, 20000, 40000, rng).phase, 2);
  EXPECT_THROW(curriculumFamily("sideways"), std::invalid_argument);
  EXPECT_EQ(curriculumFamily("spec"), CurriculumSettings::Family::kPaper);
}

TEST(Ablations, ParseAndDesign) {
  EXPECT_THROW(parseAblations("no-magic"), std::invalid_argument);
  TrainSettings s;
  s.ablation = "no-stacking,no-golden-ratio,no-dueling,no-per,no-follower-safety";
  const AgentDesign d = designFor(s);
  EXPECT_EQ(d.stack, 1);
  EXPECT_EQ(d.net.inputs, 36);
  EXPECT_FALSE(d.net.dueling);
  EXPECT_FALSE(d.prioritized);
  EXPECT_EQ(d.actions.name, "even");
  EXPECT_FALSE(d.follower_safety);
  const AgentDesign full = designFor(TrainSettings{});
  EXPECT_EQ(full.net.inputs, 108);
  EXPECT_TRUE(full.net.dueling && full.prioritized && full.follower_safety);
}

TEST(Ablations, TrainingWorldTakesTheRewardSwitches) {
  TrainSettings s;
  const EnvSettings paper = envSettingsFor(s, designFor(s));
  EXPECT_DOUBLE_EQ(paper.reward.follower_buffer_m, 0.40);
  EXPECT_DOUBLE_EQ(paper.reward.follower_safety_penalty, 0.5);
  EXPECT_DOUBLE_EQ(paper.reward.formation_cap_m, 1.0);
  EXPECT_DOUBLE_EQ(paper.reward.formation_weight, 0.3);
  EXPECT_DOUBLE_EQ(paper.reward.leader_safety_penalty, 0.0);
  s.follower_buffer = 0.55, s.follower_penalty = 1.5, s.formation_cap = 3.0, s.max_decisions = 250;
  s.leader_buffer = 0.3, s.leader_penalty = 0.8, s.formation_weight = 0.75;
  s.ablation = "no-follower-safety";
  const EnvSettings es = envSettingsFor(s, designFor(s));
  EXPECT_DOUBLE_EQ(es.reward.follower_buffer_m, 0.55);
  EXPECT_DOUBLE_EQ(es.reward.follower_safety_penalty, 1.5);
  EXPECT_DOUBLE_EQ(es.reward.formation_cap_m, 3.0);
  EXPECT_EQ(es.max_decisions, 250);
  EXPECT_DOUBLE_EQ(es.reward.leader_buffer_m, 0.3);
  EXPECT_DOUBLE_EQ(es.reward.leader_safety_penalty, 0.8);
  EXPECT_DOUBLE_EQ(es.reward.formation_weight, 0.75);
  EXPECT_FALSE(es.reward.follower_safety);
}

// --- model files -------------------------------------------------------------------------------

std::filesystem::path savedModel(const std::filesystem::path& dir) {
  torch::manual_seed(3);
  QNetwork net(QNetworkOptions{});
  ModelInfo info{QNetworkOptions{}, 36, 3, goldenRatioActions(), {}, {{"episodes", "1"}}, "", {}};
  const auto path = dir / "m.pt";
  saveModel(path, net, info);
  return path;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
void spit(const std::filesystem::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary) << s;
}

void expectModelRefused(const std::filesystem::path& p, const std::string& fragment) {
  try {
    loadModel(p);
    FAIL() << "accepted a bad model";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
  }
}

TEST(ModelFile, RoundTripGivesTheSameNetwork) {
  const auto dir = tempDir("model_rt");
  const auto path = savedModel(dir);
  LoadedModel m = loadModel(path);
  EXPECT_EQ(m.info.stack, 3);
  EXPECT_EQ(m.info.actions.size(), 40);
  EXPECT_TRUE(m.info.arch.dueling);
  EXPECT_EQ(m.info.settings.at("episodes"), "1");
  EXPECT_EQ(m.info.hash.rfind("fnv1a64:", 0), 0u);
  torch::manual_seed(3);
  QNetwork ref(QNetworkOptions{});
  torch::Tensor x = torch::randn({4, 108});
  torch::NoGradGuard g;
  EXPECT_TRUE(torch::allclose(ref->forward(x), m.net->forward(x)));
  std::filesystem::remove_all(dir);
}

TEST(ModelFile, RefusesTruncatedRandomAndMismatchedFiles) {
  const auto dir = tempDir("model_bad");
  const auto good = savedModel(dir);
  const std::string bytes = slurp(good);
  const auto p = dir / "bad.pt";
  // Truncated anywhere: in the magic line, the length, the checksum line, the header, the weights.
  for (size_t cut : {size_t{10}, size_t{26}, size_t{40}, size_t{300}, size_t{3000}, bytes.size() / 2, bytes.size() - 1}) {
    spit(p, bytes.substr(0, cut));
    expectModelRefused(p, cut < 24 ? "not a formation-bench model" : "");
  }
  std::mt19937 rng(5);
  std::string noise(5000, '\0');
  for (auto& c : noise) c = static_cast<char>(rng());
  spit(p, noise);
  expectModelRefused(p, "not a formation-bench model");
  std::string corrupt = bytes;
  corrupt[corrupt.size() - 5000] ^= 0x5a;
  spit(p, corrupt);
  expectModelRefused(p, "checksum");
  expectModelRefused(dir / "missing.pt", "cannot open");
  std::filesystem::remove_all(dir);
}

/// The model file with one header edit applied and its checksum line recomputed, so that only
/// the field validation can catch it.
std::string resealed(const std::string& bytes, const std::string& from, const std::string& to) {
  const size_t l1 = bytes.find('\n'), l2 = bytes.find('\n', l1 + 1), l3 = bytes.find('\n', l2 + 1);
  std::string header_len = bytes.substr(l1 + 1, l2 - l1 - 1);
  std::string body = bytes.substr(l3 + 1);
  const size_t at = body.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return bytes;
  body.replace(at, from.size(), to);
  const size_t n = std::stoul(header_len) + to.size() - from.size();
  return bytes.substr(0, l1 + 1) + std::to_string(n) + "\nfnv1a64:" + fnv1a64(body) + "\n" + body;
}

TEST(ModelFile, ChecksumCoversTheHeader) {
  const auto dir = tempDir("model_hdr");
  const std::string bytes = slurp(savedModel(dir));
  const auto p = dir / "bad.pt";
  std::string edited = bytes;
  edited.replace(edited.find("episodes: 1"), 11, "episodes: 2");  // a setting, not validated otherwise
  spit(p, edited);
  expectModelRefused(p, "checksum");
  std::string length = bytes;
  length.replace(length.find('\n') + 1, 1, "-");
  spit(p, length);
  expectModelRefused(p, "header length");
  std::filesystem::remove_all(dir);
}

/// Each {from, to, fragment}: the model file `bytes` with that one header edit, resealed, is
/// refused with a one-line error containing `fragment` (written to `p`).
void expectEditsRefused(const std::string& bytes, const std::filesystem::path& p,
                        const std::vector<std::array<std::string, 3>>& edits) {
  for (const auto& [from, to, fragment] : edits) {
    if (from == to) continue;
    SCOPED_TRACE(from + " -> " + to);
    spit(p, resealed(bytes, from, to));
    expectModelRefused(p, fragment);
  }
}

TEST(ModelFile, EveryHeaderFieldIsValidatedBeforeAnythingIsBuilt) {
  const auto dir = tempDir("model_fields");
  const std::string bytes = slurp(savedModel(dir));
  const auto p = dir / "bad.pt";
  const std::vector<std::array<std::string, 3>> edits{
      {"observation_size: 36", "observation_size: 40", "observation features"},
      {"observation_size: 36", "observation_size: x", "not an integer"},
      {"stack: 3", "stack: -3", "'stack' is -3"},
      {"stack: 3", "stack: 2", "input size"},
      {"inputs: 108", "inputs: 99999999999", "'inputs'"},
      {"hidden: 256", "hidden: -256", "architecture.hidden"},
      {"hidden: 256", "hidden: 255", "parameter count"},
      {"head: 128", "head: 0", "architecture.head"},
      {"layers: 3", "layers: -1", "architecture.layers"},
      {"layers: 3", "layers: 4", "parameter count"},
      {"dueling: true", "dueling: maybe", "header"},
      {"actions: 40}", "actions: 41}", "action table does not match"},
      {"action_table: golden", "action_table: random", "unknown action table"},
      {"action_table: golden", "action_table: even", "differs from the 'even' table"},
      {"[0.5, 1]", "[0.5, 0.9]", "action 39 differs"},
      {"[0.5, 1]", "[0.5]", "[v, w] pairs"},
      {"format: formation-bench-model/2", "format: formation-bench-model/9", "format tag"},
      {"weights_bytes: ", "weights_bytes: 1", "padded"},
      {"weights_fnv1a64: ", "weights_fnv1a64: 0", "weights fail"},
      {"example_input: [", "example_input: [0.5, ", "example has the wrong size"},
      {"expected_output: [", "expected_output: [", ""},
      {"parameters: ", "parameters: 1", "parameter count"},
  };
  expectEditsRefused(bytes, p, edits);
  std::filesystem::remove_all(dir);
}

TEST(ModelFile, CappedActionTableRoundTrips) {
  const auto dir = tempDir("model_capped");
  torch::manual_seed(3);
  QNetwork net(QNetworkOptions{});
  ModelInfo info{QNetworkOptions{}, 36, 3, actionTable("golden@0.4"), {}, {{"episodes", "1"}}, "", {}};
  const auto path = dir / "capped.pt";
  saveModel(path, net, info);
  const LoadedModel m = loadModel(path);
  EXPECT_EQ(m.info.actions.name, "golden@0.4");
  EXPECT_EQ(m.info.actions.actions[39].v, 0.4);
  EXPECT_EQ(DqnController(m).info().actions.actions[39].v, 0.4);  // the controller drives the capped table
  const std::string bytes = slurp(path);
  const auto p = dir / "bad.pt";
  const std::vector<std::array<std::string, 3>> edits{
      {"action_table: golden@0.4", "action_table: golden@0.3", "differs from the 'golden@0.3' table"},
      {"action_table: golden@0.4", "action_table: golden@fast", "unknown action table 'golden@fast'"},
  };
  expectEditsRefused(bytes, p, edits);
  std::filesystem::remove_all(dir);
}

TEST(ModelFile, GuidanceIsRecordedAndValidated) {
  const auto dir = tempDir("model_guidance");
  torch::manual_seed(3);
  QNetwork net(QNetworkOptions{});
  ModelInfo info{QNetworkOptions{}, 36, 3, goldenRatioActions(), {}, {{"episodes", "1"}}, "", {Guidance::kPath, 2.0, 0.25}};
  const auto path = dir / "path.pt";
  saveModel(path, net, info);
  const LoadedModel m = loadModel(path);
  EXPECT_EQ(m.info.guidance.mode, Guidance::kPath);
  EXPECT_EQ(m.info.guidance.lookahead_m, 2.0);
  EXPECT_EQ(m.info.guidance.margin_m, 0.25);
  // A controller of the model asks the world for the model's guidance.
  EXPECT_TRUE(DqnController(m).guidance() == (GuidanceSettings{Guidance::kPath, 2.0, 0.25}));
  const std::string bytes = slurp(path);
  // Without the field a model is the paper's gate guidance.
  EXPECT_EQ(loadModel(savedModel(dir)).info.guidance.mode, Guidance::kGate);
  const auto p = dir / "bad.pt";
  const std::vector<std::array<std::string, 3>> edits{
      {"guidance: path", "guidance: teleport", "unknown guidance 'teleport'"},
      {"guidance_lookahead_m: 2", "guidance_lookahead_m: -2", "guidance_lookahead_m"},
      {"guidance_lookahead_m: 2", "guidance_lookahead_m: .nan", "guidance_lookahead_m"},
      {"guidance_lookahead_m: 2", "guidance_lookahead: 2", "lacks 'guidance_lookahead_m'"},
      {"guidance_margin_m: 0.25", "guidance_margin_m: 7", "guidance_margin_m"},
      {"guidance_margin_m: 0.25", "guidance_margin: 0.25", "lacks 'guidance_margin_m'"},
  };
  expectEditsRefused(bytes, p, edits);
  std::filesystem::remove_all(dir);
}

TEST(ModelFile, SensingIsRecordedAndFixesTheObservationSize) {
  const auto dir = tempDir("model_sensing");
  torch::manual_seed(4);
  QNetworkOptions o;
  o.inputs = 57 * 3, o.hidden = 16, o.head = 8;
  QNetwork net(o);
  ModelInfo info{o, 57, 3, goldenRatioActions(), {}, {{"episodes", "1"}}, "", {}, Sensing::kFollower};
  const auto path = dir / "follower.pt";
  saveModel(path, net, info);
  const LoadedModel m = loadModel(path);
  EXPECT_EQ(m.info.sensing, Sensing::kFollower);
  EXPECT_EQ(m.info.observation_size, 57);
  EXPECT_EQ(DqnController(m).sensing(), Sensing::kFollower);
  // Without the field a model senses as the paper's.
  EXPECT_EQ(loadModel(savedModel(dir)).info.sensing, Sensing::kPaper);
  const std::string bytes = slurp(path);
  const auto p = dir / "bad.pt";
  const std::vector<std::array<std::string, 3>> edits{
      {"sensing: follower", "sensing: sonar", "unknown sensing 'sonar'"},
      // A 57-feature model without its sensing field does not fit the paper's 36 features.
      {"sensing: follower", "sensinq: follower", "this world gives 36 with paper sensing"},
  };
  expectEditsRefused(bytes, p, edits);
  std::filesystem::remove_all(dir);
}

TEST(ModelFile, OlderFormatIsRefusedWithTheWayToConvertIt) {
  const auto dir = tempDir("model_v1");
  std::string bytes = slurp(savedModel(dir));
  bytes.replace(0, std::strlen(kModelFormat), "formation-bench-model/1");
  const auto p = dir / "old.pt";
  spit(p, bytes);
  expectModelRefused(p, "upgrade_model.py");
  std::filesystem::remove_all(dir);
}

TEST(DqnController, ActsGreedilyWithItsOwnFrameStack) {
  const auto dir = tempDir("model_ctrl");
  const auto path = savedModel(dir);
  DqnController c(path);
  LoadedModel m = loadModel(path);
  LeaderView v;
  v.features.resize(36);
  for (int i = 0; i < 36; ++i) v.features[i] = 0.01f * i;
  c.reset(Map{}, Pose2{}, 0);
  const ControlOutput out = c.command(v);
  torch::Tensor x = torch::empty({1, 108});
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 36; ++i) x[0][k * 36 + i] = v.features[i];
  const int a = greedyActions(m.net, x)[0];
  EXPECT_DOUBLE_EQ(out.command.v, m.info.actions.actions[a].v);
  EXPECT_DOUBLE_EQ(out.command.w, m.info.actions.actions[a].w);
  std::filesystem::remove_all(dir);
}

TEST(DqnController, FrameStackBeyondTheFirstDecision) {
  // Over a real episode the controller's input at decision k must be observations k-2, k-1, k
  // (oldest first): its actions are compared with a stack kept here.
  const auto dir = tempDir("model_stack");
  const auto path = savedModel(dir);
  DqnController c(path);
  LoadedModel m = loadModel(path);
  FormationEnv env;
  const Map hard = buildRoom(fixedRoom("hard"));
  FrameStack fs(3);
  fs.reset(env.reset(hard, 5));
  c.reset(hard, env.leader(), 5);
  torch::Tensor x = torch::empty({1, 108});
  std::set<int> seen;
  for (int k = 0; k < 40; ++k) {
    const ControlOutput out = c.command(env.view());
    std::copy(fs.values().begin(), fs.values().end(), x.data_ptr<float>());
    const int a = greedyActions(m.net, x)[0];
    seen.insert(a);
    ASSERT_DOUBLE_EQ(out.command.v, m.info.actions.actions[a].v) << "decision " << k;
    ASSERT_DOUBLE_EQ(out.command.w, m.info.actions.actions[a].w) << "decision " << k;
    const StepResult r = env.step(out.command);
    if (r.terminated || r.truncated) break;
    fs.push(r.observation);
  }
  std::filesystem::remove_all(dir);
}

/// Decisions the pair lasts in a copy of `env` after `a` held for `hold` decisions, then the
/// greedy actions of `m` (stack `fs`), over `horizon` decisions, without a collision (first) and
/// with both robots' rim clearance at least the margin (second): horizon + 1 when it lasts.
std::pair<int, int> lastsInCopy(const FormationEnv& env, LoadedModel& m, FrameStack fs, int a, const ShieldSettings& s) {
  FormationEnv sim(env.settings());
  sim.restoreState(env.map(), env.saveState());
  GreedyNetwork g(m.net);
  int clear = s.horizon + 1;
  for (int d = 0; d < s.horizon; ++d) {
    const int act = d < s.hold ? a : g.greedy(fs.values().data());
    const StepResult r = sim.step(m.info.actions.actions[act]);
    if (r.outcome == Outcome::kSuccess || r.truncated) return {s.horizon + 1, clear};
    if (r.terminated) return {d, std::min(clear, d)};
    if (clear > s.horizon && std::min(sim.leaderClearance(), sim.followerClearance()) < s.margin_m) clear = d;
    fs.push(r.observation);
  }
  return {s.horizon + 1, clear};
}

TEST(DqnController, ShieldOverridesOnlyActionsPredictedToEndInACollision) {
  // An untrained network drives into walls: wherever the shielded leader does not take the
  // greedy action, that action, driven in a copy of the world, ends in a collision within the
  // horizon (with a margin: or comes closer than the margin) while the one taken lasts at least
  // as long; and the shield does override.
  const auto dir = tempDir("model_shield");
  const auto path = savedModel(dir);
  LoadedModel m = loadModel(path);
  GreedyNetwork g(m.net);
  FormationEnv env;
  const Map hard = buildRoom(fixedRoom("hard"));
  for (double margin : {0.0, 0.1}) {
    SCOPED_TRACE(margin);
    ShieldSettings s;
    s.on = true, s.horizon = 6, s.hold = 2, s.margin_m = margin;
    DqnController shielded(m, s);
    int overrides = 0, decisions = 0;
    for (uint64_t ep = 0; ep < 4; ++ep) {
      FrameStack fs(3);
      fs.reset(env.reset(hard, ep));
      shielded.resetInWorld(env, ep);
      for (;;) {
        const Command c = shielded.command(env.view()).command;
        const int greedy = g.greedy(fs.values().data());
        int taken = -1;
        for (int i = 0; i < m.info.actions.size(); ++i)
          if (m.info.actions.actions[i].v == c.v && m.info.actions.actions[i].w == c.w) taken = i;
        ASSERT_GE(taken, 0);
        if (taken != greedy) {
          ++overrides;
          const auto [g_safe, g_clear] = lastsInCopy(env, m, fs, greedy, s);
          const auto [t_safe, t_clear] = lastsInCopy(env, m, fs, taken, s);
          EXPECT_LE(g_clear, s.horizon) << "overrode a greedy action that lasts the horizon, clear";
          if (g_safe > s.horizon) {
            EXPECT_GT(t_clear, s.horizon) << "left a safe greedy action for one not clear";
          }
          EXPECT_GE(t_safe, std::min(g_safe, s.horizon + 1));
        }
        ++decisions;
        const StepResult r = env.step(c);
        if (r.terminated || r.truncated) break;
        fs.push(r.observation);
      }
    }
    EXPECT_GT(overrides, 0);
    EXPECT_GT(decisions, 4 * s.horizon);
  }
  // Without the world (reset instead of resetInWorld) the shield has nothing to predict in: the
  // greedy policy, as the plain controller.
  ShieldSettings s;
  s.on = true;
  DqnController shielded(m, s), plain(m);
  FrameStack fs(3);
  fs.reset(env.reset(hard, 9));
  shielded.reset(hard, env.leader(), 9);
  plain.reset(hard, env.leader(), 9);
  for (int k = 0; k < 20; ++k) {
    const Command a = shielded.command(env.view()).command, b = plain.command(env.view()).command;
    ASSERT_EQ(a.v, b.v);
    ASSERT_EQ(a.w, b.w);
    const StepResult r = env.step(a);
    if (r.terminated || r.truncated) break;
  }
  ShieldSettings bad;
  bad.on = true, bad.horizon = 0;
  EXPECT_THROW(DqnController(m, bad), std::invalid_argument);
  ShieldSettings nan_wait;
  nan_wait.on = true, nan_wait.wait_m = std::nan("");
  EXPECT_THROW(DqnController(m, nan_wait), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

/// One shielded episode on hard: how it ended, the decisions with the pair more than `apart_m`
/// apart, and how many of those drove no faster than `slow_mps`.
struct WaitCount {
  Outcome outcome;
  int apart = 0, slow = 0;
};
WaitCount countWaiting(const LoadedModel& m, const ShieldSettings& s, uint64_t seed, double apart_m, double slow_mps) {
  DqnController c(m, s);
  FormationEnv env;
  env.reset(buildRoom(fixedRoom("hard")), seed);
  c.resetInWorld(env, seed);
  WaitCount w;
  StepResult r;
  do {
    const bool far = env.pairDistance() > apart_m;
    const Command cmd = c.command(env.view()).command;
    w.apart += far, w.slow += far && cmd.v <= slow_mps;
    r = env.step(cmd);
  } while (!r.terminated && !r.truncated);
  w.outcome = r.outcome;
  return w;
}

TEST(DqnController, ShieldThatWaitsDrivesNoFasterThanTheFollowerWhileThePairIsApart) {
  // The 0.5 m/s suite leader outruns its follower; with wait = 0.3 m, whenever the pair is more
  // than d_des + 0.3 m apart and the slow actions are safe, it takes one no faster than the follower.
  LoadedModel m = loadModel("data/models/leader_suite.pt");
  ShieldSettings s;
  s.on = true, s.wait_m = 0.3;
  const FollowerSettings f;
  const WaitCount w = countWaiting(m, s, 3, f.d_des_m + s.wait_m, f.v_max_mps);
  EXPECT_EQ(w.outcome, Outcome::kSuccess);
  EXPECT_GT(w.apart, 20);
  EXPECT_GE(w.slow, w.apart - 2);  // a fast action only where no slow one lasts the horizon
}

TEST(DqnController, ShieldThatWaitsAtASpeedOfItsOwnDrivesNoFasterThanIt) {
  // A leader capped at 0.4 m/s is never faster than its follower's 0.45; with wait_speed = 0.31
  // it takes one of the table's 0.309 m/s actions or slower while the pair is apart, where
  // without the wait it mostly drives faster.
  LoadedModel m = loadModel("data/models/speed/v04-seed-1/leader_last.pt");
  const double apart_m = FollowerSettings{}.d_des_m + 0.2;
  ShieldSettings s;
  s.on = true;
  const WaitCount plain = countWaiting(m, s, 5, apart_m, 0.31);
  EXPECT_EQ(plain.outcome, Outcome::kSuccess);
  EXPECT_GT(plain.apart - plain.slow, 10);  // without the wait: faster than 0.31 m/s while apart
  s.wait_m = 0.2, s.wait_speed_mps = 0.31;
  const WaitCount w = countWaiting(m, s, 5, apart_m, 0.31);
  EXPECT_EQ(w.outcome, Outcome::kSuccess);
  EXPECT_GT(w.apart, 10);
  EXPECT_GE(w.slow, w.apart - 2);  // a faster action only where no slow one lasts the horizon
  ShieldSettings bad = s;
  bad.wait_speed_mps = -0.1;
  EXPECT_THROW(DqnController(m, bad), std::invalid_argument);
}

/// One decision of a drive: its number, whether the pair was more than d_des + wait apart, and
/// the command.
struct Decision {
  int at;
  bool apart;
  Command cmd;
};

/// `m` behind the shield `s` through one episode of hard (seed 5), in a world that observes as
/// the model was trained to; the episode's outcome into `outcome`.
std::vector<Decision> driveHard(const LoadedModel& m, const ShieldSettings& s, Outcome& outcome) {
  const double apart_m = FollowerSettings{}.d_des_m + s.wait_m;
  DqnController c(m, s);
  EnvSettings es;
  es.guidance = m.info.guidance, es.sensing = m.info.sensing;
  FormationEnv env(es);
  env.reset(buildRoom(fixedRoom("hard")), 5);
  c.resetInWorld(env, 5);
  std::vector<Decision> out;
  StepResult r;
  do {
    out.push_back({env.decision(), env.pairDistance() > apart_m, c.command(env.view()).command});
    r = env.step(out.back().cmd);
  } while (!r.terminated && !r.truncated);
  outcome = r.outcome;
  return out;
}

TEST(DqnController, ShieldThatPacesSlowsTheChosenActionAlongItsOwnArc) {
  // With pace=1 the wait keeps the network's choice and slows it: while the pair is apart every
  // command is no faster than wait_speed and has the curvature of an action of the table.
  LoadedModel m = loadModel("data/models/speed/v045-follower-sensing-seed-1/leader.pt");
  ShieldSettings s;
  s.on = true, s.wait_m = 0.5, s.wait_speed_mps = 0.31, s.pace = true;
  const std::vector<Command>& table = m.info.actions.actions;
  int apart = 0, scaled = 0, off_arc = 0, fast = 0;
  Outcome outcome;
  for (const auto& [at, far, cmd] : driveHard(m, s, outcome)) {
    const bool in_table = std::any_of(table.begin(), table.end(), [&](const Command& a) { return a.v == cmd.v && a.w == cmd.w; });
    const bool on_arc = std::any_of(table.begin(), table.end(), [&](const Command& a) {
      return std::abs(a.v) > std::abs(cmd.v) && std::abs(a.w * cmd.v - a.v * cmd.w) < 1e-9;  // same w / v, slower
    });
    apart += far, fast += far && std::abs(cmd.v) > 0.31 + 1e-9;
    scaled += far && !in_table && on_arc, off_arc += !in_table && !on_arc;
  }
  EXPECT_EQ(outcome, Outcome::kSuccess);
  EXPECT_GT(apart, 10);
  EXPECT_EQ(fast, 0);
  EXPECT_GT(scaled, apart / 2);  // mostly a faster action of the table, slowed
  EXPECT_EQ(off_arc, 0);
  ShieldSettings no_wait;
  no_wait.on = true, no_wait.pace = true;
  EXPECT_THROW(DqnController(m, no_wait), std::invalid_argument);
}

TEST(DqnController, HurryEndsTheWaitOnceTheEpisodeRunsLong) {
  // With hurry=H the wait is off once H of the episode's time limit has passed: on hard, paced
  // with hurry=0.1 (from decision 40 on), the leader drives faster than wait_speed while the
  // pair is apart, and never before decision 40, when the pair is apart too.
  LoadedModel m = loadModel("data/models/speed/v045-follower-sensing-seed-1/leader.pt");
  ShieldSettings s;
  s.on = true, s.wait_m = 0.5, s.wait_speed_mps = 0.31, s.pace = true, s.hurry = 0.1;
  const int from = static_cast<int>(std::ceil(s.hurry * EnvSettings{}.max_decisions));
  int apart_before = 0, fast_before = 0, fast_after = 0;
  Outcome outcome;
  for (const auto& [at, far, cmd] : driveHard(m, s, outcome)) {
    const bool fast = far && std::abs(cmd.v) > 0.31 + 1e-9;
    (at < from ? fast_before : fast_after) += fast;
    apart_before += far && at < from;
  }
  EXPECT_GT(apart_before, 5);
  EXPECT_EQ(fast_before, 0);
  EXPECT_GT(fast_after, 5);
  ShieldSettings bad = s;
  bad.hurry = std::nan("");
  EXPECT_THROW(DqnController(m, bad), std::invalid_argument);
}

/// Successes of `c` in the episodes `episodes` of compare's seed 1 (episode i in room(i)), with
/// the model's guidance and sensing; `off_table`, when given, counts the commands the model's
/// action table lacks; `follower_clear`, when given, gets each episode's least follower rim
/// clearance.
int episodeSuccesses(DqnController& c, const LoadedModel& m, const std::vector<int>& episodes,
                     const std::function<Map(int)>& room, int* off_table = nullptr,
                     std::vector<double>* follower_clear = nullptr) {
  EnvSettings es;
  es.guidance = m.info.guidance, es.sensing = m.info.sensing;
  FormationEnv env(es);
  const auto& table = m.info.actions.actions;
  int ok = 0;
  for (int i : episodes) {
    const Map map = room(i);
    const uint64_t seed = episodeSeed(1, i);
    env.reset(map, seed);
    c.resetInWorld(env, seed);
    StepResult r;
    double least = env.followerClearance();
    do {
      const Command cmd = c.command(env.view()).command;
      if (off_table)
        *off_table += std::none_of(table.begin(), table.end(), [&](const Command& a) { return a.v == cmd.v && a.w == cmd.w; });
      r = env.step(cmd);
      least = std::min(least, env.followerClearance());
    } while (!r.terminated && !r.truncated);
    ok += r.outcome == Outcome::kSuccess;
    if (follower_clear) follower_clear->push_back(least);
  }
  return ok;
}

/// The same in the committed suite (`compare --maps suite`: episode i in room i mod 300).
int suiteSuccesses(DqnController& c, const LoadedModel& m, const std::vector<int>& episodes, int* off_table = nullptr) {
  return episodeSuccesses(c, m, episodes, [](int i) {
    char name[64];
    std::snprintf(name, sizeof name, "data/maps/suite/suite-%05d.yaml", i % 300 + 1);
    return loadMap(name);
  }, off_table);
}

TEST(DqnController, ShieldKeepsTheSuiteLeadersFollowerSafeWhereTheNetworkAloneFails) {
  // Twenty suite episodes (compare's seed 1) that leader_suite.pt alone failed in its committed
  // results and on the machine the test was written on; a machine whose CPU rounds the
  // network's sums differently may rescue a few. With the shield, nearly all succeed.
  LoadedModel m = loadModel("data/models/leader_suite.pt");
  ShieldSettings on;
  on.on = true;
  DqnController plain(m), shielded(m, on);
  const std::vector<int> episodes{1, 4, 7, 9, 10, 12, 19, 21, 22, 24, 25, 26, 28, 29, 32, 36, 37, 38, 44, 47};
  const int plain_ok = suiteSuccesses(plain, m, episodes), shielded_ok = suiteSuccesses(shielded, m, episodes);
  EXPECT_LE(plain_ok, 10);
  EXPECT_GE(shielded_ok, 17);
}

TEST(StallRecovery, StartsAfterItsStallAndEndsOnceTheTrackerHasGainedGround) {
  // A leader that stays put is stalled after `after` decisions; the tracker's commands, driven
  // without obstacles in the way (unicycle kinematics), gain gain_m along the hard room's path
  // well within `drive` decisions, which ends the recovery.
  const Map hard = buildRoom(fixedRoom("hard"));
  FormationEnv env;
  env.reset(hard, 3);
  RecoverySettings s;
  s.on = true;
  StallRecovery r(s);
  ASSERT_TRUE(r.reset(hard, env.leader()));
  Pose2 p = env.leader();
  for (int k = 1; k < s.after; ++k) {
    r.observe(p);
    ASSERT_FALSE(r.recovering()) << "decision " << k;
  }
  r.observe(p);
  ASSERT_TRUE(r.recovering());
  const double from = r.progress();
  int driven = 0;
  while (r.recovering() && driven < s.drive) {
    const Command c = r.command(p);
    EXPECT_LE(std::abs(c.v), s.speed_mps + 1e-12);
    EXPECT_LE(std::abs(c.w), 1.0);
    p = integrateUnicycle(p, c.v, c.w, 0.2);
    r.observe(p);
    ++driven;
  }
  EXPECT_FALSE(r.recovering());
  EXPECT_LT(driven, s.drive);  // ended by its gain, not by its time
  EXPECT_GE(r.progress() - from, s.gain_m);
}

TEST(DqnController, MarginLagKeepsTheMarginFromTurningTheLeaderAway) {
  // Four generated suite-family rooms (make_maps --family suite --seed 5001, the tuning rooms;
  // compare's episodes 15, 51, 90 and 100) where the shield's margin of 0.15 m keeps the shipped
  // network from the way on and times out; preferring the margin only while a candidate keeps up
  // with the first collision-free one's path progress (within 0.1 m) brings it through.
  LoadedModel m = loadModel("data/models/leader.pt");
  ShieldSettings s;
  s.on = true, s.recovery.on = true, s.wait_m = 0.5, s.wait_speed_mps = 0.31, s.pace = true, s.margin_m = 0.15;
  const std::vector<int> episodes{15, 51, 90, 100};
  const auto room = [](int i) { return suiteMap(5001 + static_cast<uint64_t>(i % 300)); };
  DqnController no_lag(m, s);
  s.margin_lag_m = 0.1;
  DqnController lag(m, s);
  EXPECT_LE(episodeSuccesses(no_lag, m, episodes, room), 1);
  EXPECT_GE(episodeSuccesses(lag, m, episodes, room), 3);
  ShieldSettings bad = s;
  bad.margin_lag_m = std::nan("");
  EXPECT_THROW(DqnController(m, bad), std::invalid_argument);
}

TEST(DqnController, BerthWindowWidensTheFollowersClearance) {
  // Four tuning rooms (make_maps --family suite --seed 5001; compare's episodes 61, 120, 142 and
  // 149) where the shipped network behind the shield with the recovery and the paced wait
  // succeeds with its follower 0.002-0.13 m from the map at the closest; taking, among the
  // collision-free candidates within 1 of the best Q, the one whose follower keeps the widest
  // predicted clearance gives it 0.18-0.30 m and still succeeds (on the machine the test was
  // written on; another CPU's rounding may move an episode). Counting both robots' clearance
  // instead widens it as well.
  LoadedModel m = loadModel("data/models/leader.pt");
  ShieldSettings s;
  s.on = true, s.recovery.on = true, s.wait_m = 0.5, s.wait_speed_mps = 0.31, s.pace = true;
  const std::vector<int> episodes{61, 120, 142, 149};
  const auto room = [](int i) { return suiteMap(5001 + static_cast<uint64_t>(i % 300)); };
  DqnController narrow(m, s);
  s.berth_q = 1.0;
  DqnController wide(m, s);
  std::vector<double> narrow_clear, wide_clear;
  EXPECT_GE(episodeSuccesses(narrow, m, episodes, room, nullptr, &narrow_clear), 3);
  EXPECT_GE(episodeSuccesses(wide, m, episodes, room, nullptr, &wide_clear), 3);
  const auto mean = [](const std::vector<double>& x) { return std::accumulate(x.begin(), x.end(), 0.0) / x.size(); };
  EXPECT_LT(mean(narrow_clear), 0.1);
  EXPECT_GT(mean(wide_clear), mean(narrow_clear) + 0.1);
  s.berth_pair = true;  // both robots' berth: 0.16-0.24 m for the follower here
  DqnController pair(m, s);
  std::vector<double> pair_clear;
  EXPECT_GE(episodeSuccesses(pair, m, episodes, room, nullptr, &pair_clear), 3);
  EXPECT_GT(mean(pair_clear), mean(narrow_clear) + 0.1);
  ShieldSettings bad = s;
  bad.berth_m = -0.1;
  EXPECT_THROW(DqnController(m, bad), std::invalid_argument);
}

TEST(DqnController, StallRecoveryFreesLeadersTheShieldLeavesStalled) {
  // Six suite episodes (compare's seed 1) in which a 0.45 m/s leader-safety network behind the
  // shield timed out in its committed results, its leader stalled in the start room, and with
  // the recovery succeeded (on the machine the test was written on; another CPU's rounding may
  // move an episode or two). The recovery drives the tracker's commands, which the action
  // table does not hold.
  LoadedModel m = loadModel("data/models/speed/v045-leader-buffer-seed-1/leader.pt");
  ShieldSettings on;
  on.on = true;
  ShieldSettings rec = on;
  rec.recovery.on = true;
  DqnController plain(m, on), recovering(m, rec);
  const std::vector<int> episodes{74, 102, 292, 428, 441, 536};
  int tracker_commands = 0;
  const int plain_ok = suiteSuccesses(plain, m, episodes);
  const int recovered_ok = suiteSuccesses(recovering, m, episodes, &tracker_commands);
  EXPECT_LE(plain_ok, 2);
  EXPECT_GE(recovered_ok, 4);
  EXPECT_GT(tracker_commands, 6);
}

// --- the trainer --------------------------------------------------------------------------------

/// An open 5 x 4 m room, goal 2.5 m ahead of the start region, no gates.
std::filesystem::path openMapFile(const std::filesystem::path& dir) {
  const auto p = dir / "open.yaml";
  spit(p, R"(format: formation-bench-map/1
name: open
bounds: {min: [0, 0], max: [5, 4]}
obstacles:
  - {center: [2.5, -0.05], size: [5.2, 0.1], yaw: 0}
  - {center: [2.5, 4.05], size: [5.2, 0.1], yaw: 0}
gates: []
goal: {position: [4.0, 2.0], tolerance: 0.3}
start:
  leader: {x: [1.4, 1.6], y: [1.8, 2.2], yaw: [-0.3, 0.3]}
  follower_max_distance: 0.8
)");
  return p;
}

TEST(StallRecovery, TurnsTowardATargetBehindOrBacksTowardItWithReverse) {
  // In the open room the path runs straight along +x from the start region's centre: facing +x
  // the tracker drives ahead at its speed; facing -x it backs along the path, or without
  // reverse turns on the spot.
  const auto dir = tempDir("recovery_open");
  const Map open = loadMap(openMapFile(dir));
  const Pose2 ahead{1.5, 2.0, 0.0}, behind{1.5, 2.0, M_PI};
  RecoverySettings s;
  s.on = true, s.reverse = false;
  StallRecovery fwd(s);
  ASSERT_TRUE(fwd.reset(open, ahead));
  const Command go = fwd.command(ahead), turn = fwd.command(behind);
  EXPECT_NEAR(go.v, s.speed_mps, 1e-9);
  EXPECT_NEAR(go.w, 0.0, 1e-9);
  EXPECT_EQ(turn.v, 0.0);
  EXPECT_EQ(std::abs(turn.w), 1.0);
  s.reverse = true;
  StallRecovery back(s);
  ASSERT_TRUE(back.reset(open, behind));
  const Command rev = back.command(behind);
  EXPECT_NEAR(rev.v, -s.speed_mps, 1e-9);
  EXPECT_NEAR(rev.w, 0.0, 1e-9);
  // Switched off it never starts.
  RecoverySettings off;
  StallRecovery none(off);
  EXPECT_FALSE(none.reset(open, ahead));
  for (int k = 0; k < 3 * off.after; ++k) none.observe(ahead);
  EXPECT_FALSE(none.recovering());
  std::filesystem::remove_all(dir);
}

TrainSettings tinySettings(const std::filesystem::path& map) {
  TrainSettings s;
  s.maps = map.string();
  s.episodes = 24;
  s.envs = 4;
  s.buffer = 2000;
  s.batch = 32;
  s.learning_starts = 64;
  s.hidden = 32;
  s.head = 16;
  s.validate_every = 0;
  s.validation_episodes = 2;
  s.max_decisions = 60;
  return s;
}

TEST(Trainer, CheckpointRoundTripAndResume) {
  const auto dir = tempDir("resume");
  const auto map = openMapFile(dir);
  TrainSettings s = tinySettings(map);
  const auto out = dir / "run";
  {
    Trainer t(s, out, false);
    const TrainSummary r = t.run();
    EXPECT_TRUE(r.finished);
    EXPECT_EQ(r.episodes_done, 24);
  }
  for (const char* f : {"checkpoint.pt", "model_last.pt", "model_best.pt", "training.csv", "settings.yaml"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  // Refuses to overwrite a run without --resume.
  EXPECT_THROW(Trainer(s, out, false).run(), std::invalid_argument);
  // Resume with a larger budget: continues from episode 24.
  s.episodes = 40;
  Trainer t2(s, out, true);
  const TrainSummary r2 = t2.run();
  EXPECT_EQ(r2.episodes_done, 40);
  std::ifstream csv(out / "training.csv");
  std::string line;
  int rows = 0, last = 0;
  std::getline(csv, line);  // header
  while (std::getline(csv, line)) {
    ++rows;
    last = std::stoi(line.substr(0, line.find(',')));
  }
  EXPECT_EQ(rows, 40);
  EXPECT_EQ(last, 40);
  EXPECT_NO_THROW(loadModel(out / "model_last.pt"));
  std::filesystem::remove_all(dir);
}

/// Column `k` (from 0) of each data row of a CSV file.
std::vector<std::string> csvColumn(const std::filesystem::path& file, int k) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::string> out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (int i = 0; i <= k; ++i) std::getline(ss, cell, ',');
    out.push_back(cell);
  }
  return out;
}

TEST(Trainer, ReplayHoldsEveryStepByEachValidation) {
  // The learner adds each vector step's transitions at the start of its next job; a validation
  // (and a checkpoint) adds those still pending first. With one environment and one-step returns,
  // a validation right after episode E must see one transition per decision of episodes 1..E.
  const auto dir = tempDir("replay_count");
  TrainSettings s = tinySettings(openMapFile(dir));
  s.envs = 1;
  s.validate_every = 4;
  Trainer(s, dir / "run", false).run();
  const auto lengths = csvColumn(dir / "run" / "training.csv", 6);
  const auto episodes = csvColumn(dir / "run" / "diagnostics.csv", 0);
  const auto replay = csvColumn(dir / "run" / "diagnostics.csv", 11);
  ASSERT_EQ(lengths.size(), 24u);
  ASSERT_EQ(replay.size(), 6u);
  int64_t steps = 0;
  size_t row = 0;
  for (size_t e = 0; e < lengths.size(); ++e) {
    steps += std::stoll(lengths[e]);
    if (row < episodes.size() && std::stoll(episodes[row]) == static_cast<int64_t>(e + 1)) {
      EXPECT_EQ(std::stoll(replay[row++]), steps) << "validation at episode " << e + 1;
    }
  }
  EXPECT_EQ(row, replay.size());
  EXPECT_GT(steps, s.learning_starts) << "the run must learn, so that its learner adds the transitions";
  std::filesystem::remove_all(dir);
}

TEST(Trainer, KeepValidatedSavesEachValidatedNetworkAndLeavesTheModelsAlone) {
  // --keep-validated writes one model per validation; the one of the last best episode is
  // model_best.pt byte for byte, and the run's model files are those of a run without the flag.
  const auto dir = tempDir("keep_validated");
  TrainSettings s = tinySettings(openMapFile(dir));
  s.validate_every = 4;
  Trainer(s, dir / "plain", false).run();
  s.keep_validated = true;
  Trainer(s, dir / "kept", false).run();
  const auto episodes = csvColumn(dir / "kept" / "validation.csv", 0);
  const auto best = csvColumn(dir / "kept" / "validation.csv", 4);
  ASSERT_EQ(episodes.size(), 6u);
  std::string best_episode;
  for (size_t i = 0; i < episodes.size(); ++i) {
    EXPECT_TRUE(std::filesystem::exists(dir / "kept" / "validated" / ("episode-" + episodes[i] + ".pt"))) << episodes[i];
    if (best[i] == "1") best_episode = episodes[i];
  }
  ASSERT_FALSE(best_episode.empty());
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "kept" / "validated")) files += e.is_regular_file();
  EXPECT_EQ(files, episodes.size());
  const std::string model_best = slurp(dir / "kept" / "model_best.pt");
  EXPECT_EQ(slurp(dir / "kept" / "validated" / ("episode-" + best_episode + ".pt")), model_best);
  EXPECT_EQ(model_best, slurp(dir / "plain" / "model_best.pt"));
  EXPECT_EQ(slurp(dir / "kept" / "model_last.pt"), slurp(dir / "plain" / "model_last.pt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "plain" / "validated"));
  EXPECT_NO_THROW(loadModel(dir / "kept" / "validated" / ("episode-" + episodes[0] + ".pt")));
  std::filesystem::remove_all(dir);
}

TEST(Trainer, CurriculumThroughRunFollowsItsPhases) {
  const auto dir = tempDir("curriculum_run");
  TrainSettings s = tinySettings(openMapFile(dir));
  s.curriculum = true;
  s.episodes = 40;
  s.max_decisions = 30;
  Trainer(s, dir / "run", false).run();
  std::ifstream csv(dir / "run" / "training.csv");
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  std::set<int64_t> starts;
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::string episode, start, phase, eps, outcome, ret, length, map;
    std::getline(ss, episode, ','), std::getline(ss, start, ','), std::getline(ss, phase, ',');
    std::getline(ss, eps, ','), std::getline(ss, outcome, ','), std::getline(ss, ret, ',');
    std::getline(ss, length, ','), std::getline(ss, map, ',');
    const int64_t i = std::stoll(start);
    starts.insert(i);
    const int expected = i < 10 ? 1 : i < 30 ? 2 : 3;  // phase ends at 25% and 75% of 40
    EXPECT_EQ(std::stoi(phase), expected) << line;
    if (expected == 1) {
      EXPECT_EQ(map, "easy") << line;  // the widened easy room
    }
    EXPECT_NE(map, "open") << "the curriculum, not --maps, chooses the rooms";
    EXPECT_LE(std::stoi(length), 30);
    ++rows;
  }
  EXPECT_EQ(rows, 40);
  EXPECT_EQ(starts.size(), 40u) << "every start index used once";
  std::filesystem::remove_all(dir);
}

TEST(Trainer, RejectsBadSettings) {
  TrainSettings s;
  s.lr = std::nan("");
  EXPECT_THROW(validate(s), std::invalid_argument);
  TrainSettings t;
  t.envs = 0;
  EXPECT_THROW(validate(t), std::invalid_argument);
  TrainSettings u;
  u.ablation = "no-such";
  EXPECT_THROW(validate(u), std::invalid_argument);
}

/// Validation's forecast record: the summed greedy Q and discounted returns of a rollout
/// replayed by hand with the same network and world.
TEST(Trainer, GreedyRecordIsTheRolloutsQAndDiscountedReturn) {
  const auto dir = tempDir("greedy-record");
  const Map map = loadMap(openMapFile(dir));
  torch::manual_seed(5);
  QNetworkOptions o;
  o.inputs = kObservationSize * 3, o.hidden = 32, o.head = 16, o.actions = 40;
  QNetwork net(o);
  const ActionTable actions = goldenRatioActions();
  EnvSettings es;
  es.max_decisions = 30;
  const double gamma = 0.5;
  const GreedyRecord rec = greedyEpisodes(net, 3, actions, es, gamma, [&](int) { return map; },
                                          [](int i) { return validationSeed(i); }, 2);
  GreedyNetwork fast(net);
  FormationEnv env(es);
  FrameStack fs(3);
  double q_sum = 0, ret_sum = 0;
  int64_t decisions = 0, episodes = 0;
  std::vector<float> q(40);
  for (int i = 0; i < 2; ++i) {
    fs.reset(env.reset(map, validationSeed(i)));
    std::vector<double> r;
    for (bool done = false; !done;) {
      fast.qValues(fs.values().data(), 1, q.data());
      q_sum += *std::max_element(q.begin(), q.end());
      const StepResult st = env.step(actions.actions[fast.greedy(fs.values().data())]);
      fs.push(st.observation);
      r.push_back(st.reward);
      done = st.terminated || st.truncated;
    }
    for (size_t t = 0; t < r.size(); ++t)
      for (size_t k = t; k < r.size(); ++k) ret_sum += std::pow(gamma, double(k - t)) * r[k];
    decisions += static_cast<int64_t>(r.size());
    ++episodes;
  }
  int total = 0;
  for (int c : rec.outcomes) total += c;
  EXPECT_EQ(total, episodes);
  EXPECT_EQ(rec.decisions, decisions);
  EXPECT_NEAR(rec.q_sum, q_sum, 1e-6 * std::max(1.0, std::abs(q_sum)));
  EXPECT_NEAR(rec.return_sum, ret_sum, 1e-9 * std::max(1.0, std::abs(ret_sum)));
  EXPECT_NE(rec.return_sum, 0.0);
  std::filesystem::remove_all(dir);
}

/// A short training run on an open map must learn to reach the goal: the greedy policy succeeds
/// in most evaluation episodes, far above what the untrained network manages.
TEST(Trainer, LearnsToReachTheGoalOnASmallOpenMap) {
  const auto dir = tempDir("learn");
  const auto map_path = openMapFile(dir);
  TrainSettings s = tinySettings(map_path);
  s.episodes = 300;
  s.envs = 8;
  s.buffer = 20000;
  s.batch = 64;
  s.learning_starts = 500;
  s.hidden = 64;
  s.head = 32;
  s.eps_decay = 0.985;
  s.max_decisions = 80;
  const auto out = dir / "run";
  Trainer(s, out, false).run();
  LoadedModel m = loadModel(out / "model_last.pt");
  const Map map = loadMap(map_path);
  EnvSettings es;
  es.max_decisions = 80;
  const int trained = greedySuccesses(m.net, 3, m.info.actions, es, [&](int) { return map; },
                                      [](int i) { return validationSeed(i); }, 40);
  torch::manual_seed(99);
  QNetwork untrained(m.info.arch);
  const int baseline = greedySuccesses(untrained, 3, m.info.actions, es, [&](int) { return map; },
                                       [](int i) { return validationSeed(i); }, 40);
  EXPECT_GE(trained, 28) << "trained greedy policy reached the goal in " << trained << "/40";
  EXPECT_GT(trained, baseline + 10) << "untrained: " << baseline << "/40";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fb

namespace fb {
namespace {

// Inputs the fuzzer found (fuzz/regressions/model, in the fuzz target's encoding: an odd first
// byte means "put a correct checksum line in front"): each is refused with a one-line ModelError.
TEST(ModelFile, FuzzRegressionsAreRefusedOnOneLine) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator("fuzz/regressions/model")) {
    const std::string raw = slurp(e.path());
    ASSERT_FALSE(raw.empty());
    std::string bytes = raw.substr(1);
    if (raw[0] & 1) {
      const size_t nl = bytes.find('\n');
      const std::string body = nl == std::string::npos ? "" : bytes.substr(nl + 1);
      bytes = std::string(kModelFormat) + "\n" + bytes.substr(0, nl) + "\nfnv1a64:" + fnv1a64(body) + "\n" + body;
    }
    try {
      loadModelFromBytes(bytes, e.path().string());
      ADD_FAILURE() << e.path() << " was accepted";
    } catch (const ModelError& err) {
      EXPECT_EQ(std::string(err.what()).find('\n'), std::string::npos) << e.path();
    }
    ++n;
  }
  EXPECT_GE(n, 1);
}

}  // namespace
}  // namespace fb

namespace fb {
namespace {

/// Max relative difference of the fast forward's Q-values from LibTorch's over `x` ([n, in]),
/// and the number of argmax disagreements that are not exact ties within 1e-5.
std::pair<double, int> compareForward(QNetwork& net, const std::vector<float>& x, int n) {
  GreedyNetwork fast(net);
  torch::NoGradGuard g;
  net->eval();
  const torch::Tensor in = torch::from_blob(const_cast<float*>(x.data()), {n, fast.inputs()});
  const torch::Tensor ref = net->forward(in).contiguous();
  std::vector<float> q(static_cast<size_t>(n) * fast.actions());
  fast.qValues(x.data(), n, q.data());
  const std::vector<int> a = fast.greedy(x.data(), n);
  const float* r = ref.data_ptr<float>();
  double worst = 0;
  int wrong = 0;
  for (int i = 0; i < n; ++i) {
    int best = 0;
    for (int k = 0; k < fast.actions(); ++k) {
      const float rv = r[i * fast.actions() + k], fv = q[i * fast.actions() + k];
      worst = std::max(worst, std::abs(double(fv) - rv) / (1.0 + std::abs(rv)));
      if (rv > r[i * fast.actions() + best]) best = k;
    }
    if (a[i] != best && std::abs(r[i * fast.actions() + a[i]] - r[i * fast.actions() + best]) > 1e-5f) ++wrong;
  }
  return {worst, wrong};
}

TEST(GreedyNetwork, MatchesLibTorchOnRandomObservations) {
  for (bool dueling : {true, false}) {
    torch::manual_seed(dueling ? 4 : 5);
    QNetworkOptions o;
    o.dueling = dueling;
    QNetwork net(o);
    std::mt19937 rng(6);
    std::uniform_real_distribution<float> u(-1.5f, 1.5f);
    const int n = 50000;
    std::vector<float> x(static_cast<size_t>(n) * o.inputs);
    for (auto& v : x) v = u(rng);
    const auto [worst, wrong] = compareForward(net, x, n);
    EXPECT_LE(worst, 1e-4) << "dueling " << dueling;
    EXPECT_EQ(wrong, 0) << "dueling " << dueling;
  }
}

TEST(GreedyNetwork, MatchesTheShippedModelOnRecordedObservations) {
  // Observations of real hard and generalization episodes driven by the shipped leader.
  LoadedModel m = loadModel("data/models/leader.pt");
  GreedyNetwork fast(m.net);
  EnvSettings es;  // the world the model was trained to observe
  es.guidance = m.info.guidance, es.sensing = m.info.sensing;
  FormationEnv env(es);
  FrameStack fs(m.info.stack, m.info.observation_size);
  std::vector<float> x;
  const Map hard = buildRoom(fixedRoom("hard"));
  for (int ep = 0; static_cast<int64_t>(x.size()) < 50000 * fast.inputs(); ++ep) {
    const Map map = ep % 2 ? hard : generalizationMap(static_cast<uint64_t>(ep));
    fs.reset(env.reset(map, static_cast<uint64_t>(ep)));
    for (;;) {
      x.insert(x.end(), fs.values().begin(), fs.values().end());
      const StepResult r = env.step(m.info.actions.actions[fast.greedy(fs.values().data())]);
      if (r.terminated || r.truncated) break;
      fs.push(r.observation);
    }
  }
  const int n = static_cast<int>(x.size() / fast.inputs());
  const auto [worst, wrong] = compareForward(m.net, x, n);
  EXPECT_LE(worst, 1e-4);
  EXPECT_EQ(wrong, 0);
  EXPECT_GE(n, 50000);
}

TEST(GreedyNetwork, FollowsOtherArchitectures) {
  torch::manual_seed(7);
  QNetworkOptions o;
  o.inputs = 36, o.hidden = 17, o.layers = 2, o.head = 9, o.actions = 5;
  QNetwork net(o);
  std::mt19937 rng(8);
  // Widths that leave a narrower last panel (17 -> 24, 9 -> 16, 5 -> 8 outputs), and batches of
  // 1, 2 and 3k + 1 samples: every path of the kernel.
  for (int n : {1, 2, 301}) {
    std::vector<float> x(36 * n);
    for (auto& v : x) v = std::uniform_real_distribution<float>(-2, 2)(rng);
    const auto [worst, wrong] = compareForward(net, x, n);
    EXPECT_LE(worst, 1e-4) << n;
    EXPECT_EQ(wrong, 0) << n;
  }
}

}  // namespace
}  // namespace fb
