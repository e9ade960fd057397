#pragma once
// Progress of a long run on stderr: a live line on a terminal, a plain line
// every ten seconds otherwise. Rates are rolling (the last minute), not
// averages since the start.
#include <chrono>
#include <cstdint>
#include <deque>
#include <string>

namespace granular {

class Progress {
 public:
  Progress(std::string label, double end_value, std::uint64_t end_collisions, std::string unit);
  // Called often; prints only when it is time to.
  void update(double value, std::uint64_t collisions, bool force = false);
  void finish();

 private:
  struct Mark {
    std::chrono::steady_clock::time_point when;
    double value;
    std::uint64_t collisions;
  };
  std::string label_, unit_;
  double end_value_;
  std::uint64_t end_collisions_;
  bool terminal_;
  std::deque<Mark> marks_;
  std::chrono::steady_clock::time_point last_print_;
};

std::string format_duration(double seconds);

}  // namespace granular
