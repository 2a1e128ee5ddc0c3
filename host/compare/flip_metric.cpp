// Consumes two image files; produces NVIDIA FLIP's mean error by running
// python3 with the PyPI package flip-evaluator in a child process. Absent
// (nullopt) whenever python3 or the package is missing or the run fails, so
// the C++ tool works without it.
#include "compare/image_compare.hpp"

#include <cctype>
#include <cstdlib>
#include <fcntl.h>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace clr {
namespace {

constexpr const char* kScript = R"(import sys
try:
    import flip_evaluator as flip
except Exception:
    sys.exit(3)
_, mean, _ = flip.evaluate(sys.argv[1], sys.argv[2], sys.argv[3])
print("FLIP_MEAN=%.9g" % mean)
)";

// Runs argv (searched on PATH) with stdout captured and stderr discarded;
// nullopt unless it exits with status 0.
std::optional<std::string> run_capture(const std::vector<std::string>& argv) {
  int fds[2];
  if (::pipe(fds) != 0)
    return std::nullopt;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  std::vector<char*> args;
  for (const std::string& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  std::string out;
  if (spawned == 0) {
    char buf[4096];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;)
      out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (spawned != 0)
    return std::nullopt;
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return std::nullopt;
  return out;
}

bool is_exr(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".exr";
}

} // namespace

std::optional<double> flip_mean_error(const std::filesystem::path& reference, const std::filesystem::path& test) {
  const std::string mode = is_exr(reference) && is_exr(test) ? "HDR" : "LDR";
  const std::optional<std::string> out =
      run_capture({"python3", "-c", kScript, reference.string(), test.string(), mode});
  if (!out)
    return std::nullopt;
  const std::size_t at = out->rfind("FLIP_MEAN=");
  if (at == std::string::npos)
    return std::nullopt;
  char* end = nullptr;
  const char* begin = out->c_str() + at + 10;
  const double value = std::strtod(begin, &end);
  if (end == begin)
    return std::nullopt;
  return value;
}

} // namespace clr
