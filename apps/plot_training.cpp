// plot_training: the validation curves and learner diagnostics of one or more train_leader runs in
// one figure (success on hard and on the curriculum's own validation set, mean Q, mean |TD|, the
// largest gradient norm and the loss per validation interval), with each run's curriculum phase
// changes marked, so a collapse can be read beside what the learner did before it.
#include <yaml-cpp/yaml.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "apps/cli.hpp"
#include "eval/figures.hpp"

namespace fs = std::filesystem;

namespace {

/// A numeric CSV file by column name.
using Columns = std::map<std::string, std::vector<double>>;

/// The text of a log, plain or gzip-compressed: `file`, else `file`.gz (committed logs are kept
/// compressed).
bool logExists(const fs::path& file) { return fs::exists(file) || fs::exists(file.string() + ".gz"); }

std::string readLog(const fs::path& file) {
  const fs::path path = fs::exists(file) || !fs::exists(file.string() + ".gz") ? file : fs::path(file.string() + ".gz");
  gzFile in = gzopen(path.c_str(), "rb");  // reads a plain file as it is
  if (in == nullptr) throw fb::cli::UsageError(file.string() + ": cannot read");
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(in, buf, sizeof buf)) > 0) text.append(buf, static_cast<size_t>(n));
  int err = Z_OK;
  gzerror(in, &err);  // a truncated stream ends without an error from gzread, but not here
  const bool failed = n < 0 || (err != Z_OK && err != Z_STREAM_END);
  gzclose(in);
  if (failed) throw fb::cli::UsageError(path.string() + ": corrupt compressed file");
  return text;
}

Columns readCsv(const fs::path& file) {
  std::istringstream in(readLog(file));
  std::string line;
  if (!std::getline(in, line)) throw fb::cli::UsageError(file.string() + ": empty");
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string n; std::getline(hs, n, ',');) names.push_back(n);
  Columns cols;
  for (int row = 2; std::getline(in, line); ++row) {
    std::stringstream ls(line);
    size_t k = 0;
    for (std::string cell; std::getline(ls, cell, ','); ++k) {
      if (k >= names.size()) throw fb::cli::UsageError(file.string() + ":" + std::to_string(row) + ": more cells than columns");
      size_t used = 0;
      double v = 0;
      try {
        v = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != cell.size() || cell.empty()) throw fb::cli::UsageError(file.string() + ":" + std::to_string(row) + ": '" + cell + "' is not a number");
      cols[names[k]].push_back(v);
    }
    if (k != names.size()) throw fb::cli::UsageError(file.string() + ":" + std::to_string(row) + ": fewer cells than columns");
  }
  return cols;
}

const std::vector<double>& column(const Columns& c, const std::string& name, const fs::path& file) {
  const auto it = c.find(name);
  if (it == c.end()) throw fb::cli::UsageError(file.string() + ": no column " + name);
  return it->second;
}

/// One run's files: DIR/{validation,diagnostics}.csv and DIR/settings.yaml, or a model's
/// X.validation.csv beside X.diagnostics.csv and X.settings.yaml.
struct RunFiles {
  fs::path validation, diagnostics, settings;
  std::string label;
};

RunFiles runFiles(const std::string& in) {
  RunFiles f;
  const fs::path p(in);
  const std::string suffix = ".validation.csv";
  if (fs::is_directory(p)) {
    f = {p / "validation.csv", p / "diagnostics.csv", p / "settings.yaml", p.filename().string()};
    if (f.label.empty()) f.label = p.parent_path().filename().string();
  } else if (in.size() > suffix.size() && in.compare(in.size() - suffix.size(), suffix.size(), suffix) == 0) {
    const std::string stem = in.substr(0, in.size() - suffix.size());
    f = {p, stem + ".diagnostics.csv", stem + ".settings.yaml", fs::path(stem).filename().string()};
  } else {
    throw fb::cli::UsageError(in + ": not a training folder or a *.validation.csv file");
  }
  if (!logExists(f.validation)) throw fb::cli::UsageError(f.validation.string() + ": no such file");
  return f;
}

