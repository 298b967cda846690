#include "world/formation_env.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <deque>
#include <stdexcept>

namespace fb {

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::kRunning: return "running";
    case Outcome::kSuccess: return "success";
    case Outcome::kLeaderCollision: return "leader_collision";
    case Outcome::kFollowerCollision: return "follower_collision";
    case Outcome::kPairCollision: return "pair_collision";
    case Outcome::kTimeout: return "timeout";
  }
  return "?";
}

namespace {

void need(bool ok, const char* name, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("setting ") + name + " " + what);
}
#define FB_POSITIVE(x) need(std::isfinite(x) && (x) > 0, #x, "must be finite and positive")
#define FB_NONNEG(x) need(std::isfinite(x) && (x) >= 0, #x, "must be finite and non-negative")

bool sameBoxes(const std::vector<Box>& a, const std::vector<Box>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].center != b[i].center || a[i].size != b[i].size || a[i].yaw_rad != b[i].yaw_rad)
      return false;
  return true;
}

/// Noise slots of one decision (noiseUniform/noiseNormal counters: decision * kNoiseSlots + slot).
constexpr uint64_t kNoiseSlots = 128;
constexpr int kSlotFollowerPose = 0, kSlotLeaderActuation = 6, kSlotFollowerActuation = 10, kSlotRayNoise = 16,
              kSlotRayDropout = 80;

/// How far the leader's progress along the path may move in one decision (it drives at most
/// 0.1 m), and how far along the path a start may project.
constexpr double kGuideWindow_m = 0.5, kGuideStartWindow_m = 3.0;

}  // namespace

const char* guidanceName(Guidance g) { return g == Guidance::kPath ? "path" : "gate"; }

Guidance parseGuidance(const std::string& name) {
  if (name == "gate") return Guidance::kGate;
  if (name == "path") return Guidance::kPath;
  throw std::invalid_argument("guidance must be gate or path (got '" + name + "')");
}

int observationSize(Sensing s) {
  return s == Sensing::kFollower ? kObservationSize + 1 + kFollowerRays + kRearRays : kObservationSize;
}

const char* sensingName(Sensing s) { return s == Sensing::kFollower ? "follower" : "paper"; }

Sensing parseSensing(const std::string& name) {
  if (name == "paper") return Sensing::kPaper;
  if (name == "follower") return Sensing::kFollower;
  throw std::invalid_argument("sensing must be paper or follower (got '" + name + "')");
}

void validate(const EnvSettings& s) {
  FB_POSITIVE(s.physics_dt_s);
  need(validGuidanceLookahead(s.guidance.lookahead_m), "guidance.lookahead_m", "must be in (0, 10]");
  need(validGuidanceMargin(s.guidance.margin_m), "guidance.margin_m", "must be in [0, 1]");
  need(s.substeps >= 1, "substeps", "must be at least 1");
  need(s.max_decisions >= 1, "max_decisions", "must be at least 1");
  FB_POSITIVE(s.robot_radius_m);
  FB_POSITIVE(s.d_collision_m);
  FB_POSITIVE(s.d_safe_m);
  need(s.lidar_rays == 21, "lidar_rays", "must be 21 (the observation has 21 LiDAR features)");
  FB_POSITIVE(s.lidar_fov_rad);
  FB_POSITIVE(s.lidar_range_m);
  need(std::isfinite(s.v_min_mps) && s.v_min_mps <= 0, "v_min_mps", "must be finite and <= 0");
  FB_POSITIVE(s.v_max_mps);
  FB_POSITIVE(s.w_max_radps);
  FB_POSITIVE(s.position_scale_m);
  FB_POSITIVE(s.pair_scale_m);
  FB_POSITIVE(s.clearance_cap_m);
  need(std::isfinite(s.fair_start_s) && s.fair_start_s >= 0 && s.fair_start_s <= 60, "fair_start_s",
       "must be in [0, 60]");
  FB_POSITIVE(s.follower.d_des_m);
  FB_NONNEG(s.follower.kv_p);
  FB_NONNEG(s.follower.kv_d);
  FB_NONNEG(s.follower.kw_p);
  FB_NONNEG(s.follower.kw_d);
  FB_POSITIVE(s.follower.v_max_mps);
  FB_POSITIVE(s.follower.w_max_radps);
  need(s.follower.delay_decisions >= 0 && s.follower.delay_decisions <= 1000,
       "follower.delay_decisions", "must be in [0, 1000]");
  const RewardSettings& r = s.reward;
  for (double w : {r.progress_gain, r.progress_clip, r.orient_weight, r.velocity_weight,
                   r.smooth_weight, r.formation_weight, r.formation_cap_m, r.align_weight,
                   r.lidar_weight, r.lidar_power, r.follower_safety_penalty, r.follower_buffer_m,
                   r.leader_safety_penalty, r.leader_buffer_m, r.pair_penalty, r.goal_reward, r.collision_penalty, r.timeout_penalty})
    need(std::isfinite(w) && w >= 0, "reward.*", "weights must be finite and non-negative");
  const auto names = collisionBackends();
  need(std::find(names.begin(), names.end(), s.collision_backend) != names.end(),
       "collision_backend", "must be one of: bullet, fcl");
  validate(s.conditions);
  validate(s.formation);
}

FormationEnv::FormationEnv(EnvSettings settings) : s_(std::move(settings)) {
  validate(s_);
  cond_.follower = s_.follower;
  followers_ = makeTrailers(s_.follower, {}, std::vector<Pose2>(static_cast<size_t>(s_.formation.followers)));
  obs_.assign(observationSize(s_.sensing), 0.0f);
  lidar_m_.assign(s_.lidar_rays, s_.lidar_range_m);
  lidar_angles_.resize(s_.lidar_rays);
  for (int i = 0; i < s_.lidar_rays; ++i)
    lidar_angles_[i] = s_.lidar_rays == 1 ? 0.0
                                          : -0.5 * s_.lidar_fov_rad +
                                                s_.lidar_fov_rad * i / (s_.lidar_rays - 1);
  if (s_.sensing != Sensing::kFollower) return;
  for (int i = 0; i < kFollowerRays; ++i) follower_ray_angles_.push_back(2.0 * M_PI * i / kFollowerRays);
  const double back = 2.0 * M_PI - s_.lidar_fov_rad;  // the arc the front fan leaves out
  for (int i = 0; i < kRearRays; ++i) rear_angles_.push_back(0.5 * s_.lidar_fov_rad + back * (i + 0.5) / kRearRays);
  follower_rays_m_.assign(kFollowerRays, kFollowerRayRange_m);
  rear_rays_m_.assign(kRearRays, s_.lidar_range_m);
}

