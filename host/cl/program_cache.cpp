// Program builds and the two-level program cache (memory, disk binaries),
// and the set-up of the OpenCL runtime's own cache (PoCL's; its checks are
// in pocl_cache_check.cpp) before it is used.
#include "cl/program_cache.hpp"

#include "cl/error.hpp"
#include "cl/kernel_sources.hpp"
#include "cl/pocl_cache_check.hpp"
#include "image/atomic_file.hpp"
#include "image/message_text.hpp"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace clr {
namespace {

using cache_file::check_pocl_cache;
using cache_file::fnv1a;
using cache_file::hex;
using cache_file::read_whole_file;

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string join_defines(const std::vector<std::string>& defines) {
  std::string s;
  for (const std::string& d : defines)
    s += (s.empty() ? "" : " ") + d;
  return s;
}

namespace fs = std::filesystem;

// ---- cache directories: usable or not, decided once per directory and process

struct DirVerdict {
  std::optional<std::string> problem; // why it cannot be used
  bool warned = false;
};

// Whether `dir` can hold the cache: it exists or can be created, and a file
// can be written in it. Remembered per directory for the process, so that a
// broken directory costs one warning, not one per program or renderer.
class CacheDirVerdicts {
public:
  std::optional<std::string> problem(const fs::path& dir) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto [it, fresh] = verdicts_.try_emplace(dir);
    if (fresh)
      it->second.problem = probe(dir);
    return it->second.problem;
  }
  // The warning for an unusable `dir`, the first time only.
  std::optional<std::string> take_warning(const fs::path& dir) {
    std::lock_guard<std::mutex> lock(mutex_);
    DirVerdict& v = verdicts_[dir];
    if (!v.problem || v.warned)
      return std::nullopt;
    v.warned = true;
    return "cache directory " + path_for_message(dir.string()) + " cannot be used (" + *v.problem +
           "): rendering without caching";
  }

private:
  static std::optional<std::string> probe(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec)
      return ec.message();
    if (!fs::is_directory(dir, ec))
      return "not a directory";
    const fs::path probe_file = dir / (".clraster-write-probe-" + std::to_string(::getpid()));
    const int fd = ::open(probe_file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0)
      return std::string(std::strerror(errno));
    const bool written = ::write(fd, "probe\n", 6) == 6;
    const int error = written ? 0 : errno;
    ::close(fd);
    ::unlink(probe_file.c_str());
    if (!written)
      return std::string(std::strerror(error ? error : EIO));
    return std::nullopt;
  }

  std::mutex mutex_;
  std::map<fs::path, DirVerdict> verdicts_;
};

// Process-wide by nature: the runtime reads its cache directory once per
// process, and one warning per directory and process is the promise.
CacheDirVerdicts& cache_dir_verdicts() {
  // Never destroyed: a renderer held in a static (a test's shared renderers,
  // a Python module's) is destroyed at exit, possibly after this would be.
  static CacheDirVerdicts& verdicts = *new CacheDirVerdicts;
  return verdicts;
}

RuntimeCacheCheck& runtime_cache_state() {
  // Once per process, like the runtime's own reading of it; never destroyed,
  // because ~ProgramCache reads it and a renderer may live in a static that
  // is destroyed after this one would be (a segfault at exit).
  static RuntimeCacheCheck& state = *new RuntimeCacheCheck;
  return state;
}

// Clears PoCL's cache directory (when it is ours) after a build failed: the
// runtime may have failed on a broken file there.
bool clear_owned_runtime_cache() {
  const fs::path& dir = runtime_cache_state().dir;
  if (dir.empty())
    return false;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code rm_ec;
    fs::remove_all(it->path(), rm_ec);
  }
  return true;
}

} // namespace

RuntimeCacheCheck configure_runtime_cache(const fs::path& cache_dir) {
  static std::once_flag once;
  std::call_once(once, [&] {
    if (std::getenv("POCL_CACHE_DIR") || std::getenv("POCL_KERNEL_CACHE"))
      return; // the user's choice
    if (cache_dir.empty() || cache_dir_verdicts().problem(cache_dir)) {
      setenv("POCL_KERNEL_CACHE", "0", 1);
      return;
    }
    const fs::path pocl = cache_dir / "pocl";
    std::error_code ec;
    fs::create_directories(pocl, ec);
    if (ec) {
      setenv("POCL_KERNEL_CACHE", "0", 1);
      return;
    }
    runtime_cache_state() = check_pocl_cache(pocl, cache_dir / "pocl.seal");
    setenv("POCL_CACHE_DIR", pocl.c_str(), 1);
  });
  return runtime_cache_state();
}

