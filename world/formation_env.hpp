#pragma once
// FormationEnv: the leader-follower world of SPEC sections 1, 3 and 4. reset(map, seed) draws
// the starts; step(command) holds the leader's command for 4 physics steps while the delayed PD
// follower tracks it, then returns the observation (the paper's 36 features, or 57 with follower
// sensing), the reward of eq. 8 term by term, and the outcome.
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "collision/collision_world.hpp"
#include "world/conditions.hpp"
#include "world/formation.hpp"
#include "world/map.hpp"
#include "world/path_guide.hpp"
#include "world/robots.hpp"

namespace fb {

enum class Outcome { kRunning, kSuccess, kLeaderCollision, kFollowerCollision, kPairCollision, kTimeout };
const char* outcomeName(Outcome o);
inline constexpr std::array<Outcome, 5> kOutcomes{Outcome::kSuccess, Outcome::kLeaderCollision,
                                                  Outcome::kFollowerCollision,
                                                  Outcome::kPairCollision, Outcome::kTimeout};

/// Weights of the reward of eq. 8 (paper 4.1.4) and the spec's additions.
struct RewardSettings {
  double progress_gain = 5.0;        ///< r_prog = clip(gain * delta d_waypoint, -clip, clip)
  double progress_clip = 1.0;
  double orient_weight = 0.1;        ///< r_orient = w cos(psi)
  double velocity_weight = 0.2;      ///< r_vel = w v cos(psi)
  double smooth_weight = 0.15;       ///< r_smooth = w |w_t - w_{t-1}|
  double formation_weight = 0.3;     ///< r_form = w min(|d_pair - d_des|, cap)
  double formation_cap_m = 1.0;
  double align_weight = 0.1;         ///< r_align = w |theta_L - theta_F|
  double lidar_weight = 0.5;         ///< r_lidar = w (1 - min l_i)^power
  double lidar_power = 4.0;
  double follower_safety_penalty = 0.5;  ///< applied while d_F,obs < follower_buffer_m
  double follower_buffer_m = 0.40;   ///< follower centre distance to the map
  double leader_safety_penalty = 0.0;  ///< applied while the leader's rim clearance is below
  double leader_buffer_m = 0.25;        ///< this [m]; not in the paper (0: off, the paper's reward)
  bool follower_safety = true;       ///< false for the no-follower-safety ablation
  double pair_penalty = 0.3;         ///< applied while d_pair < d_safe
  double goal_reward = 50.0;
  double collision_penalty = 10.0;   ///< subtracted on any collision
  double timeout_penalty = 5.0;      ///< subtracted on timeout
};

/// Where the observation's waypoint points the leader. kGate (the paper's, SPEC section 3): the
/// next gate's midpoint, then the goal; progress is the drop in distance to it. kPath: the point
/// lookahead_m further along the map's reference path (from the leader's start) than the leader's
/// progress on it; progress
/// is the gain in that arc length, and the goal-distance feature is the path length left. A map
/// without a reference path falls back to kGate.
enum class Guidance { kGate, kPath };
struct GuidanceSettings {
  Guidance mode = Guidance::kGate;
  double lookahead_m = 1.5;
  double margin_m = 0.1;  ///< the clearance the path keeps beyond the leader's radius, where it can
  bool operator==(const GuidanceSettings& o) const {
    return mode == o.mode && lookahead_m == o.lookahead_m && margin_m == o.margin_m;
  }
};
/// The ranges every guidance setting is held to, wherever it comes from (the world's settings,
/// train_leader's flags, a model file): look-ahead in (0, 10] m, margin in [0, 1] m.
inline bool validGuidanceLookahead(double m) { return std::isfinite(m) && m > 0 && m <= 10; }
inline bool validGuidanceMargin(double m) { return std::isfinite(m) && m >= 0 && m <= 1; }
/// gate or path.
const char* guidanceName(Guidance g);
/// Throws std::invalid_argument for a name other than gate or path.
Guidance parseGuidance(const std::string& name);

/// What the leader senses. kPaper (SPEC section 3): the 36 features, its LiDAR a +-60 degree fan.
/// kFollower adds 21: the follower's centre distance to the map (what the follower-safety term
/// penalises), 12 rays from the follower's centre (30 degrees apart from its heading, 1.5 m), and
/// 8 leader rays over the 240 degrees behind the fan (30 degrees apart, the LiDAR's range), so the
/// leader sees what its follower will pass.
enum class Sensing { kPaper, kFollower };
inline constexpr int kObservationSize = 36;  ///< the paper's observation
inline constexpr int kFollowerRays = 12, kRearRays = 8;
inline constexpr double kFollowerRayRange_m = 1.5;
/// 36 for kPaper, 57 for kFollower.
int observationSize(Sensing s);
/// The range of each feature of the observation (observe()): the waypoint offset unbounded, the
/// distances non-negative, sines, cosines, bearings and commands in [-1, 1], flags and ranges in
/// [0, 1] (infinity where a feature has no bound).
struct ObservationBounds {
  std::vector<float> low, high;
};
ObservationBounds observationBounds(Sensing s);
/// paper or follower.
const char* sensingName(Sensing s);
/// Throws std::invalid_argument for a name other than paper or follower.
Sensing parseSensing(const std::string& name);

/// Every geometric, timing and sensing setting of the world, with the spec's defaults.
struct EnvSettings {
  double physics_dt_s = 0.05;        ///< integration step
  int substeps = 4;                  ///< physics steps per leader decision
  int max_decisions = 400;           ///< time limit (80 s)
  double robot_radius_m = 0.15;
  double d_collision_m = 0.50;       ///< robots closer than this have collided
  double d_safe_m = 0.65;            ///< robots closer than this are penalised
  int lidar_rays = 21;
  double lidar_fov_rad = 2.0 * M_PI / 3.0;  ///< [-60, +60] degrees
  double lidar_range_m = 3.0;
  double v_min_mps = -0.5;           ///< the world saturates every leader command to these
  double v_max_mps = 0.5;
  double w_max_radps = 1.0;
  double position_scale_m = 8.0;     ///< e_x, e_y and d_goal are divided by this
  double pair_scale_m = 2.0;         ///< d_pair is divided by this
  double clearance_cap_m = 1.0;      ///< clearances are tracked up to this value
  std::string collision_backend = "bullet";
  bool follower_collisions = true;   ///< false: follower and pair collisions do not end an episode
                                     ///< (to score a leader by itself, compare --leader-only)
  double fair_start_s = 2.0;         ///< fair starts: a drawn start is kept only if, with the leader
                                     ///< standing still, the follower stays collision-free (map, bounds
                                     ///< and pair distance) this long; 0 turns the check off
  GuidanceSettings guidance;
  Sensing sensing = Sensing::kPaper;
  FollowerSettings follower;         ///< the follower's nominal parameters (every follower's)
  FormationSettings formation;       ///< how many followers, in what shape (SPEC section 11)
  ConditionSet conditions;           ///< what each episode draws (SPEC section 10); nominal: nothing
  RewardSettings reward;
};

/// Throws std::invalid_argument naming the first setting that is non-finite or out of range.
void validate(const EnvSettings& s);

/// observationSize(settings.sensing) features.
using Observation = std::vector<float>;

/// Eq. 8 term by term, each with the sign it enters the reward with.
struct RewardTerms {
  double progress = 0, orient = 0, velocity = 0, smooth = 0, formation = 0, align = 0, lidar = 0,
         follower_safety = 0, leader_safety = 0, pair = 0, gate_bonus = 0, terminal = 0;
  double total() const {
    return progress + orient + velocity + smooth + formation + align + lidar + follower_safety +
           leader_safety + pair + gate_bonus + terminal;
  }
};

struct StepResult {
  Observation observation{};
  double reward = 0.0;
  RewardTerms terms;
  bool terminated = false;  ///< success or collision: no bootstrapping
  bool truncated = false;   ///< time limit: bootstrap
  Outcome outcome = Outcome::kRunning;
};

/// What a leader controller knows at a decision (SPEC sections 5 and 10): its own pose and past
/// poses, its sensors as noisy as the conditions make them, the follower's pose as it perceives
/// it, the map and its progress through the gates. Never the follower's true state.
struct LeaderView {
  const Map* map = nullptr;
  Pose2 pose;
  Pose2 follower;                       ///< the (first) follower's pose as the leader perceives it
  std::vector<Pose2> followers;         ///< every follower as perceived (followers[0] == follower)
  /// Per follower, its perceived poses at the last FormationEnv::kTrailDecisions decisions, oldest
  /// first, the newest being followers[k]: what a prediction feeds a chain's delay lines.
  const std::vector<std::deque<Pose2>>* follower_trails = nullptr;
  /// The leader's own poses at the last physics steps, oldest first, the newest being `pose`
  /// (FormationEnv::kTrailDecisions decisions of them): what a prediction feeds its delay line.
  const std::deque<Pose2>* trail = nullptr;
  double path_progress = 0.0;           ///< under path guidance: the leader's progress along the guide [m]
  Observation features{};
  std::vector<double> lidar_m;          ///< ranges [m], one per ray, as sensed
  std::vector<double> lidar_angles_rad; ///< ray angles relative to the heading
  int next_gate = 0;                    ///< index of the next gate to cross (== gates.size() after the last)
  Vec2 waypoint{0, 0};                  ///< midpoint of the next gate, or the goal
  Command last_command;
  int decision = 0;
  double time_s = 0.0;
};

/// A map whose start region admits no fair start.
class StartError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Whether a number read back from a saved state is a whole number in [lo, hi] (NaN is not): the
/// check every count, index and enum of a saved state or checkpoint passes before it is cast.
inline bool isWholeIn(double x, double lo, double hi) { return x >= lo && x <= hi && x == std::floor(x); }

class FormationEnv {
 public:
  /// Decisions of the leader's own past poses a view carries (LeaderView::trail).
  static constexpr int kTrailDecisions = 16;
  explicit FormationEnv(EnvSettings settings = {});

