#include "learning/throughput.hpp"

#include <iomanip>
#include <stdexcept>

namespace fb {

void ThroughputLog::open(const std::filesystem::path& path, bool append, const ThroughputCounters& start) {
  const bool fresh = !append || !std::filesystem::exists(path);
  out_.open(path, fresh ? std::ios::trunc : std::ios::app);
  if (!out_) throw std::runtime_error(path.string() + ": cannot write the throughput log");
  if (fresh) out_ << kHeader << "\n";
  last_ = start;
}

void ThroughputLog::sample(const ThroughputCounters& now, bool force) {
  const double dt = now.wall_s - last_.wall_s;
  if (dt <= 0 || (!force && dt < kIntervalS)) return;
  auto per = [](double n, double s) { return s > 0 ? n / s : 0.0; };
  const double du = double(now.updates - last_.updates), dd = double(now.decisions - last_.decisions);
  const double lb = now.learner_busy_s - last_.learner_busy_s, ab = now.actor_busy_s - last_.actor_busy_s;
  updates_per_s_ = du / dt, decisions_per_s_ = dd / dt;
  out_ << std::fixed << std::setprecision(1) << now.wall_s << "," << now.episodes << "," << now.updates << ","
       << now.decisions << "," << updates_per_s_ << "," << decisions_per_s_ << "," << per(du, lb) << "," << per(dd, ab)
       << "," << std::setprecision(3) << lb / dt << "," << ab / dt << "\n"
       << std::flush;
  last_ = now;
}

}  // namespace fb
