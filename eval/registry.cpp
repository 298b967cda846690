#include "eval/registry.hpp"

#include "eval/shield_params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fb {

namespace {

/// Where `ch` stands in `t` outside double quotes and not behind a backslash, from `from`.
size_t findBare(const std::string& t, char ch, size_t from = 0) {
  bool quoted = false;
  for (size_t i = from; i < t.size(); ++i) {
    if (t[i] == '\\') ++i;
    else if (t[i] == '"') quoted = !quoted;
    else if (!quoted && t[i] == ch) return i;
  }
  return std::string::npos;
}

/// `t` split at its bare `ch` (the pieces keep their quotes and escapes).
std::vector<std::string> splitBare(const std::string& t, char ch) {
  std::vector<std::string> out;
  size_t from = 0;
  for (size_t at; (at = findBare(t, ch, from)) != std::string::npos; from = at + 1) out.push_back(t.substr(from, at - from));
  out.push_back(t.substr(from));
  return out;
}

/// `t` without its quotes and escapes; throws for an open quote or a backslash at the end.
std::string unquote(const std::string& t, const std::string& whole) {
  std::string out;
  bool quoted = false;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] == '\\') {
      if (++i == t.size()) throw std::invalid_argument("a backslash ends '" + whole + "' (write \\\\ for one)");
      out += t[i];
    } else if (t[i] == '"') {
      quoted = !quoted;
    } else {
      out += t[i];
    }
  }
  if (quoted) throw std::invalid_argument("a quote is left open in '" + whole + "'");
  return out;
}

}  // namespace

ControllerSpec parseControllerSpec(const std::string& text) {
  ControllerSpec s;
  s.text = text;
  const auto colon = findBare(text, ':');
  s.name = unquote(text.substr(0, colon), text);
  if (s.name.empty()) throw std::invalid_argument("empty controller name in '" + text + "'");
  if (colon == std::string::npos) return s;
  for (const std::string& kv : splitBare(text.substr(colon + 1), ',')) {
    if (kv.empty()) continue;
    const auto eq = findBare(kv, '=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("controller parameter '" + kv + "' in '" + text + "' is not key=value");
    const std::string key = unquote(kv.substr(0, eq), text);
    if (s.params.count(key)) throw std::invalid_argument("controller parameter '" + key + "' is given twice in '" + text + "'");
    s.params[key] = unquote(kv.substr(eq + 1), text);
    s.order.push_back(kv);
  }
  return s;
}

std::string figureLabel(const ControllerSpec& spec) {
  if (!spec.preset.empty() || spec.name != "dqn" || !spec.params.count("model")) return spec.text;
  std::string rest;  // the other parameters, in the order given, so that two settings of one model stay apart
  for (const std::string& kv : spec.order)
    if (kv.rfind("model=", 0) != 0) rest += (rest.empty() ? ":" : ",") + kv;
  return "dqn " + std::filesystem::path(spec.params.at("model")).stem().string() + rest;
}

std::vector<ControllerSpec> parseControllerList(const std::string& list) {
  std::vector<std::string> items;
  for (const std::string& tok : splitBare(list, ',')) {
    if (tok.empty()) continue;
    if (findBare(tok, ':') == std::string::npos && findBare(tok, '=') != std::string::npos && !items.empty())
      items.back() += "," + tok;
    else
      items.push_back(tok);
  }
  if (items.empty()) throw std::invalid_argument("--controllers is empty");
  std::vector<ControllerSpec> out;
  for (const auto& i : items) out.push_back(parseControllerSpec(i));
  return out;
}

void ControllerRegistry::add(ControllerEntry e) {
  // Every leader can wear the follower shield: its parameters join the entry's, and the factory
  // wraps the leader when shield=1.
  for (const auto& [k, d] : shieldParamDocs())
    if (!e.params.emplace(k, d).second) throw std::logic_error("controller '" + e.name + "' declares the shield's parameter " + k);
  auto make = std::move(e.make);
  const std::string name = e.name;
  e.make = [make, name](const Params& p, const ControllerContext& ctx) { return withShield(make(p, ctx), p, name); };
  entries_.push_back(std::move(e));
}

std::vector<std::string> ControllerRegistry::names() const {
  std::vector<std::string> n;
  for (const auto& e : entries_) n.push_back(e.name);
  return n;
}

const ControllerEntry& ControllerRegistry::find(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return e;
  std::string known;
  for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown controller '" + name + "' (known: " + known + ")");
}

Params ControllerRegistry::effectiveParams(const ControllerSpec& spec) const {
  const ControllerEntry& e = find(spec.name);
  Params p;
  for (const auto& [k, d] : e.params) p[k] = d.default_value;
  for (const auto& [k, v] : spec.params) {
    if (!e.params.count(k)) {
      std::string known;
      for (const auto& [n, d] : e.params) known += (known.empty() ? "" : ", ") + n;
      throw std::invalid_argument("controller '" + spec.name + "' has no parameter '" + k + "' (known: " +
                                  (known.empty() ? "none" : known) + ")");
    }
    p[k] = v;
  }
  return p;
}

std::unique_ptr<Controller> ControllerRegistry::create(const ControllerSpec& spec, const ControllerContext& ctx) const {
  return find(spec.name).make(effectiveParams(spec), ctx);
}

std::string ControllerRegistry::describe() const {
  std::ostringstream os;
  const auto& shield = shieldParamDocs();
  for (const auto& e : entries_) {
    os << "  " << e.name << ": " << e.description << "\n";
    for (const auto& [k, d] : e.params)
      if (!shield.count(k)) os << "      " << k << "=" << d.default_value << "  " << d.doc << "\n";
  }
  os << "  every controller also takes the follower shield's parameters:\n";
  for (const auto& [k, d] : shield) os << "      " << k << "=" << d.default_value << "  " << d.doc << "\n";
  return os.str();
}

std::filesystem::path dqnModelPath(const Params& p, const ControllerContext& ctx) {
  const auto it = p.find("model");
  return it == p.end() || it->second.empty() ? ctx.model_path : std::filesystem::path(it->second);
}

double paramDouble(const Params& p, const std::string& c, const std::string& key, double lo, double hi) {
  const std::string& v = p.at(key);
  size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch (...) {
    used = 0;
  }
  if (used != v.size() || !std::isfinite(x) || x < lo || x > hi) {
    std::ostringstream os;
    os << c << ": parameter " << key << "=" << v << " must be a finite number in [" << lo << ", " << hi << "]";
    throw std::invalid_argument(os.str());
  }
  return x;
}

int64_t paramInt(const Params& p, const std::string& c, const std::string& key, int64_t lo, int64_t hi) {
  const std::string& v = p.at(key);
  size_t used = 0;
  long long x = 0;
  try {
    x = std::stoll(v, &used);
  } catch (...) {
    used = 0;
  }
  if (used != v.size() || x < lo || x > hi)
    throw std::invalid_argument(c + ": parameter " + key + "=" + v + " must be an integer in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

bool paramBool(const Params& p, const std::string& c, const std::string& key) {
  const std::string& v = p.at(key);
  if (v == "1" || v == "true") return true;
  if (v == "0" || v == "false") return false;
  throw std::invalid_argument(c + ": parameter " + key + "=" + v + " must be 0 or 1");
}

}  // namespace fb
