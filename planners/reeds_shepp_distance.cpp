#include "planners/reeds_shepp_distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace fb {
namespace {

constexpr double kZero = 10 * std::numeric_limits<double>::epsilon();
constexpr double kPi = M_PI;
constexpr double kHalfPi = 0.5 * M_PI;
constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// An angle to [-pi, pi] (fmod only when it is outside).
double mod2pi(double a) {
  if (a >= -kPi && a <= kPi) return a;
  double v = std::fmod(a, kTwoPi);
  if (v < -kPi)
    v += kTwoPi;
  else if (v > kPi)
    v -= kTwoPi;
  return v;
}

/// The goal in the frame of one word: position, heading and the heading's sine and cosine.
struct Goal {
  double x, y, phi, s, c;
  double turn;  ///< |phi| wrapped to [0, pi]: no path turns less, so its arcs add up to at least this
  double turn_ccsc;  ///< |phi - pi/2| wrapped: the CCSC words' free arcs turn at least this
  double turn_ccsc_flipped;  ///< the same for -phi
  double r_minus;  ///< |(x - sin phi, y - 1 + cos phi)|: the far circle's centre, as the L.L words see it
  double r_plus;   ///< |(x + sin phi, y - 1 - cos phi)|: the same for the L.R words
  /// atan2(y - 1 + cos phi, x - sin phi): the far circle's direction, which three words use
  /// (L+S+L+, L+R-L, L+R-S-L-); computed by the first of them that is tried.
  mutable double theta_minus = std::numeric_limits<double>::quiet_NaN();
  double thetaMinus() const {
    if (std::isnan(theta_minus)) theta_minus = std::atan2(y - 1.0 + c, x - s);
    return theta_minus;
  }
};

/// The shortest length so far, with the word, symmetry and free segments (t, u, v) that gave it;
/// `offer` keeps a shorter one. `word` and `sym` name the candidate being tried.
struct Shortest {
  double len;
  bool found = false;
  int word = -1, sym = -1;
  int best_word = -1, best_sym = -1;
  std::array<double, 3> tuv{};
  void offer(double l, double t, double u, double v) {
    if (l < len) {
      len = l;
      found = true;
      best_word = word, best_sym = sym;
      tuv = {t, u, v};
    }
  }
};

/// Whether a lower bound shows that a word cannot beat the best. Bounds are shrunk by a relative
/// 1e-12 first: a word's length, summed from rounded parts, may fall an ulp below its bound.
bool beaten(double bound, double best) { return bound * (1.0 - 1e-12) >= best; }

// Each word below takes the goal and offers its length when feasible. Words are tried in the
// order of their lower bounds (bound* below) and only while the bound can beat the best; the
// CCC and CCCC words check again once their arc sine or cosine tightens the bound.

void lpSpLp(const Goal& g, Shortest& best) {  // L+ S+ L+
  const double u = g.r_minus;
  const double t = g.thetaMinus();
  if (t < -kZero) return;
  const double v = mod2pi(g.phi - t);
  if (v < -kZero) return;
  best.offer(std::abs(t) + u + std::abs(v), t, u, v);
}

void lpSpRp(const Goal& g, Shortest& best) {  // L+ S+ R+
  const double xi = g.x + g.s, eta = g.y - 1.0 - g.c;
  const double r = g.r_plus, r2 = r * r;  // as OMPL rounds it at r = 2
  if (r2 < 4.0) return;
  const double u = std::sqrt(r2 - 4.0);
  const double t = mod2pi(std::atan2(eta, xi) + std::atan2(2.0, u));
  if (t < -kZero) return;
  const double v = mod2pi(t - g.phi);
  if (v < -kZero) return;
  best.offer(std::abs(t) + u + std::abs(v), t, u, v);
}

void lpRmL(const Goal& g, Shortest& best) {  // L+ R- L
  const double r = g.r_minus;
  if (r > 4.0) return;
  const double u = -2.0 * std::asin(0.25 * r);
  if (beaten(-u, best.len)) return;
  const double t = mod2pi(g.thetaMinus() + 0.5 * u + kPi);
  if (t < -kZero || u > kZero) return;
  const double v = mod2pi(g.phi - t + u);
  best.offer(std::abs(t) + std::abs(u) + std::abs(v), t, u, v);
}

/// The last two segments of the CCCC words, as the paper solves them.
void tauOmega(double u, double v, double xi, double eta, double phi, double& tau, double& omega) {
  const double delta = mod2pi(u - v);
  const double a = std::sin(u) - std::sin(delta);
  const double b = std::cos(u) - std::cos(delta) - 1.0;
  const double t1 = std::atan2(eta * a - xi * b, xi * a + eta * b);
  const double t2 = 2.0 * (std::cos(delta) - std::cos(v) - std::cos(u)) + 3.0;
  tau = t2 < 0 ? mod2pi(t1 + kPi) : mod2pi(t1);
  omega = mod2pi(tau - u + v - phi);
}

void lpRupLumRm(const Goal& g, Shortest& best) {  // L+ R+ L- R-
  const double xi = g.x + g.s, eta = g.y - 1.0 - g.c;
  const double rho = 0.25 * (2.0 + g.r_plus);
  if (rho > 1.0) return;
  const double u = std::acos(rho);
  if (beaten(2.0 * u, best.len)) return;
  double t, v;
  tauOmega(u, -u, xi, eta, g.phi, t, v);
  if (t < -kZero || v > kZero) return;
  best.offer(std::abs(t) + 2.0 * std::abs(u) + std::abs(v), t, u, v);
}

void lpRumLumRp(const Goal& g, Shortest& best) {  // L+ R- L- R+
  const double xi = g.x + g.s, eta = g.y - 1.0 - g.c;
  const double rho = (20.0 - xi * xi - eta * eta) / 16.0;
  if (rho < 0.0 || rho > 1.0) return;
  const double u = -std::acos(rho);
  if (u < -kHalfPi || beaten(-2.0 * u, best.len)) return;
  double t, v;
  tauOmega(u, u, xi, eta, g.phi, t, v);
  if (t < -kZero || v < -kZero) return;
  best.offer(std::abs(t) + 2.0 * std::abs(u) + std::abs(v), t, u, v);
}

void lpRmSmLm(const Goal& g, Shortest& best) {  // L+ R-(pi/2) S- L-
  const double rho = g.r_minus;
  if (rho < 2.0) return;
  const double r = std::sqrt(rho * rho - 4.0);
  const double u = 2.0 - r;
  if (u > kZero) return;
  const double t = mod2pi(g.thetaMinus() + std::atan2(r, -2.0));
  if (t < -kZero) return;
  const double v = mod2pi(g.phi - kHalfPi - t);
  if (v > kZero) return;
  best.offer(std::abs(t) + std::abs(u) + std::abs(v) + kHalfPi, t, u, v);
}

void lpRmSmRm(const Goal& g, Shortest& best) {  // L+ R-(pi/2) S- R-
  const double xi = g.x + g.s, eta = g.y - 1.0 - g.c;
  const double rho = g.r_plus;
  if (rho < 2.0) return;
  const double u = 2.0 - rho;
  if (u > kZero) return;
  const double t = std::atan2(xi, -eta);
  if (t < -kZero) return;
  const double v = mod2pi(t + kHalfPi - g.phi);
  if (v > kZero) return;
  best.offer(std::abs(t) + std::abs(u) + std::abs(v) + kHalfPi, t, u, v);
}

void lpRmSLmRp(const Goal& g, Shortest& best) {  // L+ R-(pi/2) S- L-(pi/2) R+
  const double xi = g.x + g.s, eta = g.y - 1.0 - g.c;
  const double rho = g.r_plus;
  if (rho < 2.0) return;
  const double u = 4.0 - std::sqrt(rho * rho - 4.0);
  if (u > kZero) return;
  const double t = mod2pi(std::atan2((4.0 - u) * xi - 2.0 * eta, -2.0 * xi + (u - 4.0) * eta));
  if (t < -kZero) return;
  const double v = mod2pi(t - g.phi);
  if (v < -kZero) return;
  best.offer(std::abs(t) + std::abs(u) + std::abs(v) + kPi, t, u, v);
}

// Lower bounds of each word's length from the part computed without trigonometry (infinity
// when that part already shows the word infeasible). The arcs of a path turn at least `turn`.

double boundSpLp(const Goal& g) {
  const double xi = g.x - g.s, eta = g.y - 1.0 + g.c;
  // t = atan2(eta, xi) must be >= -kZero: certainly not when eta < 0, unless xi > 0 and eta/xi
  // is within rounding of zero.
  if (eta < 0.0 && !(xi > 0.0 && eta > -1e-14 * xi)) return kInf;
  return g.r_minus + g.turn;
}
double boundSpRp(const Goal& g) {
  const double r = g.r_plus, r2 = r * r;
  return r2 < 4.0 ? kInf : std::sqrt(r2 - 4.0) + g.turn;
}
double boundRmL(const Goal& g) {  // |u| = 2 asin(r / 4) >= r / 2
  const double r = g.r_minus;
  return r > 4.0 ? kInf : std::max(0.5 * r, g.turn);
}
/// acos(rho) >= sqrt(2 (1 - rho)) on [0, 1], since 1 - cos(a) <= a^2 / 2.
double boundCCCC(double rho, const Goal& g) { return std::max(2.0 * std::sqrt(2.0 * (1.0 - rho)), g.turn); }
double boundRupLumRm(const Goal& g) {
  const double rho = 0.25 * (2.0 + g.r_plus);
  return rho > 1.0 ? kInf : boundCCCC(std::max(rho, 0.0), g);
}
double boundRumLumRp(const Goal& g) {
  const double xi = g.x + g.s, eta = g.y - 1.0 - g.c;
  const double rho = (20.0 - xi * xi - eta * eta) / 16.0;
  return rho < 0.0 || rho > 1.0 ? kInf : boundCCCC(rho, g);
}
double boundRmSmLm(const Goal& g) {
  const double rho = g.r_minus;
  if (rho < 2.0) return kInf;
  const double u = 2.0 - std::sqrt(rho * rho - 4.0);
  return u > kZero ? kInf : std::abs(u) + kHalfPi + g.turn_ccsc;
}
double boundRmSmRm(const Goal& g) {
  const double rho = g.r_plus;
  const double u = 2.0 - rho;
  return rho < 2.0 || u > kZero ? kInf : std::abs(u) + kHalfPi + g.turn_ccsc;
}
double boundRmSLmRp(const Goal& g) {
  const double rho = g.r_plus;
  if (rho < 2.0) return kInf;
  const double u = 4.0 - std::sqrt(rho * rho - 4.0);
  return u > kZero ? kInf : std::abs(u) + kPi + g.turn;
}

using WordFn = void (*)(const Goal&, Shortest&);
using BoundFn = double (*)(const Goal&);

constexpr std::array<std::pair<WordFn, BoundFn>, 11> kWords{{
    {lpSpLp, boundSpLp}, {lpSpRp, boundSpRp}, {lpRmL, boundRmL}, {lpRupLumRm, boundRupLumRm},
    {lpRumLumRp, boundRumLumRp}, {lpRmSmLm, boundRmSmLm}, {lpRmSmRm, boundRmSmRm}, {lpRmSLmRp, boundRmSLmRp},
    {lpRmL, boundRmL}, {lpRmSmLm, boundRmSmLm}, {lpRmSmRm, boundRmSmRm}}};  // the last three: backward

/// One word in one symmetry, with its lower bound; the goal is the symmetry's, which the words
/// of that symmetry share (a small candidate keeps the heap's moves cheap).
struct Candidate {
  double bound;
  WordFn word;
  const Goal* goal;
  int word_index, sym;
};

/// The paper's four symmetries of a goal: as it is, time-flipped (every segment driven the
/// other way), reflected (left and right swapped) and both. Lengths are unchanged by them.
std::array<Goal, 4> symmetries(const Goal& g) {
  const double a = g.turn_ccsc, b = g.turn_ccsc_flipped;
  std::array<Goal, 4> all{{{g.x, g.y, g.phi, g.s, g.c, g.turn, a, b, 0, 0},
                           {-g.x, g.y, -g.phi, -g.s, g.c, g.turn, b, a, 0, 0},
                           {g.x, -g.y, -g.phi, -g.s, g.c, g.turn, b, a, 0, 0},
                           {-g.x, -g.y, g.phi, g.s, g.c, g.turn, a, b, 0, 0}}};
  for (Goal& q : all) {
    const double xm = q.x - q.s, ym = q.y - 1.0 + q.c, xp = q.x + q.s, yp = q.y - 1.0 - q.c;
    q.r_minus = std::sqrt(xm * xm + ym * ym);
    q.r_plus = std::sqrt(xp * xp + yp * yp);
  }
  return all;
}

/// The shortest word to (x, y, phi) below `below` (best.found is false when there is none).
Shortest solve(double x, double y, double phi, double below) {
  const Goal g{x, y, phi, std::sin(phi), std::cos(phi), std::abs(mod2pi(phi)),
               std::abs(mod2pi(mod2pi(phi) - kHalfPi)), std::abs(mod2pi(-mod2pi(phi) - kHalfPi)), 0, 0};
  // The backward words: the same words driven from the goal to the start.
  const Goal back{x * g.c + y * g.s, x * g.s - y * g.c, phi, g.s, g.c, g.turn, g.turn_ccsc, g.turn_ccsc_flipped, 0, 0};
  const std::array<Goal, 4> fwd = symmetries(g), bwd = symmetries(back);
  // Best first: words in the order of their bounds, until no bound is below the shortest.
  std::array<Candidate, 44> cands;
  size_t n = 0;
  for (size_t w = 0; w < kWords.size(); ++w)
    for (int k = 0; k < 4; ++k) {
      const Goal& q = (w < 8 ? fwd : bwd)[static_cast<size_t>(k)];
      const double b = kWords[w].second(q);
      if (!beaten(b, below)) cands[n++] = {b, kWords[w].first, &q, static_cast<int>(w), k};
    }
  const auto later = [](const Candidate& a, const Candidate& b) { return a.bound > b.bound; };
  std::make_heap(cands.begin(), cands.begin() + n, later);  // usually a few are tried: no full sort
  Shortest best{below};
  for (auto end = cands.begin() + n; end != cands.begin() && !beaten(cands.front().bound, best.len); --end) {
    std::pop_heap(cands.begin(), end, later);
    best.word = (end - 1)->word_index, best.sym = (end - 1)->sym;
    (end - 1)->word(*(end - 1)->goal, best);
  }
  return best;
}

}  // namespace

