// Running the clraster binary (or any shell command) from a test: its exit
// status and output, file bytes, and JSON-lines files (manifests, claim logs).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace clr::test {

struct CliRun {
  int status = -1;    // the exit status; -1 when killed by a signal
  std::string output; // stdout and stderr
};

// `p` in single quotes, for a shell command line.
std::string quoted(const std::filesystem::path& p);
// A shell command's exit status and output (stdout and stderr).
CliRun shell(const std::string& command);
// The clraster binary run with `args` (a shell command line's words).
CliRun clraster(const std::string& args);
std::string bytes_of(const std::filesystem::path& p);
// The lines of a JSON-lines file, each parsed.
std::vector<nlohmann::json> json_lines(const std::filesystem::path& p);

} // namespace clr::test
