#pragma once
// The low-pass of a simulated force/torque sensor: the mean of the last `window` samples (one per
// step), as real sensors average their readings before they report them. Needed because quickstep
// stops its iteration before the joint forces converge, so one step's joint feedback jitters
// around the load (the iCub's wrist at rest: 2.9-4.4 N per step at 10 iterations around its
// hand's 3.63 N); the mean over a few milliseconds is the load. A window of 1 passes samples
// through. Before the first sample the reading is zero (nothing measured yet).
#include <Eigen/Core>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace scc::sim {

class WrenchFilter {
 public:
  using Sample = Eigen::Matrix<double, 6, 1>;  // force (N), then torque (Nm)

  explicit WrenchFilter(int window) {
    if (window < 1) throw std::invalid_argument("force/torque filter window must be at least 1");
    samples_.resize(std::size_t(window));
  }

  void add(const Sample& sample) {
    samples_[next_] = sample;
    next_ = (next_ + 1) % samples_.size();
    if (count_ < samples_.size()) ++count_;
  }

  // Summed afresh (a handful of samples): no drift from a running sum.
  [[nodiscard]] Sample reading() const {
    Sample sum = Sample::Zero();
    for (std::size_t i = 0; i < count_; ++i)
      sum += samples_[i];
    return count_ == 0 ? sum : Sample(sum / double(count_));
  }

  [[nodiscard]] int window() const { return int(samples_.size()); }

 private:
  std::vector<Sample> samples_;
  std::size_t next_ = 0, count_ = 0;
};

}  // namespace scc::sim