void FormationEnv::setPairCollisionDistance(double d) {
  if (!std::isfinite(d) || d <= 0) throw std::invalid_argument("pair collision distance must be positive");
  s_.d_collision_m = d;
}

void FormationEnv::setFollowerDelay(int decisions) {
  if (decisions < 0 || decisions > 1000) throw std::invalid_argument("delay must be in [0, 1000] decisions");
  fixed_delay_ = decisions;
  cond_.follower.delay_decisions = decisions;
  for (Trailer& f : followers_) f.pd = PdFollower(cond_.follower);
}

void FormationEnv::setMap(const Map& map) {
  if (!world_ || !sameBoxes(map.obstacles, map_.obstacles))
    world_ = makeCollisionWorld(s_.collision_backend, map.obstacles);
  map_ = map;
}

double FormationEnv::boundsDistance(const Vec2& p) const {
  return std::min({p.x() - map_.bounds_min.x(), map_.bounds_max.x() - p.x(), p.y() - map_.bounds_min.y(),
                   map_.bounds_max.y() - p.y()});
}

bool FormationEnv::inBounds(const Vec2& p) const {
  const double r = s_.robot_radius_m;
  return p.x() - r >= map_.bounds_min.x() && p.x() + r <= map_.bounds_max.x() &&
         p.y() - r >= map_.bounds_min.y() && p.y() + r <= map_.bounds_max.y();
}

std::pair<Pose2, Pose2> FormationEnv::sampleStart(const Map& map, std::mt19937_64& rng) {
  setMap(map);
  auto u = [&](double lo, double hi) {
    return lo == hi ? lo : std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const double r = s_.robot_radius_m;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    Pose2 L{u(map.start.x[0], map.start.x[1]), u(map.start.y[0], map.start.y[1]),
            u(map.start.yaw[0], map.start.yaw[1])};
    if (!inBounds(L.position()) || world_->clearance({L.position(), r}, 0.1) <= 0.0) continue;
    if (s_.formation.several()) {  // a formation starts on its targets, at rest, where it fits
      const Vec2 t = virtualTarget(L, s_.follower.d_des_m);
      const Pose2 F{t.x(), t.y(), L.theta};
      if (clearSpot(F.position()) && followerStaysClear(L, F)) return {L, F};
    }
    for (int k = 0; k < 50; ++k) {
      const double dmax = std::max(map.start.follower_max_distance_m, s_.d_safe_m);
      const double d = u(std::min(s_.d_safe_m, dmax), dmax);
      const double bearing = L.theta + M_PI + u(-M_PI / 2, M_PI / 2);
      Pose2 F{L.x + d * std::cos(bearing), L.y + d * std::sin(bearing),
              wrapAngle(L.theta + u(-0.5, 0.5))};
      if (clearSpot(F.position()) && followerStaysClear(L, F)) return {L, F};
    }
  }
  throw StartError("map '" + map.name +
                   "': its start region admits no fair start (leader and follower clear of the map, and the "
                   "follower collision-free for " + std::to_string(s_.fair_start_s).substr(0, 4) +
                   " s behind a standing leader)");
}

bool FormationEnv::fairStart(const Map& map, const Pose2& leader, const Pose2& follower) {
  setMap(map);
  return followerStaysClear(leader, follower);
}

bool FormationEnv::clearSpot(const Vec2& p) const {
  return inBounds(p) && world_->clearance({p, s_.robot_radius_m}, 0.1) > 0.0;
}

std::vector<Pose2> FormationEnv::formationStart(const Pose2& leader, const Pose2& follower) const {
  const FormationSettings& f = s_.formation;
  if (!f.several()) return {};
  const double d = s_.follower.d_des_m, squeeze = squeezeAt(leader);
  std::vector<Pose2> poses;
  auto clear = [&](const Pose2& p) {  // of the map, and d_safe from the leader and the followers placed so far
    if (!clearSpot(p.position()) || (p.position() - leader.position()).norm() < s_.d_safe_m ||
        (p.position() - follower.position()).norm() < s_.d_safe_m)
      return false;
    for (const Pose2& q : poses)
      if ((p.position() - q.position()).norm() < s_.d_safe_m) return false;
    return true;
  };
  // Each follower on its target (it stands until what it follows moves); where that is not clear,
  // on the target of the pose it follows turned by the first angle that clears.
  for (int k = 1; k < f.followers; ++k) {
    const Pose2& ahead = k == 1 ? follower : poses.back();
    const Pose2 seen = f.shape == FormationShape::kWedge ? wedgeSeen(leader, ahead, d, k, squeeze) : ahead;
    Pose2 p;
    for (double bend : {0.0, 0.5, -0.5, 1.0, -1.0, 1.5, -1.5, 2.0, -2.0, 2.5, -2.5, M_PI}) {
      const double th = wrapAngle(seen.theta + bend);
      const Vec2 at = virtualTarget({seen.x, seen.y, th}, d);
      p = {at.x(), at.y(), th};
      if (clear(p)) break;
    }
    poses.push_back(p);  // none clear: followerStaysClear refuses the start
  }
  return poses;
}

