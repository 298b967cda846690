#pragma once
// Artificial Potential Field leader (Khatib 1986), the paper's naive baseline: an attractive pull
// toward the goal (or, with waypoints, the next gate), repulsion from the LiDAR returns and from
// the map clearance field around the robot, turned into unicycle commands. It watches its own
// progress and reports being stuck or oscillating instead of hanging.
#include <deque>
#include <memory>

#include "collision/collision_world.hpp"
#include "world/controller.hpp"

namespace fb {

struct ApfSettings {
  double k_att = 1.0;          ///< attractive gain (unit-length pull, a conic well)
  double k_rep = 0.02;         ///< LiDAR repulsion gain (per ray, averaged over the rays)
  double k_map = 0.05;         ///< map-clearance repulsion gain
  double influence_m = 0.8;    ///< obstacles farther than this do not repel
  double v_max_mps = 0.4;      ///< cruise speed
  double k_w = 1.5;            ///< heading gain [1/s]
  bool waypoints = false;      ///< pull toward the next gate instead of the goal
  bool path = false;           ///< pull toward the world's path guidance (a point lookahead_m along
                               ///< the map's reference path); implies waypoints
  double lookahead_m = 1.5;
  double path_margin_m = 0.1;
  int window = 50;             ///< progress window [decisions] (10 s)
  double stuck_m = 0.25;       ///< net displacement over the window below this: stuck
  double oscillation_ratio = 3.0;  ///< path over the window / stuck_m above this: oscillating
  double robot_radius_m = 0.15;
};

/// The command of the potential field at a pose: exposed for unit tests.
Command apfCommand(const ApfSettings& s, const Pose2& pose, const Vec2& target,
                   const std::vector<double>& lidar_m, const std::vector<double>& angles_rad,
                   const CollisionWorld* world);

/// Classifies the last `window` positions: kOk, kStuck or kOscillating.
ControlStatus progressStatus(const ApfSettings& s, const std::deque<Vec2>& history);

class ApfController final : public Controller {
 public:
  explicit ApfController(ApfSettings s = {}) : s_(s) {}
  void reset(const Map& map, const Pose2& leader_start, uint64_t seed) override;
  /// Builds its obstacle world with the episode's collision backend.
  void start(const EpisodeStart& s) override;
  /// The backend its next reset() builds (the model's, after start).
  const std::string& backend() const { return backend_; }
  ControlOutput command(const LeaderView& view) override;
  /// A copy with its progress history, sharing the obstacle world: a shield's prediction
  /// continues with it.
  std::unique_ptr<Controller> clone() const override { return std::make_unique<ApfController>(*this); }
  std::optional<GuidanceSettings> guidance() const override {
    if (!s_.path) return std::nullopt;
    return GuidanceSettings{Guidance::kPath, s_.lookahead_m, s_.path_margin_m};
  }

 private:
  ApfSettings s_;
  std::string backend_ = EnvSettings{}.collision_backend;
  std::shared_ptr<const CollisionWorld> world_;  ///< shared with copies (queries only)
  std::deque<Vec2> history_;
};

}  // namespace fb
