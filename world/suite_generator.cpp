#include "world/suite_generator.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <array>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "world/formation_env.hpp"
#include "world/map_generator.hpp"
#include "world/seeding.hpp"

namespace fb {

Map translateMap(const Map& m, const Vec2& d) {
  Map out = m;
  out.bounds_min += d, out.bounds_max += d;
  for (Box& b : out.obstacles) b.center += d;
  for (Gate& g : out.gates) g.from += d, g.to += d;
  out.goal.position += d;
  out.start.x = {m.start.x[0] + d.x(), m.start.x[1] + d.x()};
  out.start.y = {m.start.y[0] + d.y(), m.start.y[1] + d.y()};
  return out;
}

bool validMapScale(double k) { return std::isfinite(k) && k >= 0.25 && k <= 8.0; }

Map scaleMap(const Map& m, double k) {
  if (!validMapScale(k)) throw std::invalid_argument("the scale factor must be in [0.25, 8]");
  Map out = m;
  std::ostringstream name;
  name << m.name << "-x" << k;
  out.name = name.str();
  out.bounds_min *= k, out.bounds_max *= k;
  for (Box& b : out.obstacles) b.center *= k, b.size *= k;
  for (Gate& g : out.gates) g.from *= k, g.to *= k;
  out.goal.position *= k;
  out.start.x = {k * m.start.x[0], k * m.start.x[1]};
  out.start.y = {k * m.start.y[0], k * m.start.y[1]};
  return out;
}

std::string mapInfeasibility(const Map& map, ReferencePath* path) {
  const std::string problem = findMapProblem(map, nullptr);
  if (!problem.empty()) return "map '" + map.name + "': " + problem;
  try {
    *path = referencePath(map);
    FormationEnv e{EnvSettings{}};
    std::mt19937_64 rng(splitmix64(map.obstacles.size() + 17));
    e.sampleStart(map, rng);
  } catch (const NoReferencePath& e) {
    return e.what();
  } catch (const StartError& e) {
    return e.what();
  }
  return {};
}

std::string feasibleSuiteRoom(const Map& map, ReferencePath* path) {
  const std::string why = mapInfeasibility(map, path);
  if (!why.empty()) return why;
  const EnvSettings env;
  const double limit_m = 0.5 * env.max_decisions * env.substeps * env.physics_dt_s * env.v_max_mps;
  if (path->length_m > limit_m) return "reference path longer than half the time limit allows";
  return {};
}

namespace {

constexpr double kWall = kWallThickness_m, kMinCell = 1.8;

/// An inner wall from (bottom, 0) to (top, H) in the room's own frame, with one gap.
struct InnerWall {
  double bottom = 0, top = 0;
  double gap_center = 0, gap = 0;  ///< along the wall from its bottom end
  double xAt(double y, double H) const { return bottom + (top - bottom) * y / H; }
};

struct Draw {
  std::mt19937_64& rng;
  double u(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  int i(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
  bool chance(double p) { return u(0.0, 1.0) < p; }
};

/// 1-3 walls across the room, cells at least kMinCell wide at both ends, tilted up to 35 degrees.
std::vector<InnerWall> drawWalls(Draw& r, double W, double H) {
  const int most = std::clamp(static_cast<int>(std::floor(W / 2.2)) - 1, 1, 3);
  const int n = r.i(1, most);
  std::vector<InnerWall> walls(n);
  for (int attempt = 0; attempt < 50; ++attempt) {
    const bool tilt = attempt < 40 && r.chance(0.6);
    for (int k = 0; k < n; ++k) {
      const double c = W * (k + 1) / (n + 1) + r.u(-0.2, 0.2) * W / (n + 1);
      const double shift = tilt ? 0.5 * H * std::tan(r.u(-35.0, 35.0) * M_PI / 180.0) : 0.0;
      walls[k].bottom = c - shift, walls[k].top = c + shift;
    }
    bool ok = true;
    for (int k = 0; k <= n && ok; ++k) {
      const double b0 = k ? walls[k - 1].bottom : 0.0, t0 = k ? walls[k - 1].top : 0.0;
      const double b1 = k < n ? walls[k].bottom : W, t1 = k < n ? walls[k].top : W;
      ok = b1 - b0 >= kMinCell && t1 - t0 >= kMinCell;
    }
    if (ok) break;
    if (attempt == 49)  // evenly spaced and upright always fits (W / (n + 1) >= 2.2)
      for (int k = 0; k < n; ++k) walls[k].bottom = walls[k].top = W * (k + 1) / (n + 1);
  }
  for (InnerWall& w : walls) {
    const double len = std::hypot(w.top - w.bottom, H);
    w.gap = r.u(kSuiteMinGap_m, kSuiteMaxGap_m);
    w.gap_center = r.u(0.5 + 0.5 * w.gap, len - 0.5 - 0.5 * w.gap);
  }
  return walls;
}

/// A wall segment from a to b as a box of the wall's thickness.
Box segmentBox(const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  return {0.5 * (a + b), {d.norm(), kWall}, std::atan2(d.y(), d.x())};
}

/// Where the room's parts are, in its own frame: cells along x, door in the last cell.
struct Layout {
  double W = 0, H = 0;
  std::vector<InnerWall> walls;
  std::string door_wall;  ///< right, top or bottom (before the symmetry)
  double door_c = 0, door_w = 0;
};

Layout drawLayout(Draw& r) {
  Layout L;
  L.W = r.u(6.0, 14.0), L.H = r.u(6.0, 10.0);
  L.walls = drawWalls(r, L.W, L.H);
  L.door_w = r.u(kSuiteMinDoor_m, kSuiteMaxDoor_m);
  const double p = r.u(0.0, 1.0);
  L.door_wall = p < 0.5 ? "right" : p < 0.75 ? "top" : "bottom";
  if (L.door_wall != "right") {
    const InnerWall& last = L.walls.back();
    const double lo = (L.door_wall == "top" ? last.top : last.bottom) + 0.6 + 0.5 * L.door_w;
    const double hi = L.W - 0.5 - 0.5 * L.door_w;
    if (hi > lo) L.door_c = r.u(lo, hi);
    else L.door_wall = "right";
  }
  if (L.door_wall == "right") L.door_c = r.u(0.5 + 0.5 * L.door_w, L.H - 0.5 - 0.5 * L.door_w);
  return L;
}

/// Outer walls (with the door), inner walls (with their gaps), the gates, the goal and bounds.
Map buildShell(const Layout& L) {
  Map m;
  const double W = L.W, H = L.H, t = kWall;
  auto box = [&](double x0, double y0, double x1, double y1) {
    m.obstacles.push_back({{0.5 * (x0 + x1), 0.5 * (y0 + y1)}, {x1 - x0, y1 - y0}, 0.0});
  };
  const double d0 = L.door_c - 0.5 * L.door_w, d1 = L.door_c + 0.5 * L.door_w;
  if (L.door_wall == "bottom") box(-t, -t, d0, 0), box(d1, -t, W + t, 0);
  else box(-t, -t, W + t, 0);
  if (L.door_wall == "top") box(-t, H, d0, H + t), box(d1, H, W + t, H + t);
  else box(-t, H, W + t, H + t);
  box(-t, 0, 0, H);
  if (L.door_wall == "right") box(W, 0, W + t, d0), box(W, d1, W + t, H);
  else box(W, 0, W + t, H);
  for (size_t k = 0; k < L.walls.size(); ++k) {
    const InnerWall& w = L.walls[k];
    const Vec2 a{w.bottom, 0.0}, b{w.top, H};
    const Vec2 dir = (b - a).normalized();
    const double reach = 0.5 * t / dir.y();  // into the outer walls, so no sliver stays open
    const Vec2 g0 = a + dir * (w.gap_center - 0.5 * w.gap), g1 = a + dir * (w.gap_center + 0.5 * w.gap);
    m.obstacles.push_back(segmentBox(a - dir * reach, g0));
    m.obstacles.push_back(segmentBox(g1, b + dir * reach));
    m.gates.push_back({"gap" + std::to_string(k + 1), g0, g1, 10.0});
  }
  const double beyond = kGoalBeyondDoor_m;
  m.bounds_min = {0, 0}, m.bounds_max = {W, H};
  if (L.door_wall == "right") {
    m.gates.push_back({"door", {W, d0}, {W, d1}, 20.0});
    m.goal = {{W + beyond, L.door_c}, 0.3};
    m.bounds_max.x() += 1.5;
  } else if (L.door_wall == "top") {
    m.gates.push_back({"door", {d0, H}, {d1, H}, 20.0});
    m.goal = {{L.door_c, H + beyond}, 0.3};
    m.bounds_max.y() += 1.5;
  } else {
    m.gates.push_back({"door", {d0, 0}, {d1, 0}, 20.0});
    m.goal = {{L.door_c, -beyond}, 0.3};
    m.bounds_min.y() -= 1.5;
  }
  return m;
}

/// The start region: cell 0 kept 1 m from its walls (as the paper's rooms keep it), so the
/// follower, up to 0.8 m behind, starts clear of them; the heading toward the first gate, away
/// from it, or any.
std::string placeStart(Draw& r, const Layout& L, Map& m) {
  const InnerWall& w = L.walls.front();
  const double x_hi = std::min(w.bottom, w.top) - 1.0;
  m.start.x = {1.0, std::max(1.0, x_hi)};
  m.start.y = {1.0, L.H - 1.0};
  m.start.follower_max_distance_m = 0.8;
  const Vec2 centre{0.5 * (m.start.x[0] + m.start.x[1]), 0.5 * (m.start.y[0] + m.start.y[1])};
  const Vec2 to_gate = m.gates.front().midpoint() - centre;
  const double toward = std::atan2(to_gate.y(), to_gate.x());
  const double p = r.u(0.0, 1.0);
  if (p < 0.4) {
    m.start.yaw = {toward - M_PI / 4, toward + M_PI / 4};
    return "toward";
  }
  if (p < 0.7) {
    m.start.yaw = {toward + 3 * M_PI / 4, toward + 5 * M_PI / 4};
    return "away";
  }
  m.start.yaw = {-M_PI, M_PI};
  return "any";
}

/// Signed distance from a point to the line through a wall (positive to its right, +x side).
double sideOfWall(const InnerWall& w, double H, const Vec2& p) {
  const Vec2 a{w.bottom, 0.0}, d = Vec2{w.top - w.bottom, H}.normalized();
  const Vec2 q = p - a;
  return q.x() * d.y() - q.y() * d.x();
}

/// The corners of a box.
std::array<Vec2, 4> corners(const Box& b) {
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad), hx = 0.5 * b.size.x(), hy = 0.5 * b.size.y();
  return {b.center + Vec2{c * hx - s * hy, s * hx + c * hy}, b.center + Vec2{-c * hx - s * hy, -s * hx + c * hy},
          b.center + Vec2{-c * hx + s * hy, -s * hx - c * hy}, b.center + Vec2{c * hx + s * hy, s * hx - c * hy}};
}

/// Distance between two boxes that do not cross: the closest corner of one to the other
/// (0 or less when a corner lies inside).
double boxGap(const Box& a, const Box& b) {
  double d = std::numeric_limits<double>::infinity();
  for (const Vec2& p : corners(a)) d = std::min(d, boxSignedDistance(b, p));
  for (const Vec2& p : corners(b)) d = std::min(d, boxSignedDistance(a, p));
  return d;
}

constexpr double kPassable = 0.7;  ///< boxes leave at least this between them and other obstacles, or touch

/// A box inside cell k, clear of its walls, the gates, the goal and the start's centre; against
/// any other obstacle it either stands touching (a cluster, a box against an outer wall) or
/// leaves a passage the robots fit through.
bool boxFits(const Layout& L, const Map& m, int k, const Box& b) {
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2) {
      const Vec2 p = b.center + Vec2{c * sx * 0.5 * b.size.x() - s * sy * 0.5 * b.size.y(),
                                     s * sx * 0.5 * b.size.x() + c * sy * 0.5 * b.size.y()};
      if (p.x() < 0.1 || p.x() > L.W - 0.1 || p.y() < 0.1 || p.y() > L.H - 0.1) return false;
      if (k > 0 && sideOfWall(L.walls[k - 1], L.H, p) < kPassable) return false;
      if (k < static_cast<int>(L.walls.size()) && sideOfWall(L.walls[k], L.H, p) > -kPassable) return false;
    }
  for (const Gate& g : m.gates)
    for (int i = 0; i <= 10; ++i)  // the passage and its approach stay open
      if (boxSignedDistance(b, g.from + (g.to - g.from) * (i / 10.0)) < 0.8) return false;
  for (const Box& o : m.obstacles) {
    const double gap = boxGap(b, o);
    if (gap > 0.02 && gap < kPassable) return false;
  }
  const Vec2 start{0.5 * (m.start.x[0] + m.start.x[1]), 0.5 * (m.start.y[0] + m.start.y[1])};
  return boxSignedDistance(b, m.goal.position) > 0.5 && boxSignedDistance(b, start) > 0.6;
}

/// 0-8 boxes per cell (fewer in small cells: at most one per 3 m^2), sides 0.3-1.2 m, any yaw.
std::vector<int> placeBoxes(Draw& r, const Layout& L, Map& m) {
  const int cells = static_cast<int>(L.walls.size()) + 1;
  std::vector<int> counts(cells, 0);
  for (int k = 0; k < cells; ++k) {
    const double x0 = k ? 0.5 * (L.walls[k - 1].bottom + L.walls[k - 1].top) : 0.0;
    const double x1 = k < cells - 1 ? 0.5 * (L.walls[k].bottom + L.walls[k].top) : L.W;
    const int most = std::min(kSuiteMaxBoxesPerRoom, static_cast<int>((x1 - x0) * L.H / 3.0));
    const double lo = k ? std::min(L.walls[k - 1].bottom, L.walls[k - 1].top) : 0.0;  // the cell's x extent
    const double hi = k < cells - 1 ? std::max(L.walls[k].bottom, L.walls[k].top) : L.W;
    const int want = r.i(0, std::max(0, most));
    for (int tries = 0; counts[k] < want && tries < 40 * want; ++tries) {
      Box b;
      b.size = {r.u(0.3, 1.2), r.u(0.3, 1.2)};
      b.yaw_rad = r.chance(0.5) ? r.u(0.0, M_PI) : 0.0;
      b.center = {r.u(lo, hi), r.u(0.0, L.H)};
      if (!boxFits(L, m, k, b)) continue;
      m.obstacles.push_back(b);
      ++counts[k];
    }
  }
  return counts;
}

std::string doorWallAfter(const std::string& wall, int symmetry) {
  static const char* kWalls[4] = {"right", "top", "left", "bottom"};  // counter-clockwise
  int k = wall == "right" ? 0 : wall == "top" ? 1 : 3;
  if (symmetry >= 4) k = (k == 0 ? 2 : k == 2 ? 0 : k);  // a mirror in the vertical line swaps right and left
  return kWalls[(k + symmetry % 4) % 4];
}

/// One drawn room (not yet checked feasible).
SuiteRoom drawRoom(Draw& r) {
  const Layout L = drawLayout(r);
  Map m = buildShell(L);
  SuiteRoom room;
  room.features.start_heading = placeStart(r, L, m);
  const std::vector<int> counts = placeBoxes(r, L, m);
  const int symmetry = r.i(0, 7);
  m = transformMap(m, symmetry, {0.5 * L.W, 0.5 * L.H});
  m = translateMap(m, -m.bounds_min);
  SuiteFeatures& f = room.features;
  f.symmetry = symmetry;
  f.width_m = symmetry % 2 ? L.H : L.W;
  f.height_m = symmetry % 2 ? L.W : L.H;
  f.inner_walls = static_cast<int>(L.walls.size());
  f.narrowest_gap_m = kSuiteMaxGap_m;
  for (const InnerWall& w : L.walls) {
    f.tilted_walls += std::abs(std::atan2(w.top - w.bottom, L.H)) > M_PI / 180.0;
    f.narrowest_gap_m = std::min(f.narrowest_gap_m, w.gap);
  }
  f.door_wall = doorWallAfter(L.door_wall, symmetry);
  f.door_m = L.door_w;
  for (int c : counts) f.boxes += c, f.most_boxes_in_a_room = std::max(f.most_boxes_in_a_room, c);
  f.start_room_boxes = counts.front();
  room.map = std::move(m);
  return room;
}

}  // namespace

SuiteRoom suiteRoom(uint64_t seed) {
  std::mt19937_64 rng(splitmix64(seed ^ 0x5317E5u));
  Draw r{rng};
  for (int attempt = 1; attempt <= 1000; ++attempt) {
    SuiteRoom room = drawRoom(r);
    std::ostringstream name;
    name << "suite-" << std::setw(5) << std::setfill('0') << seed;
    room.map.name = name.str();
    if (feasibleSuiteRoom(room.map, &room.path).empty()) {
      room.features.attempts = attempt;
      return room;
    }
  }
  throw std::logic_error("suite generator: no feasible room in 1000 draws for seed " + std::to_string(seed));
}

}  // namespace fb

