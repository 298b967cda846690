// plot_runs: success by difficulty bin of the leaders of several compare runs in one figure, for
// leaders evaluated separately on the same map set (the suite's planners take twenty minutes; a
// new leader should not need them rerun to be drawn beside them). Reads summary.json files.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "apps/cli.hpp"
#include "eval/figures.hpp"
#include "eval/registry.hpp"
#include "world/descriptors.hpp"
#include "world/formation.hpp"

namespace fs = std::filesystem;

namespace {

/// The success-by-bin curves of the runs of `maps` in one summary (every run with bins when
/// `maps` is empty; only the runs labelled in `only` when it is not empty), skipping labels
/// already drawn; a run whose label `names` holds is drawn under that name.
void addCurves(const fs::path& file, const std::string& maps, const std::set<std::string>& only,
               const std::map<std::string, std::string>& names, std::set<std::string>& seen,
               std::vector<fb::SuccessCurve>& curves) {
  const YAML::Node s = YAML::LoadFile(file.string());
  if (!s["runs"] || !s["runs"].IsSequence()) throw fb::cli::UsageError(file.string() + ": not a compare summary.json (no runs)");
  for (const auto& r : s["runs"]) {
    if (!maps.empty() && r["maps"].as<std::string>() != maps) continue;
    if (!only.empty() && !only.count(r["label"].as<std::string>())) continue;
    const std::string run = r["label"].as<std::string>();
    const auto named = names.find(run);
    const std::string label = named != names.end() ? named->second : fb::figureLabel(fb::parseControllerSpec(run));
    if (!r["by_difficulty"] || r["by_difficulty"].size() == 0 || !seen.insert(label).second) continue;
    fb::SuccessCurve c;
    c.label = label;
    for (const auto& b : r["by_difficulty"]) {
      c.x.push_back(b["bin"].as<int>());
      c.success.push_back(b["success_rate"].as<double>());
      c.lo.push_back(b["success_rate_ci95"][0].as<double>());
      c.hi.push_back(b["success_rate_ci95"][1].as<double>());
    }
    curves.push_back(std::move(c));
  }
}

/// --against followers: a point per run (x: its followers, 1 where the summary names none) on the
/// curve of its label, the curves in the order their labels first appear.
void addFollowerPoints(const fs::path& file, const std::string& maps, const std::set<std::string>& only,
                       const std::map<std::string, std::string>& names, std::vector<fb::SuccessCurve>& curves) {
  const YAML::Node s = YAML::LoadFile(file.string());
  if (!s["runs"] || !s["runs"].IsSequence()) throw fb::cli::UsageError(file.string() + ": not a compare summary.json (no runs)");
  for (const auto& r : s["runs"]) {
    if (!maps.empty() && r["maps"].as<std::string>() != maps) continue;
    const std::string run = r["label"].as<std::string>();
    if (!only.empty() && !only.count(run)) continue;
    const auto named = names.find(run);
    const std::string label = named != names.end() ? named->second : fb::figureLabel(fb::parseControllerSpec(run));
    auto c = std::find_if(curves.begin(), curves.end(), [&](const fb::SuccessCurve& x) { return x.label == label; });
    if (c == curves.end()) c = curves.insert(curves.end(), fb::SuccessCurve{label, {}, {}, {}, {}});
    const int n = r["followers"] ? r["followers"].as<int>() : 1;
    if (std::find(c->x.begin(), c->x.end(), n) != c->x.end())
      throw fb::cli::UsageError(file.string() + ": a second run of '" + run + "' with " + std::to_string(n) + " followers");
    size_t at = 0;  // kept in order of x
    while (at < c->x.size() && c->x[at] < n) ++at;
    c->x.insert(c->x.begin() + static_cast<std::ptrdiff_t>(at), n);
    c->success.insert(c->success.begin() + static_cast<std::ptrdiff_t>(at), r["success_rate"].as<double>());
    c->lo.insert(c->lo.begin() + static_cast<std::ptrdiff_t>(at), r["success_rate_ci95"][0].as<double>());
    c->hi.insert(c->hi.begin() + static_cast<std::ptrdiff_t>(at), r["success_rate_ci95"][1].as<double>());
  }
}

}  // namespace

