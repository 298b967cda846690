#include "world/map_generator.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fb {

Map buildRoom(const RoomParams& p) {
  const double t = kWallThickness_m, L = kRoomSize_m, h = 0.5 * t;
  const double gap_lo = p.gap_center_x_m - 0.5 * p.gap_width_m;
  const double gap_hi = p.gap_center_x_m + 0.5 * p.gap_width_m;
  const bool top = p.door_wall == DoorWall::kTop;
  const double door_c = top ? p.door_center_x_m : p.door_center_y_m;
  const double door_lo = door_c - 0.5 * p.door_width_m;
  const double door_hi = door_c + 0.5 * p.door_width_m;
  if (!(gap_lo > 0.0 && gap_hi < L && p.gap_width_m > 0))
    throw std::invalid_argument("room: the gap does not fit in the inner wall");
  if (top && !(door_lo > 0.0 && door_hi < L && p.door_width_m > 0))
    throw std::invalid_argument("room: the door does not fit in the top wall");
  if (!top && !(door_lo > p.wall_y_m + h && door_hi < L && p.door_width_m > 0))
    throw std::invalid_argument("room: the door must lie above the inner wall and below the top");
  if (!(p.wall_y_m > 1.0 && p.wall_y_m < L - 1.0))
    throw std::invalid_argument("room: the inner wall must lie between y = 1 and y = 7");

  Map m;
  m.name = p.name;
  m.bounds_min = {0.0, 0.0};
  m.bounds_max = top ? Vec2{L, L + 1.5} : Vec2{L + 1.5, L};
  auto box = [&](double x0, double y0, double x1, double y1) {
    m.obstacles.push_back({{0.5 * (x0 + x1), 0.5 * (y0 + y1)}, {x1 - x0, y1 - y0}, 0.0});
  };
  box(-t, -t, L + t, 0.0);  // bottom wall
  if (top) {
    box(-t, L, door_lo, L + t);     // top wall left of the door
    box(door_hi, L, L + t, L + t);  // top wall right of the door
  } else {
    box(-t, L, L + t, L + t);  // top wall
  }
  box(-t, 0.0, 0.0, L);  // left wall
  if (top) {
    box(L, 0.0, L + t, L);  // right wall
  } else {
    box(L, 0.0, L + t, door_lo);  // right wall below the door
    box(L, door_hi, L + t, L);    // right wall above the door
  }
  box(0.0, p.wall_y_m - h, gap_lo, p.wall_y_m + h);  // inner wall, left of the gap
  box(gap_hi, p.wall_y_m - h, L, p.wall_y_m + h);    // inner wall, right of the gap
  m.gates.push_back({"gap", {gap_lo, p.wall_y_m}, {gap_hi, p.wall_y_m}, 10.0});
  if (top) {
    m.gates.push_back({"door", {door_lo, L}, {door_hi, L}, 20.0});
    m.goal = {{p.door_center_x_m, L + kGoalBeyondDoor_m}, 0.3};
  } else {
    m.gates.push_back({"door", {L, door_lo}, {L, door_hi}, 20.0});
    m.goal = {{L + kGoalBeyondDoor_m, p.door_center_y_m}, 0.3};
  }
  m.start.x = {1.0, 7.0};
  m.start.y = {1.0, std::min(2.0, p.wall_y_m - h - kOpeningMargin_m)};
  m.start.yaw = {M_PI / 4, 3 * M_PI / 4};
  m.start.follower_max_distance_m = 0.8;
  return m;
}

RoomParams fixedRoom(const std::string& name) {
  RoomParams p;
  p.name = name;
  if (name == "easy") {
    p.gap_width_m = 3.0, p.door_width_m = 2.0;
  } else if (name == "medium") {
    p.gap_width_m = 2.5, p.door_width_m = 1.5;
  } else if (name == "hard") {
    p.gap_width_m = 2.0, p.door_width_m = 1.0;
  } else {
    throw std::invalid_argument("unknown fixed map '" + name + "' (known: easy, medium, hard)");
  }
  return p;
}

RoomParams sampleGeneralizationRoom(std::mt19937_64& rng, double gap_w, double door_w) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  RoomParams p;
  p.gap_width_m = gap_w;
  p.door_width_m = door_w;
  p.wall_y_m = uniform(3.0, 5.0);
  p.gap_center_x_m = uniform(kOpeningMargin_m + 0.5 * gap_w, kRoomSize_m - kOpeningMargin_m - 0.5 * gap_w);
  const double door_min = p.wall_y_m + 0.5 * kWallThickness_m + kOpeningMargin_m + 0.5 * door_w;
  const double door_max = kRoomSize_m - kOpeningMargin_m - 0.5 * door_w;
  p.door_center_y_m = uniform(door_min, door_max);
  p.name = "generalization";
  return p;
}

