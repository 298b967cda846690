#pragma once
// The follower shield's parameters, which every controller of the registry takes (the registry
// adds them to each entry): `NAME:shield=1,...` wears the shield of shield/follower_shield.hpp.
#include <map>
#include <memory>
#include <string>

#include "eval/registry.hpp"
#include "shield/follower_shield.hpp"

namespace fb {

/// Every shield parameter with its default and its meaning.
const std::map<std::string, ParamDoc>& shieldParamDocs();
/// The shield settings of a parameter set; throws std::invalid_argument naming `controller` for a
/// value out of range, or for a setting that would change nothing (it needs shield=1, or the
/// setting it modifies).
ShieldSettings shieldSettings(const Params& p, const std::string& controller);
/// `leader` behind the shield when the parameters say shield=1, else `leader` itself.
std::unique_ptr<Controller> withShield(std::unique_ptr<Controller> leader, const Params& p, const std::string& controller);

}  // namespace fb