bool FormationEnv::followerStaysClear(const Pose2& leader, const Pose2& follower) const {
  std::vector<Pose2> poses{follower};
  for (const Pose2& p : formationStart(leader, follower)) {
    if (!clearSpot(p.position())) return false;
    poses.push_back(p);
  }
  for (size_t i = 0; i < poses.size(); ++i)  // placed apart from each other and the leader
    for (size_t j = i + 1; j < poses.size(); ++j)
      if ((poses[i].position() - poses[j].position()).norm() < s_.d_collision_m) return false;
  if (s_.fair_start_s <= 0.0) return true;
  std::vector<Trailer> fs = makeTrailers(s_.follower, leader, poses);
  Pose2 L = leader;
  // Each follower reacts a delay after the one ahead: the window grows by half for each one more.
  const double window_s = s_.fair_start_s * (1.0 + 0.5 * static_cast<double>(fs.size() - 1));
  const int steps = static_cast<int>(std::ceil(window_s / s_.physics_dt_s - 1e-9));
  for (int k = 0; k < steps; ++k) {
    L = integrateUnicycle(L, 0.0, 0.0, s_.physics_dt_s);
    stepFollowers(fs, L, false);
    for (size_t i = 0; i < fs.size(); ++i) {
      const Vec2 p = fs[i].pose.position();
      if (!inBounds(p) || world_->clearance({p, s_.robot_radius_m}, 0.1) <= 0.0) return false;
      if ((L.position() - p).norm() < s_.d_collision_m) return false;
      for (size_t j = 0; j < i; ++j)
        if ((fs[j].pose.position() - p).norm() < s_.d_collision_m) return false;
    }
  }
  return true;
}

std::vector<FormationEnv::Trailer> FormationEnv::makeTrailers(const FollowerSettings& model, const Pose2& leader,
                                                              const std::vector<Pose2>& poses) const {
  std::vector<Trailer> fs(poses.size());
  for (size_t k = 0; k < poses.size(); ++k) {
    fs[k].pose = fs[k].perceived = poses[k];
    fs[k].pd = PdFollower(model);
    const bool chained = k > 0 && s_.formation.shape == FormationShape::kChain;
    const int delay = model.delay_decisions * s_.substeps;
    fs[k].line.reset(chained ? poses[k - 1] : leader, delay + (chained ? kTrailSteps : 0));
    if (k > 0 && !chained) fs[k].behind.reset(poses[k - 1], delay + kTrailSteps);
  }
  return fs;
}

double FormationEnv::squeezeAt(const Pose2& leader) const {
  const FormationSettings& f = s_.formation;
  if (!f.several() || f.shape != FormationShape::kWedge) return 1.0;
  const double r = s_.robot_radius_m;
  const double cap = r + f.squeeze_margin_m + f.wedge_lateral_m + 0.01;  // beyond it, the full wedge
  const double c = std::min(world_->clearance({leader.position(), 0.0}, cap), boundsDistance(leader.position()));
  return wedgeSqueeze(f, c, r);
}

Pose2 FormationEnv::seenBy(const std::vector<Trailer>& fs, int k, double squeeze) const {
  const Trailer& f = fs[static_cast<size_t>(k)];
  if (k == 0) return f.line.delayed();
  const double d = f.pd.settings().d_des_m;
  if (s_.formation.shape == FormationShape::kChain) return trailPose(f.line, d);
  return wedgeSeen(f.line.delayed(), trailPose(f.behind, d), d, k, squeeze);
}

Pose2 FormationEnv::trailPose(const PoseDelayLine& trail, double d) const {
  // The newest pose received is kTrailSteps from the oldest (the delay's poses are still on the way).
  const std::deque<Pose2>& p = trail.poses();
  size_t i = std::min(static_cast<size_t>(kTrailSteps), p.size() - 1);
  double left = d;
  for (; i > 0; --i) {
    const double step = (p[i].position() - p[i - 1].position()).norm();
    if (step >= left) {
      const Vec2 at = p[i].position() + (left / step) * (p[i - 1].position() - p[i].position());
      return {at.x() + d, at.y(), 0.0};  // its virtual target d_des behind is `at`
    }
    left -= step;
  }
  const Vec2 at = virtualTarget(p[0], left);  // a trail shorter than d_des: on behind its oldest pose
  return {at.x() + d, at.y(), 0.0};
}

Pose2 FormationEnv::wedgeSeen(const Pose2& leader, const Pose2& ahead, double d, int k, double squeeze) const {
  const Vec2 o = slotOffset(s_.formation, d, k, 1.0);
  const double ax = o.x() + d, ay = o.y();  // virtualTarget of the shifted pose is the slot
  const double c = std::cos(leader.theta), sn = std::sin(leader.theta);
  const Pose2 slot{leader.x + c * ax - sn * ay, leader.y + sn * ax + c * ay, leader.theta};
  if (squeeze >= 1.0) return slot;  // closed (0): the follower tracks the one ahead, as in a chain
  return {ahead.x + squeeze * (slot.x - ahead.x), ahead.y + squeeze * (slot.y - ahead.y),
          wrapAngle(ahead.theta + squeeze * wrapAngle(slot.theta - ahead.theta))};
}

void FormationEnv::stepFollowers(std::vector<Trailer>& fs, const Pose2& leader, bool actuate) const {
  const double squeeze = fs.size() > 1 ? squeezeAt(fs[0].line.delayed()) : 1.0;
  Command cmd[kMaxFollowers];
  for (size_t k = 0; k < fs.size(); ++k) {
    const FollowerSettings& f = fs[k].pd.settings();
    cmd[k] = fs[k].pd.command(fs[k].pose, seenBy(fs, static_cast<int>(k), squeeze), s_.physics_dt_s);
    if (actuate) cmd[k] = actuated(cmd[k], kSlotFollowerActuation, -f.v_max_mps, f.v_max_mps, f.w_max_radps, static_cast<int>(k));
  }
  for (size_t k = 0; k < fs.size(); ++k) {
    fs[k].pose = integrateUnicycle(fs[k].pose, cmd[k].v, cmd[k].w, s_.physics_dt_s);
    const bool chained = k > 0 && s_.formation.shape == FormationShape::kChain;
    fs[k].line.push(chained ? fs[k - 1].pose : leader);
    if (k > 0 && !chained) fs[k].behind.push(fs[k - 1].pose);
  }
}

