#include "world/map_generator.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fb {

Map buildRoom(const RoomParams& p) {
  const double t = kWallThickness_m, L = kRoomSize_m, h = 0.5 * t;
  const double gap_lo = p.gap_center_x_m - 0.5 * p.gap_width_m;
  const double gap_hi = p.gap_center_x_m + 0.5 * p.gap_width_m;
  const double door_lo = p.door_center_y_m - 0.5 * p.door_width_m;
  const double door_hi = p.door_center_y_m + 0.5 * p.door_width_m;
  if (!(gap_lo > 0.0 && gap_hi < L && p.gap_width_m > 0))
    throw std::invalid_argument("room: the gap does not fit in the inner wall");
  if (!(door_lo > p.wall_y_m + h && door_hi < L && p.door_width_m > 0))
    throw std::invalid_argument("room: the door must lie above the inner wall and below the top");
  if (!(p.wall_y_m > 1.0 && p.wall_y_m < L - 1.0))
    throw std::invalid_argument("room: the inner wall must lie between y = 1 and y = 7");

  Map m;
  m.name = p.name;
  m.bounds_min = {0.0, 0.0};
  m.bounds_max = {L + 1.5, L};
  auto box = [&](double x0, double y0, double x1, double y1) {
    m.obstacles.push_back({{0.5 * (x0 + x1), 0.5 * (y0 + y1)}, {x1 - x0, y1 - y0}, 0.0});
  };
  box(-t, -t, L + t, 0.0);             // bottom wall
  box(-t, L, L + t, L + t);            // top wall
  box(-t, 0.0, 0.0, L);                // left wall
  box(L, 0.0, L + t, door_lo);         // right wall below the door
  box(L, door_hi, L + t, L);           // right wall above the door
  box(0.0, p.wall_y_m - h, gap_lo, p.wall_y_m + h);  // inner wall, left of the gap
  box(gap_hi, p.wall_y_m - h, L, p.wall_y_m + h);    // inner wall, right of the gap
  m.gates.push_back({"gap", {gap_lo, p.wall_y_m}, {gap_hi, p.wall_y_m}, 10.0});
  m.gates.push_back({"door", {L, door_lo}, {L, door_hi}, 20.0});
  m.goal = {{L + kGoalBeyondDoor_m, p.door_center_y_m}, 0.3};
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

}  // namespace fb
