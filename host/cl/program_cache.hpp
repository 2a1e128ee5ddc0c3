// Builds OpenCL programs from the embedded kernel sources with -D options and
// caches them: in memory for the process, and on disk as device binaries keyed
// by (expanded source, options, device, driver), so a second run of the same
// scene skips compilation. Compile time is accounted here, apart from render time.
#pragma once

#include "cl/device.hpp"
#include "clraster/stats.hpp"

#include <CL/opencl.hpp>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace clr {

// The OpenCL runtime's own compiler cache. PoCL keeps compiled kernels under
// POCL_CACHE_DIR and aborts the process on a truncated or garbled file there,
// so clraster owns that directory: `cache_dir`/pocl, checked before the
// platform loads (every file against the seal written when it was last found
// good; new files by their structure: ELF objects, LLVM bitcode), and each
// program directory holding a broken file removed, so PoCL builds it again.
// PoCL's stale temporary files (over an hour old) are removed too. Empty
// `cache_dir`, or one that cannot be created or written: PoCL's kernel cache
// is turned off (POCL_KERNEL_CACHE=0). A POCL_CACHE_DIR or POCL_KERNEL_CACHE
// set by the user is left alone. PoCL reads its environment once, when the
// first OpenCL call loads the platform: only the first call in a process has
// an effect (ClDevice makes it with default_disk_dir()).
struct RuntimeCacheCheck {
  std::filesystem::path dir; // where PoCL caches; empty when its cache is off or the user's
  int files_checked = 0, programs_removed = 0, temp_files_removed = 0;
};
RuntimeCacheCheck configure_runtime_cache(const std::filesystem::path& cache_dir);
// The result of the call that took effect (files_checked etc. of this process).
const RuntimeCacheCheck& runtime_cache_check();

class ProgramCache {
public:
  // `disk_dir` empty: no disk cache. default_disk_dir() follows CLRASTER_CACHE_DIR,
  // XDG_CACHE_HOME, HOME ("off" in CLRASTER_CACHE_DIR disables it). A
  // directory that cannot be created or written gives one warning (in
  // stats().warnings, once per directory and process) and no disk cache.
  // `common_defines` are added to every program's (the renderer's tile height:
  // every pass's programs must agree on it). `shared_dir`, when not empty, is
  // a read-only cache consulted after `disk_dir` misses: one that
  // `clraster warm` filled for every user of the machine (default_shared_dir()).
  // `lanes` (16 or 8) is the kernels' vector width (clr_shared.h, CLR_LANES):
  // every program is built for it, and passes size their launches by lanes().
  ProgramCache(ClDevice& device, std::filesystem::path disk_dir, std::vector<std::string> common_defines = {},
               std::filesystem::path shared_dir = {}, std::uint32_t lanes = 16);
  // Seals what the runtime added to its (owned) cache while this one was in
  // use, so the next process checks those files by content, not only by form.
  // Binaries still pending are not written (see save_pending_binaries).
  ~ProgramCache();
  ProgramCache(const ProgramCache&) = delete;
  ProgramCache& operator=(const ProgramCache&) = delete;
  static std::filesystem::path default_disk_dir();
  // CLRASTER_SHARED_CACHE_DIR ("off": none), else /var/cache/clraster.
  static std::filesystem::path default_shared_dir();

  // Writes the binaries of the programs built from source since the last call
  // to the disk cache. The renderer calls it after a frame, not at build time:
  // by then the runtime has compiled each launched kernel for its work-group
  // size (PoCL: 0.5-1 s per kernel, inside the first frame), and PoCL's
  // binary carries those compiled kernels, so a process that loads the binary
  // into an empty runtime cache compiles nothing at all. A caller that builds
  // programs without the renderer calls it itself before it is done.
  void save_pending_binaries();

  cl::Program& program(const std::string& file, const std::vector<std::string>& defines);
  cl::Kernel kernel(const std::string& file, const std::vector<std::string>& defines, const std::string& name);
  const CompileStats& stats() const { return stats_; }
  std::uint32_t lanes() const { return lanes_; }
  // The options string a program is built with (also part of the cache key).
  static std::string build_options(const std::vector<std::string>& defines);

private:
  cl::Program build(const std::string& file, const std::string& source, const std::string& options,
                    const std::string& key);
  bool try_load_binary(const std::filesystem::path& path, const std::string& key, const std::string& options,
                       cl::Program& out);
  void save_binary(const cl::Program& program, const std::string& key, const std::filesystem::path& path);
  cl::Program build_from_source(const std::string& label, const std::string& source, const std::string& options);

  ClDevice& device_;
  std::filesystem::path disk_dir_;
  std::filesystem::path shared_dir_;
  std::vector<std::string> common_defines_;
  std::uint32_t lanes_;
  struct PendingSave {
    std::string key;
    std::filesystem::path path;
  };
  std::vector<PendingSave> pending_saves_;
  std::map<std::string, cl::Program> programs_;
  CompileStats stats_;
};

} // namespace clr
