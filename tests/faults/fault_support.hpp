// What the fault-injection tests share: running the clraster binary as a
// child (with a timeout, an environment, optionally a lowered address-space
// limit or as an unprivileged user), generated input images, and the checks
// every fault ends with (old file byte for byte, no stray file, one line).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace clr::faults {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1; // -1 when killed by a signal
  int signal = 0;
  std::string out, err;
  std::string all() const {
    return "exit " + std::to_string(exit_code) + " signal " + std::to_string(signal) + "\n" + out + err;
  }
};

struct RunOptions {
  std::map<std::string, std::string> env; // added to (or replacing in) this process's environment
  long long address_space_limit = 0;      // RLIMIT_AS bytes, 0: unchanged
  bool as_nobody = false;                 // through setpriv as uid/gid 65534 (CI runs as root)
  int timeout_s = 60;                     // then SIGKILL: a hang is a failure, not a stuck suite
};

// Runs `args` (args[0] the program) and collects its output and status.
Outcome run(const std::vector<std::string>& args, const RunOptions& options = {});
// The built clraster with `args`.
Outcome clraster(const std::vector<std::string>& args, const RunOptions& options = {});

// A fresh scratch directory for the current test.
fs::path scratch();
// A w x h noise image (seeded) written as PNG or EXR by the extension.
void write_noise_image(const fs::path& path, int w, int h, unsigned seed);
std::string read_bytes(const fs::path& path);
void write_bytes(const fs::path& path, const std::string& bytes);
// Every entry of `dir` (names), sorted.
std::vector<std::string> entries(const fs::path& dir);
// A small scene (one plane, one light, no shadows or transparency: few programs) in `dir`.
fs::path write_small_scene(const fs::path& dir, const std::string& name = "scene.json");
// The path of the LD_PRELOAD shim (write_fault_preload.c).
std::string preload_library();
// Lines in `text` (newline-terminated).
int line_count(const std::string& text);

} // namespace clr::faults
