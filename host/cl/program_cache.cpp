// Program builds and the two-level program cache (memory, disk binaries),
// and the check of the OpenCL runtime's own cache (PoCL's) before it is used.
#include "cl/program_cache.hpp"

#include "cl/error.hpp"
#include "cl/kernel_sources.hpp"
#include "image/atomic_file.hpp"
#include "image/message_text.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace clr {
namespace {

// FNV-1a, 64 bit: a stable content hash for cache file names.
std::uint64_t fnv1a(const std::string& text, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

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

std::optional<std::string> read_whole_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad())
    return std::nullopt;
  return std::move(s).str();
}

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

// ---- PoCL's cache: structure checks of the two kinds of file it loads

// An ELF object whose section and loadable segment tables lie inside the file
// (a truncated or garbled .so fails; PoCL would abort in dlopen).
bool is_whole_elf(const std::string& f) {
  auto u16 = [&](std::size_t at) {
    return std::uint64_t(std::uint8_t(f[at])) | std::uint64_t(std::uint8_t(f[at + 1])) << 8;
  };
  auto u32 = [&](std::size_t at) { return u16(at) | u16(at + 2) << 16; };
  auto u64 = [&](std::size_t at) { return u32(at) | u32(at + 4) << 32; };
  if (f.size() < 64 ||
      f.compare(0, 4,
                "\x7f"
                "ELF") != 0 ||
      f[4] != 2 || f[5] != 1)
    return false; // 64-bit little-endian only: what PoCL's CPU device writes here
  const std::uint64_t size = f.size(), phoff = u64(32), shoff = u64(40);
  const std::uint64_t phentsize = u16(54), phnum = u16(56), shentsize = u16(58), shnum = u16(60);
  if (shoff > size || shnum * shentsize > size - shoff || phoff > size || phnum * phentsize > size - phoff)
    return false;
  for (std::uint64_t i = 0; i < phnum; ++i) {
    const std::size_t ph = std::size_t(phoff + i * phentsize);
    if (phentsize < 56 || u32(ph) != 1) // PT_LOAD
      continue;
    const std::uint64_t offset = u64(ph + 8), filesz = u64(ph + 32);
    if (offset > size || filesz > size - offset)
      return false;
  }
  return true;
}

// LLVM bitcode whose top-level blocks (each ENTER_SUBBLOCK with its length in
// 32-bit words) end exactly at the end of the file.
bool is_whole_bitcode(const std::string& f) {
  if (f.size() < 8 || f.size() % 4 != 0 || f.compare(0, 4, "BC\xc0\xde") != 0)
    return false;
  const std::uint64_t total_bits = std::uint64_t(f.size()) * 8;
  std::uint64_t pos = 32;
  auto bits = [&](unsigned n) {
    std::uint64_t v = 0;
    for (unsigned i = 0; i < n; ++i, ++pos)
      v |= std::uint64_t((std::uint8_t(f[std::size_t(pos >> 3)]) >> (pos & 7)) & 1) << i;
    return v;
  };
  auto vbr = [&](unsigned n) {
    std::uint64_t v = 0;
    for (unsigned shift = 0; shift < 64; shift += n - 1) {
      if (pos + n > total_bits)
        return ~std::uint64_t(0);
      const std::uint64_t chunk = bits(n);
      v |= (chunk & ((1u << (n - 1)) - 1)) << shift;
      if (!(chunk >> (n - 1)))
        return v;
    }
    return ~std::uint64_t(0);
  };
  while (pos < total_bits) {
    if (pos + 64 > total_bits || bits(2) != 1) // ENTER_SUBBLOCK, abbreviation width 2 at the top level
      return false;
    if (vbr(8) == ~std::uint64_t(0) || vbr(4) == ~std::uint64_t(0))
      return false;
    pos = (pos + 31) / 32 * 32;
    if (pos + 32 > total_bits)
      return false;
    const std::uint64_t words = bits(32);
    if (words * 32 > total_bits - pos)
      return false;
    pos += words * 32;
  }
  return pos == total_bits;
}

bool structurally_valid(const fs::path& file, const std::string& bytes) {
  const std::string ext = file.extension().string();
  if (ext == ".so")
    return is_whole_elf(bytes);
  if (ext == ".bc")
    return is_whole_bitcode(bytes);
  return true; // build logs and the like: PoCL does not load them
}

// ---- PoCL's cache: the seal, what was found good last time

struct SealEntry {
  std::uint64_t size = 0;
  long long mtime_ns = 0;
  std::string hash;
  bool operator==(const SealEntry&) const = default;
};
using Seal = std::map<std::string, SealEntry>; // path relative to the PoCL cache -> entry

long long mtime_ns(const struct stat& st) {
  return static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
}

