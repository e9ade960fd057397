#include "granular/analysis/h5md_frames.hpp"

#include "granular/error.hpp"

#include <hdf5.h>

#include <cmath>
#include <stdexcept>

namespace granular::analysis {

H5mdFrames::H5mdFrames(const h5::File& file, std::string element, const std::string& value, const std::string& time)
    : file_(file), element_(std::move(element)), value_(value) {
  if (!file.exists(value) || !file.exists(time))
    throw InputError(file.path() + ": " + (file.exists(value) ? time : value) + ": missing; expected " + element_ +
                     " frames x N x 3 positions and their times");
  const h5::Dims dims = h5::shape(file, value);
  if (dims.size() != 3 || dims[2] != 3) throw InputError(file.path() + ": " + value + ": expected frames x N x 3");
  time_ = h5::read<double>(file, time);
  for (double t : time_)
    if (!std::isfinite(t)) throw InputError(file.path() + ": " + time + ": a NaN or infinity; expected finite times");
  if (time_.size() != dims[0])
    throw InputError(file.path() + ": " + time + ": " + std::to_string(time_.size()) + " times for " +
                     std::to_string(dims[0]) + " frames");
  particles_ = static_cast<long>(dims[1]);
  dataset_ = H5Dopen2(file.id(), value.c_str(), H5P_DEFAULT);
  if (dataset_ < 0) throw InputError(file.path() + ": cannot open " + value + "; expected a dataset");
  space_ = H5Dget_space(dataset_);
}

H5mdFrames::~H5mdFrames() {
  if (space_ >= 0) H5Sclose(space_);
  if (dataset_ >= 0) H5Dclose(dataset_);
}

void H5mdFrames::read_block(long frame, int component, double* out) const {
  if (frame < 0 || frame >= frames()) throw std::out_of_range("h5md frames: frame out of range");
  const hsize_t start[3] = {static_cast<hsize_t>(frame), 0, static_cast<hsize_t>(component < 0 ? 0 : component)};
  const hsize_t count[3] = {1, static_cast<hsize_t>(particles_), static_cast<hsize_t>(component < 0 ? 3 : 1)};
  H5Sselect_hyperslab(space_, H5S_SELECT_SET, start, nullptr, count, nullptr);
  const hid_t memory = H5Screate_simple(3, count, nullptr);
  // HDF5 converts float or integer storage to double on the way in.
  const herr_t status = H5Dread(dataset_, H5T_NATIVE_DOUBLE, memory, space_, H5P_DEFAULT, out);
  H5Sclose(memory);
  if (status < 0)
    throw InputError(file_.path() + ": " + value_ + ": cannot read frame " + std::to_string(frame) +
                     "; expected frames x N x 3 numbers");
  const long values = particles_ * (component < 0 ? 3 : 1);
  for (long k = 0; k < values; ++k)
    if (!std::isfinite(out[k]))
      throw InputError(file_.path() + ": " + value_ + ": frame " + std::to_string(frame) +
                       " holds a NaN or infinity; expected finite positions");
}

Positions H5mdFrames::read(long frame) const {
  Positions x(particles_, 3);  // row-major N x 3: the file's layout
  read_block(frame, -1, x.data());
  return x;
}

Positions H5mdFrames::read_in(long frame, const Box& cell) const {
  Positions x = read(frame);
  for (long i = 0; i < x.rows(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!(std::abs(x(i, k) - 0.5 * cell.length[k]) <= 1.5 * cell.length[k]))
        throw InputError(file_.path() + ": " + value_ + ": frame " + std::to_string(frame) + ": grain " +
                         std::to_string(i) + " at " + shown(x(i, k)) + " along " + "xyz"[k] +
                         "; expected a centre in the cell (0 to " + shown(cell.length[k]) + ")");
  return x;
}

Eigen::VectorXd H5mdFrames::read_component(long frame, int component) const {
  Eigen::VectorXd v(particles_);
  read_block(frame, component, v.data());
  return v;
}

std::vector<long> H5mdFrames::within(double lo, double hi) const {
  std::vector<long> out;
  for (long k = 0; k < frames(); ++k) {
    const double t = time_[static_cast<std::size_t>(k)];
    if (t < lo || t > hi) continue;
    if (!out.empty() && t == time_[static_cast<std::size_t>(out.back())]) continue;
    out.push_back(k);
  }
  return out;
}

}  // namespace granular::analysis
