#include "world/descriptors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>

namespace fb {

MapDistance::MapDistance(const Map& map) : lo_(map.bounds_min), hi_(map.bounds_max) {
  for (const Box& b : map.obstacles)
    boxes_.push_back({b.center, 0.5 * b.size, std::cos(b.yaw_rad), std::sin(b.yaw_rad)});
}

double MapDistance::at(const Vec2& p) const {
  double d = std::min({p.x() - lo_.x(), hi_.x() - p.x(), p.y() - lo_.y(), hi_.y() - p.y()});
  for (const FastBox& b : boxes_) {
    const double dx = p.x() - b.center.x(), dy = p.y() - b.center.y();
    const double qx = std::abs(b.c * dx + b.s * dy) - b.half.x();
    const double qy = std::abs(-b.s * dx + b.c * dy) - b.half.y();
    const double ox = std::max(qx, 0.0), oy = std::max(qy, 0.0);
    d = std::min(d, std::sqrt(ox * ox + oy * oy) + std::min(std::max(qx, qy), 0.0));
  }
  return d;
}

double MapDistance::ray(const Vec2& o, const Vec2& dir, double max_range) const {
  double t_best = max_range;
  for (int i = 0; i < 2; ++i) {  // the bounds, from inside
    if (dir[i] > 1e-15) t_best = std::min(t_best, (hi_[i] - o[i]) / dir[i]);
    if (dir[i] < -1e-15) t_best = std::min(t_best, (lo_[i] - o[i]) / dir[i]);
  }
  for (const FastBox& b : boxes_) {
    const double dx = o.x() - b.center.x(), dy = o.y() - b.center.y();
    const double ox[2] = {b.c * dx + b.s * dy, -b.s * dx + b.c * dy};
    const double dd[2] = {b.c * dir.x() + b.s * dir.y(), -b.s * dir.x() + b.c * dir.y()};
    const double h[2] = {b.half.x(), b.half.y()};
    double t_enter = 0.0, t_exit = t_best;
    bool hit = true;
    for (int i = 0; i < 2 && hit; ++i) {
      if (std::abs(dd[i]) < 1e-15) {
        hit = ox[i] >= -h[i] && ox[i] <= h[i];
        continue;
      }
      double t0 = (-h[i] - ox[i]) / dd[i], t1 = (h[i] - ox[i]) / dd[i];
      if (t0 > t1) std::swap(t0, t1);
      t_enter = std::max(t_enter, t0);
      t_exit = std::min(t_exit, t1);
      hit = t_enter <= t_exit;
    }
    if (hit) t_best = std::min(t_best, t_enter);
  }
  return std::max(0.0, t_best);
}

ClearanceField::ClearanceField(const Map& map, const MapDistance& distance, double h)
    : h_(h), origin_(map.bounds_min) {
  const Vec2 span = map.bounds_max - map.bounds_min;
  nx_ = static_cast<int>(std::floor(span.x() / h)) + 1;
  ny_ = static_cast<int>(std::floor(span.y() / h)) + 1;
  d_.resize(static_cast<size_t>(nx_) * ny_);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) d_[static_cast<size_t>(j) * nx_ + i] = distance.at(node(i, j));
}

namespace {

/// Whether the straight segment keeps at least `c` from the map (samples 2 cm apart, each
/// exact, and the Lipschitz bound between them).
bool segmentClear(const MapDistance& dist, const Vec2& a, const Vec2& b, double c) {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / 0.02)));
  const double half_step = 0.5 * len / n;
  for (int k = 0; k <= n; ++k)
    if (dist.at(a + (b - a) * (double(k) / n)) < c + (k == 0 || k == n ? 0.0 : half_step) - half_step) return false;
  return true;
}

struct Grid {
  const ClearanceField& f;
  int layers;
  int index(int i, int j, int layer) const { return (layer * f.ny() + j) * f.nx() + i; }
};

/// The grid node closest to `p` whose clearance is at least `c`, searching outward a little.
std::optional<std::pair<int, int>> nearestFreeNode(const ClearanceField& f, const Vec2& origin, const Vec2& p, double c) {
  const double h = f.resolution();
  const int ci = static_cast<int>(std::lround((p.x() - origin.x()) / h));
  const int cj = static_cast<int>(std::lround((p.y() - origin.y()) / h));
  std::optional<std::pair<int, int>> best;
  double best_d = std::numeric_limits<double>::infinity();
  const int reach = static_cast<int>(std::ceil(0.5 / h));
  for (int j = std::max(0, cj - reach); j <= std::min(f.ny() - 1, cj + reach); ++j)
    for (int i = std::max(0, ci - reach); i <= std::min(f.nx() - 1, ci + reach); ++i) {
      const double d = (f.node(i, j) - p).norm();
      if (f.at(i, j) >= c && d < best_d) best_d = d, best = std::make_pair(i, j);
    }
  return best;
}

