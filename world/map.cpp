#include "world/map.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

namespace fb {
namespace {

[[noreturn]] void fail(const std::string& source, const YAML::Node& node, const std::string& what) {
  std::ostringstream os;
  os << source;
  if (node.IsDefined() && node.Mark().line >= 0) os << ":" << node.Mark().line + 1;
  os << ": " << what;
  throw MapError(os.str());
}

YAML::Node require(const std::string& src, const YAML::Node& parent, const std::string& key,
                   const std::string& where) {
  if (!parent.IsMap()) fail(src, parent, where + " must be a mapping");
  YAML::Node n = parent[key];
  if (!n) fail(src, parent, "missing field '" + key + "' in " + where);
  return n;
}

double number(const std::string& src, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) fail(src, n, what + " must be a number");
  double v;
  if (!YAML::convert<double>::decode(n, v)) fail(src, n, what + " must be a number");
  if (!std::isfinite(v)) fail(src, n, what + " must be finite");
  return v;
}

Vec2 vec2(const std::string& src, const YAML::Node& n, const std::string& what) {
  if (!n.IsSequence() || n.size() != 2) fail(src, n, what + " must be a list of two numbers");
  return {number(src, n[0], what + "[0]"), number(src, n[1], what + "[1]")};
}

std::array<double, 2> range(const std::string& src, const YAML::Node& n, const std::string& what) {
  const Vec2 v = vec2(src, n, what);
  if (v[0] > v[1]) fail(src, n, what + " must be [low, high] with low <= high");
  return {v[0], v[1]};
}

bool inside(const Map& m, const Vec2& p) {
  return p.x() >= m.bounds_min.x() && p.x() <= m.bounds_max.x() && p.y() >= m.bounds_min.y() &&
         p.y() <= m.bounds_max.y();
}

double nearestObstacle(const Map& m, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const Box& b : m.obstacles) d = std::min(d, boxSignedDistance(b, p));
  return d;
}

std::string fmt(const Vec2& p) {
  std::ostringstream os;
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}

}  // namespace

namespace {
Map mapFromYaml(const YAML::Node& root, const std::string& src);
}  // namespace

Map parseMap(const std::string& text, const std::string& src) {
  // Any yaml-cpp error, while loading or while reading a node of an unexpected kind (a scalar
  // where a mapping belongs, say), becomes a MapError naming the file and the line.
  auto error = [&](const YAML::Exception& e, const char* what) {
    std::ostringstream os;
    os << src << ":" << e.mark.line + 1 << ": " << what << ": " << e.msg;
    return MapError(os.str());
  };
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw error(e, "malformed YAML");
  }
  try {
    return mapFromYaml(root, src);
  } catch (const YAML::Exception& e) {
    throw error(e, "malformed map");
  }
}

namespace {

void readBounds(const std::string& src, const YAML::Node& root, Map& m) {
  const YAML::Node bounds = require(src, root, "bounds", "the file");
  m.bounds_min = vec2(src, require(src, bounds, "min", "bounds"), "bounds.min");
  m.bounds_max = vec2(src, require(src, bounds, "max", "bounds"), "bounds.max");
  if (!(m.bounds_min.array() < m.bounds_max.array()).all())
    fail(src, bounds, "bounds.min must be below bounds.max in x and y");
}

void readObstacles(const std::string& src, const YAML::Node& root, Map& m) {
  const YAML::Node obstacles = require(src, root, "obstacles", "the file");
  if (!obstacles.IsSequence()) fail(src, obstacles, "obstacles must be a list");
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const YAML::Node o = obstacles[i];
    const std::string w = "obstacle " + std::to_string(i);
    Box b;
    b.center = vec2(src, require(src, o, "center", w), w + " center");
    b.size = vec2(src, require(src, o, "size", w), w + " size");
    b.yaw_rad = o["yaw"] ? number(src, o["yaw"], w + " yaw") : 0.0;
    if (b.size.x() <= 0 || b.size.y() <= 0) fail(src, o, w + " size must be positive");
    m.obstacles.push_back(b);
  }
}