/// The episodes at which the curriculum's phases change, from the run's settings (none without
/// a curriculum or settings).
std::vector<double> phaseChanges(const fs::path& settings) {
  if (!fs::exists(settings)) return {};
  try {
    const YAML::Node s = YAML::LoadFile(settings.string());
    if (!s["curriculum"] || s["curriculum"].as<std::string>() != "true") return {};
    const double n = s["episodes"].as<double>();
    return {n * s["phase1-end"].as<double>(), n * s["phase2-end"].as<double>()};
  } catch (const YAML::Exception& e) {
    throw fb::cli::UsageError(settings.string() + ": not a readable settings.yaml (" + e.what() + ")");
  }
}

struct Quantity {
  const char* column;
  const char* title;
  const char* y_label;
  bool percent;
  bool diagnostic;
};
const Quantity kQuantities[] = {
    {"hard_success", "validation success, hard", "success", true, false},
    {"generalization_success", "validation success, the curriculum's set", "success", true, false},
    {"q_mean", "mean Q of the sampled batches", "Q", false, true},
    {"td_abs_mean", "mean |TD error|", "|TD|", false, true},
    {"grad_norm_max", "largest gradient norm (before the clip)", "norm", false, true},
    {"loss_mean", "mean loss (weighted Huber)", "loss", false, true},
};

}  // namespace

int main(int argc, char** argv) {
  return fb::cli::run("plot_training", [&] {
    namespace po = fb::cli::po;
    std::vector<std::string> inputs, labels;
    std::string out, title;
    po::options_description desc("options");
    desc.add_options()("help", "this help")("out", po::value<std::string>(&out)->required(),
                                            "figure stem: writes STEM.png and STEM.svg")(
        "title", po::value<std::string>(&title)->default_value("training: validation and learner diagnostics"),
        "figure title")("label", po::value<std::vector<std::string>>(&labels)->composing(),
                        "a legend label per run, in order (default: the folder or model name)")(
        "run", po::value<std::vector<std::string>>(&inputs), "train_leader output folders or MODEL.validation.csv files");
    po::positional_options_description pos;
    pos.add("run", -1);
    fb::cli::parse(argc, argv, desc, "usage: plot_training --out STEM [--label NAME]... RUN_DIR_OR_VALIDATION_CSV...", &pos);
    if (inputs.empty()) throw fb::cli::UsageError("give at least one training folder or *.validation.csv");
    if (!labels.empty() && labels.size() != inputs.size())
      throw fb::cli::UsageError(std::to_string(labels.size()) + " labels for " + std::to_string(inputs.size()) + " runs");
    std::vector<fb::LinePanel> panels;
    bool any_diagnostics = false;
    for (const auto& q : kQuantities) panels.push_back({q.title, q.y_label, {}, q.percent});
    for (size_t i = 0; i < inputs.size(); ++i) {
      const RunFiles f = runFiles(inputs[i]);
      const Columns val = readCsv(f.validation);
      const bool has_diag = logExists(f.diagnostics);
      const Columns diag = has_diag ? readCsv(f.diagnostics) : Columns{};
      any_diagnostics = any_diagnostics || has_diag;
      const std::vector<double> marks = phaseChanges(f.settings);
      for (size_t k = 0; k < panels.size(); ++k) {
        const Quantity& q = kQuantities[k];
        fb::LineSeries s{labels.empty() ? f.label : labels[i], {}, {}, marks};
        if (!q.diagnostic) s.x = column(val, "episode", f.validation), s.y = column(val, q.column, f.validation);
        else if (has_diag) s.x = column(diag, "episode", f.diagnostics), s.y = column(diag, q.column, f.diagnostics);
        panels[k].series.push_back(std::move(s));
      }
    }
    if (!any_diagnostics) panels.resize(2);
    fb::writeLineFigure(panels, title, "training episode", out);
    std::cerr << "plot_training: " << inputs.size() << " runs, " << panels.size() << " panels; wrote " << out << ".{png,svg}\n";
    return 0;
  });
}
