#include "granular/output_check.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <vector>

#include "granular/error.hpp"

namespace granular {
namespace {

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

void check_output_paths(const StageSpec& spec, const StageArgs& args) {
  const std::string& out = args.out;
  if (out.empty()) throw OutputError("--out: an empty name; expected the path of the output file");
  if (out.back() == '/')
    throw OutputError(out + ": --out: names a folder; expected the path of a file in an existing, writable folder");
  // What the stage renames into place or creates beside it.
  std::vector<std::string> written = {out, out + ".lock"};
  if (spec.resumable) written.push_back(checkpoint_path(out));
  for (const std::string& path : written) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) continue;  // a new name (or a dangling symlink: renamed over, not followed)
    if (!S_ISREG(st.st_mode))
      throw OutputError(path + ": --out: not a regular file (" + kind_of(st.st_mode) +
                        "); expected a regular file or a new name, which the stage replaces");
  }
  std::error_code ec;
  for (const auto& [flag, input] : {std::pair<std::string, std::string>{"--in", args.in}, {"--config", args.config}}) {
    if (input.empty()) continue;
    for (const std::string& path : written)
      if (std::filesystem::equivalent(path, input, ec) && !ec)
        throw OutputError(path + ": --out: the same file as " + flag + " " + input +
                          "; expected an output apart from the inputs, which a stage never overwrites");
  }
}

}  // namespace granular
