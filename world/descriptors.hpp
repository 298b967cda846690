#pragma once
// Difficulty descriptors of a map (SPEC section 8), after BARN (Perille et al. 2020): computed
// from the exact distance to the map, a clearance grid and a reference path (the shortest path
// of the leader's disc, with a margin, from the start region through the gates in order to the
// goal). They apply to any map, generated or drawn by hand.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "world/map.hpp"

namespace fb {

/// Exact distance from points to a map: the obstacles' surfaces and the edges of its bounds
/// (a robot may not leave the bounds, so they count as walls). Negative inside an obstacle or
/// outside the bounds.
class MapDistance {
 public:
  explicit MapDistance(const Map& map);
  double at(const Vec2& p) const;
  /// Distance along the unit vector `dir` to the first obstacle or bound, at most `max_range`.
  double ray(const Vec2& origin, const Vec2& dir, double max_range) const;

 private:
  struct FastBox {
    Vec2 center, half;
    double c, s;  ///< cos and sin of the yaw
  };
  std::vector<FastBox> boxes_;
  Vec2 lo_, hi_;
};

/// MapDistance sampled on a grid over the bounds: exact at the nodes (spacing `resolution_m`).
/// Between nodes the distance is at least (d_a + d_b - |a - b|) / 2 (it is 1-Lipschitz).
class ClearanceField {
 public:
  ClearanceField(const Map& map, const MapDistance& distance, double resolution_m);
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double resolution() const { return h_; }
  Vec2 node(int i, int j) const { return origin_ + Vec2{i * h_, j * h_}; }
  double at(int i, int j) const { return d_[static_cast<size_t>(j) * nx_ + i]; }

 private:
  int nx_ = 0, ny_ = 0;
  double h_ = 0.1;
  Vec2 origin_;
  std::vector<double> d_;
};

struct DescriptorSettings {
  double robot_radius_m = 0.15;
  double margin_m = 0.10;        ///< the reference path keeps the disc this far from the map
  double grid_m = 0.10;          ///< clearance grid spacing of the path search
  double sample_m = 0.10;        ///< spacing of the descriptor samples along the path
  int rays = 72;                 ///< rays per sample (5 degrees apart)
  double visibility_range_m = 5.0;
  double dispersion_range_m = 3.0;  ///< a ray "sees free space" when it reaches this far
};

/// A polyline from the start region's centre through the gates in order to the goal.
struct ReferencePath {
  std::vector<Vec2> points;
  std::vector<Vec2> gate_crossings;  ///< where the path crosses each gate, in order
  double length_m = 0.0;
};

/// The map admits no reference path (the message names the map and where the path ends).
class NoReferencePath : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The shortest path of a disc of radius robot_radius_m + margin_m on the grid (8-connected),
/// pulled taut with exact checks. Throws NoReferencePath when there is none.
ReferencePath referencePath(const Map& map, const DescriptorSettings& s = {});

/// The descriptors, in the order of descriptorNames().
struct MapDescriptors {
  double closest_obstacle_m = 0;         ///< BARN: distance to the closest obstacle, path mean
  double visibility_m = 0;               ///< BARN: mean ray length (capped), path mean
  double dispersion = 0;                 ///< BARN: free/blocked alternations around a sample, path mean
  double characteristic_dimension_m = 0; ///< BARN: min over directions of d(a) + d(a + pi), path mean
  double tortuosity = 0;                 ///< BARN: path length / start-goal chord
  double path_length_m = 0;
  double narrowest_passage_m = 0;        ///< min over the path of the characteristic dimension
  double gates = 0;
  double turning_rad = 0;                ///< total absolute heading change of the path
  double difficulty = 0;                 ///< difficultyIndex() of the above
  std::array<double, 9> metrics() const {
    return {closest_obstacle_m, visibility_m, dispersion, characteristic_dimension_m, tortuosity,
            path_length_m, narrowest_passage_m, gates, turning_rad};
  }
};

/// Names of the nine metrics and the index, as CSV columns (metrics() order, then "difficulty").
const std::vector<std::string>& descriptorNames();

/// Describes a map. Throws NoReferencePath when it has no reference path.
MapDescriptors describeMap(const Map& map, const DescriptorSettings& s = {});
/// The same from an already computed reference path.
MapDescriptors describeMap(const Map& map, const ReferencePath& path, const DescriptorSettings& s = {});

/// The combined difficulty index: the mean over the nine metrics of sign_k (m_k - mu_k) / sigma_k,
/// with mu and sigma the metric's mean and standard deviation over the committed suite
/// (data/maps/suite) and sign_k +1 where a larger value makes a room harder, -1 where it makes
/// it easier (clearance, visibility, characteristic dimension, narrowest passage).
double difficultyIndex(const std::array<double, 9>& metrics);

/// The normalisation of difficultyIndex: per metric its sign, suite mean and suite deviation.
struct MetricNorm {
  double sign, mean, std;
};
const std::array<MetricNorm, 9>& difficultyNorm();

/// Difficulty bins, fixed by the committed suite: quintiles of its index. Bin b in [0, 5) holds
/// indices in [edge b-1, edge b) (the first and last are open-ended).
inline constexpr int kDifficultyBins = 5;
const std::array<double, kDifficultyBins - 1>& difficultyEdges();
int difficultyBin(double index);
/// "1 (easiest)" .. "5 (hardest)".
std::string difficultyBinLabel(int bin);

/// The reference time of SPEC section 8: reference path length over the leader's top speed.
inline double referenceTime(const MapDescriptors& d, double v_max_mps) { return d.path_length_m / v_max_mps; }
/// BARN-style score of an episode: success * T_ref / clip(T, 2 T_ref, 8 T_ref).
double barnScore(bool success, double time_s, double t_ref_s);

}  // namespace fb
