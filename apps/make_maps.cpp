// make_maps: writes seeded generalization maps (SPEC section 1), or the fixed maps, as YAML files.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "apps/cli.hpp"
#include "world/map_generator.hpp"

int main(int argc, char** argv) {
  namespace po = fb::cli::po;
  return fb::cli::run("make_maps", [&] {
    int count = 0;
    int64_t seed = 1;
    std::string out, fixed, layout;
    po::options_description desc("Options");
    desc.add_options()("help,h", "show this help")
        ("count", po::value<int>(&count)->default_value(0), "number of generalization maps to write")
        ("layout", po::value<std::string>(&layout)->default_value("spec"),
         "spec: right-wall door (SPEC section 1); varied: also top-wall doors, rotated and mirrored rooms")
        ("seed", po::value<int64_t>(&seed)->default_value(1), "seed of the first map; map i uses seed + i")
        ("fixed", po::value<std::string>(&fixed)->default_value(""), "also write fixed maps, e.g. easy,medium,hard")
        ("out", po::value<std::string>(&out)->required(), "output folder (created if missing)");
    fb::cli::parse(argc, argv, desc,
                   "usage: make_maps --count N [--seed S] [--layout spec|varied] [--fixed easy,medium,hard] --out DIR");
    if (layout != "spec" && layout != "varied") throw fb::cli::UsageError("--layout must be spec or varied");
    if (seed < 0) throw fb::cli::UsageError("--seed must be non-negative");
    if (count < 0 || count > 1000000) throw fb::cli::UsageError("--count must be in [0, 1000000]");
    if (count == 0 && fixed.empty()) throw fb::cli::UsageError("nothing to write: give --count N or --fixed");
    std::vector<std::string> fixed_names;
    std::stringstream ss(fixed);
    for (std::string n; std::getline(ss, n, ',');)
      if (!n.empty()) fixed_names.push_back(n), fb::fixedRoom(n);  // validates the name
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec || !std::filesystem::is_directory(out))
      throw std::runtime_error(out + ": cannot create the output folder");
    for (const auto& n : fixed_names) fb::saveMap(fb::buildRoom(fb::fixedRoom(n)), std::filesystem::path(out) / (n + ".yaml"));
    for (int i = 0; i < count; ++i) {
      const uint64_t s = static_cast<uint64_t>(seed) + static_cast<uint64_t>(i);
      const fb::Map m = layout == "varied" ? fb::variedMap(s) : fb::generalizationMap(s);
      fb::saveMap(m, std::filesystem::path(out) / (m.name + ".yaml"));
    }
    std::cerr << "make_maps: wrote " << count + fixed_names.size() << " maps to " << out << "\n";
    return 0;
  });
}