RoomParams sampleRandomisedRoom(std::mt19937_64& rng, double s, double gap_w, double door_w) {
  const RoomParams r = sampleGeneralizationRoom(rng, gap_w, door_w);
  RoomParams p;
  p.gap_width_m = gap_w;
  p.door_width_m = door_w;
  p.wall_y_m = 4.0 + s * (r.wall_y_m - 4.0);
  p.gap_center_x_m = 4.0 + s * (r.gap_center_x_m - 4.0);
  p.door_center_y_m = 6.0 + s * (r.door_center_y_m - 6.0);
  p.name = "randomised";
  return p;
}

Map generalizationMap(uint64_t seed) {
  std::mt19937_64 rng(seed);
  RoomParams p = sampleGeneralizationRoom(rng);
  std::ostringstream name;
  name << "generalization-" << seed;
  p.name = name.str();
  return buildRoom(p);
}

Map transformMap(const Map& m, int symmetry, Vec2 c) {
  if (symmetry < 0 || symmetry > 7) throw std::invalid_argument("transformMap: symmetry must be in [0, 7]");
  const int k = symmetry % 4;
  const bool mirror = symmetry >= 4;
  static constexpr int kCos[4] = {1, 0, -1, 0}, kSin[4] = {0, 1, 0, -1};  // quarter turns, exactly
  const int ck = kCos[k], sk = kSin[k];
  auto point = [&](Vec2 p) {
    Vec2 d = p - c;
    if (mirror) d.x() = -d.x();
    return Vec2(c + Vec2{ck * d.x() - sk * d.y(), sk * d.x() + ck * d.y()});
  };
  auto heading = [&](double a) { return (mirror ? M_PI - a : a) + k * M_PI / 2; };
  auto corners = [&](std::array<double, 2> xs, std::array<double, 2> ys, std::array<double, 2>* xo,
                     std::array<double, 2>* yo) {
    const Vec2 a = point({xs[0], ys[0]}), b = point({xs[1], ys[1]});
    *xo = {std::min(a.x(), b.x()), std::max(a.x(), b.x())};
    *yo = {std::min(a.y(), b.y()), std::max(a.y(), b.y())};
  };
  Map out = m;
  if (symmetry == 0) return out;
  out.name = m.name + "-s" + std::to_string(symmetry);
  std::array<double, 2> bx, by;
  corners({m.bounds_min.x(), m.bounds_max.x()}, {m.bounds_min.y(), m.bounds_max.y()}, &bx, &by);
  out.bounds_min = {bx[0], by[0]};
  out.bounds_max = {bx[1], by[1]};
  for (Box& b : out.obstacles) {
    b.center = point(b.center);
    // A box is symmetric under a half turn: a mirror negates its yaw, a quarter turn swaps its sides.
    b.yaw_rad = wrapAngle(mirror ? -b.yaw_rad : b.yaw_rad);
    if (k % 2 == 1) std::swap(b.size.x(), b.size.y());
  }
  for (Gate& g : out.gates) g.from = point(g.from), g.to = point(g.to);
  out.goal.position = point(m.goal.position);
  corners(m.start.x, m.start.y, &out.start.x, &out.start.y);
  double y0 = heading(m.start.yaw[0]), y1 = heading(m.start.yaw[1]);
  if (y0 > y1) std::swap(y0, y1);
  const double shift = wrapAngle(y0) - y0;  // keep the range's start in [-pi, pi)
  out.start.yaw = {y0 + shift, y1 + shift};
  return out;
}

Map sampleVariedRoom(std::mt19937_64& rng, double s, double gap_w, double door_w) {
  RoomParams p = sampleRandomisedRoom(rng, s, gap_w, door_w);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (u(rng) >= s) return buildRoom(p);
  if (u(rng) < 1.0 / 3.0) {
    p.door_wall = DoorWall::kTop;
    const double lo = kOpeningMargin_m + 0.5 * door_w, hi = kRoomSize_m - kOpeningMargin_m - 0.5 * door_w;
    p.door_center_x_m = 4.0 + s * (std::uniform_real_distribution<double>(lo, hi)(rng) - 4.0);
  }
  const int symmetry = std::uniform_int_distribution<int>(0, 7)(rng);
  p.name = "varied";
  return transformMap(buildRoom(p), symmetry);
}

Map variedMap(uint64_t seed) {
  std::mt19937_64 rng(seed);
  Map m = sampleVariedRoom(rng, 1.0, 2.0, 1.0);
  std::ostringstream name;
  name << "varied-" << seed;
  m.name = name.str();
  return m;
}

}  // namespace fb
