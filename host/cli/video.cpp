#include "cli/video.hpp"

#include "image/message_text.hpp"

#include <cerrno>
#include <cstring>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace clr::sequence {
namespace {

namespace fs = std::filesystem;

// Runs argv[0] from PATH; its exit status, or -1 with errno set when it could not start.
int run_program(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int error = ::posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  if (error != 0) {
    errno = error;
    return -1;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

} // namespace

void encode_video(const std::string& pattern, int first, int last, double fps, const fs::path& out) {
  const fs::path partial =
      out.parent_path() / (".clraster-" + std::to_string(::getpid()) + "-" + out.filename().string() + ".partial");
  const std::string rate = std::to_string(fps);
  const int status = run_program({"ffmpeg",
                                  "-nostdin",
                                  "-loglevel",
                                  "error",
                                  "-y",
                                  "-framerate",
                                  rate,
                                  "-start_number",
                                  std::to_string(first),
                                  "-i",
                                  pattern,
                                  "-frames:v",
                                  std::to_string(last - first + 1),
                                  "-vf",
                                  "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                  "-c:v",
                                  "libx264",
                                  "-pix_fmt",
                                  "yuv420p",
                                  "-f",
                                  "mp4",
                                  partial.string()});
  const std::string name = path_for_message(out.string());
  if (status < 0)
    throw std::runtime_error("--video " + name + ": cannot run ffmpeg (" + std::strerror(errno) +
                             "); install it (Debian package ffmpeg, scripts/install-deps.sh)");
  if (status != 0) {
    std::error_code ec;
    fs::remove(partial, ec);
    throw std::runtime_error("--video " + name + ": ffmpeg failed (exit status " + std::to_string(status) +
                             ", its message above)");
  }
  fs::rename(partial, out);
}

} // namespace clr::sequence
