#include "faults/fault_support.hpp"

#include "image/image_write.hpp"
#include "support/test_paths.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace clr::faults {

namespace {

std::string drain(int fd) {
  std::string s;
  char buf[4096];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;)
    s.append(buf, std::size_t(n));
  return s;
}

} // namespace

Outcome run(const std::vector<std::string>& given, const RunOptions& options) {
  std::vector<std::string> args = given;
  if (options.as_nobody)
    args.insert(args.begin(), {"setpriv", "--reuid=65534", "--regid=65534", "--clear-groups", "--"});
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    std::string entry = *e;
    if (!options.env.count(entry.substr(0, entry.find('='))))
      env_strings.push_back(entry);
  }
  for (const auto& [k, v] : options.env)
    env_strings.push_back(k + "=" + v);
  std::vector<char*> argv, envp;
  for (std::string& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  for (std::string& e : env_strings)
    envp.push_back(e.data());
  envp.push_back(nullptr);
  // Output goes to files, not pipes: a child that is killed mid-write, or
  // one that writes a lot, can neither block on a full pipe nor lose output.
  char out_name[] = "/tmp/clraster-fault-out-XXXXXX", err_name[] = "/tmp/clraster-fault-err-XXXXXX";
  const int out_fd = ::mkstemp(out_name), err_fd = ::mkstemp(err_name);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(out_fd, 1);
    ::dup2(err_fd, 2);
    if (options.address_space_limit > 0) {
      rlimit limit{rlim_t(options.address_space_limit), rlim_t(options.address_space_limit)};
      ::setrlimit(RLIMIT_AS, &limit);
    }
    ::alarm(unsigned(options.timeout_s)); // SIGALRM ends a hung child
    ::execvpe(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  Outcome r;
  if (WIFEXITED(status))
    r.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    r.signal = WTERMSIG(status);
  ::lseek(out_fd, 0, SEEK_SET);
  ::lseek(err_fd, 0, SEEK_SET);
  r.out = drain(out_fd);
  r.err = drain(err_fd);
  ::close(out_fd);
  ::close(err_fd);
  ::unlink(out_name);
  ::unlink(err_name);
  return r;
}

Outcome clraster(const std::vector<std::string>& args, const RunOptions& options) {
  std::vector<std::string> full{test::clraster_binary().string()};
  full.insert(full.end(), args.begin(), args.end());
  return run(full, options);
}

fs::path scratch() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = test::scratch_dir(std::string("faults/") + info->test_suite_name() + "." + info->name());
  fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                           fs::perms::others_exec);
  return dir;
}

void write_noise_image(const fs::path& path, int w, int h, unsigned seed) {
  FloatImage img = make_float_image(w, h, 3);
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (float& v : img.pixels)
    v = unit(random);
  write_image(path, img);
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

fs::path write_small_scene(const fs::path& dir, const std::string& name) {
  const fs::path path = dir / name;
  write_bytes(path, R"({
  "format": "clraster-scene/1",
  "image": { "width": 40, "height": 30 },
  "camera": { "eye": [0, 2, 4], "target": [0, 0, 0] },
  "lights": [ { "type": "directional", "direction": [-1, -2, -1] } ],
  "objects": [ { "primitive": "plane", "size": [4, 4] } ],
  "render": { "transparency": { "method": "none" } }
})");
  return path;
}

std::string preload_library() {
  return CLRASTER_FAULT_PRELOAD;
}

int line_count(const std::string& text) {
  return int(std::count(text.begin(), text.end(), '\n'));
}

} // namespace clr::faults