Seal read_seal(const fs::path& path) {
  Seal seal;
  const std::optional<std::string> text = read_whole_file(path);
  if (!text)
    return seal;
  std::istringstream lines(*text);
  std::string line;
  if (!std::getline(lines, line) || line != "clraster-pocl-seal-v1")
    return seal; // a garbled seal only costs a fresh check of every file
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string rel;
    SealEntry e;
    if (std::getline(fields, rel, '\t') && fields >> e.size >> e.mtime_ns >> e.hash)
      seal[rel] = e;
  }
  return seal;
}

std::string seal_text(const Seal& seal) {
  std::string text = "clraster-pocl-seal-v1\n";
  for (const auto& [rel, e] : seal)
    text += rel + "\t" + std::to_string(e.size) + " " + std::to_string(e.mtime_ns) + " " + e.hash + "\n";
  return text;
}

// Checks one program directory of PoCL's cache against the seal, adding what
// is new and good to `next`; false when any file in it is broken.
bool check_program_dir(const fs::path& root, const fs::path& dir, const Seal& seal, Seal& next, int& checked) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    struct stat st;
    if (::lstat(it->path().c_str(), &st) != 0 || !S_ISREG(st.st_mode))
      continue;
    const std::string name = it->path().filename().string();
    if (name == "last_accessed" || name.rfind("tempfile_", 0) == 0)
      continue; // PoCL touches the first on every use, and the second are its writes in progress
    ++checked;
    const std::string rel = it->path().lexically_relative(root).generic_string();
    const auto sealed = seal.find(rel);
    if (sealed != seal.end() && sealed->second.size == std::uint64_t(st.st_size) &&
        sealed->second.mtime_ns == mtime_ns(st)) {
      next[rel] = sealed->second;
      continue;
    }
    const std::optional<std::string> bytes = read_whole_file(it->path());
    if (!bytes)
      return false;
    const std::string hash = hex(fnv1a(*bytes));
    if (sealed != seal.end() ? sealed->second.hash != hash : !structurally_valid(it->path(), *bytes))
      return false;
    next[rel] = {bytes->size(), mtime_ns(st), hash};
  }
  return !ec;
}

RuntimeCacheCheck check_pocl_cache(const fs::path& root, const fs::path& seal_path) {
  RuntimeCacheCheck result;
  result.dir = root;
  const Seal seal = read_seal(seal_path);
  Seal next;
  std::error_code ec;
  const auto now = fs::file_time_type::clock::now();
  std::vector<fs::path> program_dirs;
  for (fs::directory_iterator top(root, ec), end; !ec && top != end; top.increment(ec)) {
    if (top->path().filename().string().rfind("tempfile_", 0) == 0) {
      std::error_code age_ec;
      if (now - fs::last_write_time(top->path(), age_ec) > std::chrono::hours(1) && !age_ec &&
          fs::remove(top->path(), age_ec))
        ++result.temp_files_removed;
      continue;
    }
    std::error_code sub_ec;
    if (top->is_directory(sub_ec))
      for (fs::directory_iterator d(top->path(), sub_ec), dend; !sub_ec && d != dend; d.increment(sub_ec))
        program_dirs.push_back(d->path());
  }
  for (const fs::path& dir : program_dirs) {
    Seal mine;
    if (check_program_dir(root, dir, seal, mine, result.files_checked)) {
      next.insert(mine.begin(), mine.end());
    } else {
      std::error_code rm_ec;
      fs::remove_all(dir, rm_ec);
      ++result.programs_removed;
    }
  }
  if (next != seal) {
    try {
      write_file_atomically(seal_path, seal_text(next));
    } catch (const FileWriteError&) {
      // Without a seal the next run checks every file's structure again: slower, not wrong.
    }
  }
  return result;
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

ProgramCache::ProgramCache(ClDevice& device, std::filesystem::path disk_dir)
    : device_(device), disk_dir_(std::move(disk_dir)) {
  if (disk_dir_.empty() || !cache_dir_verdicts().problem(disk_dir_))
    return;
  if (std::optional<std::string> warning = cache_dir_verdicts().take_warning(disk_dir_))
    stats_.warnings.push_back(*warning);
  disk_dir_.clear();
}

ProgramCache::~ProgramCache() {
  const fs::path& pocl = runtime_cache_state().dir;
  if (pocl.empty())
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

std::string ProgramCache::build_options(const std::vector<std::string>& defines) {
  std::string options = "-cl-std=CL1.2";
#if CLR_TILE_H_LOG2 != 4
  // A build with another tile height (CMake CLRASTER_TILE_H_LOG2) passes it
  // on: the kernels' clr_shared.h defaults to 4 like the host's.
  options += " -DCLR_TILE_H_LOG2=" + std::to_string(CLR_TILE_H_LOG2);
#endif
  for (const std::string& d : defines)
    options += " -D" + d;
  return options;
}

cl::Program& ProgramCache::program(const std::string& file, const std::vector<std::string>& defines) {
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
  } else {
    program = build_from_source(label, source, options);
    ++stats_.built_from_source;
    how = "built";
    if (!path.empty())
      save_binary(program, key, path);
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