const RuntimeCacheCheck& runtime_cache_check() {
  return runtime_cache_state();
}

ProgramCache::ProgramCache(ClDevice& device, std::filesystem::path disk_dir, std::vector<std::string> common_defines,
                           std::filesystem::path shared_dir, std::uint32_t lanes)
    : device_(device), disk_dir_(std::move(disk_dir)), shared_dir_(std::move(shared_dir)),
      common_defines_(std::move(common_defines)), lanes_(lanes) {
  if (lanes != 8 && lanes != 16)
    throw std::invalid_argument("ProgramCache: lanes must be 8 or 16 (got " + std::to_string(lanes) + ")");
  if (lanes == 8) // 16 is clr_shared.h's default
    common_defines_.push_back("CLR_LANES_LOG2=3");
  if (shared_dir_ == disk_dir_)
    shared_dir_.clear();
  if (disk_dir_.empty() || !cache_dir_verdicts().problem(disk_dir_))
    return;
  if (std::optional<std::string> warning = cache_dir_verdicts().take_warning(disk_dir_))
    stats_.warnings.push_back(*warning);
  disk_dir_.clear();
}

ProgramCache::~ProgramCache() {
  // Pending binaries are not saved here: a cache held in a static is
  // destroyed at exit, after the runtime's compiler (LLVM, loaded with the
  // platform) has destroyed its own statics, and writing a binary compiles.
  const fs::path& pocl = runtime_cache_state().dir;
  // The runtime writes new files only for programs built from source or
  // unpacked from the shared cache (the user's own binaries carry their
  // kernels, so loading them compiles nothing): otherwise the seal is as the
  // start-up check left it, and walking the whole cache again (0.1-0.4 s
  // for thousands of programs) is saved. A file the runtime does write in
  // such a process is checked by its structure at the next start instead.
  if (pocl.empty() || (stats_.built_from_source == 0 && stats_.loaded_from_shared == 0))
    return;
  try {
    check_pocl_cache(pocl, pocl.parent_path() / "pocl.seal");
  } catch (const std::exception&) {
    // Unsealed files are checked by their structure next time.
  }
}

std::filesystem::path ProgramCache::default_disk_dir() {
  if (const char* dir = std::getenv("CLRASTER_CACHE_DIR"))
    return std::string(dir) == "off" ? std::filesystem::path() : std::filesystem::path(dir);
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"))
    return std::filesystem::path(xdg) / "clraster";
  if (const char* home = std::getenv("HOME"))
    return std::filesystem::path(home) / ".cache" / "clraster";
  return {};
}

std::filesystem::path ProgramCache::default_shared_dir() {
  if (const char* dir = std::getenv("CLRASTER_SHARED_CACHE_DIR"))
    return std::string(dir) == "off" ? std::filesystem::path() : std::filesystem::path(dir);
  return "/var/cache/clraster";
}

std::string ProgramCache::build_options(const std::vector<std::string>& defines) {
  std::string options = "-cl-std=CL1.2";
  for (const std::string& d : defines)
    options += " -D" + d;
  return options;
}

cl::Program& ProgramCache::program(const std::string& file, const std::vector<std::string>& own_defines) {
  std::vector<std::string> defines = own_defines;
  defines.insert(defines.end(), common_defines_.begin(), common_defines_.end());
  std::string options = build_options(defines);
  std::string source = expand_kernel_source(file);
  std::string key = hex(fnv1a(device_.info().describe(), fnv1a(options, fnv1a(source))));
  auto it = programs_.find(key);
  if (it != programs_.end()) {
    ++stats_.reused_in_memory;
    return it->second;
  }
  cl::Program built = build(file + (defines.empty() ? "" : " [" + join_defines(defines) + "]"), source, options, key);
  return programs_.emplace(key, std::move(built)).first->second;
}

cl::Kernel ProgramCache::kernel(const std::string& file, const std::vector<std::string>& defines,
                                const std::string& name) {
  cl::Program& p = program(file, defines);
  return cl_call("clCreateKernel(" + name + ")", [&] { return cl::Kernel(p, name.c_str()); });
}

