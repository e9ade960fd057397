#include "granular/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace granular {

Progress::Progress(std::string label, double end_value, std::uint64_t end_collisions, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      end_value_(end_value),
      end_collisions_(end_collisions),
      terminal_(::isatty(STDERR_FILENO)),
      last_print_(std::chrono::steady_clock::now()) {}

std::string format_duration(double s) {
  if (!std::isfinite(s)) return "?";
  if (s >= 1e9) return "over 30 years";  // and no long overflows on the way
  // Round to the unit shown first, so 6839.7 s reads 1h54m, never 113m60s.
  char buffer[64];
  const long seconds = std::lround(std::max(s, 0.0));
  if (seconds < 120) std::snprintf(buffer, sizeof buffer, "%lds", seconds);
  else if (seconds < 7200) std::snprintf(buffer, sizeof buffer, "%ldm%02lds", seconds / 60, seconds % 60);
  else {
    const long minutes = std::lround(s / 60);
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", minutes / 60, minutes % 60);
  }
  return buffer;
}

void Progress::update(double value, std::uint64_t collisions, bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (marks_.empty() || now - marks_.back().when > std::chrono::seconds(1)) marks_.push_back({now, value, collisions});
  while (marks_.size() > 2 && now - marks_.front().when > std::chrono::seconds(60)) marks_.pop_front();
  const auto interval = terminal_ ? std::chrono::seconds(1) : std::chrono::seconds(10);
  if (!force && now - last_print_ < interval) return;
  last_print_ = now;
  const Mark& first = marks_.front();
  const double dt = std::chrono::duration<double>(now - first.when).count();
  const double rate = dt > 0 ? (collisions - first.collisions) / dt : 0.0;
  const double speed = dt > 0 ? (value - first.value) / dt : 0.0;
  double eta = std::numeric_limits<double>::infinity();
  if (std::isfinite(end_value_) && speed > 0) eta = (end_value_ - value) / speed;
  if (end_collisions_ != std::numeric_limits<std::uint64_t>::max() && rate > 0)
    eta = std::min(eta, (end_collisions_ - static_cast<double>(collisions)) / rate);
  char end[32] = "";
  if (std::isfinite(end_value_)) std::snprintf(end, sizeof end, " of %.4g", end_value_);
  std::fprintf(stderr, "%s%s: %s %.4g%s, %.3g collisions, %.3g collisions/s, ETA %s%s", terminal_ ? "\r" : "",
               label_.c_str(), unit_.c_str(), value, end, static_cast<double>(collisions), rate,
               format_duration(eta).c_str(), terminal_ ? "   " : "\n");
  std::fflush(stderr);
}

void Progress::finish() {
  if (terminal_) std::fputc('\n', stderr);
}

}  // namespace granular