namespace fb {

std::vector<std::pair<std::string, double>> featureShares(const std::vector<SuiteFeatures>& rooms) {
  using Test = std::function<bool(const SuiteFeatures&)>;
  const std::vector<std::pair<std::string, Test>> tests{
      {"one inner wall", [](const SuiteFeatures& f) { return f.inner_walls == 1; }},
      {"two inner walls", [](const SuiteFeatures& f) { return f.inner_walls == 2; }},
      {"three inner walls", [](const SuiteFeatures& f) { return f.inner_walls == 3; }},
      {"a tilted inner wall", [](const SuiteFeatures& f) { return f.tilted_walls > 0; }},
      {"door in the right wall", [](const SuiteFeatures& f) { return f.door_wall == "right"; }},
      {"door in the top wall", [](const SuiteFeatures& f) { return f.door_wall == "top"; }},
      {"door in the left wall", [](const SuiteFeatures& f) { return f.door_wall == "left"; }},
      {"door in the bottom wall", [](const SuiteFeatures& f) { return f.door_wall == "bottom"; }},
      {"boxes in the start room", [](const SuiteFeatures& f) { return f.start_room_boxes > 0; }},
      {"a room with 8 boxes", [](const SuiteFeatures& f) { return f.most_boxes_in_a_room == kSuiteMaxBoxesPerRoom; }},
      {"no boxes at all", [](const SuiteFeatures& f) { return f.boxes == 0; }},
      {"a gap under 1.6 m", [](const SuiteFeatures& f) { return f.narrowest_gap_m < 1.6; }},
      {"a door under 1.0 m", [](const SuiteFeatures& f) { return f.door_m < 1.0; }},
      {"a side of 13 m or more", [](const SuiteFeatures& f) { return std::max(f.width_m, f.height_m) >= 13.0; }},
      {"a room under 7 x 7 m", [](const SuiteFeatures& f) { return std::max(f.width_m, f.height_m) < 7.0; }},
      {"start facing the first gate", [](const SuiteFeatures& f) { return f.start_heading == "toward"; }},
      {"start facing away from it", [](const SuiteFeatures& f) { return f.start_heading == "away"; }},
      {"start heading unrestricted", [](const SuiteFeatures& f) { return f.start_heading == "any"; }},
  };
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [name, test] : tests) {
    const auto n = std::count_if(rooms.begin(), rooms.end(), test);
    out.push_back({name, rooms.empty() ? 0.0 : double(n) / rooms.size()});
  }
  return out;
}

}  // namespace fb