cl::Program ProgramCache::build(const std::string& label, const std::string& source, const std::string& options,
                                const std::string& key) {
  auto t0 = std::chrono::steady_clock::now();
  std::filesystem::path path = disk_dir_.empty() ? disk_dir_ : disk_dir_ / (key + ".bin");
  cl::Program program;
  std::string how;
  if (!path.empty() && try_load_binary(path, key, options, program)) {
    ++stats_.loaded_from_disk;
    how = "disk-hit";
  } else if (!shared_dir_.empty() && try_load_binary(shared_dir_ / (key + ".bin"), key, options, program)) {
    ++stats_.loaded_from_shared;
    how = "shared-hit";
  } else {
    program = build_from_source(label, source, options);
    ++stats_.built_from_source;
    how = "built";
    if (!path.empty())
      pending_saves_.push_back({key, path});
  }
  double ms = ms_since(t0);
  stats_.compile_ms += ms;
  std::ostringstream line;
  line << label << " " << how << " " << static_cast<int>(ms + 0.5) << " ms";
  stats_.programs.push_back(line.str());
  return program;
}

// Our kernels always build: a failure may come from a broken file in the
// runtime's cache, so that cache is cleared (when it is ours) and the build
// tried once more before the error is reported.
cl::Program ProgramCache::build_from_source(const std::string& label, const std::string& source,
                                            const std::string& options) {
  auto attempt = [&] {
    return cl_call("clBuildProgram(" + label + ")", [&] {
      cl::Program program(device_.context(), source);
      program.build(std::vector<cl::Device>{device_.device()}, options.c_str());
      return program;
    });
  };
  try {
    return attempt();
  } catch (const ClError&) {
    if (!clear_owned_runtime_cache())
      throw;
    stats_.warnings.push_back("a program build failed with the runtime's kernel cache in place; cache cleared and "
                              "built again");
    return attempt();
  }
}

// A cache file is one header line naming the program's key and the binary's
// size and hash, then the binary: a file holding another program's (or a
// truncated) binary is never trusted, whatever the device would accept.
std::string binary_header(const std::string& key, const std::vector<unsigned char>& binary) {
  std::string bytes(binary.begin(), binary.end());
  return "clraster-program-v1 " + key + " " + std::to_string(binary.size()) + " " + hex(fnv1a(bytes)) + "\n";
}

bool ProgramCache::try_load_binary(const std::filesystem::path& path, const std::string& key,
                                   const std::string& options, cl::Program& out) {
  const std::optional<std::string> file = read_whole_file(path);
  const std::size_t newline = file ? file->find('\n') : std::string::npos;
  if (newline == std::string::npos)
    return false;
  std::vector<unsigned char> bytes(file->begin() + std::ptrdiff_t(newline + 1), file->end());
  if (bytes.empty() || file->substr(0, newline + 1) != binary_header(key, bytes))
    return false;
  try {
    cl::Program::Binaries binaries{bytes};
    out = cl::Program(device_.context(), {device_.device()}, binaries);
    out.build(std::vector<cl::Device>{device_.device()}, options.c_str());
    return true;
  } catch (const cl::Error&) {
    return false; // stale or foreign binary: rebuild from source and overwrite it
  }
}

void ProgramCache::save_pending_binaries() {
  if (pending_saves_.empty())
    return;
  auto t0 = std::chrono::steady_clock::now();
  for (const PendingSave& p : pending_saves_)
    save_binary(programs_.at(p.key), p.key, p.path);
  pending_saves_.clear();
  // The runtime compiles a work-group-size-generic kernel for each binary.
  stats_.compile_ms += ms_since(t0);
}

void ProgramCache::save_binary(const cl::Program& program, const std::string& key, const std::filesystem::path& path) {
  try {
    std::vector<std::vector<unsigned char>> binaries = program.getInfo<CL_PROGRAM_BINARIES>();
    if (binaries.empty() || binaries.front().empty())
      return;
    const std::vector<unsigned char>& binary = binaries.front();
    // Atomic: a concurrent reader (another clraster) sees all or nothing.
    write_file_atomically(path, binary_header(key, binary) + std::string(binary.begin(), binary.end()));
  } catch (const FileWriteError& e) {
    // The cache is an optimisation: failing to write it must not fail a render.
    if (stats_.warnings.empty())
      stats_.warnings.push_back(std::string("program cache not written: ") + e.what());
  } catch (const cl::Error&) {
  }
}

} // namespace clr
