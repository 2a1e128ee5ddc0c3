// Reads input files through POSIX calls, because the standard library cannot
// open without blocking: opening a FIFO for reading waits for a writer, so the
// type is checked with stat() first, and the file is opened O_NONBLOCK and
// checked again with fstat() (it may have been replaced in between).
#include "scene/input_file.hpp"

#include "image/message_text.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <string_view>
#include <sys/stat.h>
#include <unistd.h>

namespace clr {
namespace {

// Closes the descriptor it holds.
class FileDescriptor {
public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0)
      ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

private:
  int fd_;
};

// What messages call each kind of file, and its cap in ReadLimits.
struct KindInfo {
  const char* name;
  const char* cap_field;
  std::uint64_t ReadLimits::*cap;
};

const KindInfo& info(InputKind kind) {
  static const KindInfo table[] = {
      {"scene file", "--max-scene-size, ReadLimits::scene_bytes", &ReadLimits::scene_bytes},
      {"mesh file", "--max-mesh-size, ReadLimits::mesh_bytes", &ReadLimits::mesh_bytes},
      {"material file", "--max-material-size, ReadLimits::material_bytes", &ReadLimits::material_bytes},
  };
  return table[static_cast<int>(kind)];
}

// "123 bytes" or "3221225472 bytes (3.0 GiB)".
std::string byte_count(std::uint64_t n) {
  std::string out = std::to_string(n) + " bytes";
  const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
  double v = static_cast<double>(n);
  int unit = -1;
  while (v >= 1024 && unit < 3) {
    v /= 1024;
    ++unit;
  }
  if (unit >= 0) {
    char buf[32];
    std::snprintf(buf, sizeof buf, " (%.1f %s)", v, units[unit]);
    out += buf;
  }
  return out;
}

class Reader {
public:
  Reader(const std::filesystem::path& path, const std::string& label, InputKind kind, const ReadLimits& limits,
         bool text)
      : path_(path), label_(label), kind_(kind), cap_(limits.*info(kind).cap), text_(text) {}

  std::string read() const {
    struct stat st {};
    if (::stat(path_.c_str(), &st) != 0)
      fail_errno(errno);
    check_regular(st);
    const FileDescriptor fd(::open(path_.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
    if (fd.get() < 0)
      fail_errno(errno);
    if (::fstat(fd.get(), &st) != 0)
      fail_errno(errno);
    check_regular(st);
    return read_all(fd.get(), static_cast<std::uint64_t>(st.st_size));
  }

private:
  [[noreturn]] void fail(const std::string& reason) const { throw InputFileError(label_, reason); }

  [[noreturn]] void fail_errno(int error) const {
    if (error == ENOENT)
      fail(std::string(input_kind_name(kind_)) + " not found");
    fail(std::string("cannot open ") + input_kind_name(kind_) + ": " + std::strerror(error));
  }

  void check_regular(const struct stat& st) const {
    if (!S_ISREG(st.st_mode))
      fail("is " + file_kind_for_message(st.st_mode) + ", not a " + input_kind_name(kind_));
    check_size(static_cast<std::uint64_t>(st.st_size));
  }

  void check_size(std::uint64_t size) const {
    if (size > cap_)
      fail(std::string("the ") + input_kind_name(kind_) + " is " + byte_count(size) + ", over the limit of " +
           byte_count(cap_) + " (" + info(kind_).cap_field + ")");
  }

  // Reads to the end, at most cap + 1 bytes: a file that grows past the cap
  // while being read (or reports a size of 0, as /proc files do) still stops there.
  std::string read_all(int fd, std::uint64_t size) const {
    std::string text;
    text.reserve(static_cast<std::size_t>(size));
    char buffer[1 << 16];
    for (;;) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR)
        continue;
      if (n < 0)
        fail(std::string("cannot read ") + input_kind_name(kind_) + ": " + std::strerror(errno));
      if (n == 0)
        break;
      text.append(buffer, static_cast<std::size_t>(n));
      if (text.size() > cap_)
        check_size(text.size());
    }
    return text_ ? without_byte_order_mark(std::move(text)) : text;
  }

  std::string without_byte_order_mark(std::string text) const {
    const std::string_view t(text);
    if (t.starts_with("\xEF\xBB\xBF"))
      return text.erase(0, 3);
    const bool utf32 =
        t.starts_with(std::string_view("\xFF\xFE\0\0", 4)) || t.starts_with(std::string_view("\0\0\xFE\xFF", 4));
    if (utf32 || t.starts_with("\xFF\xFE") || t.starts_with("\xFE\xFF"))
      fail(std::string("is ") + (utf32 ? "UTF-32" : "UTF-16") +
           " text (it starts with that byte-order mark); save it as UTF-8");
    return text;
  }

  const std::filesystem::path& path_;
  const std::string& label_;
  InputKind kind_;
  std::uint64_t cap_;
  bool text_; // a text format: byte-order marks are checked
};

} // namespace

const char* input_kind_name(InputKind kind) {
  return info(kind).name;
}

std::string read_input_file(const std::filesystem::path& path, const std::string& label, InputKind kind,
                            const ReadLimits& limits) {
  return Reader(path, label, kind, limits, true).read();
}

std::string read_input_bytes(const std::filesystem::path& path, const std::string& label, InputKind kind,
                             const ReadLimits& limits) {
  return Reader(path, label, kind, limits, false).read();
}

} // namespace clr