double FormationEnv::minPairDistance() const {
  double m = pairDistance();
  for (size_t i = 0; i < followers_.size(); ++i) {
    if (i > 0) m = std::min(m, (leader_.position() - followers_[i].pose.position()).norm());
    for (size_t j = 0; j < i; ++j) m = std::min(m, (followers_[j].pose.position() - followers_[i].pose.position()).norm());
  }
  return m;
}

double FormationEnv::followerClearance() const {
  double m = followers_[0].clear_m;
  for (const Trailer& f : followers_) m = std::min(m, f.clear_m);
  return m;
}

double FormationEnv::formationError(int k) const {
  const double d = s_.follower.d_des_m;
  const Vec2 p = followers_[static_cast<size_t>(k)].pose.position();
  if (k == 0) return std::abs(pairDistance() - d);
  if (s_.formation.shape == FormationShape::kChain)
    return std::abs((followers_[static_cast<size_t>(k) - 1].pose.position() - p).norm() - d);
  const Vec2 o = slotOffset(s_.formation, d, k, squeezeAt(leader_));
  const double c = std::cos(leader_.theta), sn = std::sin(leader_.theta);
  return (leader_.position() + Vec2{c * o.x() - sn * o.y(), sn * o.x() + c * o.y()} - p).norm();
}

Observation FormationEnv::reset(const Map& map, uint64_t seed) {
  if (s_.conditions.active()) {
    cond_ = drawConditions(s_.conditions, s_.follower, seed);
    if (fixed_delay_ >= 0) cond_.follower.delay_decisions = fixed_delay_;
  }
  std::mt19937_64 rng(seed);
  auto [L, F] = sampleStart(map, rng);
  return reset(map, L, F);
}

Observation FormationEnv::reset(const Map& map, const Pose2& leader, const Pose2& follower) {
  setMap(map);
  leader_ = leader;
  std::vector<Pose2> poses{follower};
  for (const Pose2& p : formationStart(leader, follower)) poses.push_back(p);
  followers_ = makeTrailers(cond_.follower, leader_, poses);
  last_cmd_ = {};
  decision_ = 0;
  next_gate_ = 0;
  outcome_ = Outcome::kRunning;
  hit_robot_ = hit_partner_ = -1;
  trail_.assign(static_cast<size_t>(kTrailDecisions * s_.substeps + 1), leader_);
  leader_clear_m_ = world_->clearance({leader_.position(), s_.robot_radius_m}, s_.clearance_cap_m);
  for (Trailer& f : followers_) f.clear_m = world_->clearance({f.pose.position(), s_.robot_radius_m}, s_.clearance_cap_m);
  buildGuide(leader_.position());
  guide_s_ = pathGuided() ? guide_.project(leader_.position(), 0.0, kGuideStartWindow_m) : 0.0;
  observe();
  rememberSeen(true);
  return obs_;
}

std::vector<double> FormationEnv::saveState() const {
  const Trailer& f0 = followers_[0];
  std::vector<double> v{leader_.x, leader_.y, leader_.theta, f0.pose.x, f0.pose.y, f0.pose.theta,
                        last_cmd_.v, last_cmd_.w, double(decision_), double(next_gate_), double(static_cast<int>(outcome_)),
                        f0.obs_m, leader_clear_m_, f0.clear_m, s_.d_collision_m,
                        double(cond_.follower.delay_decisions)};
  for (double x : f0.pd.state()) v.push_back(x);
  if (s_.guidance.mode == Guidance::kPath)
    v.insert(v.end(), {guide_s_, guide_start_.x(), guide_start_.y(), s_.guidance.lookahead_m});
  if (s_.conditions.active()) {  // the episode's draw: the true follower and the noise seed in halves
    const FollowerSettings& f = cond_.follower;
    v.insert(v.end(), {f.kv_p, f.kv_d, f.kw_p, f.kw_d, f.v_max_mps, f.w_max_radps,
                       double(cond_.noise_seed >> 32), double(cond_.noise_seed & 0xFFFFFFFFull)});
  }
  for (size_t k = 1; k < followers_.size(); ++k) {  // the other followers, kTrailerState numbers each
    const Trailer& f = followers_[k];
    const auto pd = f.pd.state();
    v.insert(v.end(), {f.pose.x, f.pose.y, f.pose.theta, pd[0], pd[1], pd[2], f.obs_m, f.clear_m});
  }
  v.insert(v.end(), lidar_m_.begin(), lidar_m_.end());
  v.insert(v.end(), obs_.begin(), obs_.end());
  for (const Trailer& f : followers_)  // every delay line, of the same length
    for (const PoseDelayLine* l : {&f.line, &f.behind})
      if (!l->poses().empty())
        for (const Pose2& p : l->poses()) v.insert(v.end(), {p.x, p.y, p.theta});
  return v;
}