/// Dijkstra over (node, gates crossed): an edge that crosses the next gate moves up a layer.
std::vector<Vec2> gridPath(const Map& map, const ClearanceField& f, double c, std::pair<int, int> start,
                           std::string* where_stuck) {
  const int G = static_cast<int>(map.gates.size());
  const Grid grid{f, G + 1};
  const size_t n = static_cast<size_t>(f.nx()) * f.ny() * (G + 1);
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int s = grid.index(start.first, start.second, 0);
  dist[s] = 0;
  open.push({0.0, s});
  const double h = f.resolution(), tol = map.goal.tolerance_m;
  const double edge_slack = h * std::sqrt(2.0) / 2.0;  // a diagonal may dip this far between valid nodes
  int goal = -1, deepest = 0;
  const int plane = f.nx() * f.ny();
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u]) continue;
    const int layer = u / plane, rem = u % plane, i = rem % f.nx(), j = rem / f.nx();
    deepest = std::max(deepest, layer);
    const Vec2 pu = f.node(i, j);
    if (layer == G && (pu - map.goal.position).norm() <= tol) {
      goal = u;
      break;
    }
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int a = i + di, b = j + dj;
        if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= f.nx() || b >= f.ny() || f.at(a, b) < c) continue;
        const double len = h * std::sqrt(double(di * di + dj * dj));
        if (0.5 * (f.at(i, j) + f.at(a, b) - len) < c - edge_slack) continue;
        const Vec2 pv = f.node(a, b);
        int next_layer = layer;
        if (layer < G && segmentsIntersect(pu, pv, map.gates[layer].from, map.gates[layer].to)) ++next_layer;
        const int v = grid.index(a, b, next_layer);
        if (d + len < dist[v]) dist[v] = d + len, parent[v] = u, open.push({d + len, v});
      }
  }
  if (goal < 0) {
    *where_stuck = deepest < G ? "gate '" + map.gates[deepest].name + "'" : "the goal";
    return {};
  }
  std::vector<Vec2> pts;
  for (int u = goal; u >= 0; u = parent[u]) {
    const int rem = u % plane;
    pts.push_back(f.node(rem % f.nx(), rem / f.nx()));
  }
  std::reverse(pts.begin(), pts.end());
  return pts;
}

/// The index of the next gate that the segment a-b crosses, from `next`, and the crossing.
bool crossing(const Gate& g, const Vec2& a, const Vec2& b, Vec2* at) {
  if (!segmentsIntersect(a, b, g.from, g.to)) return false;
  const Vec2 r = b - a, s = g.to - g.from;
  const double den = r.x() * s.y() - r.y() * s.x();
  const Vec2 q = g.from - a;
  const double t = std::abs(den) < 1e-15 ? 0.5 : (q.x() * s.y() - q.y() * s.x()) / den;
  *at = a + std::clamp(t, 0.0, 1.0) * r;
  return true;
}

/// Greedy string pulling: from each anchor, the farthest later point seen along a clear segment
/// that crosses the same gates as the grid path between them.
std::vector<Vec2> pullTaut(const Map& map, const MapDistance& dist, const std::vector<Vec2>& pts, double c) {
  std::vector<int> layer(pts.size(), 0);  // gates crossed before point k
  for (size_t k = 1; k < pts.size(); ++k) {
    layer[k] = layer[k - 1];
    Vec2 x;
    if (layer[k] < static_cast<int>(map.gates.size()) && crossing(map.gates[layer[k]], pts[k - 1], pts[k], &x)) ++layer[k];
  }
  std::vector<Vec2> out{pts.front()};
  size_t a = 0;
  while (a + 1 < pts.size()) {
    size_t best = a + 1;
    for (size_t b = pts.size() - 1; b > a + 1; --b) {
      if (layer[b] - layer[a] > 1) continue;  // crosses at most the one gate between them
      Vec2 x;
      const bool crosses = layer[b] > layer[a] && crossing(map.gates[layer[a]], pts[a], pts[b], &x);
      if ((layer[b] == layer[a] || crosses) && segmentClear(dist, pts[a], pts[b], c)) {
        best = b;
        break;
      }
    }
    out.push_back(pts[best]);
    a = best;
  }
  return out;
}

}  // namespace

ReferencePath referencePath(const Map& map, const DescriptorSettings& s) {
  const MapDistance dist(map);
  const ClearanceField field(map, dist, s.grid_m);
  const double c = s.robot_radius_m + s.margin_m;
  const Vec2 start{0.5 * (map.start.x[0] + map.start.x[1]), 0.5 * (map.start.y[0] + map.start.y[1])};
  const auto node = nearestFreeNode(field, map.bounds_min, start, c);
  if (!node)
    throw NoReferencePath("map '" + map.name + "': no reference path (the start region's centre is not clear of the map by " +
                          std::to_string(c).substr(0, 4) + " m)");
  std::string stuck;
  std::vector<Vec2> pts = gridPath(map, field, c, *node, &stuck);
  if (pts.empty())
    throw NoReferencePath("map '" + map.name + "': no reference path (a disc of radius " + std::to_string(c).substr(0, 4) +
                          " m cannot reach " + stuck + ")");
  if ((pts.front() - start).norm() > 1e-9 && segmentClear(dist, start, pts.front(), c)) pts.insert(pts.begin(), start);
  if (segmentClear(dist, pts.back(), map.goal.position, c)) pts.push_back(map.goal.position);
  ReferencePath p;
  p.points = pullTaut(map, dist, pts, c);
  size_t next = 0;
  for (size_t k = 1; k < p.points.size(); ++k) {
    p.length_m += (p.points[k] - p.points[k - 1]).norm();
    Vec2 x;
    while (next < map.gates.size() && crossing(map.gates[next], p.points[k - 1], p.points[k], &x))
      p.gate_crossings.push_back(x), ++next;
  }
  return p;
}

