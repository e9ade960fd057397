#pragma once
// Errors a stage reports: bad input (exit 2) versus an internal failure (exit 1).
#include <stdexcept>
#include <string>

namespace granular {

// Bad input: a config, a flag or an input file of the wrong kind. The message
// is one line naming the file, the key and what was expected.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A run that cannot go on for a physical reason (inelastic collapse, jamming).
struct PhysicsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace granular