void FormationEnv::restoreState(const Map& map, const std::vector<double>& v) {
  const bool path = s_.guidance.mode == Guidance::kPath;
  const bool drawn = s_.conditions.active();
  const size_t n = followers_.size();
  const size_t kExtras = 19 + (path ? 4 : 0) + (drawn ? 8 : 0), kTrailerState = 8;
  const size_t kFixed = kExtras + kTrailerState * (n - 1);
  const size_t head = kFixed + lidar_m_.size() + obs_.size();
  // Every follower's delay line, a wedge's followers after the first with the trail of the one
  // ahead beside it; a trail holds kTrailSteps poses more than a delay line.
  const bool wedge = s_.formation.shape == FormationShape::kWedge;
  const size_t trails = n - 1, lines = n + (wedge ? n - 1 : 0);
  const size_t tail = v.size() >= head ? (v.size() - head) : 0;
  const size_t trail_extra = 3 * trails * static_cast<size_t>(kTrailSteps);
  if (tail < 3 * lines + trail_extra || (tail - trail_extra) % (3 * lines) != 0)
    throw std::invalid_argument("not a saved environment state");
  if (path && v[22] != s_.guidance.lookahead_m)
    throw std::invalid_argument("not a saved environment state of these guidance settings");
  for (double x : v)
    if (!std::isfinite(x)) throw std::invalid_argument("a saved environment state holds a number that is not finite");
  auto whole = [&](size_t i, double lo, double hi, const char* what) {
    if (!isWholeIn(v[i], lo, hi))
      throw std::invalid_argument(std::string("a saved environment state's ") + what + " is out of range");
    return static_cast<int>(v[i]);
  };
  const int delay = whole(15, 0, 1000, "follower delay");
  if (drawn) {
    const size_t c = 19 + (path ? 4 : 0);
    for (size_t i = c; i < c + 6; ++i)
      if (v[i] < 0) throw std::invalid_argument("a saved environment state's follower parameters are negative");
    whole(c + 6, 0, 4294967295.0, "noise seed");
    whole(c + 7, 0, 4294967295.0, "noise seed");
    cond_.follower = s_.follower;
    cond_.follower.kv_p = v[c], cond_.follower.kv_d = v[c + 1], cond_.follower.kw_p = v[c + 2];
    cond_.follower.kw_d = v[c + 3], cond_.follower.v_max_mps = v[c + 4], cond_.follower.w_max_radps = v[c + 5];
    cond_.noise_seed = (static_cast<uint64_t>(v[c + 6]) << 32) | static_cast<uint64_t>(v[c + 7]);
  }
  cond_.follower.delay_decisions = delay;
  const int decision = whole(8, 0, 1e9, "decision count");
  const int gate = whole(9, 0, static_cast<double>(map.gates.size()), "next gate");
  const int outcome = whole(10, 0, static_cast<double>(Outcome::kTimeout), "outcome");
  if (v[14] < 0) throw std::invalid_argument("a saved environment state's pair-collision distance is negative");
  if (path && v[19] < 0) throw std::invalid_argument("a saved environment state's guide progress is negative");
  setMap(map);
  leader_ = {v[0], v[1], v[2]};
  std::vector<Pose2> poses{{v[3], v[4], v[5]}};
  for (size_t k = 1; k < n; ++k) {
    const size_t b = kExtras + kTrailerState * (k - 1);
    poses.push_back({v[b], v[b + 1], v[b + 2]});
  }
  followers_ = makeTrailers(cond_.follower, leader_, poses);
  last_cmd_ = {v[6], v[7]};
  decision_ = decision;
  next_gate_ = gate;
  outcome_ = static_cast<Outcome>(outcome);
  hit_robot_ = hit_partner_ = -1;
  followers_[0].obs_m = v[11], leader_clear_m_ = v[12], followers_[0].clear_m = v[13];
  setPairCollisionDistance(v[14]);
  followers_[0].pd.setState({v[16], v[17], v[18]});
  for (size_t k = 1; k < n; ++k) {
    const size_t b = kExtras + kTrailerState * (k - 1);
    followers_[k].pd.setState({v[b + 3], v[b + 4], v[b + 5]});
    followers_[k].obs_m = v[b + 6], followers_[k].clear_m = v[b + 7];
  }
  if (path) {
    buildGuide({v[20], v[21]});
    guide_s_ = v[19];
  }
  size_t k = kFixed;
  for (double& x : lidar_m_) x = v[k++];
  for (float& x : obs_) x = static_cast<float>(v[k++]);
  const size_t per_line = (tail - trail_extra) / (3 * lines);
  auto readLine = [&](bool trail) {
    std::deque<Pose2> line;
    for (size_t i = 0; i < per_line + (trail ? kTrailSteps : 0); ++i, k += 3) line.push_back({v[k], v[k + 1], v[k + 2]});
    return line;
  };
  for (size_t f = 0; f < n; ++f) {
    std::deque<Pose2> line = readLine(f > 0 && !wedge);
    if (f > 0 && wedge) followers_[f].behind.restore(readLine(true));
    if (f == 0) {
      // The trail: the delay line's poses, the oldest repeated before them (no controller's decision
      // depends on a restored world's trail: training checkpoints restore, controllers restart).
      trail_.assign(static_cast<size_t>(kTrailDecisions * s_.substeps + 1), line.front());
      for (size_t i = 0; i < line.size() && i < trail_.size(); ++i) trail_[trail_.size() - 1 - i] = line[line.size() - 1 - i];
    }
    followers_[f].line.restore(std::move(line));
  }
  sense();
  rememberSeen(true);
}

void FormationEnv::restartFrom(const LeaderView& view, const Pose2* follower_before) {
  if (!view.trail || view.trail->empty()) throw std::invalid_argument("restartFrom: a view without the leader's trail");
  leader_ = view.pose;
  last_cmd_ = view.last_command;
  decision_ = view.decision;
  next_gate_ = std::clamp(view.next_gate, 0, static_cast<int>(map_.gates.size()));
  outcome_ = Outcome::kRunning;
  hit_robot_ = hit_partner_ = -1;
  if (pathGuided()) guide_s_ = view.path_progress;
  const std::deque<Pose2>& t = *view.trail;
  const size_t need = static_cast<size_t>(cond_.follower.delay_decisions * s_.substeps) + 1;
  const size_t back = need + static_cast<size_t>(s_.substeps);  // the delayed pose the last decision's follower saw
  const bool rate = follower_before && t.size() >= back;
  const Pose2& seen_before = rate ? t[t.size() - back] : t.front();
  for (size_t k = 0; k < followers_.size(); ++k) {
    Trailer& f = followers_[k];
    f.pose = k == 0 || k >= view.followers.size() ? view.follower : view.followers[k];
    const bool chained = k > 0 && s_.formation.shape == FormationShape::kChain;
    const size_t trail = need + static_cast<size_t>(kTrailSteps);
    f.line.restore(chained ? predecessorLine(view, k, trail) : lineFromTrail(t, need));
    if (k > 0 && !chained) f.behind.restore(predecessorLine(view, k, trail));
    if (k == 0) {
      f.pd.prime(f.pose, f.line.delayed(), rate ? *follower_before : f.pose, seen_before, rate ? s_.substeps : 0);
    } else {  // the others' derivative terms start from their errors now
      f.pd.prime(f.pose, seenBy(followers_, static_cast<int>(k), squeezeAt(followers_[0].line.delayed())), f.pose,
                 f.pose, 0);
    }
    f.clear_m = world_->clearance({f.pose.position(), s_.robot_radius_m}, s_.clearance_cap_m);
  }
  trail_ = t;
  leader_clear_m_ = world_->clearance({leader_.position(), s_.robot_radius_m}, s_.clearance_cap_m);
  observe();
  if (view.follower_trails && view.follower_trails->size() == followers_.size()) {
    seen_ = *view.follower_trails;
  } else {
    rememberSeen(true);
  }
}

