// Bounded, one-line message text: every error path that quotes something it
// did not choose (a key, a value, a path, a build log) passes it through here,
// so a message stays one readable line however large or odd the input was.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <sys/types.h>

namespace clr {

// The longest quoted item (key, value, path) a message carries whole.
inline constexpr std::size_t kMaxQuotedChars = 160;
// The longest message line the command line prints.
inline constexpr std::size_t kMaxMessageChars = 600;

// `text` on one line: control characters (newlines, tabs, escapes) become
// spaces, and text over `max_chars` keeps its head and tail around " ... "
// (never splitting a UTF-8 sequence), e.g. "aaaa ... (12345 characters) ... zzzz".
std::string shorten_for_message(std::string_view text, std::size_t max_chars = kMaxQuotedChars);

// A path as messages name it: the user's spelling, shortened as above.
std::string path_for_message(const std::string& path);

// The kind of a file of mode `mode` (st_mode) as messages name it when it is
// not a regular file ("a directory", "a FIFO (named pipe)", ...); "" for a
// regular file. Used for inputs and outputs alike.
std::string file_kind_for_message(mode_t mode);

// A file's extension in lower case (".png", ".glb"): how inputs and outputs
// choose their format, and how messages list the ones accepted.
std::string lower_extension(const std::filesystem::path& path);

} // namespace clr
