#include "world/conditions.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

#include "world/seeding.hpp"

namespace fb {

bool ConditionSet::active() const {
  return delay_min >= 0 || gain_spread > 0 || limit_spread > 0 || noisy();
}

bool ConditionSet::noisy() const {
  return lidar_noise_m > 0 || lidar_dropout > 0 || follower_position_noise_m > 0 || follower_heading_noise_rad > 0 ||
         actuation_noise > 0;
}

void validate(const ConditionSet& c) {
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("conditions '" + c.name + "': " + what);
  };
  const bool nominal_delay = c.delay_min == -1 && c.delay_max == -1;
  need(nominal_delay || (c.delay_min >= 0 && c.delay_max <= 50 && c.delay_min <= c.delay_max),
       "follower.delay must be [min, max] decisions with 0 <= min <= max <= 50");
  for (double s : {c.gain_spread, c.limit_spread})
    need(std::isfinite(s) && s >= 0 && s <= 0.9, "follower spreads must be in [0, 0.9]");
  for (double x : {c.lidar_noise_m, c.follower_position_noise_m, c.follower_heading_noise_rad, c.actuation_noise})
    need(std::isfinite(x) && x >= 0 && x <= 10, "noise figures must be in [0, 10]");
  need(std::isfinite(c.lidar_dropout) && c.lidar_dropout >= 0 && c.lidar_dropout <= 0.5,
       "sensing.lidar_dropout must be in [0, 0.5]");
}

namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

double number(const std::string& where, const YAML::Node& n, const std::string& key) {
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
    fail(where, key + " must be a finite number");
  return v;
}

/// The keys of one section, each read by its setter; any other key is refused.
using Setters = std::map<std::string, std::function<void(const YAML::Node&, const std::string&)>>;

void readSection(const std::string& where, const YAML::Node& root, const std::string& section, const Setters& set) {
  const YAML::Node n = root[section];
  if (!n) return;
  if (!n.IsMap()) fail(where, section + " must be a mapping of keys");
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    const auto it = set.find(key);
    if (it == set.end()) fail(where, "unknown key " + section + "." + key);
    it->second(kv.second, section + "." + key);
  }
}

}  // namespace

ConditionSet parseConditions(const std::string& yaml, const std::string& where, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    fail(where, "not valid YAML (" + e.msg + ")");
  }
  if (!root.IsMap()) fail(where, "a condition set is a mapping (name, follower, sensing, actuation)");
  ConditionSet c;
  c.name = name;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "name" && key != "follower" && key != "sensing" && key != "actuation")
      fail(where, "unknown key " + key + " (give name, follower, sensing, actuation)");
  }
  if (root["name"]) {
    if (!root["name"].IsScalar() || root["name"].as<std::string>().empty()) fail(where, "name must be a word");
    c.name = root["name"].as<std::string>();
  }
  const auto num = [&](double& out) {
    return [&out, &where](const YAML::Node& n, const std::string& k) { out = number(where, n, k); };
  };
  readSection(where, root, "follower",
              {{"delay",
                [&](const YAML::Node& n, const std::string& k) {
                  if (!n.IsSequence() || n.size() != 2) fail(where, k + " must be [min, max] decisions");
                  const double lo = number(where, n[0], k), hi = number(where, n[1], k);
                  if (lo != std::floor(lo) || hi != std::floor(hi) || lo < 0 || hi > 50 || lo > hi)
                    fail(where, k + " must be whole decisions with 0 <= min <= max <= 50");
                  c.delay_min = static_cast<int>(lo), c.delay_max = static_cast<int>(hi);
                }},
               {"gain_spread", num(c.gain_spread)},
               {"limit_spread", num(c.limit_spread)}});
  double heading_deg = 0;
  readSection(where, root, "sensing",
              {{"lidar_noise_m", num(c.lidar_noise_m)},
               {"lidar_dropout", num(c.lidar_dropout)},
               {"follower_position_noise_m", num(c.follower_position_noise_m)},
               {"follower_heading_noise_deg", num(heading_deg)}});
  c.follower_heading_noise_rad = heading_deg * M_PI / 180.0;
  readSection(where, root, "actuation", {{"noise", num(c.actuation_noise)}});
  try {
    validate(c);
  } catch (const std::invalid_argument& e) {
    fail(where, e.what());
  }
  return c;
}

ConditionSet loadConditions(const std::string& spec, const std::filesystem::path& data_dir) {
  namespace fs = std::filesystem;
  const bool is_name = spec.find('/') == std::string::npos && fs::path(spec).extension() != ".yaml";
  const fs::path file = is_name ? data_dir / "conditions" / (spec + ".yaml") : fs::path(spec);
  std::ifstream in(file);
  if (!in)
    throw std::invalid_argument("conditions '" + spec + "': no such condition set (give nominal, realistic, harsh or "
                                "a .yaml file)");
  std::stringstream text;
  text << in.rdbuf();
  return parseConditions(text.str(), file.string(), file.stem().string());
}

EpisodeConditions drawConditions(const ConditionSet& c, const FollowerSettings& nominal, uint64_t episode_seed) {
  EpisodeConditions e;
  e.follower = nominal;
  if (!c.active()) return e;
  std::mt19937_64 rng(splitmix64(episode_seed ^ 0xC0DD17105EEDull));
  auto scaled = [&](double x, double spread) {
    return spread > 0 ? x * std::uniform_real_distribution<double>(1 - spread, 1 + spread)(rng) : x;
  };
  if (c.delay_min >= 0) e.follower.delay_decisions = std::uniform_int_distribution<int>(c.delay_min, c.delay_max)(rng);
  e.follower.kv_p = scaled(nominal.kv_p, c.gain_spread);
  e.follower.kv_d = scaled(nominal.kv_d, c.gain_spread);
  e.follower.kw_p = scaled(nominal.kw_p, c.gain_spread);
  e.follower.kw_d = scaled(nominal.kw_d, c.gain_spread);
  e.follower.v_max_mps = scaled(nominal.v_max_mps, c.limit_spread);
  e.follower.w_max_radps = scaled(nominal.w_max_radps, c.limit_spread);
  e.noise_seed = rng();
  return e;
}

double noiseUniform(uint64_t seed, uint64_t counter) {
  return static_cast<double>(splitmix64(seed ^ splitmix64(counter)) >> 11) * 0x1.0p-53;
}

double noiseNormal(uint64_t seed, uint64_t counter) {
  const double u1 = 1.0 - noiseUniform(seed, counter), u2 = noiseUniform(seed, counter + 1);  // u1 in (0, 1]
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace fb
