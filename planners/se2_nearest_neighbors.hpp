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
  /// The distance of two elements when it is below a bound (else infinity): a caller that can
  /// stop early on a long path gives one; without it the structure's distance function is used.
  using BoundedDistance = std::function<double(const T&, const T&, double below)>;

  explicit Se2BoundedNearestNeighbors(double turning_radius_m, BoundedDistance bounded = {})
      : rho_(turning_radius_m), bounded_(std::move(bounded)) {}

  bool reportsSortedResults() const override { return true; }
  void clear() override { data_.clear(); }
  void add(const T& d) override { data_.push_back(d); }
  bool remove(const T& d) override {
    const auto it = std::find(data_.begin(), data_.end(), d);
    if (it == data_.end()) return false;
    data_.erase(it);
    return true;
  }
  T nearest(const T& d) const override {
    std::vector<T> one;
    nearestK(d, 1, one);
    return one.empty() ? T{} : one.front();
  }
  void nearestK(const T& d, std::size_t k, std::vector<T>& nbh) const override {
    nbh.clear();
    if (k == 0) return;
    orderByBound(d);
    std::vector<std::pair<double, std::size_t>>& best = best_;  // max-heap of the k best so far
    best.clear();
    for (const auto& [bound, i] : order_) {
      if (best.size() == k && bound > best.front().first) break;
      const double dist = distance(data_[i], d, best.size() == k ? best.front().first : kInf);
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
  void nearestR(const T& d, double radius, std::vector<T>& nbh) const override {
    nbh.clear();
    orderByBound(d);
    std::vector<std::pair<double, std::size_t>>& hits = best_;
    hits.clear();
    for (const auto& [bound, i] : order_) {
      if (bound > radius) break;
      const double dist = distance(data_[i], d, std::nextafter(radius, kInf));
      if (dist <= radius) hits.emplace_back(dist, i);
    }
    std::sort(hits.begin(), hits.end());
    for (const auto& h : hits) nbh.push_back(data_[h.second]);
  }
  std::size_t size() const override { return data_.size(); }
  void list(std::vector<T>& data) const override { data = data_; }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double distance(const T& a, const T& b, double below) const {
    return bounded_ ? bounded_(a, b, below) : this->distFun_(a, b);
  }
  /// A lower bound of the Reeds-Shepp distance, shrunk by a relative 1e-9 so that rounding in
  /// the Reeds-Shepp solution can never make the bound exceed the distance it bounds.
  double bound(const T& a, const T& b) const {
    const auto* p = a->state->template as<ompl::base::SE2StateSpace::StateType>();
    const auto* q = b->state->template as<ompl::base::SE2StateSpace::StateType>();
    const double euclid = std::hypot(p->getX() - q->getX(), p->getY() - q->getY());
    const double turn = std::abs(std::remainder(p->getYaw() - q->getYaw(), 2.0 * M_PI));
    return std::max(euclid, rho_ * turn) * (1.0 - 1e-9);
  }
  void orderByBound(const T& d) const {
    order_.resize(data_.size());
    for (std::size_t i = 0; i < data_.size(); ++i) order_[i] = {bound(data_[i], d), i};
    std::sort(order_.begin(), order_.end());
  }

  double rho_;
  BoundedDistance bounded_;
  std::vector<T> data_;
  mutable std::vector<std::pair<double, std::size_t>> order_, best_;
};

}  // namespace fb
