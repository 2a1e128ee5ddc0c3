// Line-oriented text for the OBJ and MTL loaders (and the line formats that
// join them): lines, blank-separated words and whole-token numbers, parsed
// with std::from_chars (exact, locale-independent, correctly rounded).
#pragma once

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace clr::line_text {

using Words = std::vector<std::string_view>;

inline std::string line_at(std::size_t line) {
  return "line " + std::to_string(line);
}

inline bool is_blank(char c) {
  return c == ' ' || c == '\t';
}

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back()))
    s.remove_suffix(1);
  return s;
}

// The text after the first word of `line` (e.g. a material name with spaces).
inline std::string_view rest_after_keyword(std::string_view line, std::string_view keyword) {
  line = trim(line);
  return trim(line.substr(std::min(keyword.size(), line.size())));
}

inline void split(std::string_view line, Words& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i]))
      ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i]))
      ++i;
    if (i > start)
      out.push_back(line.substr(start, i - start));
  }
}

// Calls fn(line_number, line) for each line; \n, \r\n and a lone \r all end a line.
template <class Fn> void for_each_line(std::string_view text, Fn&& fn) {
  std::size_t number = 0, pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find_first_of("\r\n", pos), text.size());
    fn(++number, text.substr(pos, end - pos));
    if (end == text.size())
      break;
    pos = end + 1;
    if (text[end] == '\r' && pos < text.size() && text[pos] == '\n')
      ++pos;
  }
}

// A whole token as a decimal number (an optional leading '+' allowed).
inline std::optional<double> parse_real(std::string_view tok) {
  if (!tok.empty() && tok.front() == '+')
    tok.remove_prefix(1);
  double v = 0;
  const auto res = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (res.ec != std::errc() || res.ptr != tok.data() + tok.size())
    return std::nullopt;
  return v;
}

inline std::optional<long long> parse_int(std::string_view tok) {
  long long v = 0;
  const auto res = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (res.ec != std::errc() || res.ptr != tok.data() + tok.size())
    return std::nullopt;
  return v;
}

} // namespace clr::line_text