/// The gates, in the order the leader must cross them; each within the bounds (read first).
void readGates(const std::string& src, const YAML::Node& root, Map& m) {
  const YAML::Node gates = require(src, root, "gates", "the file");
  if (!gates.IsSequence()) fail(src, gates, "gates must be a list");
  for (size_t i = 0; i < gates.size(); ++i) {
    const YAML::Node g = gates[i];
    const std::string w = "gate " + std::to_string(i);
    Gate gate;
    gate.name = g["name"] && g["name"].IsScalar() ? g["name"].as<std::string>() : w;
    gate.from = vec2(src, require(src, g, "from", w), w + " from");
    gate.to = vec2(src, require(src, g, "to", w), w + " to");
    gate.bonus = g["bonus"] ? number(src, g["bonus"], w + " bonus") : 0.0;
    if (!inside(m, gate.from) || !inside(m, gate.to)) fail(src, g, w + " lies outside the bounds");
    if ((gate.from - gate.to).norm() <= 0.0) fail(src, g, w + " has zero length");
    m.gates.push_back(gate);
  }
}

void readGoalAndStart(const std::string& src, const YAML::Node& root, Map& m) {
  const YAML::Node goal = require(src, root, "goal", "the file");
  m.goal.position = vec2(src, require(src, goal, "position", "goal"), "goal.position");
  m.goal.tolerance_m = number(src, require(src, goal, "tolerance", "goal"), "goal.tolerance");
  if (m.goal.tolerance_m <= 0) fail(src, goal, "goal.tolerance must be positive");

  const YAML::Node start = require(src, root, "start", "the file");
  const YAML::Node leader = require(src, start, "leader", "start");
  m.start.x = range(src, require(src, leader, "x", "start.leader"), "start.leader.x");
  m.start.y = range(src, require(src, leader, "y", "start.leader"), "start.leader.y");
  m.start.yaw = range(src, require(src, leader, "yaw", "start.leader"), "start.leader.yaw");
  const YAML::Node fmax = require(src, start, "follower_max_distance", "start");
  m.start.follower_max_distance_m = number(src, fmax, "start.follower_max_distance");
  if (m.start.follower_max_distance_m <= 0)
    fail(src, fmax, "start.follower_max_distance must be positive");
}

Map mapFromYaml(const YAML::Node& root, const std::string& src) {
  if (!root.IsMap()) throw MapError(src + ": not a map file (expected a YAML mapping)");
  const YAML::Node tag = require(src, root, "format", "the file");
  if (!tag.IsScalar() || tag.as<std::string>() != kMapFormat)
    fail(src, tag, std::string("wrong format tag (expected '") + kMapFormat + "')");

  Map m;
  const YAML::Node name = require(src, root, "name", "the file");
  if (!name.IsScalar()) fail(src, name, "name must be a string");
  m.name = name.as<std::string>();
  readBounds(src, root, m);
  readObstacles(src, root, m);
  readGates(src, root, m);
  readGoalAndStart(src, root, m);

  // Semantic checks, reported at the line of the block they concern.
  std::string section;
  const std::string problem = findMapProblem(m, &section);
  if (!problem.empty()) fail(src, root[section], problem);
  return m;
}

}  // namespace

