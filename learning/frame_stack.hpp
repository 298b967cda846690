#pragma once
// Frame stacking (paper 4.1.1): the network sees the last `depth` observations concatenated,
// oldest first; at the start of an episode the first observation fills every slot.
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "world/formation_env.hpp"

namespace fb {

class FrameStack {
 public:
  /// `features`: the observation's size (observationSize() of the world's sensing).
  explicit FrameStack(int depth = 3, int features = kObservationSize)
      : depth_(depth), features_(features), data_(size_t(depth) * features, 0.0f) {}
  void reset(const Observation& first) {
    check(first);
    for (int k = 0; k < depth_; ++k) std::copy(first.begin(), first.end(), data_.begin() + k * features_);
  }
  void push(const Observation& o) {
    check(o);
    std::copy(data_.begin() + features_, data_.end(), data_.begin());
    std::copy(o.begin(), o.end(), data_.end() - features_);
  }
  const std::vector<float>& values() const { return data_; }
  /// Sets the stacked values (a checkpoint's); throws std::invalid_argument on a size mismatch.
  void restore(const std::vector<float>& values) {
    if (values.size() != data_.size()) throw std::invalid_argument("frame stack of the wrong size");
    data_ = values;
  }
  int depth() const { return depth_; }
  int features() const { return features_; }
  int size() const { return static_cast<int>(data_.size()); }

 private:
  void check(const Observation& o) const {
    if (static_cast<int>(o.size()) != features_) throw std::invalid_argument("observation of the wrong size for the frame stack");
  }
  int depth_, features_;
  std::vector<float> data_;
};

}  // namespace fb
