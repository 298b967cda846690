#include "eval/report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace fb {

std::string jsonString(const std::string& s) {
  std::ostringstream os;
  os << '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': os << "\\\""; break;
      case '\\': os << "\\\\"; break;
      case '\n': os << "\\n"; break;
      case '\t': os << "\\t"; break;
      default:
        if (c < 0x20) os << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
        else os << c;
    }
  }
  os << '"';
  return os.str();
}

namespace {

std::string num(double v, int precision = 6) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os << std::setprecision(precision) << v;
  return os.str();
}

std::string pct(double v) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << 100.0 * v;
  return os.str();
}

std::string pm(const MeanStd& m, int prec) {
  if (m.n == 0) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << m.mean << " +- " << m.std;
  return os.str();
}

}  // namespace

std::string mapsCell(const RunSummary& r) {
  if (r.conditions == "nominal") return r.maps + " (" + std::to_string(r.delay) + ")";
  return r.maps + " (" + r.conditions + (r.fixed_delay ? ", " + std::to_string(r.delay) : std::string()) + ")";
}

std::string formatTable(const std::vector<RunSummary>& runs) {
  std::ostringstream os;
  auto row = [&](const std::vector<std::string>& cells, const std::vector<int>& widths) {
    for (size_t i = 0; i < cells.size(); ++i) os << std::left << std::setw(widths[i]) << cells[i];
    os << "\n";
  };
  std::vector<int> w{26, 24, 22, 14, 20, 11, 15, 16, 12, 10};
  for (const auto& r : runs) {  // long labels (model paths) and map paths widen their columns
    w[0] = std::max<int>(w[0], r.label.size() + 2);
    w[1] = std::max<int>(w[1], mapsCell(r).size() + 2);
  }
  row({"Controller", "Maps (delay)", "Success % [95% CI]", "Collisions %", "leader/follow/pair", "Timeout %",
       "Avg Time (s)", "Final Dist (m)", "Decide (us)", "Shield %"}, w);
  for (const auto& r : runs) {
    const double coll = r.rate(1) + r.rate(2) + r.rate(3);
    std::ostringstream ci, split, us;
    ci << pct(r.rate(0)) << " [" << pct(r.intervals[0].lo) << "," << pct(r.intervals[0].hi) << "]";
    split << pct(r.rate(1)) << "/" << pct(r.rate(2)) << "/" << pct(r.rate(3));
    us << std::fixed << std::setprecision(0) << r.decision_us.mean;
    const std::string shield = r.shielded ? pct(r.interventionRate()) : "-";  // share of decisions the shield changed
    row({r.label, mapsCell(r), ci.str(), pct(coll), split.str(), pct(r.rate(4)), pm(r.time_s, 1),
         pm(r.final_dist_m, 2), us.str(), shield}, w);
  }
  return os.str();
}

