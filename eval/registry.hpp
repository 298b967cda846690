#pragma once
// Controller name -> factory. A controller is named on the command line as NAME or
// NAME:key=value,key=value (e.g. ompl:planner=BITstar,time=0.5). Each entry declares its
// parameters with defaults, so unknown names and parameters are errors that list what exists, and
// the parameters in effect can be recorded with every run.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "world/controller.hpp"

namespace fb {

using Params = std::map<std::string, std::string>;

/// A controller as written on the command line.
struct ControllerSpec {
  std::string name;  ///< registry name, e.g. "ompl"
  Params params;     ///< as given
  std::string text;  ///< the original text, e.g. "ompl:follower_aware=1"
  std::vector<std::string> order;  ///< the k=v texts as written, in their order
  std::string preset;  ///< the preset it names (eval/presets.hpp), resolved; empty: a controller
};

/// Parses NAME[:k=v,k=v]. A value may hold `,`, `:` or `=` inside double quotes
/// (`dqn:model="runs/a,b/x.pt"`) or behind a backslash (`model=runs/a\,b/x.pt`); `\\` is one
/// backslash, `\"` one quote. A key given twice is an error naming it.
ControllerSpec parseControllerSpec(const std::string& text);
/// A controller's name in figures: a preset's text as written, a dqn's model by its file name,
/// not its path.
std::string figureLabel(const ControllerSpec& spec);
/// Splits a --controllers list: commas separate controllers, except that a k=v token without a
/// colon continues the parameters of the controller before it.
std::vector<ControllerSpec> parseControllerList(const std::string& list);

/// What factories may need beyond their parameters.
struct ControllerContext {
  std::filesystem::path model_path = "data/models/leader.pt";  ///< for learned controllers
};

struct ParamDoc {
  std::string default_value;
  std::string doc;
};

struct ControllerEntry {
  std::string name;
  std::string description;
  std::map<std::string, ParamDoc> params;  ///< every accepted parameter with its default
  /// Builds a controller from the complete parameter set (defaults filled in).
  std::function<std::unique_ptr<Controller>(const Params&, const ControllerContext&)> make;
};

class ControllerRegistry {
 public:
  /// Adds a controller; the follower shield's parameters (eval/shield_params.hpp) join its own,
  /// and its factory's leader is wrapped in the shield when shield=1.
  void add(ControllerEntry e);
  /// Throws std::invalid_argument naming the known controllers.
  const ControllerEntry& find(const std::string& name) const;
  /// Defaults overridden by the spec's parameters; throws for an unknown parameter (listing the
  /// known ones).
  Params effectiveParams(const ControllerSpec& spec) const;
  std::unique_ptr<Controller> create(const ControllerSpec& spec, const ControllerContext& ctx) const;
  std::vector<std::string> names() const;
  /// A help text listing controllers and parameters.
  std::string describe() const;

 private:
  std::vector<ControllerEntry> entries_;
};

/// dqn, apf and ompl. Adding a controller: write the class, add one entry here.
ControllerRegistry builtinControllers();

/// The model file a `dqn` controller loads: its `model` parameter, else the context's path.
std::filesystem::path dqnModelPath(const Params& p, const ControllerContext& ctx);

/// Typed parameter readers: throw std::invalid_argument("NAME: parameter KEY ...").
double paramDouble(const Params& p, const std::string& controller, const std::string& key, double lo, double hi);
int64_t paramInt(const Params& p, const std::string& controller, const std::string& key, int64_t lo, int64_t hi);
bool paramBool(const Params& p, const std::string& controller, const std::string& key);

}  // namespace fb
