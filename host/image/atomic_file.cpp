// Consumes a target path and the bytes of a whole file; produces that file,
// replaced atomically (see atomic_file.hpp), or a FileWriteError and no change.
//
// How: on Linux the bytes go to an unnamed file (O_TMPFILE) in the target's
// directory, so a process killed at any point while writing leaves nothing
// behind; once written, fsync'ed and closed it is linked under a unique
// temporary name and renamed over the target (the only window in which a kill
// leaves a temporary file is between those two calls). Filesystems without
// O_TMPFILE get a named temporary file from the start.
#include "image/atomic_file.hpp"

#include "image/message_text.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace clr {
namespace fs = std::filesystem;

namespace {

constexpr int kMaxSymlinkHops = 40; // as the kernel's own limit (ELOOP)

[[noreturn]] void fail_errno(const fs::path& path, int error) {
  throw FileWriteError(path, std::strerror(error));
}

// The file `path` names after following symlinks (a dangling link names the
// file it would create); errors name `path`.
fs::path resolve_symlinks(const fs::path& path) {
  fs::path p = path;
  for (int hops = 0;; ++hops) {
    struct stat st;
    if (::lstat(p.c_str(), &st) != 0) {
      if (errno == ENOENT)
        return p;
      fail_errno(path, errno);
    }
    if (!S_ISLNK(st.st_mode))
      return p;
    if (hops == kMaxSymlinkHops)
      fail_errno(path, ELOOP);
    std::error_code ec;
    const fs::path target = fs::read_symlink(p, ec);
    if (ec)
      throw FileWriteError(path, ec.message());
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
}

std::string random_suffix() {
  std::random_device random;
  const unsigned long long bits = (static_cast<unsigned long long>(random()) << 32) ^ random();
  return std::to_string(::getpid()) + "-" + std::to_string(bits);
}

// The file being written: an open descriptor and, once it has one, its
// temporary name. Whatever has not been committed is closed and removed.
class PendingFile {
public:
  PendingFile(const fs::path& user_path, const fs::path& target) : user_path_(user_path), target_(target) {
    dir_ = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    fd_ = ::open(dir_.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    if (fd_ < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL))
      open_named();
    else if (fd_ < 0)
      fail_errno(user_path_, errno);
  }
  ~PendingFile() {
    if (fd_ >= 0)
      ::close(fd_);
    if (!name_.empty())
      ::unlink(name_.c_str());
  }
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  void write_all(std::string_view bytes) {
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
      const ssize_t n = ::write(fd_, p, std::min<std::size_t>(left, std::size_t(1) << 30));
      if (n < 0 && errno == EINTR)
        continue;
      if (n < 0)
        fail_errno(user_path_, errno);
      if (n == 0)
        fail_errno(user_path_, EIO); // a regular file that takes no bytes
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }

  void keep_mode_of_existing_target() {
    struct stat st;
    if (::stat(target_.c_str(), &st) == 0 && ::fchmod(fd_, st.st_mode & 07777) != 0)
      fail_errno(user_path_, errno);
  }

  // fsync, close, give it a name (if it has none yet) and rename it over the target.
  void commit() {
    if (::fsync(fd_) != 0)
      fail_errno(user_path_, errno);
    const int fd = fd_;
    fd_ = -1;
    if (name_.empty())
      link_anonymous(fd); // before closing: the descriptor is its only reference
    if (::close(fd) != 0)
      fail_errno(user_path_, errno);
    if (::rename(name_.c_str(), target_.c_str()) != 0)
      fail_errno(user_path_, errno);
    name_.clear();
    sync_directory();
  }

private:
  fs::path temp_name() const { return dir_ / ("." + target_.filename().string() + ".tmp-" + random_suffix()); }

  void open_named() {
    for (int attempt = 0; attempt < 16; ++attempt) {
      const fs::path name = temp_name();
      fd_ = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd_ >= 0) {
        name_ = name;
        return;
      }
      if (errno != EEXIST)
        fail_errno(user_path_, errno);
    }
    fail_errno(user_path_, EEXIST);
  }

  // Links the O_TMPFILE file under a fresh temporary name: directly where the
  // process may (CAP_DAC_READ_SEARCH), else through /proc/self/fd.
  void link_anonymous(int fd) {
    const std::string proc = "/proc/self/fd/" + std::to_string(fd);
    for (int attempt = 0; attempt < 16; ++attempt) {
      const fs::path name = temp_name();
      if (::linkat(fd, "", AT_FDCWD, name.c_str(), AT_EMPTY_PATH) == 0 ||
          (errno != EEXIST && ::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0)) {
        name_ = name;
        return;
      }
      if (errno != EEXIST) {
        const int error = errno;
        ::close(fd);
        fail_errno(user_path_, error);
      }
    }
    ::close(fd);
    fail_errno(user_path_, EEXIST);
  }

  // The rename is durable only once the directory is synced. A failure here
  // is not reported: the file is complete and in place, and some filesystems
  // refuse fsync on directories.
  void sync_directory() const {
    const int dir = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
      ::fsync(dir);
      ::close(dir);
    }
  }

  fs::path user_path_, target_, dir_;
  fs::path name_; // empty while the file is unnamed (O_TMPFILE) or after commit
  int fd_ = -1;
};

} // namespace

FileWriteError::FileWriteError(const fs::path& path, const std::string& reason)
    : std::runtime_error("cannot write " + path_for_message(path.string()) + ": " + shorten_for_message(reason)) {}

std::string non_regular_kind(const fs::path& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 ? file_kind_for_message(st.st_mode) : std::string();
}

void write_file_atomically(const fs::path& path, std::string_view bytes) {
  if (path.empty())
    throw FileWriteError(path, "empty path");
  const fs::path target = resolve_symlinks(path);
  struct stat st;
  const bool exists = ::stat(target.c_str(), &st) == 0;
  if (exists && !S_ISREG(st.st_mode))
    throw FileWriteError(path, "it is " + file_kind_for_message(st.st_mode) + ", not a regular file");
  PendingFile file(path, target);
  file.write_all(bytes);
  if (exists)
    file.keep_mode_of_existing_target();
  file.commit();
}

void refuse_to_overwrite_inputs(const fs::path& output, const std::vector<fs::path>& inputs) {
  struct stat out;
  if (::stat(output.c_str(), &out) != 0) {
    if (errno == ELOOP)
      fail_errno(output, errno);
    return; // a file that does not exist yet is no input
  }
  for (const fs::path& input : inputs) {
    struct stat in;
    if (::stat(input.c_str(), &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino)
      throw FileWriteError(output, "it is " + path_for_message(input.string()) +
                                       ", a file this command reads; choose another output path");
  }
}

} // namespace clr
