#include "granular/stage.hpp"

#include <fcntl.h>
#include <malloc.h>
#include <sys/stat.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "granular/apart.hpp"
#include "granular/content_seal.hpp"
#include "granular/error.hpp"
#include "granular/output_check.hpp"

namespace granular {

extern const char* const version_text;

int run_stage(int argc, char** argv, const StageSpec& spec,
              const std::function<int(const StageArgs&, const Scene&)>& body) {
  // A fixed mmap threshold: glibc's own rises to the largest block freed, after which the
  // MiB buffers of HDF5 and the seal come from the heap, which does not shrink, and a long
  // run's peak RSS grows with its length (docs/PERFORMANCE.md, "Memory in long runs").
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
  CLI::App app(spec.description, spec.name);
  StageArgs args;
  app.add_option("--config", args.config, "scene JSON (config/scene.schema.json)")->required();
  if (!spec.input_stage.empty())
    app.add_option("--in", args.in, "input HDF5 written by `" + spec.input_stage + "`")->required();
  app.add_option("--out", args.out, "output HDF5 (written under a temporary name, renamed when done)")->required();
  if (spec.resumable) app.add_flag("--resume", args.resume, "continue from the checkpoint beside --out");
  if (spec.shares_packings)
    app.add_option("--packings", args.packings,
                   "folder of packings shared between scenes that differ only outside the packing's keys "
                   "(made there if absent, taken from there if present)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << spec.name << ": " << e.what() << " (see --help)\n";
    return 2;
  }
  try {
    check_output_paths(spec, args);  // before any work: a rename over a device or an input destroys it
    Scene scene = load_scene(args.config);
    OutputLock lock(args.out);
    if (!spec.resumable) remove_leftovers(args.out, ".tmp-");
    return body(args, scene);
  } catch (const InputError& e) {
    std::cerr << spec.name << ": " << one_line(e.what()) << "\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << spec.name << ": " << one_line(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << spec.name << ": internal error: " << one_line(e.what()) << "\n";
    return 1;
  }
}

namespace {

// The input at `path` opened, with the stage that wrote it checked.
h5::File open_written_by(const std::string& path, const std::string& stage) {
  const std::string want = "; expected an HDF5 file written by `" + stage + "`";
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path + ": --in: not an HDF5 file" + want);
  h5::File f = [&] {
    try {
      return h5::File::open(path);
    } catch (const InputError&) {
      throw InputError(path + ": --in: cannot open as HDF5 (truncated or damaged)" + want);
    }
  }();
  if (!h5::has_attr(f, "/parameters", "stage"))
    throw InputError(path + ": /parameters@stage: missing; expected a file written by `" + stage + "`");
  std::string writer = h5::read_attr_string(f, "/parameters", "stage");
  if (writer != stage)
    throw InputError(path + ": /parameters@stage: written by `" + writer + "`, expected `" + stage + "`");
  return f;
}

}  // namespace

h5::File open_input(const std::string& path, const std::string& stage) {
  std::error_code ec;
  const std::string want = "; expected an HDF5 file written by `" + stage + "`";
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": --in: no such file" + want);
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": --in: not a regular file" + want);
  // Files of earlier versions carry no checksum; their contents are checked where they are read.
  check_apart(
      [&] {
        verify_seal(open_written_by(path, stage), "/parameters",
                    "a damaged file; expected the file as `" + stage + "` wrote it (run it again)");
      },
      path + ": --in: the HDF5 library crashed reading it: its metadata is damaged" + want);
  return open_written_by(path, stage);
}

