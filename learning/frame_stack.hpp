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
  explicit FrameStack(int depth = 3) : depth_(depth), data_(depth * kObservationSize, 0.0f) {}
  void reset(const Observation& first) {
    for (int k = 0; k < depth_; ++k) std::copy(first.begin(), first.end(), data_.begin() + k * kObservationSize);
  }
  void push(const Observation& o) {
    std::copy(data_.begin() + kObservationSize, data_.end(), data_.begin());
    std::copy(o.begin(), o.end(), data_.end() - kObservationSize);
  }
  const std::vector<float>& values() const { return data_; }
  /// Sets the stacked values (a checkpoint's); throws std::invalid_argument on a size mismatch.
  void restore(const std::vector<float>& values) {
    if (values.size() != data_.size()) throw std::invalid_argument("frame stack of the wrong size");
    data_ = values;
  }
  int depth() const { return depth_; }
  int size() const { return static_cast<int>(data_.size()); }

 private:
  int depth_;
  std::vector<float> data_;
};

}  // namespace fb