  /// Starts an episode on `map` with starts drawn from `seed` (SPEC section 1), and the episode's
  /// conditions from the same seed (section 10).
  Observation reset(const Map& map, uint64_t seed);
  /// Starts an episode from given poses, under the conditions last drawn (nominal at first); the
  /// followers after the first take their places behind it (formationStart).
  Observation reset(const Map& map, const Pose2& leader, const Pose2& follower);
  /// A prediction world's restart (SPEC section 10): the episode as a leader senses it in `view`
  /// (its pose, the perceived follower pose, its past poses for the delay line, its last command,
  /// counters and progress), on the map of the last reset, with this world's own follower model.
  /// The follower's derivative terms start from the perceived error's change since
  /// `follower_before`, the follower as perceived at the decision before the view's (null: the
  /// error is taken as steady).
  void restartFrom(const LeaderView& view, const Pose2* follower_before = nullptr);
  /// Applies one leader decision (saturated by the world). Throws on a non-finite command.
  StepResult step(Command command);

  const EnvSettings& settings() const { return s_; }
  /// Curriculum hook: the inter-robot collision distance (phase 1 relaxes it).
  void setPairCollisionDistance(double d_m);
  /// Delay sweep hook: the follower's true delay in decisions, from the next episode on (it
  /// overrides the delay the conditions draw).
  void setFollowerDelay(int decisions);
  /// The episode's draw: the follower as it truly is and the noise seed (for the evaluator's
  /// records; a controller never sees it).
  const EpisodeConditions& conditions() const { return cond_; }

