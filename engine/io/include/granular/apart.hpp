#pragma once
// Reading a damaged file in a child process. HDF5 1.10 trusts its metadata:
// a flipped byte in a link table can make it free a wild pointer and die of
// SIGSEGV, which no check in this process could turn into a refusal. So the
// first full reading of an input (its checks and its checksum) runs in a
// forked child; the parent reads the file only once the child has read all of
// it and returned.
#include <functional>
#include <string>

namespace granular {

// Runs `check` in a child. An InputError it throws is thrown here with the
// same message; any other exception becomes std::runtime_error; a child
// killed by a signal becomes InputError(`crashed` + " (signal N)").
void check_apart(const std::function<void()>& check, const std::string& crashed);

}  // namespace granular
