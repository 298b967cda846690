#pragma once
// Exact nearest neighbours under the Reeds-Shepp distance with a cheap lower bound.
//
// A Reeds-Shepp path of length L moves the robot's position by at most L and turns its heading
// by at most L / rho, so L >= max(|p_b - p_a|, rho * |wrap(theta_b - theta_a)|). This structure
// keeps the tree's states in a list, orders them by that bound, and solves the Reeds-Shepp
// problem only for states whose bound could still beat the k-th best distance found so far. It
// returns what a linear scan (and OMPL's GNAT, which is exact for a metric) returns, with a
// fraction of the Reeds-Shepp solutions: on the hard room they are most of a plan's time.
//
// T is a planner's Motion* whose `state` member is an SE(2) state (RRT, RRT*, RRTConnect).
// Given a bounded distance (planners/reeds_shepp_distance.hpp), a candidate that cannot enter
// the k best is dropped inside the Reeds-Shepp solution, as soon as its words are too long.
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include "planners/reeds_shepp_distance.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace fb {

template <typename T>
class Se2BoundedNearestNeighbors : public ompl::NearestNeighbors<T> {
 public:
  /// The distance of two elements when it is below a bound (else infinity), given the cosine and
  /// sine of the first one's heading (which the structure keeps): a caller that can stop early on
  /// a long path gives one; without it the structure's distance function is used.
  using BoundedDistance = std::function<double(const T&, const T&, double below, double cos_a, double sin_a)>;

  explicit Se2BoundedNearestNeighbors(double turning_radius_m, BoundedDistance bounded = {})
      : rho_(turning_radius_m), bounded_(std::move(bounded)) {}

  bool reportsSortedResults() const override { return true; }
  void clear() override {
    data_.clear();
    poses_.clear();
  }
  /// An element's state must not change while it is in the structure (tree planners' motions).
  void add(const T& d) override {
    data_.push_back(d);
    poses_.push_back(pose(d));
  }
  bool remove(const T& d) override {
    const auto it = std::find(data_.begin(), data_.end(), d);
    if (it == data_.end()) return false;
    poses_.erase(poses_.begin() + (it - data_.begin()));
    data_.erase(it);
    return true;
  }
  T nearest(const T& d) const override {
    std::vector<T> one;
    nearestWithin(d, 1, kInf, one);
    return one.empty() ? T{} : one.front();
  }
  /// From now on nearestK() leaves out elements at `radius` or farther: it returns the k nearest
  /// of those closer, in the same order. For a caller that never uses a neighbour that far (RRT*
  /// with k nearest neighbours connects a new state only within its range), the result is the
  /// same with fewer Reeds-Shepp solutions. nearest() and nearestR() ignore it. Infinity, the
  /// default, restores the plain search.
  void setNearestKRadius(double radius) { k_radius_ = radius; }