void FormationEnv::rememberSeen(bool restart) {
  seen_.resize(followers_.size());
  for (size_t k = 0; k < followers_.size(); ++k) {
    if (restart) {
      seen_[k].assign(static_cast<size_t>(kTrailDecisions + 1), followers_[k].perceived);
    } else {
      seen_[k].push_back(followers_[k].perceived);
      seen_[k].pop_front();
    }
  }
}

std::deque<Pose2> FormationEnv::lineFromTrail(const std::deque<Pose2>& t, size_t need) {
  std::deque<Pose2> line(t.end() - static_cast<std::ptrdiff_t>(std::min(need, t.size())), t.end());
  while (line.size() < need) line.push_front(t.front());  // a trail shorter than this delay: its oldest pose
  return line;
}

std::deque<Pose2> FormationEnv::predecessorLine(const LeaderView& view, size_t k, size_t need) const {
  // The predecessor's physics-step poses, from its perceived pose at each decision, interpolated.
  const std::deque<Pose2>* seen = view.follower_trails && view.follower_trails->size() > k - 1
                                      ? &(*view.follower_trails)[k - 1] : nullptr;
  const Pose2 now = k - 1 < view.followers.size() ? view.followers[k - 1] : view.follower;
  std::deque<Pose2> line;
  const int sub = s_.substeps;
  for (size_t i = 0; i < need; ++i) {
    const int lag = static_cast<int>(need - 1 - i);  // physics steps before now
    if (!seen || seen->empty()) {
      line.push_back(now);
      continue;
    }
    const int n = static_cast<int>(seen->size());
    const int q = std::min(lag / sub, n - 1), q1 = std::min(q + 1, n - 1);
    const double a = q1 == q ? 0.0 : double(lag % sub) / sub;
    const Pose2& p = (*seen)[static_cast<size_t>(n - 1 - q)];
    const Pose2& o = (*seen)[static_cast<size_t>(n - 1 - q1)];
    line.push_back({p.x + a * (o.x - p.x), p.y + a * (o.y - p.y), wrapAngle(p.theta + a * wrapAngle(o.theta - p.theta))});
  }
  return line;
}

std::unique_ptr<FormationEnv> FormationEnv::copy() const {
  auto c = std::make_unique<FormationEnv>(s_);
  c->restoreState(map_, saveState());
  return c;
}

void FormationEnv::buildGuide(const Vec2& start) {
  if (s_.guidance.mode != Guidance::kPath) return;
  guide_.buildFrom(map_, start, s_.guidance.margin_m);  // from where the leader starts
  guide_start_ = start;
}

Vec2 FormationEnv::waypoint() const {
  if (pathGuided()) return guide_.at(guide_s_ + s_.guidance.lookahead_m);
  if (next_gate_ < static_cast<int>(map_.gates.size())) return map_.gates[next_gate_].midpoint();
  return map_.goal.position;
}

uint64_t FormationEnv::noiseCounter(int slot, int robot) const {
  return (static_cast<uint64_t>(robot) << 48) + static_cast<uint64_t>(decision_) * kNoiseSlots + static_cast<uint64_t>(slot);
}

double FormationEnv::noiseNormal(int slot, int robot) const {
  return fb::noiseNormal(cond_.noise_seed, noiseCounter(slot, robot));
}

void FormationEnv::sense() {
  for (Trailer& f : followers_) f.perceived = f.pose;
  sensed_lidar_m_ = lidar_m_;
  if (!s_.conditions.noisy()) return;
  const ConditionSet& c = s_.conditions;
  for (size_t k = 0; k < followers_.size(); ++k) {
    Pose2& p = followers_[k].perceived;
    const int robot = static_cast<int>(k);
    p.x += c.follower_position_noise_m * noiseNormal(kSlotFollowerPose, robot);
    p.y += c.follower_position_noise_m * noiseNormal(kSlotFollowerPose + 2, robot);
    p.theta = wrapAngle(p.theta + c.follower_heading_noise_rad * noiseNormal(kSlotFollowerPose + 4, robot));
  }
  for (size_t i = 0; i < sensed_lidar_m_.size(); ++i) sensed_lidar_m_[i] = sensedRange(sensed_lidar_m_[i], i);
}

double FormationEnv::sensedRange(double r, size_t ray) const {
  const ConditionSet& c = s_.conditions;
  if (noiseUniform(cond_.noise_seed, noiseCounter(kSlotRayDropout + static_cast<int>(ray))) < c.lidar_dropout)
    return s_.lidar_range_m;
  return std::clamp(r + c.lidar_noise_m * noiseNormal(kSlotRayNoise + 2 * static_cast<int>(ray)), 0.0, s_.lidar_range_m);
}

Command FormationEnv::actuated(const Command& c, int slot, double v_lo, double v_hi, double w_max, int robot) const {
  if (s_.conditions.actuation_noise <= 0) return c;
  const double a = s_.conditions.actuation_noise;
  return {std::clamp(c.v * (1.0 + a * noiseNormal(slot, robot)), v_lo, v_hi),
          std::clamp(c.w * (1.0 + a * noiseNormal(slot + 2, robot)), -w_max, w_max)};
}

