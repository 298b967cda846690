// make_maps: writes seeded maps of a family (paper generalization rooms, varied layouts, or the
// scenario suite of SPEC section 8) or the fixed maps as YAML files, and describes any map by
// its difficulty descriptors (--describe).
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "apps/cli.hpp"
#include "world/descriptors.hpp"
#include "world/map_generator.hpp"
#include "world/clutter_generator.hpp"
#include "world/suite_generator.hpp"

namespace fs = std::filesystem;

namespace {

struct Args {
  int count = 0;
  int64_t seed = 1;
  double scale = 1.0;
  std::string out, fixed, family = "paper", layout, describe, csv;
};

Args parseArgs(int argc, char** argv) {
  namespace po = fb::cli::po;
  Args a;
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("count", po::value<int>(&a.count)->default_value(0), "number of maps to write")
      ("family", po::value<std::string>(&a.family)->default_value(a.family),
       "paper: generalization rooms (SPEC section 1); varied: also top-wall doors, rotated and mirrored rooms; "
       "suite: the scenario suite (SPEC section 8), with index.csv; clutter: dense clutter grown by a cellular "
       "automaton (docs/map-files.md#dense-clutter), with index.csv")
      ("layout", po::value<std::string>(&a.layout), "older name of --family (spec = paper, varied)")
      ("seed", po::value<int64_t>(&a.seed)->default_value(1), "seed of the first map; map i uses seed + i")
      ("fixed", po::value<std::string>(&a.fixed)->default_value(""), "also write fixed maps, e.g. easy,medium,hard")
      ("scale", po::value<double>(&a.scale)->default_value(1.0),
       "enlarge every map written this many times (rooms, obstacles, doors, gates; robot-sized things stay), in [0.25, 8]")
      ("out", po::value<std::string>(&a.out), "output folder (created if missing)")
      ("describe", po::value<std::string>(&a.describe), "print the difficulty descriptors of a map FILE or of every map in a DIR")
      ("csv", po::value<std::string>(&a.csv), "with --describe: also write them to this CSV file");
  fb::cli::parse(argc, argv, desc,
                 "usage: make_maps --count N [--seed S] [--family paper|varied|suite|clutter] [--fixed easy,medium,hard] [--scale K] --out DIR\n"
                 "       make_maps --describe FILE|DIR [--csv FILE]");
  if (!a.layout.empty()) a.family = a.layout == "spec" ? "paper" : a.layout;
  if (a.family != "paper" && a.family != "varied" && a.family != "suite" && a.family != "clutter")
    throw fb::cli::UsageError("--family must be paper, varied, suite or clutter (got '" + a.family + "')");
  if (a.seed < 0) throw fb::cli::UsageError("--seed must be non-negative");
  if (a.count < 0 || a.count > 1000000) throw fb::cli::UsageError("--count must be in [0, 1000000]");
  if (a.describe.empty() && a.out.empty()) throw fb::cli::UsageError("give --out DIR (or --describe PATH)");
  if (a.describe.empty() && a.count == 0 && a.fixed.empty())
    throw fb::cli::UsageError("nothing to write: give --count N or --fixed");
  if (!a.csv.empty() && a.describe.empty()) throw fb::cli::UsageError("--csv goes with --describe");
  if (!fb::validMapScale(a.scale)) throw fb::cli::UsageError("--scale must be in [0.25, 8]");
  return a;
}

std::string num(double v, int precision = 4) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(precision) << v;
  return os.str();
}

/// One CSV line of descriptors (descriptorNames() order, then the bin).
std::string descriptorCells(const fb::MapDescriptors& d) {
  std::ostringstream os;
  for (double m : d.metrics()) os << num(m) << ",";
  os << num(d.difficulty) << "," << fb::difficultyBin(d.difficulty) + 1;
  return os.str();
}

std::string descriptorHeader() {
  std::string h;
  for (const auto& n : fb::descriptorNames()) h += n + ",";
  return h + "difficulty_bin";
}

