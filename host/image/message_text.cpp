// Consumes arbitrary text (keys, values, paths, tool output); produces one
// line of bounded length for an error message.
#include "image/message_text.hpp"

#include <algorithm>
#include <cctype>
#include <sys/stat.h>
#include <utility>

namespace clr {
namespace {

bool is_continuation_byte(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

// Moves `at` back (or forward) to the start of a UTF-8 sequence.
std::size_t sequence_start(std::string_view s, std::size_t at, bool forward) {
  while (at > 0 && at < s.size() && is_continuation_byte(s[at]))
    at += forward ? 1 : std::size_t(-1);
  return at;
}

} // namespace

std::string shorten_for_message(std::string_view text, std::size_t max_chars) {
  std::string line(text);
  for (char& c : line)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F)
      c = ' ';
  while (!line.empty() && line.back() == ' ')
    line.pop_back();
  if (line.size() <= max_chars)
    return line;
  const std::string middle = " ... (" + std::to_string(line.size()) + " characters) ... ";
  const std::size_t keep = max_chars > middle.size() + 2 ? max_chars - middle.size() : 2;
  const std::size_t head = sequence_start(line, keep / 2, false);
  const std::size_t tail = sequence_start(line, line.size() - (keep - keep / 2), true);
  return line.substr(0, head) + middle + line.substr(tail);
}

std::string path_for_message(const std::string& path) {
  return shorten_for_message(path);
}

std::string file_kind_for_message(mode_t mode) {
  static const std::pair<mode_t, const char*> kinds[] = {{S_IFREG, ""},
                                                         {S_IFDIR, "a directory"},
                                                         {S_IFIFO, "a FIFO (named pipe)"},
                                                         {S_IFCHR, "a character device"},
                                                         {S_IFBLK, "a block device"},
                                                         {S_IFSOCK, "a socket"}};
  for (const auto& [type, name] : kinds)
    if ((mode & S_IFMT) == type)
      return name;
  return "not a regular file";
}

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

} // namespace clr