ObservationBounds observationBounds(Sensing s) {
  const float inf = std::numeric_limits<float>::infinity();
  const size_t n = static_cast<size_t>(observationSize(s));
  ObservationBounds b{std::vector<float>(n, 0.0f), std::vector<float>(n, 1.0f)};
  b.low[0] = b.low[1] = -inf, b.high[0] = b.high[1] = b.high[2] = b.high[3] = inf;  // waypoint, goal, pair
  for (int k : {4, 5, 6, 7, 8, 11, 12, 13, 14}) b.low[k] = -1.0f;  // sines, cosines, bearing, command
  return b;
}

Observation FormationEnv::observe() {
  world_->scan(leader_.position(), leader_.theta, lidar_angles_, s_.lidar_range_m, lidar_m_);
  for (Trailer& fo : followers_)
    fo.obs_m = std::min(world_->clearance({fo.pose.position(), 0.0}, s_.clearance_cap_m), boundsDistance(fo.pose.position()));
  sense();  // the features are what the leader senses; the reward's terms use the true state

  Observation& o = obs_;  // built in place: one copy per observation, the one returned
  std::fill(o.begin(), o.end(), 0.0f);
  const double c = std::cos(leader_.theta), sn = std::sin(leader_.theta);
  auto toLeader = [&](const Vec2& p) {
    const Vec2 d = p - leader_.position();
    return Vec2{c * d.x() + sn * d.y(), -sn * d.x() + c * d.y()};
  };
  const Vec2 e = toLeader(waypoint());
  const Pose2& perceived = followers_[0].perceived;
  const Vec2 f = toLeader(perceived.position());
  const double ps = s_.position_scale_m;
  o[0] = static_cast<float>(e.x() / ps);
  o[1] = static_cast<float>(e.y() / ps);
  const double to_goal = pathGuided() ? guide_.length() - guide_s_ : (map_.goal.position - leader_.position()).norm();
  o[2] = static_cast<float>(to_goal / ps);
  o[3] = static_cast<float>((leader_.position() - perceived.position()).norm() / s_.pair_scale_m);
  o[4] = static_cast<float>(std::sin(leader_.theta));
  o[5] = static_cast<float>(std::cos(leader_.theta));
  const double rel = wrapAngle(perceived.theta - leader_.theta);
  o[6] = static_cast<float>(std::sin(rel));
  o[7] = static_cast<float>(std::cos(rel));
  o[8] = static_cast<float>(std::atan2(e.y(), e.x()) / M_PI);
  o[9] = next_gate_ >= 1 ? 1.0f : 0.0f;
  o[10] = next_gate_ >= 2 ? 1.0f : 0.0f;
  o[11] = static_cast<float>(last_cmd_.v / s_.v_max_mps);
  o[12] = static_cast<float>(last_cmd_.w / s_.w_max_radps);
  const double alpha = std::atan2(f.y(), f.x());
  o[13] = static_cast<float>(std::sin(alpha));
  o[14] = static_cast<float>(std::cos(alpha));
  for (int i = 0; i < 21 && i < s_.lidar_rays; ++i)
    o[15 + i] = static_cast<float>(sensed_lidar_m_[i] / s_.lidar_range_m);
  if (s_.sensing == Sensing::kFollower) observeSurroundings(o);
  return o;
}

void FormationEnv::observeSurroundings(Observation& o) {
  // The follower's surroundings as the leader finds them in its map, at the perceived pose.
  const Pose2& perceived = followers_[0].perceived;
  world_->scan(perceived.position(), perceived.theta, follower_ray_angles_, kFollowerRayRange_m, follower_rays_m_);
  world_->scan(leader_.position(), leader_.theta, rear_angles_, s_.lidar_range_m, rear_rays_m_);
  double follower_obs = followers_[0].obs_m;
  if (s_.conditions.noisy()) {
    follower_obs = std::min(world_->clearance({perceived.position(), 0.0}, s_.clearance_cap_m),
                            boundsDistance(perceived.position()));
    for (size_t j = 0; j < rear_rays_m_.size(); ++j)  // the rear rays are the leader's LiDAR too
      rear_rays_m_[j] = sensedRange(rear_rays_m_[j], sensed_lidar_m_.size() + j);
  }
  int k = kObservationSize;
  o[k++] = static_cast<float>(std::max(0.0, follower_obs) / s_.clearance_cap_m);
  for (double r : follower_rays_m_) o[k++] = static_cast<float>(r / kFollowerRayRange_m);
  for (double r : rear_rays_m_) o[k++] = static_cast<float>(r / s_.lidar_range_m);
}

StepResult FormationEnv::step(Command cmd) {
  if (outcome_ != Outcome::kRunning) throw std::logic_error("step() after the episode ended; call reset()");
  if (!std::isfinite(cmd.v) || !std::isfinite(cmd.w))
    throw std::invalid_argument("non-finite leader command");
  cmd.v = std::clamp(cmd.v, s_.v_min_mps, s_.v_max_mps);
  cmd.w = std::clamp(cmd.w, -s_.w_max_radps, s_.w_max_radps);

  StepResult out;
  const Vec2 wp_before = waypoint();
  const double d_wp_before = (leader_.position() - wp_before).norm();
  const double s_before = guide_s_;
  simulate(actuated(cmd, kSlotLeaderActuation, s_.v_min_mps, s_.v_max_mps, s_.w_max_radps), out.terms.gate_bonus);
  ++decision_;
  const double prev_w = last_cmd_.w;
  last_cmd_ = cmd;
  if (pathGuided()) guide_s_ = guide_.project(leader_.position(), guide_s_ - kGuideWindow_m, guide_s_ + kGuideWindow_m);
  out.observation = observe();
  rememberSeen(false);
  const double gained = pathGuided() ? guide_s_ - s_before : d_wp_before - (leader_.position() - wp_before).norm();
  shapeReward(cmd, prev_w, gained, out.terms);
  settleOutcome(out);
  return out;
}

