#pragma once
// Reads frames x N x 3 positions one frame at a time (hyperslabs), so a long
// trajectory never sits in memory whole: an H5MD element ({step, time, value})
// or any pair of time and value datasets (shear's /trajectory).
#include "granular/analysis/geometry.hpp"
#include "granular/h5.hpp"

#include <string>
#include <vector>

namespace granular::analysis {

class H5mdFrames {
 public:
  // value: frames x N x 3, time: one per frame. Throws InputError if either is
  // missing or the shapes disagree. `element` names them in messages.
  H5mdFrames(const h5::File& file, std::string element, const std::string& value, const std::string& time);
  // An H5MD element, e.g. "/particles/grains/position".
  H5mdFrames(const h5::File& file, const std::string& element)
      : H5mdFrames(file, element, element + "/value", element + "/time") {}
  H5mdFrames(const H5mdFrames&) = delete;
  H5mdFrames& operator=(const H5mdFrames&) = delete;
  ~H5mdFrames();

  long frames() const { return static_cast<long>(time_.size()); }
  long particles() const { return particles_; }
  const std::vector<double>& time() const { return time_; }
  const std::string& element() const { return element_; }

  // One frame, N x 3, converted to double whatever the stored type.
  Positions read(long frame) const;
  // One frame of wrapped centres (the snapshots), refused (InputError) if any lies more than a cell
  // length outside `cell`: a resealed edit can put one anywhere, and a centre 1e300 away once
  // made measure-order hang.
  Positions read_in(long frame, const Box& cell) const;
  // One component (0, 1, 2) of one frame.
  Eigen::VectorXd read_component(long frame, int component) const;

  // Indices of the frames with lo <= time <= hi. A frame at the same time as
  // the one before is left out: shear writes the final state as a last
  // snapshot even when run.snapshots already ends there.
  std::vector<long> within(double lo, double hi) const;

 private:
  void read_block(long frame, int component, double* out) const;

  const h5::File& file_;
  std::string element_, value_;
  std::vector<double> time_;
  long particles_ = 0;
  hid_t dataset_ = -1, space_ = -1;
};

}  // namespace granular::analysis