  const Map& map() const { return map_; }
  const Pose2& leader() const { return leader_; }
  /// The first follower; follower(k): follower k of followerCount().
  const Pose2& follower(int k = 0) const { return followers_[static_cast<size_t>(k)].pose; }
  int followerCount() const { return static_cast<int>(followers_.size()); }
  int decision() const { return decision_; }
  int nextGate() const { return next_gate_; }
  Vec2 waypoint() const;
  /// With path guidance on a map with a reference path: the guide (the map's reference path
  /// from the leader's start) and the leader's progress along it [m]; otherwise an inactive guide.
  const PathGuide& pathGuide() const { return guide_; }
  double pathProgress() const { return guide_s_; }
  /// The leader's distance to the first follower.
  double pairDistance() const { return (leader_.position() - followers_[0].pose.position()).norm(); }
  /// The least centre distance between any two robots (pairDistance() with one follower).
  double minPairDistance() const;
  /// Follower k's formation error [m]: for the first follower and a chain's, |distance to what it
  /// follows - d_des|; for a wedge's slot k >= 1, its distance to its slot at the leader's pose now.
  double formationError(int k) const;
  /// Centre distance of follower k to the map (obstacles and the edge of the bounds, which
  /// end an episode as walls do), capped at clearance_cap_m.
  double followerObstacleDistance(int k = 0) const { return followers_[static_cast<size_t>(k)].obs_m; }
  /// Smallest rim clearance of each robot over the decision just taken (capped); of the followers,
  /// the least (followerClearance(k): follower k's).
  double leaderClearance() const { return leader_clear_m_; }
  double followerClearance() const;
  double followerClearance(int k) const { return followers_[static_cast<size_t>(k)].clear_m; }
  /// Which robot ended the episode in a collision, and with what: robots are numbered 0 (the
  /// leader) and k + 1 (follower k); the partner is another robot's number or -1 (the map or its
  /// bounds). {-1, -1} while no collision ended it.
  std::pair<int, int> collision() const { return {hit_robot_, hit_partner_}; }
  const std::vector<double>& lidar() const { return lidar_m_; }
  const std::vector<double>& lidarAngles() const { return lidar_angles_; }
  LeaderView view() const;
  const CollisionWorld& collisionWorld() const { return *world_; }
  Outcome outcome() const { return outcome_; }

