#include "world/clutter_generator.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "world/seeding.hpp"
#include "world/suite_generator.hpp"

namespace fb {

namespace {

constexpr double kStartClear_m = 2.0, kGoalClear_m = 1.2, kGateSpacing_m = 2.5;

double uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

/// Cells of a grid, row-major; row j spans y in [j h, (j + 1) h].
struct Grid {
  int nx = 0, ny = 0;
  std::vector<uint8_t> c;
  uint8_t& at(int i, int j) { return c[static_cast<size_t>(j) * nx + i]; }
  uint8_t at(int i, int j) const { return c[static_cast<size_t>(j) * nx + i]; }
  int neighbours(int i, int j) const {  // cells beyond the grid count as empty
    int n = 0;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if ((di || dj) && i + di >= 0 && i + di < nx && j + dj >= 0 && j + dj < ny) n += at(i + di, j + dj);
    return n;
  }
};

void smooth(Grid& g) {
  Grid next = g;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const int n = g.neighbours(i, j);
      next.at(i, j) = g.at(i, j) ? n >= 4 : n >= 5;
    }
  g = std::move(next);
}

/// Distance from (x, y) to the corridor's centre line: through (xs[k], k * step), straight between.
double corridorDistance(const std::vector<double>& xs, double step, double x, double y) {
  double best = 1e9;
  for (size_t k = 0; k + 1 < xs.size(); ++k) {
    const Vec2 a{xs[k], k * step}, b{xs[k + 1], (k + 1) * step}, q{x, y};
    const double t = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (q - (a + t * (b - a))).norm());
  }
  return best;
}

/// The filled cells as rectangles: from each unclaimed filled cell, as far right as the row is
/// filled, then down as far as every cell of that span is.
std::vector<Box> rectangles(Grid g, double h) {
  std::vector<Box> out;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      if (!g.at(i, j)) continue;
      int i1 = i;
      while (i1 + 1 < g.nx && g.at(i1 + 1, j)) ++i1;
      int j1 = j;
      auto rowFull = [&](int jj) {
        for (int k = i; k <= i1; ++k)
          if (!g.at(k, jj)) return false;
        return true;
      };
      while (j1 + 1 < g.ny && rowFull(j1 + 1)) ++j1;
      for (int jj = j; jj <= j1; ++jj)
        for (int k = i; k <= i1; ++k) g.at(k, jj) = 0;
      Box b;
      b.center = {(i + i1 + 1) * h / 2, (j + j1 + 1) * h / 2};
      b.size = {(i1 - i + 1) * h, (j1 - j + 1) * h};
      b.yaw_rad = 0;
      out.push_back(b);
    }
  return out;
}

}  // namespace

ClutterParams drawClutterParams(uint64_t seed) {
  std::mt19937_64 rng(splitmix64(seed ^ 0xC1A77E5ull));
  ClutterParams p;
  p.width_m = uniform(rng, 4.5, 6.0);
  p.length_m = uniform(rng, 10.5, 12.0);
  p.fill = uniform(rng, 0.36, 0.46);
  p.smoothing = std::uniform_int_distribution<int>(2, 4)(rng);
  p.corridor_m = uniform(rng, 0.7, 1.0);
  return p;
}

Map buildClutter(const ClutterParams& p, uint64_t seed) {
  if (!(p.width_m >= 2 && p.width_m <= 20 && p.length_m >= 5 && p.length_m <= 40 && p.cell_m >= 0.05 &&
        p.cell_m <= 0.5 && p.fill >= 0 && p.fill <= 1 && p.smoothing >= 0 && p.smoothing <= 10 &&
        p.corridor_m >= 0.5 && p.corridor_m < p.width_m))
    throw std::invalid_argument("clutter parameters out of range");
  std::mt19937_64 rng(splitmix64(seed ^ 0xB10B5ull));
  Grid g;
  g.nx = static_cast<int>(std::floor(p.width_m / p.cell_m)), g.ny = static_cast<int>(std::floor(p.length_m / p.cell_m));
  g.c.resize(static_cast<size_t>(g.nx) * g.ny);
  for (auto& c : g.c) c = uniform(rng, 0.0, 1.0) < p.fill;
  for (int k = 0; k < p.smoothing; ++k) smooth(g);

  Map m;
  m.bounds_min = {0, 0};
  m.bounds_max = {g.nx * p.cell_m, g.ny * p.cell_m};
  const double W = m.bounds_max.x(), L = m.bounds_max.y(), half = 0.5 * p.corridor_m;
  const double start_x = 0.5 * W, goal_x = uniform(rng, 1.0, W - 1.0);
  constexpr double kStep = 2.0;
  std::vector<double> xs{start_x};
  while ((xs.size()) * kStep < L) xs.push_back(uniform(rng, half + 0.3, W - half - 0.3));
  xs.back() = goal_x;
  xs.push_back(goal_x);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double x = (i + 0.5) * p.cell_m, y = (j + 0.5) * p.cell_m;
      const bool corridor = corridorDistance(xs, kStep, x, y) < half + 0.5 * p.cell_m;
      if (corridor || y < kStartClear_m || y > L - kGoalClear_m) g.at(i, j) = 0;
    }
  m.obstacles = rectangles(g, p.cell_m);
  for (double y = kGateSpacing_m; y < L - kGoalClear_m; y += kGateSpacing_m)
    m.gates.push_back({"row-" + std::to_string(m.gates.size() + 1), {0.01, y}, {W - 0.01, y}, 10.0});
  m.goal.position = {goal_x, L - 0.6};
  m.goal.tolerance_m = 0.3;
  m.start.x = {start_x - 0.3, start_x + 0.3};
  m.start.y = {1.0, 1.4};
  m.start.yaw = {M_PI / 2 - 0.4, M_PI / 2 + 0.4};
  m.start.follower_max_distance_m = 0.8;
  return m;
}

Map clutterMap(uint64_t seed) {
  std::ostringstream name;
  name << "clutter-" << std::setw(5) << std::setfill('0') << seed;
  const ClutterParams p = drawClutterParams(seed);
  for (uint64_t attempt = 0; attempt < 1000; ++attempt) {
    Map m = buildClutter(p, splitmix64(seed + attempt * 0x9E3779B97F4A7C15ull));
    m.name = name.str();
    ReferencePath path;
    if (feasibleSuiteRoom(m, &path).empty()) return m;
  }
  throw std::logic_error("clutter generator: no feasible world in 1000 draws for seed " + std::to_string(seed));
}

}  // namespace fb
