// Tests of the replay buffers (sum tree, prioritised and uniform), n-step returns and the frame
// stack.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "learning/checkpoint_io.hpp"
#include "learning/frame_stack.hpp"
#include "learning/n_step.hpp"
#include "learning/replay.hpp"

namespace fb {
namespace {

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

namespace {
/// A prioritized buffer of 4 with two transitions, saved; `edit` changes one entry before loading.
void loadEdited(const std::string& key, const torch::Tensor& value) {
  PrioritizedReplay r(4, 2, 0.6, 1e-3, 1.0);
  const float o[2] = {1, 2}, n[2] = {3, 4};
  r.add(o, 0, 1.0f, n, false, 1);
  r.add(o, 1, 2.0f, n, true, 1);
  torch::serialize::OutputArchive ar;
  r.save(ar);
  ar.write(key, value);
  std::stringstream buf;
  ar.save_to(buf);
  torch::serialize::InputArchive in;
  in.load_from(buf);
  PrioritizedReplay back(4, 2, 0.6, 1e-3, 1.0);
  back.load(in);
}
}  // namespace

/// The fill and write position, the arrays and the priorities are checked before use.
TEST(PrioritizedReplay, ADamagedCheckpointIsRefusedBeforeUse) {
  EXPECT_NO_THROW(loadEdited("replay_meta", torch::tensor({int64_t{4}, int64_t{2}, int64_t{2}, int64_t{2}})));
  for (auto meta : {std::vector<int64_t>{4, 2, 5, 1}, {4, 2, 2, 4}, {4, 2, -1, 0}, {4, 2, 2, 3}, {4, 3, 2, 2}})
    EXPECT_THROW(loadEdited("replay_meta", torch::tensor(meta)), CheckpointError) << meta[2] << ", " << meta[3];
  EXPECT_THROW(loadEdited("replay_meta", torch::tensor({4.0, 2.0, 2.0, 2.0})), CheckpointError);  // another type
  EXPECT_THROW(loadEdited("replay_obs", torch::zeros({7})), CheckpointError);                      // another length
  EXPECT_THROW(loadEdited("replay_actions", torch::zeros({4}, torch::kUInt8)), CheckpointError);
  EXPECT_THROW(loadEdited("per_leaves", torch::tensor({1.0, -1.0, 0.0, 0.0}, torch::kFloat64)), CheckpointError);
  EXPECT_THROW(loadEdited("per_leaves", torch::zeros({3}, torch::kFloat64)), CheckpointError);
}

TEST(UniformReplay, ContentsOutOfRangeAreFound) {
  UniformReplay r(4, 2);
  const float o[2] = {1, 2}, n[2] = {3, 4};
  r.add(o, 3, 1.0f, n, false, 2);
  EXPECT_TRUE(r.validContents(4, 2));
  EXPECT_FALSE(r.validContents(3, 2));  // action 3 of 3
  EXPECT_FALSE(r.validContents(4, 1));  // two steps where one is the most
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
  copy.restore(q.state(), 1, 8);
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
  EXPECT_THROW(copy.restore({5.0}, 1, 8), std::invalid_argument);  // more queued than n - 1
  EXPECT_THROW(copy.restore({1.0, 0.0, 1.0}, 1, 8), std::invalid_argument);  // a step without its observation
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

}  // namespace
}  // namespace fb