  void nearestK(const T& d, std::size_t k, std::vector<T>& nbh) const override { nearestWithin(d, k, k_radius_, nbh); }
  void nearestR(const T& d, double radius, std::vector<T>& nbh) const override {
    nbh.clear();
    const double above = std::nextafter(radius, kInf);  // below `above` is at most `radius`
    Ascending order(*this, d, false, above);            // so no ordered element is beyond the radius
    std::vector<std::pair<double, std::size_t>>& hits = best_;
    hits.clear();
    for (std::pair<double, std::size_t> next; order.next(next);) {
      const double dist = distance(next.second, d, above);
      if (dist <= radius) hits.emplace_back(dist, next.second);
    }
    std::sort(hits.begin(), hits.end());
    for (const auto& h : hits) nbh.push_back(data_[h.second]);
  }
  std::size_t size() const override { return data_.size(); }
  void list(std::vector<T>& data) const override { data = data_; }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  /// The k nearest elements closer than `radius`, nearest first.
  void nearestWithin(const T& d, std::size_t k, double radius, std::vector<T>& nbh) const {
    nbh.clear();
    if (k == 0) return;
    Ascending order(*this, d, 4 * k < data_.size(), radius);
    std::vector<std::pair<double, std::size_t>>& best = best_;  // max-heap of the k best so far
    best.clear();
    for (std::pair<double, std::size_t> next; order.next(next);) {
      const auto [bound, i] = next;
      if (best.size() == k && bound > best.front().first) break;
      const double dist = distance(i, d, best.size() == k ? best.front().first : radius);
      if (dist >= radius) continue;
      if (best.size() < k) {
        best.emplace_back(dist, i);
        std::push_heap(best.begin(), best.end());
      } else if (dist < best.front().first) {
        std::pop_heap(best.begin(), best.end());
        best.back() = {dist, i};
        std::push_heap(best.begin(), best.end());
      }
    }
    std::sort_heap(best.begin(), best.end());
    for (const auto& b : best) nbh.push_back(data_[b.second]);
  }
  /// An element's pose and its heading's cosine and sine, kept from add().
  static HeadedPose pose(const T& d) {
    const auto* p = d->state->template as<ompl::base::SE2StateSpace::StateType>();
    return {p->getX(), p->getY(), p->getYaw(), std::cos(p->getYaw()), std::sin(p->getYaw())};
  }
  double distance(std::size_t i, const T& b, double below) const {
    return bounded_ ? bounded_(data_[i], b, below, poses_[i].c, poses_[i].s) : this->distFun_(data_[i], b);
  }
  /// |a| wrapped to [0, pi] as |std::remainder(a, 2 pi)| gives it, without the division: for
  /// |a| <= 3 pi one subtraction of 2 pi is exact (Sterbenz), so the two agree bit for bit.
  static double absWrapped(double a) {
    if (a > M_PI) a -= 2.0 * M_PI;
    else if (a < -M_PI) a += 2.0 * M_PI;
    return std::abs(a) <= M_PI ? std::abs(a) : std::abs(std::remainder(a, 2.0 * M_PI));
  }
  /// A lower bound of the Reeds-Shepp distance, shrunk by a relative 1e-9 so that rounding in
  /// the Reeds-Shepp solution can never make the bound exceed the distance it bounds.
  double bound(const HeadedPose& p, double qx, double qy, double qyaw) const {
    const double euclid = std::hypot(p.x - qx, p.y - qy);
    return std::max(euclid, rho_ * absWrapped(p.yaw - qyaw)) * (1.0 - 1e-9);
  }
  /// The elements by ascending (bound to the query, index): sorted at once, or drawn from a heap
  /// when only a few are likely to be needed (a nearest query). Both give the same order.
  class Ascending {
   public:
    /// Only the elements whose bound is below `cut` are ordered (the rest cannot be wanted).
    Ascending(const Se2BoundedNearestNeighbors& nn, const T& d, bool lazy, double cut) : order_(nn.order_), lazy_(lazy) {
      const auto* q = d->state->template as<ompl::base::SE2StateSpace::StateType>();
      const double qx = q->getX(), qy = q->getY(), qyaw = q->getYaw();
      order_.clear();
      for (std::size_t i = 0; i < nn.data_.size(); ++i) {
        // hypot(dx, dy) >= max(|dx|, |dy|) in floating point too, so an element whose larger
        // offset already reaches the cut has a bound at the cut or beyond: skipped unsolved.
        const HeadedPose& p = nn.poses_[i];
        if (std::max(std::abs(p.x - qx), std::abs(p.y - qy)) * (1.0 - 1e-9) >= cut) continue;
        const double b = nn.bound(p, qx, qy, qyaw);
        if (b < cut) order_.emplace_back(b, i);
      }
      if (lazy_)
        std::make_heap(order_.begin(), order_.end(), std::greater<>{});
      else
        std::sort(order_.begin(), order_.end());
    }
    bool next(std::pair<double, std::size_t>& out) {
      const std::size_t n = order_.size();
      if (taken_ == n) return false;
      if (!lazy_) {
        out = order_[taken_++];
        return true;
      }
      std::pop_heap(order_.begin(), order_.begin() + (n - taken_), std::greater<>{});
      out = order_[n - ++taken_];
      return true;
    }

   private:
    std::vector<std::pair<double, std::size_t>>& order_;
    bool lazy_;
    std::size_t taken_ = 0;
  };

  double rho_;
  double k_radius_ = kInf;
  BoundedDistance bounded_;
  std::vector<T> data_;
  std::vector<HeadedPose> poses_;
  mutable std::vector<std::pair<double, std::size_t>> order_, best_;
};

}  // namespace fb