double reedsSheppLength(double x, double y, double phi, double below) {
  const Shortest best = solve(x, y, phi, below);
  return best.found ? best.len : kInf;
}

ReedsSheppSegments reedsSheppPath(double x, double y, double phi) {
  using K = ReedsSheppSegments::Kind;
  constexpr K L = K::kLeft, S = K::kStraight, R = K::kRight;
  // Each word of kWords in its first symmetry: its segments' kinds, and which value each
  // segment's length is (0-2: the word's t, u, v; 3: -pi/2; 4: -u), as Reeds and Shepp write
  // them (the backward words driven from the start). The other symmetries negate every length
  // (time flip), swap left and right (reflection), or both.
  struct Layout {
    int count;
    std::array<K, 5> kinds;
    std::array<int, 5> from;
  };
  static constexpr std::array<Layout, 11> kLayouts{{
      {3, {L, S, L}, {0, 1, 2}},       {3, {L, S, R}, {0, 1, 2}},          {3, {L, R, L}, {0, 1, 2}},
      {4, {L, R, L, R}, {0, 1, 4, 2}}, {4, {L, R, L, R}, {0, 1, 1, 2}},    {4, {L, R, S, L}, {0, 3, 1, 2}},
      {4, {L, R, S, R}, {0, 3, 1, 2}}, {5, {L, R, S, L, R}, {0, 3, 1, 3, 2}},
      {3, {L, R, L}, {2, 1, 0}},       {4, {L, S, R, L}, {2, 1, 3, 0}},    {4, {R, S, R, L}, {2, 1, 3, 0}},
  }};
  const Shortest best = solve(x, y, phi, kInf);
  ReedsSheppSegments out;
  if (!best.found) return out;
  const Layout& lay = kLayouts[static_cast<size_t>(best.best_word)];
  const bool flip = best.best_sym == 1 || best.best_sym == 3, reflect = best.best_sym >= 2;
  const std::array<double, 5> value{best.tuv[0], best.tuv[1], best.tuv[2], -kHalfPi, -best.tuv[1]};
  out.count = lay.count;
  for (size_t i = 0; i < static_cast<size_t>(lay.count); ++i) {
    const K k = lay.kinds[i];
    out.kind[i] = reflect && k != S ? (k == L ? R : L) : k;
    const double v = value[static_cast<size_t>(lay.from[i])];
    out.length[i] = flip ? -v : v;
  }
  return out;
}

double reedsSheppDistance(double x1, double y1, double yaw1, double x2, double y2, double yaw2,
                          double rho, double below) {
  return reedsSheppDistance({x1, y1, yaw1, std::cos(yaw1), std::sin(yaw1)}, x2, y2, yaw2, rho, below);
}

double reedsSheppDistance(const HeadedPose& from, double x2, double y2, double yaw2, double rho, double below) {
  const double dx = x2 - from.x, dy = y2 - from.y;
  const double x = from.c * dx + from.s * dy, y = -from.s * dx + from.c * dy;
  return rho * reedsSheppLength(x / rho, y / rho, yaw2 - from.yaw, below / rho);
}

}  // namespace fb
