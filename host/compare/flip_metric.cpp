// Consumes two image files; produces NVIDIA FLIP's mean error by running
// Python with the PyPI package flip-evaluator in a child process. A missing
// Python or package, or a failed run, is an error saying what to install:
// compare never prints a shorter list of metrics without saying so.
#include "compare/image_compare.hpp"

#include "image/message_text.hpp"

#include <cctype>
#include <cstdlib>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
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
try:
    _, mean, _ = flip.evaluate(sys.argv[1], sys.argv[2], sys.argv[3])
except Exception as e:
    print("FLIP_ERROR=%s" % str(e).replace("\n", " "))
    sys.exit(4)
print("FLIP_MEAN=%.9g" % mean)
)";

struct Captured {
  bool started = false;
  int status = -1; // exit status, -1 when killed by a signal
  std::string out;
};

// Runs argv (searched on PATH) with stdout captured and stderr discarded.
Captured run_capture(const std::vector<std::string>& argv) {
  Captured result;
  int fds[2];
  if (::pipe(fds) != 0)
    return result;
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
    return result;
  result.started = true;
  result.out = std::move(out);
  int status = 0;
  if (::waitpid(pid, &status, 0) == pid && WIFEXITED(status))
    result.status = WEXITSTATUS(status);
  return result;
}

// CLRASTER_PYTHON, else the environment scripts/install-deps.sh makes, else python3 on PATH.
std::string flip_python() {
  if (const char* python = std::getenv("CLRASTER_PYTHON"); python && *python)
    return python;
  const char* venv = "/opt/clraster/venv/bin/python3";
  return ::access(venv, X_OK) == 0 ? venv : "python3";
}

[[noreturn]] void unavailable(const std::string& why) {
  throw std::runtime_error("FLIP not available: " + why +
                           " (install it: bash scripts/install-deps.sh; or leave FLIP out with --no-flip)");
}

bool is_exr(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".exr";
}

} // namespace

double flip_mean_error(const std::filesystem::path& reference, const std::filesystem::path& test) {
  const std::string mode = is_exr(reference) && is_exr(test) ? "HDR" : "LDR";
  const std::string python = flip_python();
  const Captured run = run_capture({python, "-c", kScript, reference.string(), test.string(), mode});
  if (!run.started)
    unavailable("cannot run " + shorten_for_message(python));
  if (run.status == 3)
    unavailable(shorten_for_message(python) + " cannot import the PyPI package flip-evaluator");
  const std::size_t error_at = run.out.rfind("FLIP_ERROR=");
  if (error_at != std::string::npos)
    throw std::runtime_error("FLIP failed: " + shorten_for_message(run.out.substr(error_at + 11)));
  const std::size_t at = run.out.rfind("FLIP_MEAN=");
  char* end = nullptr;
  const char* begin = at == std::string::npos ? nullptr : run.out.c_str() + at + 10;
  const double value = begin ? std::strtod(begin, &end) : 0.0;
  if (run.status != 0 || !begin || end == begin)
    unavailable(shorten_for_message(python) + " exited with status " + std::to_string(run.status));
  return value;
}

} // namespace clr