/// The maps of --describe: one file, or every *.yaml of a folder (sorted).
std::vector<fs::path> mapFiles(const std::string& spec) {
  if (!fs::exists(spec)) throw fb::MapError(spec + ": no such map file or folder");
  if (!fs::is_directory(spec)) return {spec};
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(spec))
    if (e.path().extension() == ".yaml" || e.path().extension() == ".yml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw fb::MapError(spec + ": no *.yaml map files in this folder");
  return files;
}

int describe(const Args& a) {
  const auto files = mapFiles(a.describe);
  std::vector<fb::Map> maps;
  for (const auto& f : files) maps.push_back(fb::loadMap(f));  // every file checked before output
  std::ostringstream csv;
  csv << "file,name," << descriptorHeader() << "\n";
  for (size_t i = 0; i < maps.size(); ++i) {
    const fb::MapDescriptors d = fb::describeMap(maps[i]);  // NoReferencePath: one line, exit 1
    csv << files[i].string() << "," << maps[i].name << "," << descriptorCells(d) << "\n";
    std::cout << files[i].string() << " (" << maps[i].name << ")\n";
    const auto m = d.metrics();
    for (size_t k = 0; k < m.size(); ++k)
      std::cout << "  " << std::left << std::setw(28) << fb::descriptorNames()[k] << num(m[k]) << "\n";
    std::cout << "  " << std::left << std::setw(28) << "difficulty" << num(d.difficulty) << " (bin "
              << fb::difficultyBinLabel(fb::difficultyBin(d.difficulty)) << " of " << fb::kDifficultyBins << ")\n";
  }
  if (!a.csv.empty()) fb::writeFileAtomically(a.csv, csv.str());
  return 0;
}

/// The map as written: enlarged by --scale, and refused when that leaves it infeasible.
fb::Map scaled(const Args& a, const fb::Map& m) {
  if (a.scale == 1.0) return m;
  fb::Map out = fb::scaleMap(m, a.scale);
  fb::ReferencePath path;
  const std::string why = fb::mapInfeasibility(out, &path);
  if (!why.empty()) throw std::runtime_error("--scale " + num(a.scale, 2) + " leaves a map infeasible: " + why);
  return out;
}

/// A suite room enlarged by --scale, its lengths in the index with it.
fb::SuiteRoom scaled(const Args& a, fb::SuiteRoom room) {
  room.map = scaled(a, room.map);
  fb::SuiteFeatures& f = room.features;
  f.width_m *= a.scale, f.height_m *= a.scale, f.door_m *= a.scale, f.narrowest_gap_m *= a.scale;
  return room;
}

/// Writes each row's map (`map_of(row)`) into --out and describes it as written (numbers rounded
/// by the YAML), so that the index matches what every command computes from the file; then
/// orders the rows by difficulty.
template <class Row, class MapOf>
void saveDescribed(const Args& a, std::vector<Row>& rows, MapOf map_of) {
  for (Row& r : rows) {
    fb::saveMap(map_of(r), fs::path(a.out) / r.file);
    r.d = fb::describeMap(fb::loadMap(fs::path(a.out) / r.file));
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& x, const Row& y) { return x.d.difficulty < y.d.difficulty; });
}

/// Writes the suite rooms and index.csv (every descriptor and feature, ordered by difficulty).
void writeSuite(const Args& a) {
  struct Row {
    std::string file;
    fb::SuiteRoom room;
    fb::MapDescriptors d;
  };
  std::vector<Row> rows;
  for (int i = 0; i < a.count; ++i) {  // every room first: a refused scale writes nothing
    const uint64_t s = static_cast<uint64_t>(a.seed) + static_cast<uint64_t>(i);
    fb::SuiteRoom room = scaled(a, fb::suiteRoom(s));
    rows.push_back({room.map.name + ".yaml", std::move(room), {}});
  }
  saveDescribed(a, rows, [](const Row& r) -> const fb::Map& { return r.room.map; });
  std::ostringstream csv;
  csv << "rank,file,name," << descriptorHeader()
      << ",width_m,height_m,inner_walls,tilted_walls,door_wall,door_m,narrowest_gap_m,boxes,start_room_boxes,start_heading,attempts\n";
  std::vector<fb::SuiteFeatures> features;
  for (size_t r = 0; r < rows.size(); ++r) {
    const fb::SuiteFeatures& f = rows[r].room.features;
    features.push_back(f);
    csv << r + 1 << "," << rows[r].file << "," << rows[r].room.map.name << "," << descriptorCells(rows[r].d) << ","
        << num(f.width_m, 3) << "," << num(f.height_m, 3) << "," << f.inner_walls << "," << f.tilted_walls << ","
        << f.door_wall << "," << num(f.door_m, 3) << "," << num(f.narrowest_gap_m, 3) << "," << f.boxes << ","
        << f.start_room_boxes << "," << f.start_heading << "," << f.attempts << "\n";
  }
  fb::writeFileAtomically(fs::path(a.out) / "index.csv", csv.str());
  std::cerr << "make_maps: suite features (share of " << rows.size() << " rooms):\n";
  for (const auto& [name, share] : fb::featureShares(features))
    std::cerr << "  " << std::left << std::setw(30) << name << num(100.0 * share, 1) << "%\n";
}

