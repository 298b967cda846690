#pragma once
// Small, exact statistics for the evaluator: Wilson score intervals for rates, means with
// standard deviations, and McNemar's exact test for paired outcomes.
#include <cmath>
#include <limits>
#include <vector>

namespace fb {

struct Interval {
  double lo = 0.0, hi = 1.0;
};

/// 95% (z = 1.96) Wilson score interval of k successes in n trials; [0, 1] for n = 0.
Interval wilsonInterval(int k, int n, double z = 1.959963984540054);

struct MeanStd {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double std = std::numeric_limits<double>::quiet_NaN();  ///< sample standard deviation (n - 1)
  int n = 0;
};
MeanStd meanStd(const std::vector<double>& values);

/// McNemar's exact (binomial) two-sided test on the discordant pairs: `b` episodes only the first
/// controller won, `c` only the second. Returns the p-value (1 when b + c = 0).
double mcnemarExactP(int b, int c);

}  // namespace fb
