#include "granular/analysis/real_fft.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace granular::analysis {
namespace {
std::mutex planner;  // FFTW's planner is not thread-safe; execution is
}

RealFft::RealFft(int n) : n_(n) {
  if (n < 2) throw std::invalid_argument("fft: length < 2");
  in_ = fftw_alloc_real(static_cast<std::size_t>(n));
  auto* out = fftw_alloc_complex(static_cast<std::size_t>(n / 2 + 1));
  out_ = out;
  const std::lock_guard lock(planner);
  // FFTW_ESTIMATE: planning must not overwrite or time the data, and is cheap.
  plan_ = fftw_plan_dft_r2c_1d(n, in_, out, FFTW_ESTIMATE);
  if (!plan_) throw std::runtime_error("fft: FFTW could not plan");
}

RealFft::~RealFft() {
  const std::lock_guard lock(planner);
  fftw_destroy_plan(static_cast<fftw_plan>(plan_));
  fftw_free(in_);
  fftw_free(out_);
}

const std::complex<double>* RealFft::forward(const double* x) {
  std::copy(x, x + n_, in_);
  fftw_execute(static_cast<fftw_plan>(plan_));
  // fftw_complex is layout-compatible with std::complex<double> (FFTW manual 4.1.1).
  return reinterpret_cast<const std::complex<double>*>(out_);
}

std::vector<double> hamming(int n) {
  std::vector<double> w(static_cast<std::size_t>(n), 1.0);
  if (n < 2) return w;
  for (int j = 0; j < n; ++j)
    w[static_cast<std::size_t>(j)] = 0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * j / (n - 1));
  return w;
}

}  // namespace granular::analysis