namespace {

/// A run's controller, parameters, model and what it ran on (the start of its summary object).
void runIdentityJson(std::ostream& os, const RunSummary& r) {
  os << "{\"controller\": " << jsonString(r.controller) << ", \"label\": " << jsonString(r.label) << ", \"params\": {";
  bool first = true;
  for (const auto& [k, v] : r.params) os << (first ? "" : ", ") << jsonString(k) << ": " << jsonString(v), first = false;
  os << "}, \"model\": ";
  if (r.learned) os << "{\"path\": " << jsonString(r.model) << ", \"hash\": " << jsonString(r.model_hash) << "}";
  else os << "null";
  os << ", \"ablation\": ";
  if (r.learned) {
    os << "[";
    for (size_t k = 0; k < r.ablations.size(); ++k) os << (k ? ", " : "") << jsonString(r.ablations[k]);
    os << "]";
  } else {
    os << "null";
  }
  os << ",\n   \"maps\": " << jsonString(r.maps) << ", \"episodes\": " << r.episodes << ", \"seed\": " << r.seed
     << ", \"delay\": " << r.delay << ", \"leader_only\": " << (r.leader_only ? "true" : "false")
     << ", \"conditions\": " << jsonString(r.conditions) << ", \"delay_drawn\": " << (r.fixed_delay ? "false" : "true");
  if (r.formation.several())
    os << ", \"followers\": " << r.formation.followers << ", \"formation\": " << jsonString(formationName(r.formation.shape));
}

/// With several followers: each follower's means, and which robots collided with what.
void followersJson(std::ostream& os, const RunSummary& r) {
  if (!r.formation.several()) return;
  os << ",\n   \"per_follower\": [";
  for (size_t k = 0; k < r.followers.size(); ++k) {
    const FollowerRecord& f = r.followers[k];
    os << (k ? ", " : "") << "{\"follower\": " << k + 1 << ", \"min_clearance_mean_m\": " << num(f.min_clear_m)
       << ", \"buffer_time_mean_s\": " << num(f.buffer_s) << ", \"formation_error_mean_m\": " << num(f.formation_err_mean_m)
       << ", \"formation_error_max_mean_m\": " << num(f.formation_err_max_m) << ", \"path_mean_m\": " << num(f.path_m) << "}";
  }
  os << "],\n   \"collisions\": {";
  for (size_t k = 0; k < r.collisions.size(); ++k)
    os << (k ? ", " : "") << jsonString(r.collisions[k].first) << ": " << r.collisions[k].second;
  os << "}";
}

/// The outcome rates with their 95% intervals, then the episode metrics' means.
void runMetricsJson(std::ostream& os, const RunSummary& r) {
  const char* names[5] = {"success_rate", "leader_collision_rate", "follower_collision_rate", "pair_collision_rate", "timeout_rate"};
  for (int k = 0; k < 5; ++k) {
    os << ",\n   \"" << names[k] << "\": " << num(r.rate(k)) << ", \"" << names[k] << "_ci95\": [" << num(r.intervals[k].lo)
       << ", " << num(r.intervals[k].hi) << "]";
  }
  os << ",\n   \"collision_rate\": " << num(r.rate(1) + r.rate(2) + r.rate(3));
  os << ",\n  ";
  os << " \"time_mean_s\": " << num(r.time_s.mean) << ", \"time_std_s\": " << num(r.time_s.std);
  os << ", \"final_dist_mean_m\": " << num(r.final_dist_m.mean) << ", \"final_dist_std_m\": " << num(r.final_dist_m.std);
  os << ",\n   \"formation_error_mean_m\": " << num(r.formation_err_m.mean) << ", \"formation_error_std_m\": " << num(r.formation_err_m.std);
  os << ", \"formation_error_max_mean_m\": " << num(r.formation_err_max_m.mean);
  os << ",\n   \"leader_path_mean_m\": " << num(r.leader_path_m.mean) << ", \"follower_path_mean_m\": " << num(r.follower_path_m.mean);
  os << ", \"leader_min_clearance_mean_m\": " << num(r.leader_min_clear_m.mean)
     << ", \"follower_min_clearance_mean_m\": " << num(r.follower_min_clear_m.mean);
  os << ",\n   \"follower_buffer_time_mean_s\": " << num(r.follower_buffer_s.mean);
  os << ", \"decision_time_mean_us\": " << num(r.decision_us.mean) << ", \"decision_time_std_us\": " << num(r.decision_us.std)
     << ", \"decision_time_max_us\": " << num(r.decision_us_max);
  os << ", \"planning_time_mean_s\": " << num(r.planning_s.mean);
  os << ",\n   \"shielded_decisions\": " << r.shielded << ", \"interventions\": " << r.interventions
     << ", \"intervention_rate\": " << (r.shielded ? num(r.interventionRate()) : std::string("null"));
}

/// The score, success per difficulty bin, the failure counts and the command (the object's end).
void runBreakdownJson(std::ostream& os, const RunSummary& r) {
  os << ",\n   \"score_mean\": " << num(r.score_mean) << ", \"by_difficulty\": [";
  for (size_t k = 0; k < r.by_difficulty.size(); ++k) {
    const DifficultyBinStats& b = r.by_difficulty[k];
    os << (k ? ", " : "") << "{\"bin\": " << b.bin + 1 << ", \"label\": " << jsonString(difficultyBinLabel(b.bin))
       << ", \"episodes\": " << b.episodes << ", \"success_rate\": " << num(double(b.successes) / b.episodes)
       << ", \"success_rate_ci95\": [" << num(b.interval.lo) << ", " << num(b.interval.hi) << "]}";
  }
  os << "]";
  os << ",\n   \"failures\": {";
  for (size_t k = 0; k < r.failures.size(); ++k)
    os << (k ? ", " : "") << jsonString(r.failures[k].first) << ": " << r.failures[k].second;
  os << "},\n   \"command\": " << jsonString(r.command) << "}";
}

/// One paired comparison: the counts of who succeeded, McNemar's p, and both-succeeded metrics.
void pairedJson(std::ostream& os, const PairedRecord& p, const std::vector<RunSummary>& runs) {
  const RunSummary &a = runs.at(p.a), &b = runs.at(p.b);
  os << "{\"a\": " << jsonString(a.label) << ", \"b\": " << jsonString(b.label)
     << ", \"maps\": " << jsonString(a.maps) << ", \"delay\": " << a.delay << ", \"episodes\": "
     << (p.result.a_only + p.result.b_only + p.result.both + p.result.neither) << ", \"a_only\": " << p.result.a_only
     << ", \"b_only\": " << p.result.b_only << ", \"both\": " << p.result.both << ", \"neither\": " << p.result.neither
     << ", \"mcnemar_p\": " << num(p.result.p_value) << ", \"both_follower_min_clearance_m\": ["
     << num(p.result.both_follower_clear_a_m) << ", " << num(p.result.both_follower_clear_b_m)
     << "], \"both_formation_error_m\": [" << num(p.result.both_formation_err_a_m) << ", "
     << num(p.result.both_formation_err_b_m) << "]}";
}

}  // namespace