OutputLock::OutputLock(const std::string& out, bool wait) : path_(out + ".lock") {
  while (true) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw OutputError(out + ": --out: cannot create files beside it (" + std::strerror(errno) +
                        "); expected an existing, writable folder");
    // A record lock (fcntl), not flock: it belongs to this process, so a check it forks
    // (check_apart) does not hold it too, and it goes the moment this process dies.
    struct flock whole {};
    whole.l_type = F_WRLCK;
    whole.l_whence = SEEK_SET;  // from the start, length 0: the whole file
    int locked;
    while ((locked = ::fcntl(fd_, wait ? F_SETLKW : F_SETLK, &whole)) != 0 && errno == EINTR) {
    }
    if (locked != 0) {
      const int error = errno;
      char holder[32] = {};
      const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
      ::close(fd_);
      fd_ = -1;
      if (error != EACCES && error != EAGAIN)
        throw OutputError(out + ": --out: cannot lock " + path_ + " (" + std::strerror(error) +
                          "); expected a folder whose file system takes locks");
      throw OutputError(out + ": --out: another process (pid " + std::string(holder, n > 0 ? n : 0) +
                        ") is writing it now; expected one writer per output");
    }
    // The previous holder may have removed the file between our open and lock: lock the one that is there.
    struct stat held {
    }, named{};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev)
      break;
    ::close(fd_);
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // Only the holder's pid in messages is lost; the lock itself holds.
  }
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still holding the lock
  ::close(fd_);
}

void remove_leftovers(const std::string& out, const std::string& infix, const std::string& keep) {
  const std::filesystem::path target(out);
  const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
  const std::string prefix = target.filename().string() + infix;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && name != std::filesystem::path(keep).filename().string())
      std::filesystem::remove(entry.path(), ec);
  }
}

AtomicOutput::AtomicOutput(std::string path) : path_(std::move(path)) {
  temporary_ = path_ + ".tmp-" + std::to_string(::getpid());
}

AtomicOutput::AtomicOutput(std::string path, std::string temporary)
    : path_(std::move(path)), temporary_(std::move(temporary)) {}

AtomicOutput::~AtomicOutput() {
  if (!committed_ && !keep_) std::remove(temporary_.c_str());
}

void AtomicOutput::commit() {
  std::error_code ec;
  std::filesystem::rename(temporary_, path_, ec);
  if (ec)
    throw OutputError(path_ + ": --out: cannot rename " + temporary_ + " to it (" + ec.message() +
                      "); expected a writable folder");
  committed_ = true;
}

void write_output(const StageArgs& args, const Scene& scene, const std::string& stage,
                  const std::function<void(const h5::File&)>& fill) {
  AtomicOutput out(args.out);
  h5::File f = h5::File::create(out.temporary());
  write_provenance(f, scene, stage, args.in);
  fill(f);
  seal(f, "/parameters");  // last: over everything written
  f.finish();  // a full disk shows here, before the rename
  out.commit();
}

void write_provenance(const h5::File& f, const Scene& scene, const std::string& stage, const std::string& input_path) {
  h5::make_group(f, "/h5md/creator");
  h5::make_group(f, "/h5md/author");
  h5::write_attr(f, "/h5md", "version", std::vector<std::int64_t>{1, 1});
  h5::write_attr(f, "/h5md/creator", "name", std::string("granular-shear ") + stage);
  h5::write_attr(f, "/h5md/creator", "version", std::string(version_text));
  const char* user = std::getenv("USER");
  h5::write_attr(f, "/h5md/author", "name", std::string(user ? user : "unknown"));
  h5::make_group(f, "/parameters");
  h5::write_attr(f, "/parameters", "scene_json", scene.json.dump());
  h5::write_attr(f, "/parameters", "stage", stage);
  h5::write_attr(f, "/parameters", "version", std::string(version_text));
  h5::write_attr(f, "/parameters", "input_sha256", input_path.empty() ? std::string() : sha256_of_file(input_path));
  h5::write_attr(f, "/parameters", "diameter", scene.diameter);
  h5::write_attr(f, "/parameters", "solid_fraction_definition", std::string("N pi sigma^3 / 6 / (Lx Ly Lz)"));
}

}  // namespace granular