/// Writes the clutter worlds and index.csv (every descriptor and the draw, ordered by difficulty).
void writeClutter(const Args& a) {
  struct Row {
    std::string file;
    fb::Map map;
    fb::ClutterParams p;
    fb::MapDescriptors d;
  };
  std::vector<Row> rows;
  for (int i = 0; i < a.count; ++i) {  // every world first: a refused scale writes nothing
    const uint64_t s = static_cast<uint64_t>(a.seed) + static_cast<uint64_t>(i);
    fb::Map m = scaled(a, fb::clutterMap(s));
    rows.push_back({m.name + ".yaml", std::move(m), fb::drawClutterParams(s), {}});
  }
  saveDescribed(a, rows, [](const Row& r) -> const fb::Map& { return r.map; });
  std::ostringstream csv;
  csv << "rank,file,name," << descriptorHeader() << ",width_m,length_m,fill,smoothing,corridor_m,boxes\n";
  for (size_t r = 0; r < rows.size(); ++r) {
    const fb::ClutterParams& p = rows[r].p;
    csv << r + 1 << "," << rows[r].file << "," << rows[r].map.name << "," << descriptorCells(rows[r].d) << ","
        << num(p.width_m, 3) << "," << num(p.length_m, 3) << "," << num(p.fill, 3) << "," << p.smoothing << ","
        << num(p.corridor_m, 3) << "," << rows[r].map.obstacles.size() << "\n";
  }
  fb::writeFileAtomically(fs::path(a.out) / "index.csv", csv.str());
}

int write(const Args& a) {
  std::vector<std::string> fixed_names;
  std::stringstream ss(a.fixed);
  for (std::string n; std::getline(ss, n, ',');)
    if (!n.empty()) fixed_names.push_back(n), fb::fixedRoom(n);  // validates the name
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec || !fs::is_directory(a.out)) throw std::runtime_error(a.out + ": cannot create the output folder");
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::pair<std::string, fb::Map>> maps;  // file, map; every map first: a refused scale writes nothing
  for (const auto& n : fixed_names) {
    fb::Map m = scaled(a, fb::buildRoom(fb::fixedRoom(n)));
    maps.emplace_back(a.scale == 1.0 ? n : m.name, std::move(m));
  }
  for (int i = 0; a.family != "suite" && a.family != "clutter" && i < a.count; ++i) {
    const uint64_t s = static_cast<uint64_t>(a.seed) + static_cast<uint64_t>(i);
    fb::Map m = scaled(a, a.family == "varied" ? fb::variedMap(s) : fb::generalizationMap(s));
    maps.emplace_back(m.name, std::move(m));
  }
  if (a.family == "suite") writeSuite(a);
  if (a.family == "clutter") writeClutter(a);
  for (const auto& [file, m] : maps) fb::saveMap(m, fs::path(a.out) / (file + ".yaml"));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cerr << "make_maps: wrote " << a.count + fixed_names.size() << " maps to " << a.out << " in " << num(s, 2) << " s\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return fb::cli::run("make_maps", [&] {
    const Args a = parseArgs(argc, argv);
    return a.describe.empty() ? write(a) : describe(a);
  });
}