std::string summaryJson(const std::vector<RunSummary>& runs, const std::vector<PairedRecord>& paired) {
  std::ostringstream os;
  os << "{\"format\": " << jsonString(kSummaryFormat) << ",\n \"runs\": [";
  for (size_t i = 0; i < runs.size(); ++i) {
    os << (i ? ",\n  " : "\n  ");
    runIdentityJson(os, runs[i]);
    runMetricsJson(os, runs[i]);
    followersJson(os, runs[i]);
    runBreakdownJson(os, runs[i]);
  }
  os << "\n ],\n \"paired\": [";
  for (size_t i = 0; i < paired.size(); ++i) {
    os << (i ? ",\n  " : "\n  ");
    pairedJson(os, paired[i], runs);
  }
  os << (paired.empty() ? "]}\n" : "\n ]}\n");
  return os.str();
}

std::string episodesCsv(const std::vector<RunSummary>& runs, const std::vector<std::vector<EpisodeResult>>& results) {
  std::ostringstream os;
  os << "controller,label,maps,delay,episode,seed,map,outcome,failure,decisions,time_s,final_dist_m,leader_path_m,"
        "follower_path_m,formation_err_mean_m,formation_err_max_m,leader_min_clear_m,follower_min_clear_m,"
        "follower_buffer_s,decision_us_mean,decision_us_max,planning_s,plans";
  for (const auto& n : descriptorNames()) os << "," << n;
  os << ",difficulty_bin,score,shielded,interventions";
  bool drawn = false;  // conditions other than nominal: the follower each episode drew
  for (const auto& res : results)
    for (const auto& e : res) drawn = drawn || e.true_follower.has_value();
  if (drawn) os << ",true_delay,true_kv_p,true_kv_d,true_kw_p,true_kw_d,true_v_max_mps,true_w_max_radps";
  size_t several = 0;  // with several followers: the collision's robots, and each follower's columns
  for (const auto& res : results)
    for (const auto& e : res) several = std::max(several, e.followers.size());
  if (several) os << ",collision";
  for (size_t k = 1; k <= several; ++k)
    os << ",f" << k << "_min_clear_m,f" << k << "_buffer_s,f" << k << "_formation_err_mean_m,f" << k
       << "_formation_err_max_m,f" << k << "_path_m";
  os << "\n";
  auto quote = [](const std::string& s) {
    if (s.find_first_of(",\"") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  for (size_t i = 0; i < runs.size(); ++i) {
    for (const auto& e : results[i]) {
      os << runs[i].controller << "," << quote(runs[i].label) << "," << quote(runs[i].maps) << "," << runs[i].delay << ","
         << e.index << "," << e.seed << "," << quote(e.map_name) << "," << outcomeName(e.outcome) << "," << e.failure << ","
         << e.decisions << "," << num(e.time_s) << "," << num(e.final_dist_m) << "," << num(e.leader_path_m) << ","
         << num(e.follower_path_m) << "," << num(e.formation_err_mean_m) << "," << num(e.formation_err_max_m) << ","
         << num(e.leader_min_clear_m) << "," << num(e.follower_min_clear_m) << "," << num(e.follower_buffer_s) << ","
         << num(e.decision_us_mean) << "," << num(e.decision_us_max) << "," << num(e.planning_s) << "," << e.plans;
      if (e.map_descriptors) {
        for (double m : e.map_descriptors->metrics()) os << "," << num(m);
        os << "," << num(e.map_descriptors->difficulty) << "," << difficultyBin(e.map_descriptors->difficulty) + 1 << ","
           << num(e.score);
      } else {
        os << std::string(descriptorNames().size() + 2, ',');  // not described: empty cells
      }
      os << "," << e.shielded << "," << e.interventions;
      if (drawn && e.true_follower) {
        const FollowerSettings& f = *e.true_follower;
        os << "," << f.delay_decisions << "," << num(f.kv_p) << "," << num(f.kv_d) << "," << num(f.kw_p) << ","
           << num(f.kw_d) << "," << num(f.v_max_mps) << "," << num(f.w_max_radps);
      } else if (drawn) {
        os << ",,,,,,,";
      }
      if (several) os << "," << e.collision;
      for (size_t k = 0; k < several; ++k) {
        if (k >= e.followers.size()) {
          os << ",,,,,";
          continue;
        }
        const FollowerRecord& f = e.followers[k];
        os << "," << num(f.min_clear_m) << "," << num(f.buffer_s) << "," << num(f.formation_err_mean_m) << ","
           << num(f.formation_err_max_m) << "," << num(f.path_m);
      }
      os << "\n";
    }
  }
  return os.str();
}

PairedComparison pairedComparison(const std::vector<EpisodeResult>& a, const std::vector<EpisodeResult>& b) {
  PairedComparison p;
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i) {
    const bool sa = a[i].outcome == Outcome::kSuccess, sb = b[i].outcome == Outcome::kSuccess;
    if (sa && sb) {
      ++p.both;
      p.both_follower_clear_a_m += a[i].follower_min_clear_m, p.both_follower_clear_b_m += b[i].follower_min_clear_m;
      p.both_formation_err_a_m += a[i].formation_err_mean_m, p.both_formation_err_b_m += b[i].formation_err_mean_m;
    } else if (sa) ++p.a_only;
    else if (sb) ++p.b_only;
    else ++p.neither;
  }
  p.p_value = mcnemarExactP(p.a_only, p.b_only);
  if (p.both > 0)
    for (double* m : {&p.both_follower_clear_a_m, &p.both_follower_clear_b_m, &p.both_formation_err_a_m, &p.both_formation_err_b_m})
      *m /= p.both;
  return p;
}

std::vector<PairedRecord> pairedRecords(const std::vector<RunSummary>& runs,
                                        const std::vector<std::vector<EpisodeResult>>& results) {
  std::vector<PairedRecord> out;
  for (size_t i = 0; i < runs.size(); ++i)
    for (size_t j = i + 1; j < runs.size(); ++j)
      if (runs[i].maps == runs[j].maps && runs[i].delay == runs[j].delay)
        out.push_back({i, j, pairedComparison(results.at(i), results.at(j))});
  return out;
}

}  // namespace fb