  /// The episode's whole dynamic state as numbers (poses, last command, counters, follower and
  /// delay-line memory, sensors, pair-collision distance and delay), for training checkpoints:
  /// restoreState(map, saveState()) on any env of the same settings continues the episode
  /// exactly as this one would.
  std::vector<double> saveState() const;
  /// Throws std::invalid_argument when `state` is not a saved state of these settings.
  void restoreState(const Map& map, const std::vector<double>& state);
  /// A world of the same settings in the same state (restoreState of saveState), for controllers
  /// that predict the follower by driving a copy.
  std::unique_ptr<FormationEnv> copy() const;

  /// Draws a fair start (leader in the map's start region, follower behind it, both clear of the
  /// map, and fairStart() holds). With several followers, the first stands on its target d_des
  /// behind the drawn leader, facing as it does, where that start is fair (else it is drawn as the
  /// one follower is), and the others on theirs (formationStart): the formation starts at rest.
  /// Throws StartError when the start region admits none.
  std::pair<Pose2, Pose2> sampleStart(const Map& map, std::mt19937_64& rng);
  /// Whether the follower stays clear of the map, the bounds and the leader for fair_start_s
  /// while the leader stands still at `leader` (the same PD law and delay line as step()).
  bool fairStart(const Map& map, const Pose2& leader, const Pose2& follower);
  /// Where the followers after the first start, given the leader and the first follower: each on
  /// the target of what it tracks (a chain's: d_des behind the one ahead; a wedge's: its slot, as
  /// squeezed at the leader's start), facing as that does; where that spot is not clear of the map
  /// and d_safe from the leader and the others, the target of that pose turned by the first of
  /// +-0.5, +-1, ..., +-2.5, pi rad that is. Empty with one follower.
  std::vector<Pose2> formationStart(const Pose2& leader, const Pose2& follower) const;

