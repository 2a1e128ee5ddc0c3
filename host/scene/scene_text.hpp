// Small text helpers shared by the scene, OBJ and MTL loaders so every error
// message stays one line: quoting of user text and shortest number formatting.
#pragma once

#include <charconv>
#include <cstdio>
#include <string>
#include <string_view>

namespace clr {

// 'text' in single quotes, control characters escaped as \xNN (keeps messages one
// line whatever bytes a file holds; non-UTF-8 bytes pass through unchanged).
inline std::string quote(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char buf[5];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "'";
}

// Shortest round-trip decimal form: 95, 0.1, 1e+300, nan, inf (of a float:
// the shortest that reads back as that float, 1.1754944e-38).
inline std::string format_number(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}
// A derived quantity (a product, a sum) to 3 significant digits: 1.2e+30.
inline std::string format_approx(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}
inline std::string format_number(float v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

} // namespace clr
