#pragma once
// Named presets: a leader as it is meant to run, in a small YAML file under data/controllers/
// (or anywhere, named by its path):
//
//   description: the shipped leader as it is meant to run
//   controller: dqn
//   settings:
//     model: data/models/leader.pt
//     shield: 1
//
// `--controllers NAME` finds data/controllers/NAME.yaml; `NAME:key=value` overrides a setting as
// for any controller; runs are labelled by the text as written (the preset's name). A relative
// model path in a preset is taken from the repository root, so a preset works from any folder.
#include <filesystem>
#include <string>
#include <vector>

#include "eval/registry.hpp"

namespace fb {

struct Preset {
  std::string name;         ///< the file's stem
  std::string description;  ///< one line
  std::string controller;   ///< a registered controller
  Params settings;          ///< checked against the controller's parameters
};

/// Reads and checks a preset file: YAML, only the keys description, controller and settings, a
/// known controller, settings that are its parameters, given once each, as scalars. Throws
/// std::invalid_argument naming the file and the problem, in one line.
Preset loadPreset(const std::filesystem::path& file, const ControllerRegistry& registry);
/// The presets of a folder (data/controllers), by name.
std::vector<Preset> listPresets(const std::filesystem::path& dir, const ControllerRegistry& registry);
/// `spec` with a preset resolved: the preset's controller, its settings under the spec's own
/// parameters (a relative model path of the preset taken from `root`), the text kept as the
/// label. A spec naming a controller is returned unchanged. Throws std::invalid_argument for a
/// name that is neither a controller nor a preset, listing both; the overrides are checked with
/// every other parameter by ControllerRegistry::effectiveParams.
ControllerSpec resolvePreset(const ControllerSpec& spec, const ControllerRegistry& registry,
                             const std::filesystem::path& presets_dir, const std::filesystem::path& root);
/// Every controller and preset with its one-line description (`compare --list-controllers`).
std::string listControllers(const ControllerRegistry& registry, const std::filesystem::path& presets_dir);

}  // namespace fb