 private:
  void setMap(const Map& map);
  Observation observe();
  /// With noisy conditions: the sensed LiDAR (noise, dropouts) and the perceived follower pose.
  void sense();
  /// A command as a robot executes it under actuation noise (`slot`: the first of its noise slots),
  /// within [v_lo, v_hi] and |w| <= w_max.
  Command actuated(const Command& c, int slot, double v_lo, double v_hi, double w_max, int robot = 0) const;
  /// The noise counter of this decision's `slot` (noiseUniform, noiseNormal), and its normal draw.
  /// `robot`: 0 for the leader and the first follower, k for follower k (its own counters).
  uint64_t noiseCounter(int slot, int robot = 0) const;
  double noiseNormal(int slot, int robot = 0) const;
  /// A range `r` of LiDAR ray `ray` (the front fan's, then the rear rays) as sensed: noise, or a dropout.
  double sensedRange(double r, size_t ray) const;
  /// kFollower sensing: appends the follower's clearance and the follower and rear rays to `o`.
  void observeSurroundings(Observation& o);
  bool inBounds(const Vec2& p) const;
  /// step()'s physics: the decision's substeps of both robots under `cmd` until the episode
  /// ends; adds the bonus of each gate the leader crosses to `gate_bonus`.
  void simulate(const Command& cmd, double& gate_bonus);
  /// The outcome after a substep: a collision (which robots: hit_robot_, hit_partner_), out of
  /// bounds, the goal after every gate, or running.
  Outcome substepOutcome(double leader_clearance);
  /// The shaping terms of the decision just simulated (paper eq. 1-3), but for the gate bonus.
  void shapeReward(const Command& cmd, double prev_w, double gained, RewardTerms& t) const;
  /// The terminal term and flags of `out` once the outcome is known; a timeout ends the episode.
  void settleOutcome(StepResult& out);
  /// fairStart() on the current map (sampleStart has set it once for all its candidates).
  bool followerStaysClear(const Pose2& leader, const Pose2& follower) const;
  /// One of the world's followers: its pose, as perceived, its PD law and delay line, fed the
  /// leader's pose (the first follower, a wedge's) or its predecessor's (a chain's).
  struct Trailer {
    Pose2 pose, perceived;
    PdFollower pd;
    PoseDelayLine line;             ///< a chain's follower k >= 1: the trail of the one ahead
    PoseDelayLine behind;           ///< a wedge's follower k >= 1: the trail of the one ahead (its column)
    double obs_m = 0, clear_m = 0;  ///< centre distance to the map; least rim clearance of the decision
    double step_clear_m = 0;        ///< rim clearance at the last physics step
  };
  /// The followers' physics step, the leader being at `leader` after its own: each computes its
  /// command from its delay line as it was (actuated under noise when `actuate`), moves, and its
  /// line takes in its source's new pose. A wedge opens as the delayed leader's clearance allows.
  void stepFollowers(std::vector<Trailer>& fs, const Pose2& leader, bool actuate) const;
  /// The pose follower k's PD law tracks: the first follower's, its delay line's pose; a chain's
  /// k >= 1, trailPose of the one ahead; a wedge's k >= 1, the leader's shifted to the slot,
  /// blended by `squeeze` with that trail pose (0: it follows as in a chain).
  Pose2 seenBy(const std::vector<Trailer>& fs, int k, double squeeze) const;
  /// What a wedge's follower k >= 1 tracks, from the leader's pose and that of the follower ahead.
  Pose2 wedgeSeen(const Pose2& leader, const Pose2& ahead, double d_des_m, int k, double squeeze) const;
  /// Physics steps of the trail of the one ahead that a following follower keeps beyond its delay
  /// (3 s: at least d_des of travel at 0.3 m/s).
  static constexpr int kTrailSteps = 60;
  /// A pose whose virtual target lies d_des back along the trail of the one ahead, as received
  /// (the poses of its trail, but for the delay's newest): the follower follows the path the one
  /// ahead drove, not a point behind its heading (which swings and cuts corners down a chain).
  /// Where the trail is shorter than d_des, the target continues behind its oldest pose.
  Pose2 trailPose(const PoseDelayLine& trail, double d_des_m) const;
  /// The wedge's opening for a leader pose (1 for a chain or one follower).
  double squeezeAt(const Pose2& leader) const;
  /// New followers of `model` at `leader` and the given follower poses, their lines full of their sources.
  std::vector<Trailer> makeTrailers(const FollowerSettings& model, const Pose2& leader,
                                    const std::vector<Pose2>& poses) const;
  /// A delay line of `need` poses from the end of the leader's trail (its oldest repeated before it).
  static std::deque<Pose2> lineFromTrail(const std::deque<Pose2>& trail, size_t need);
  /// A chain follower k's delay line in a restart, from its predecessor's perceived poses in `view`.
  std::deque<Pose2> predecessorLine(const LeaderView& view, size_t k, size_t need) const;
  /// Whether a follower at `p` is in bounds and clear of the map.
  bool clearSpot(const Vec2& p) const;
  /// Distance of a point to the edge of the map's bounds (negative outside).
  double boundsDistance(const Vec2& p) const;

  EnvSettings s_;
  EpisodeConditions cond_;  ///< the episode's true follower (every follower's PD law and delay line) and noise
  int fixed_delay_ = -1;    ///< the delay sweep's true delay; -1: the conditions'
  std::vector<double> sensed_lidar_m_;  ///< lidar_m_ as sensed
  std::deque<Pose2> trail_;  ///< the leader's last poses (LeaderView::trail)
  Map map_;
  std::unique_ptr<CollisionWorld> world_;
  std::vector<Trailer> followers_;  ///< 1 to 4; the true follower model (cond_.follower) drives each
  int hit_robot_ = -1, hit_partner_ = -1;
  std::vector<std::deque<Pose2>> seen_;  ///< per follower, as perceived at the last decisions (LeaderView::follower_trails)
  void rememberSeen(bool restart);       ///< seen_: each follower's perceived pose appended, or (restart) filling it
  Pose2 leader_;
  Command last_cmd_;
  Observation obs_{};
  int decision_ = 0, next_gate_ = 0;
  Outcome outcome_ = Outcome::kRunning;
  double leader_clear_m_ = 0;
  std::vector<double> lidar_m_, lidar_angles_;
  std::vector<double> follower_ray_angles_, follower_rays_m_, rear_angles_, rear_rays_m_;
  bool pathGuided() const { return s_.guidance.mode == Guidance::kPath && guide_.active(); }
  /// Under path guidance: the reference path of map_ from `start`, the leader's start.
  void buildGuide(const Vec2& start);
  PathGuide guide_;
  Vec2 guide_start_{0, 0};
  double guide_s_ = 0.0;  ///< the leader's progress along guide_ [m]
};

}  // namespace fb