const std::vector<std::string>& descriptorNames() {
  static const std::vector<std::string> names{"closest_obstacle_m", "visibility_m", "dispersion",
                                              "characteristic_dimension_m", "tortuosity", "path_length_m",
                                              "narrowest_passage_m", "gates", "turning_rad", "difficulty"};
  return names;
}

namespace {

/// Samples every `step` metres along the polyline, its vertices and the gate crossings included.
std::vector<Vec2> samplesAlong(const ReferencePath& p, double step) {
  std::vector<Vec2> out;
  for (size_t k = 1; k < p.points.size(); ++k) {
    const Vec2 a = p.points[k - 1], b = p.points[k];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int i = 0; i < n; ++i) out.push_back(a + (b - a) * (double(i) / n));
  }
  if (!p.points.empty()) out.push_back(p.points.back());
  out.insert(out.end(), p.gate_crossings.begin(), p.gate_crossings.end());
  return out;
}

double totalTurning(const std::vector<Vec2>& pts) {
  double sum = 0.0;
  for (size_t k = 2; k < pts.size(); ++k) {
    const Vec2 a = pts[k - 1] - pts[k - 2], b = pts[k] - pts[k - 1];
    sum += std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
  }
  return sum;
}

}  // namespace

MapDescriptors describeMap(const Map& map, const ReferencePath& path, const DescriptorSettings& s) {
  const MapDistance dist(map);
  const std::vector<Vec2> samples = samplesAlong(path, s.sample_m);
  std::vector<Vec2> dirs(s.rays);
  for (int k = 0; k < s.rays; ++k) dirs[k] = {std::cos(2 * M_PI * k / s.rays), std::sin(2 * M_PI * k / s.rays)};
  MapDescriptors d;
  d.narrowest_passage_m = std::numeric_limits<double>::infinity();
  std::vector<double> r(s.rays);
  const size_t n_path = samples.size() - path.gate_crossings.size();  // means over the even samples only
  for (size_t i = 0; i < samples.size(); ++i) {
    for (int k = 0; k < s.rays; ++k) r[k] = dist.ray(samples[i], dirs[k], s.visibility_range_m);
    double width = std::numeric_limits<double>::infinity();
    for (int k = 0; k < s.rays / 2; ++k) width = std::min(width, r[k] + r[k + s.rays / 2]);
    d.narrowest_passage_m = std::min(d.narrowest_passage_m, width);
    if (i >= n_path) continue;
    int alternations = 0;
    for (int k = 0; k < s.rays; ++k)
      alternations += (r[k] >= s.dispersion_range_m) != (r[(k + 1) % s.rays] >= s.dispersion_range_m);
    double mean_ray = 0;
    for (double x : r) mean_ray += x;
    d.closest_obstacle_m += dist.at(samples[i]);
    d.visibility_m += mean_ray / s.rays;
    d.dispersion += alternations;
    d.characteristic_dimension_m += width;
  }
  const double n = static_cast<double>(std::max<size_t>(1, n_path));
  d.closest_obstacle_m /= n, d.visibility_m /= n, d.dispersion /= n, d.characteristic_dimension_m /= n;
  d.path_length_m = path.length_m;
  const double chord = path.points.empty() ? 0.0 : (path.points.back() - path.points.front()).norm();
  d.tortuosity = chord > 1e-9 ? path.length_m / chord : 1.0;
  d.gates = static_cast<double>(map.gates.size());
  d.turning_rad = totalTurning(path.points);
  d.difficulty = difficultyIndex(d.metrics());
  return d;
}

MapDescriptors describeMap(const Map& map, const DescriptorSettings& s) {
  return describeMap(map, referencePath(map, s), s);
}

double difficultyIndex(const std::array<double, 9>& m) {
  const auto& norm = difficultyNorm();
  double sum = 0;
  for (size_t k = 0; k < m.size(); ++k) sum += norm[k].sign * (m[k] - norm[k].mean) / norm[k].std;
  return sum / static_cast<double>(m.size());
}

int difficultyBin(double index) {
  const auto& e = difficultyEdges();
  return static_cast<int>(std::upper_bound(e.begin(), e.end(), index) - e.begin());
}

std::string difficultyBinLabel(int bin) {
  std::string label = std::to_string(bin + 1);
  if (bin == 0) label += " (easiest)";
  if (bin == kDifficultyBins - 1) label += " (hardest)";
  return label;
}

double barnScore(bool success, double time_s, double t_ref_s) {
  if (!success || !(t_ref_s > 0)) return 0.0;
  return t_ref_s / std::clamp(time_s, 2.0 * t_ref_s, 8.0 * t_ref_s);
}

}  // namespace fb
