#pragma once
// Errors a stage reports: bad input (exit 2) versus an internal failure (exit 1).
#include <sstream>
#include <stdexcept>
#include <string>

namespace granular {

// Bad input: a config, a flag or an input file of the wrong kind. The message
// is one line naming the file, the key and what was expected.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A message on one line whatever it quotes (a JSON key may hold a newline).
inline std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

// A number as a message quotes it: `digits` significant digits, as a stream prints them.
inline std::string shown(double x, int digits = 6) {
  std::ostringstream s;
  s.precision(digits);
  s << x;
  return s.str();
}

// An output that cannot be written: the folder is missing or read-only, the
// disk is full, another process writes the same file. Exit 2 as well: the
// user must change something, and nothing half-written is left.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A run that cannot go on for a physical reason (inelastic collapse, jamming).
struct PhysicsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace granular
