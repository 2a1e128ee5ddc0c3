// Program builds and the two-level program cache (memory, disk binaries).
#include "cl/program_cache.hpp"

#include "cl/error.hpp"
#include "cl/kernel_sources.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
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

} // namespace

ProgramCache::ProgramCache(ClDevice& device, std::filesystem::path disk_dir)
    : device_(device), disk_dir_(std::move(disk_dir)) {}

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
    cl_call("clBuildProgram(" + label + ")", [&] {
      program = cl::Program(device_.context(), source);
      program.build(std::vector<cl::Device>{device_.device()}, options.c_str());
    });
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

// A cache file is one header line naming the program's key and the binary's
// size and hash, then the binary: a file holding another program's (or a
// truncated) binary is never trusted, whatever the device would accept.
std::string binary_header(const std::string& key, const std::vector<unsigned char>& binary) {
  std::string bytes(binary.begin(), binary.end());
  return "clraster-program-v1 " + key + " " + std::to_string(binary.size()) + " " + hex(fnv1a(bytes)) + "\n";
}

bool ProgramCache::try_load_binary(const std::filesystem::path& path, const std::string& key,
                                   const std::string& options, cl::Program& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return false;
  std::string header;
  std::getline(in, header);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), {});
  if (bytes.empty() || header + "\n" != binary_header(key, bytes))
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
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    std::filesystem::path tmp = path;
    tmp += ".tmp" + std::to_string(::getpid()); // unique per concurrent process
    {
      std::ofstream out(tmp, std::ios::binary);
      out << binary_header(key, binaries.front());
      out.write(reinterpret_cast<const char*>(binaries.front().data()),
                static_cast<std::streamsize>(binaries.front().size()));
      if (!out)
        return;
    }
    std::filesystem::rename(tmp, path, ec); // atomic: a concurrent reader sees all or nothing
  } catch (const std::exception&) {
    // The cache is an optimisation: failing to write it must not fail a render.
  }
}

} // namespace clr