int main(int argc, char** argv) {
  return fb::cli::run("plot_runs", [&] {
    namespace po = fb::cli::po;
    std::vector<std::string> inputs, only, name;
    std::string out, maps, title, against = "difficulty";
    po::options_description desc("options");
    desc.add_options()("help", "this help")("out", po::value<std::string>(&out)->required(),
                                            "figure stem: writes STEM.png and STEM.svg")(
        "maps", po::value<std::string>(&maps), "the map set whose runs to draw (default: every run with difficulty bins)")(
        "title", po::value<std::string>(&title), "figure title (default: success by map difficulty, or against the followers)")(
        "against", po::value<std::string>(&against)->default_value(against),
        "x axis: difficulty (each run's success by difficulty bin) or followers (each run's success at its number of followers)")(
        "only", po::value<std::vector<std::string>>(&only)->composing(),
        "draw only the run with this compare label (repeatable; a label may hold commas)")(
        "name", po::value<std::vector<std::string>>(&name)->composing(),
        "the legend's name for the --only label in the same place (repeatable: one per --only, or none)")(
        "summary", po::value<std::vector<std::string>>(&inputs), "compare output folders or summary.json files");
    po::positional_options_description pos;
    pos.add("summary", -1);
    fb::cli::parse(argc, argv, desc, "usage: plot_runs --out STEM [--maps suite] RUN_DIR_OR_SUMMARY...", &pos);
    if (inputs.empty()) throw fb::cli::UsageError("give at least one compare output folder or summary.json");
    if (against != "difficulty" && against != "followers") throw fb::cli::UsageError("--against must be difficulty or followers");
    const bool by_followers = against == "followers";
    if (title.empty()) title = by_followers ? "success against the number of followers" : "success by map difficulty";
    std::vector<fb::SuccessCurve> curves;
    std::set<std::string> seen;
    const std::set<std::string> wanted(only.begin(), only.end());
    if (!name.empty() && name.size() != only.size()) throw fb::cli::UsageError("give one --name per --only, or none");
    std::map<std::string, std::string> names;
    for (size_t i = 0; i < name.size(); ++i) names[only[i]] = name[i];
    for (const auto& in : inputs) {
      const fs::path file = fs::is_directory(in) ? fs::path(in) / "summary.json" : fs::path(in);
      if (!fs::exists(file)) throw fb::cli::UsageError(file.string() + ": no such file");
      try {
        if (by_followers) addFollowerPoints(file, maps, wanted, names, curves);
        else addCurves(file, maps, wanted, names, seen, curves);
      } catch (const YAML::Exception& e) {
        throw fb::cli::UsageError(file.string() + ": not a readable summary.json (" + e.what() + ")");
      }
    }
    if (!wanted.empty() && curves.size() < wanted.size()) throw fb::cli::UsageError("some --only labels are in no run given");
    if (curves.empty())
      throw fb::cli::UsageError(std::string(by_followers ? "no run" : "no run with difficulty bins") + (maps.empty() ? "" : " on " + maps));
    std::vector<std::pair<int, std::string>> ticks;
    if (by_followers) {
      for (int n = 1; n <= fb::kMaxFollowers; ++n) ticks.push_back({n, std::to_string(n)});
      fb::writeSuccessFigure(curves, {title, "followers in the formation", ticks}, out);
    } else {
      for (int b = 0; b < fb::kDifficultyBins; ++b) ticks.push_back({b + 1, fb::difficultyBinLabel(b)});
      fb::writeSuccessFigure(curves, {title, "difficulty bin (quintiles of the suite's difficulty index)", ticks}, out);
    }
    std::cerr << "plot_runs: " << curves.size() << " leaders; wrote " << out << ".{png,svg}\n";
    return 0;
  });
}
