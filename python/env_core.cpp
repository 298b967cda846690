#include "python/env_core.hpp"

#include <algorithm>
#include <stdexcept>

#include "world/conditions.hpp"
#include "world/seeding.hpp"

namespace fb::pyenv {

namespace fs = std::filesystem;

EnvSettings envSettings(const EnvConfig& c, const fs::path& data_dir) {
  auto fail = [](const std::string& m) { throw std::invalid_argument(m); };
  if (c.delay != -1 && (c.delay < 0 || c.delay > 100)) fail("delay must be in [0, 100] or None");
  if (c.stack < 1 || c.stack > 16) fail("stack must be in [1, 16], got " + std::to_string(c.stack));
  if (c.max_decisions < 1 || c.max_decisions > 100000) fail("max_decisions must be in [1, 100000]");
  if (c.backend != "bullet" && c.backend != "fcl") fail("backend must be bullet or fcl, got '" + c.backend + "'");
  EnvSettings s;
  s.collision_backend = c.backend;
  s.max_decisions = c.max_decisions;
  s.sensing = parseSensing(c.sensing);
  s.guidance = {parseGuidance(c.guidance), c.guidance_lookahead_m, c.guidance_margin_m};
  if (!validGuidanceLookahead(c.guidance_lookahead_m)) fail("guidance_lookahead_m must be in (0, 10]");
  if (!validGuidanceMargin(c.guidance_margin_m)) fail("guidance_margin_m must be in [0, 1]");
  s.conditions = loadConditions(c.conditions, data_dir);
  s.formation.followers = c.followers;
  s.formation.shape = parseFormation(c.formation);
  validate(s);
  return s;
}

namespace {

MapSet mapSet(const EnvConfig& c, const fs::path& data_dir) {
  if (c.map_list.empty()) return resolveMapSet(c.maps, data_dir);
  for (const Map& m : c.map_list) validateMap(m, m.name.empty() ? "a map" : m.name);
  MapSet set;
  set.name = c.map_list.size() == 1 ? c.map_list[0].name : "maps";
  auto maps = std::make_shared<const std::vector<Map>>(c.map_list);
  set.map_for = [maps](int i, uint64_t) { return (*maps)[i % maps->size()]; };
  set.fixed_maps = static_cast<int>(maps->size());
  return set;
}

}  // namespace

EnvCore::EnvCore(const EnvConfig& c, const fs::path& data_dir)
    : maps_(mapSet(c, data_dir)),
      env_(envSettings(c, data_dir)),
      actions_(actionTable(c.actions)),
      stack_(c.stack, fb::observationSize(env_.settings().sensing)),
      base_seed_(c.seed) {
  if (c.delay >= 0) env_.setFollowerDelay(c.delay);
  checkStarts(maps_, env_.settings(), base_seed_);  // a map without a fair start: refused now
}

uint64_t EnvCore::episodeSeed() const { return fb::episodeSeed(base_seed_, std::max(0, episode_)); }

void EnvCore::reset(std::optional<uint64_t> seed, std::optional<int> episode, float* obs) {
  if (episode && *episode < 0) throw std::invalid_argument("options['episode'] must be a non-negative integer");
  if (seed) base_seed_ = *seed, episode_ = -1;
  episode_ = episode ? *episode : episode_ + 1;
  const uint64_t s = episodeSeed();
  stack_.reset(env_.reset(maps_.map_for(episode_, s), s));
  started_ = true;
  last_ = StepResult{};
  return_ = 0;
  leader_path_.assign(1, env_.leader());
  follower_path_.assign(1, env_.follower());
  write(obs);
}

EnvCore::Step EnvCore::step(int64_t action, float* obs) {
  if (action < 0 || action >= actions_.size())
    throw std::invalid_argument("action must be an integer in [0, " + std::to_string(actions_.size()) + "), got " +
                                std::to_string(action));
  if (done()) throw std::logic_error("step() after the episode ended: call reset()");
  last_ = env_.step(actions_.actions[action]);
  stack_.push(last_.observation);
  return_ += last_.reward;
  leader_path_.push_back(env_.leader());
  follower_path_.push_back(env_.follower());
  write(obs);
  return {last_.reward, last_.terminated, last_.truncated, last_.outcome};
}

void EnvCore::write(float* obs) const { std::copy(stack_.values().begin(), stack_.values().end(), obs); }

// --- VectorCore ----------------------------------------------------------------------------------

VectorCore::VectorCore(int n, const EnvConfig& c, const fs::path& data_dir, int threads, Autoreset mode)
    : mode_(mode), threads_(threads) {
  if (n < 1 || n > 4096) throw std::invalid_argument("num_envs must be in [1, 4096], got " + std::to_string(n));
  if (threads < 1 || threads > 256) throw std::invalid_argument("threads must be in [1, 256], got " + std::to_string(threads));
  threads_ = std::min(threads, n);
  for (int i = 0; i < n; ++i) {
    EnvConfig ci = c;
    ci.seed = c.seed + static_cast<uint64_t>(i);
    envs_.push_back(std::make_unique<EnvCore>(ci, data_dir));
  }
  obs_size_ = envs_[0]->observationSize();
  errors_.resize(threads_);
  for (int w = 1; w < threads_; ++w) pool_.emplace_back([this, w] { work(w); });
}

VectorCore::~VectorCore() {
  {
    std::lock_guard<std::mutex> l(m_);
    quit_ = true;
  }
  wake_.notify_all();
  for (auto& t : pool_) t.join();
}

void VectorCore::work(int worker) {
  uint64_t seen = 0;
  for (;;) {
    const std::function<void(int)>* job;
    {
      std::unique_lock<std::mutex> l(m_);
      wake_.wait(l, [&] { return quit_ || generation_ != seen; });
      if (quit_) return;
      seen = generation_;
      job = job_;
    }
    try {
      (*job)(worker);
    } catch (...) {
      errors_[worker] = std::current_exception();
    }
    std::lock_guard<std::mutex> l(m_);
    if (--pending_ == 0) finished_.notify_one();
  }
}

void VectorCore::parallel(const std::function<void(int)>& per_env) {
  const int n = size();
  const std::function<void(int)> job = [&](int worker) {
    for (int i = worker * n / threads_; i < (worker + 1) * n / threads_; ++i) per_env(i);
  };
  {
    std::lock_guard<std::mutex> l(m_);
    job_ = &job;
    pending_ = threads_ - 1;
    ++generation_;
  }
  wake_.notify_all();
  try {
    job(0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  {
    std::unique_lock<std::mutex> l(m_);
    finished_.wait(l, [&] { return pending_ == 0; });
  }
  for (auto& e : errors_)
    if (e) {
      std::exception_ptr first = e;
      for (auto& x : errors_) x = nullptr;
      std::rethrow_exception(first);
    }
}

void VectorCore::reset(std::optional<uint64_t> seed, float* obs) {
  std::lock_guard<std::mutex> turn(call_m_);
  parallel([&](int i) {
    envs_[i]->reset(seed ? std::optional<uint64_t>(*seed + uint64_t(i)) : std::nullopt, std::nullopt, obs + size_t(i) * obs_size_);
  });
}

void VectorCore::step(const int64_t* actions, const Out& out) {
  std::lock_guard<std::mutex> turn(call_m_);
  const int64_t n_actions = envs_[0]->actions().size();
  for (int i = 0; i < size(); ++i)
    if (actions[i] < 0 || actions[i] >= n_actions)
      throw std::invalid_argument("actions[" + std::to_string(i) + "] must be in [0, " + std::to_string(n_actions) +
                                  "), got " + std::to_string(actions[i]));
  parallel([&](int i) {
    EnvCore& e = *envs_[i];
    float* obs = out.obs + size_t(i) * obs_size_;
    if (mode_ == Autoreset::kSameStep) out.has_final[i] = false;
    if (e.done()) {  // next-step auto-reset (or a world never reset)
      e.reset(std::nullopt, std::nullopt, obs);
      out.reward[i] = 0, out.terminated[i] = out.truncated[i] = false, out.outcome[i] = 0;
      return;
    }
    const EnvCore::Step s = e.step(actions[i], obs);
    out.reward[i] = s.reward, out.terminated[i] = s.terminated, out.truncated[i] = s.truncated;
    out.outcome[i] = 0;
    for (size_t k = 0; k < kOutcomes.size(); ++k)
      if (kOutcomes[k] == s.outcome) out.outcome[i] = static_cast<int8_t>(k + 1);
    if (mode_ == Autoreset::kSameStep && (s.terminated || s.truncated)) {
      std::copy(obs, obs + obs_size_, out.final_obs + size_t(i) * obs_size_);
      out.has_final[i] = true;
      e.reset(std::nullopt, std::nullopt, obs);
    }
  });
}

}  // namespace fb::pyenv
