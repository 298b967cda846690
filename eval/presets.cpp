#include "eval/presets.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

namespace fb {
namespace {

std::invalid_argument bad(const std::filesystem::path& file, const std::string& why) {
  std::string line = file.string() + ": " + why;
  std::replace(line.begin(), line.end(), '\n', ' ');
  return std::invalid_argument(line);
}

bool isPath(const std::string& name) {
  return name.find('/') != std::string::npos || std::filesystem::path(name).extension() == ".yaml";
}

std::string scalar(const YAML::Node& n, const std::filesystem::path& file, const std::string& key) {
  if (!n || !n.IsScalar()) throw bad(file, "'" + key + "' must be a single value");
  return n.as<std::string>();
}

}  // namespace

Preset loadPreset(const std::filesystem::path& file, const ControllerRegistry& registry) {
  YAML::Node y;
  try {
    y = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw bad(file, "cannot read the preset file");
  } catch (const YAML::Exception& e) {
    throw bad(file, "malformed preset: " + e.msg);
  }
  if (!y.IsMap()) throw bad(file, "a preset is a map of description, controller and settings");
  for (const auto& kv : y) {
    const std::string k = kv.first.as<std::string>();
    if (k != "description" && k != "controller" && k != "settings")
      throw bad(file, "unknown key '" + k + "' (known: controller, description, settings)");
  }
  Preset p;
  p.name = file.stem().string();
  p.description = scalar(y["description"], file, "description");
  p.controller = scalar(y["controller"], file, "controller");
  const ControllerEntry* entry = nullptr;
  try {
    entry = &registry.find(p.controller);
  } catch (const std::invalid_argument& e) {
    throw bad(file, e.what());
  }
  const YAML::Node s = y["settings"];
  if (s && !s.IsNull()) {
    if (!s.IsMap()) throw bad(file, "'settings' must be a map of key: value");
    for (const auto& kv : s) {
      const std::string k = kv.first.as<std::string>();
      if (!entry->params.count(k)) throw bad(file, "controller '" + p.controller + "' has no parameter '" + k + "'");
      if (p.settings.count(k)) throw bad(file, "setting '" + k + "' is given twice");
      p.settings[k] = scalar(kv.second, file, k);
    }
  }
  return p;
}

std::vector<Preset> listPresets(const std::filesystem::path& dir, const ControllerRegistry& registry) {
  std::vector<Preset> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".yaml") out.push_back(loadPreset(e.path(), registry));
  std::sort(out.begin(), out.end(), [](const Preset& a, const Preset& b) { return a.name < b.name; });
  return out;
}

ControllerSpec resolvePreset(const ControllerSpec& spec, const ControllerRegistry& registry,
                             const std::filesystem::path& presets_dir, const std::filesystem::path& root) {
  const auto names = registry.names();
  if (std::find(names.begin(), names.end(), spec.name) != names.end()) return spec;
  const std::filesystem::path file = isPath(spec.name) ? std::filesystem::path(spec.name) : presets_dir / (spec.name + ".yaml");
  if (!isPath(spec.name) && !std::filesystem::exists(file)) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    for (const auto& p : listPresets(presets_dir, registry)) known += ", " + p.name;
    throw std::invalid_argument("unknown controller or preset '" + spec.name + "' (known: " + known + ")");
  }
  const Preset p = loadPreset(file, registry);
  ControllerSpec out = spec;
  out.name = p.controller;
  out.preset = p.name;
  out.params = p.settings;
  if (out.params.count("model") && !out.params["model"].empty() && std::filesystem::path(out.params["model"]).is_relative())
    out.params["model"] = (root / out.params["model"]).lexically_normal().string();
  for (const auto& [k, v] : spec.params) out.params[k] = v;  // the overrides (checked with the rest by effectiveParams)
  return out;
}

std::string listControllers(const ControllerRegistry& registry, const std::filesystem::path& presets_dir) {
  std::ostringstream os;
  os << "controllers (NAME or NAME:key=value,...; every parameter: --help):\n";
  for (const auto& n : registry.names()) os << "  " << n << "  " << registry.find(n).description << "\n";
  os << "presets (" << presets_dir.string() << "; overrides as for a controller, e.g. shipped:model=FILE):\n";
  for (const auto& p : listPresets(presets_dir, registry)) os << "  " << p.name << "  " << p.description << " (" << p.controller << ")\n";
  return os.str();
}

}  // namespace fb
