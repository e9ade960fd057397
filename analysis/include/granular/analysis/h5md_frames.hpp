#pragma once
// Reads an H5MD time-dependent element ({step, time, value}, value frames x N x 3)
// one frame at a time (hyperslabs), so a long trajectory never sits in memory whole.
#include "granular/analysis/geometry.hpp"
#include "granular/h5.hpp"

#include <string>
#include <vector>

namespace granular::analysis {

class H5mdFrames {
 public:
  // element: e.g. "/particles/grains/position". Throws InputError if it is
  // missing or not frames x N x 3.
  H5mdFrames(const h5::File& file, std::string element);
  H5mdFrames(const H5mdFrames&) = delete;
  H5mdFrames& operator=(const H5mdFrames&) = delete;
  ~H5mdFrames();

  long frames() const { return static_cast<long>(time_.size()); }
  long particles() const { return particles_; }
  const std::vector<double>& time() const { return time_; }
  const std::string& element() const { return element_; }

  // One frame, N x 3, converted to double whatever the stored type.
  Positions read(long frame) const;
  // One component (0, 1, 2) of one frame.
  Eigen::VectorXd read_component(long frame, int component) const;

  // Indices of the frames with lo <= time <= hi.
  std::vector<long> within(double lo, double hi) const;

 private:
  void read_block(long frame, int component, double* out) const;

  const h5::File& file_;
  std::string element_;
  std::vector<double> time_;
  long particles_ = 0;
  hid_t dataset_ = -1, space_ = -1;
};

}  // namespace granular::analysis