void FormationEnv::simulate(const Command& cmd, double& gate_bonus) {
  const double r = s_.robot_radius_m;
  leader_clear_m_ = s_.clearance_cap_m;
  for (Trailer& f : followers_) f.clear_m = s_.clearance_cap_m;
  for (int k = 0; k < s_.substeps && outcome_ == Outcome::kRunning; ++k) {
    const Pose2 next = integrateUnicycle(leader_, cmd.v, cmd.w, s_.physics_dt_s);
    if (next_gate_ < static_cast<int>(map_.gates.size())) {
      const Gate& g = map_.gates[next_gate_];
      if (segmentsIntersect(leader_.position(), next.position(), g.from, g.to)) {
        gate_bonus += g.bonus;
        ++next_gate_;
      }
    }
    leader_ = next;
    stepFollowers(followers_, leader_, true);
    trail_.push_back(leader_);
    trail_.pop_front();

    const double cl = world_->clearance({leader_.position(), r}, s_.clearance_cap_m);
    leader_clear_m_ = std::min(leader_clear_m_, cl);
    for (Trailer& f : followers_) {
      f.step_clear_m = world_->clearance({f.pose.position(), r}, s_.clearance_cap_m);
      f.clear_m = std::min(f.clear_m, f.step_clear_m);
    }
    outcome_ = substepOutcome(cl);
  }
}

Outcome FormationEnv::substepOutcome(double cl) {
  auto hit = [&](int robot, int partner, Outcome o) {
    hit_robot_ = robot, hit_partner_ = partner;
    return o;
  };
  if (cl <= 0.0 || !inBounds(leader_.position())) return hit(0, -1, Outcome::kLeaderCollision);
  if (s_.follower_collisions) {
    const int n = followerCount();
    for (int k = 0; k < n; ++k) {
      const Trailer& f = followers_[static_cast<size_t>(k)];
      if (f.step_clear_m <= 0.0 || !inBounds(f.pose.position())) return hit(k + 1, -1, Outcome::kFollowerCollision);
    }
    auto at = [&](int robot) { return robot == 0 ? leader_.position() : followers_[static_cast<size_t>(robot - 1)].pose.position(); };
    for (int j = 1; j <= n; ++j)
      for (int i = 0; i < j; ++i)
        if ((at(i) - at(j)).norm() < s_.d_collision_m) return hit(j, i, Outcome::kPairCollision);
  }
  if (next_gate_ == static_cast<int>(map_.gates.size()) &&
      (leader_.position() - map_.goal.position).norm() <= map_.goal.tolerance_m)
    return Outcome::kSuccess;  // the goal counts only after every gate, in order
  return Outcome::kRunning;
}

void FormationEnv::shapeReward(const Command& cmd, double prev_w, double gained, RewardTerms& t) const {
  const RewardSettings& rw = s_.reward;
  t.progress = std::clamp(rw.progress_gain * gained, -rw.progress_clip, rw.progress_clip);
  const Vec2 to_wp = waypoint() - leader_.position();
  const double psi = wrapAngle(std::atan2(to_wp.y(), to_wp.x()) - leader_.theta);
  t.orient = rw.orient_weight * std::cos(psi);
  t.velocity = rw.velocity_weight * cmd.v * std::cos(psi);
  t.smooth = -rw.smooth_weight * std::abs(cmd.w - prev_w);
  double formation = 0.0;  // the followers' mean
  for (int k = 0; k < followerCount(); ++k) formation += std::min(formationError(k), rw.formation_cap_m);
  t.formation = -rw.formation_weight * (formation / followerCount());
  t.align = -rw.align_weight * std::abs(wrapAngle(leader_.theta - followers_[0].pose.theta));
  const double lmin = *std::min_element(lidar_m_.begin(), lidar_m_.end()) / s_.lidar_range_m;
  t.lidar = -rw.lidar_weight * std::pow(1.0 - lmin, rw.lidar_power);
  bool in_buffer = false;
  for (const Trailer& f : followers_) in_buffer = in_buffer || f.obs_m < rw.follower_buffer_m;
  if (rw.follower_safety && in_buffer) t.follower_safety = -rw.follower_safety_penalty;
  if (leader_clear_m_ < rw.leader_buffer_m) t.leader_safety = -rw.leader_safety_penalty;  // the step's closest
  if (minPairDistance() < s_.d_safe_m) t.pair = -rw.pair_penalty;
}

void FormationEnv::settleOutcome(StepResult& out) {
  const RewardSettings& rw = s_.reward;
  RewardTerms& t = out.terms;
  if (outcome_ == Outcome::kSuccess) {
    t.terminal = rw.goal_reward;
  } else if (outcome_ != Outcome::kRunning) {
    t.terminal = -rw.collision_penalty;
    t.gate_bonus = 0.0;  // a gate crossed in a decision that ends in a collision earns nothing
  } else if (decision_ >= s_.max_decisions) {
    outcome_ = Outcome::kTimeout;
    t.terminal = -rw.timeout_penalty;
    out.truncated = true;
  }
  out.terminated = outcome_ != Outcome::kRunning && outcome_ != Outcome::kTimeout;
  out.outcome = outcome_;
  out.reward = t.total();
}

LeaderView FormationEnv::view() const {
  LeaderView v;
  v.map = &map_;
  v.pose = leader_;
  v.follower = followers_[0].perceived;
  v.followers.reserve(followers_.size());
  for (const Trailer& f : followers_) v.followers.push_back(f.perceived);
  v.follower_trails = &seen_;
  v.trail = &trail_;
  v.path_progress = guide_s_;
  v.features = obs_;
  v.lidar_m = sensed_lidar_m_;
  v.lidar_angles_rad = lidar_angles_;
  v.next_gate = next_gate_;
  v.waypoint = waypoint();
  v.last_command = last_cmd_;
  v.decision = decision_;
  v.time_s = decision_ * s_.substeps * s_.physics_dt_s;
  return v;
}

}  // namespace fb
