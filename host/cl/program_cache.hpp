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

class ProgramCache {
public:
  // `disk_dir` empty: no disk cache. default_disk_dir() follows CLRASTER_CACHE_DIR,
  // XDG_CACHE_HOME, HOME ("off" in CLRASTER_CACHE_DIR disables it).
  ProgramCache(ClDevice& device, std::filesystem::path disk_dir);
  static std::filesystem::path default_disk_dir();

  cl::Program& program(const std::string& file, const std::vector<std::string>& defines);
  cl::Kernel kernel(const std::string& file, const std::vector<std::string>& defines, const std::string& name);
  const CompileStats& stats() const { return stats_; }
  // The options string a program is built with (also part of the cache key).
  static std::string build_options(const std::vector<std::string>& defines);

private:
  cl::Program build(const std::string& file, const std::string& source, const std::string& options,
                    const std::string& key);
  bool try_load_binary(const std::filesystem::path& path, const std::string& key, const std::string& options,
                       cl::Program& out);
  void save_binary(const cl::Program& program, const std::string& key, const std::filesystem::path& path);

  ClDevice& device_;
  std::filesystem::path disk_dir_;
  std::map<std::string, cl::Program> programs_;
  CompileStats stats_;
};

} // namespace clr