std::string findMapProblem(const Map& m, std::string* section) {
  auto at = [&](const char* where, std::string what) {
    if (section) *section = where;
    return what;
  };
  if (!(m.bounds_min.array() < m.bounds_max.array()).all())
    return at("bounds", "bounds.min must be below bounds.max in x and y");
  for (size_t i = 0; i < m.obstacles.size(); ++i) {
    const Box& b = m.obstacles[i];
    if (!b.center.allFinite() || !b.size.allFinite() || !std::isfinite(b.yaw_rad) ||
        b.size.minCoeff() <= 0)
      return at("obstacles", "obstacle " + std::to_string(i) + " has a non-finite or non-positive size");
  }
  for (const Gate& g : m.gates)
    if (!inside(m, g.from) || !inside(m, g.to))
      return at("gates", "gate '" + g.name + "' lies outside the bounds");
  if (!std::isfinite(m.goal.tolerance_m) || m.goal.tolerance_m <= 0)
    return at("goal", "goal.tolerance must be positive");
  if (!inside(m, m.goal.position)) return at("goal", "goal " + fmt(m.goal.position) + " lies outside the bounds");
  if (nearestObstacle(m, m.goal.position) <= 0)
    return at("goal", "goal " + fmt(m.goal.position) + " lies inside an obstacle");
  const StartRegion& s = m.start;
  const Vec2 lo{s.x[0], s.y[0]}, hi{s.x[1], s.y[1]};
  if (!inside(m, lo) || !inside(m, hi)) return at("start", "start region lies outside the bounds");
  const Vec2 centre = 0.5 * (lo + hi);
  if (nearestObstacle(m, centre) <= 0)
    return at("start", "start region lies inside an obstacle (its centre " + fmt(centre) + " is blocked)");
  if (!std::isfinite(s.follower_max_distance_m) || s.follower_max_distance_m <= 0)
    return at("start", "start.follower_max_distance must be positive");
  return {};
}

void validateMap(const Map& m, const std::string& src) {
  const std::string problem = findMapProblem(m, nullptr);
  if (!problem.empty()) throw MapError(src + ": " + problem);
}

Map loadMap(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw MapError(path.string() + ": cannot open map file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseMap(ss.str(), path.string());
}

std::string mapToYaml(const Map& m) {
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  auto v2 = [&](const Vec2& v) { out << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << YAML::EndSeq; };
  auto r2 = [&](const std::array<double, 2>& r) {
    out << YAML::Flow << YAML::BeginSeq << r[0] << r[1] << YAML::EndSeq;
  };
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kMapFormat;
  out << YAML::Key << "name" << YAML::Value << m.name;
  out << YAML::Key << "bounds" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "min" << YAML::Value; v2(m.bounds_min);
  out << YAML::Key << "max" << YAML::Value; v2(m.bounds_max);
  out << YAML::EndMap;
  out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const Box& b : m.obstacles) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "center" << YAML::Value; v2(b.center);
    out << YAML::Key << "size" << YAML::Value; v2(b.size);
    out << YAML::Key << "yaw" << YAML::Value << b.yaw_rad;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "gates" << YAML::Value << YAML::BeginSeq;
  for (const Gate& g : m.gates) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << g.name;
    out << YAML::Key << "from" << YAML::Value; v2(g.from);
    out << YAML::Key << "to" << YAML::Value; v2(g.to);
    out << YAML::Key << "bonus" << YAML::Value << g.bonus;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "goal" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "position" << YAML::Value; v2(m.goal.position);
  out << YAML::Key << "tolerance" << YAML::Value << m.goal.tolerance_m;
  out << YAML::EndMap;
  out << YAML::Key << "start" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "leader" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "x" << YAML::Value; r2(m.start.x);
  out << YAML::Key << "y" << YAML::Value; r2(m.start.y);
  out << YAML::Key << "yaw" << YAML::Value; r2(m.start.yaw);
  out << YAML::EndMap;
  out << YAML::Key << "follower_max_distance" << YAML::Value << m.start.follower_max_distance_m;
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

namespace {
/// Writes all of `text` to a new file `tmp` and flushes it to the disk; false on any failure.
bool writeSynced(const std::filesystem::path& tmp, const std::string& text) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<size_t>(n);
  }
  const bool ok = done == text.size() && ::fsync(fd) == 0;
  return ::close(fd) == 0 && ok;
}

/// Flushes a folder's entries (a rename into it) to the disk.
void syncFolder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}
}  // namespace

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  if (!writeSynced(tmp, text)) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": cannot write (is the folder writable, the disk not full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": cannot rename into place: " + ec.message());
  }
  syncFolder(path.parent_path());
}

void saveMap(const Map& m, const std::filesystem::path& path) { writeFileAtomically(path, mapToYaml(m)); }

}  // namespace fb
