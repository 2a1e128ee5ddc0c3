// The override language of `--set`: "json.path=value" applied to a scene
// document before it is validated (scene_load.hpp; the syntax is in
// docs/scene-format-extensions.md, "Overrides").
#include "scene/json_reader.hpp"
#include "scene/json_text.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_load.hpp"
#include "scene/scene_text.hpp"

#include <algorithm>

namespace clr {
namespace {

namespace jr = json_reader;
using nlohmann::json;

struct PathSegment {
  bool is_index = false;
  std::size_t index = 0;
  std::string key;
};

template <class Fail> PathSegment bracket_segment(const std::string& path, std::size_t& i, const Fail& fail) {
  const std::size_t close = path[i + 1] == '"' ? path.find("\"]", i + 2) : path.find(']', i);
  if (close == std::string::npos)
    fail("unclosed '[' in the path");
  PathSegment seg;
  if (path[i + 1] == '"') { // ["odd key"], as messages print keys that are not identifiers
    try {
      seg.key = json::parse(path.substr(i + 1, close + 1 - (i + 1))).get<std::string>();
    } catch (const json::exception&) {
      fail("bad quoted key in the path");
    }
    i = close + 2;
    return seg;
  }
  const std::string digits = path.substr(i + 1, close - i - 1);
  if (digits.empty() || digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), ::isdigit))
    fail("array index " + quote(digits) + " is not a non-negative integer");
  seg.is_index = true;
  seg.index = std::stoul(digits);
  i = close + 1;
  return seg;
}

template <class Fail> std::vector<PathSegment> parse_override_path(const std::string& path, const Fail& fail) {
  std::vector<PathSegment> segments;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      segments.push_back(bracket_segment(path, i, fail));
    } else {
      const std::size_t end = std::min(path.find_first_of(".[", i), path.size());
      if (end == i)
        fail("empty key in the path");
      segments.push_back({false, 0, path.substr(i, end - i)});
      i = end;
    }
    if (i == path.size() || path[i] == '[')
      continue;
    if (path[i] != '.')
      fail("expected '.' or '[' after " + quote(path.substr(0, i)));
    if (++i == path.size() || path[i] == '[')
      fail("'.' must be followed by a key");
  }
  if (segments.empty())
    fail("empty path (expected path=value, e.g. render.samples=4)");
  if (segments.size() > static_cast<std::size_t>(kMaxJsonDepth))
    fail("the path has more than " + std::to_string(kMaxJsonDepth) + " parts (the nesting limit for scene files)");
  return segments;
}

std::string trimmed(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

} // namespace

void apply_override(json& doc, const std::string& assignment, const std::string& file_label) {
  const std::string where = "override " + quote(assignment);
  const auto fail = [&](const std::string& reason) { throw SceneError(file_label, where, reason); };
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos)
    fail("expected path=value (e.g. render.samples=4)");
  const std::vector<PathSegment> segments = parse_override_path(trimmed(assignment.substr(0, eq)), fail);
  json* cur = &doc;
  std::string walked;
  for (const PathSegment& seg : segments) {
    const std::string name = walked.empty() ? "the scene" : walked;
    if (seg.is_index) {
      if (!cur->is_array())
        fail(name + " is " + jr::describe(*cur) + ", not an array");
      if (seg.index >= cur->size())
        fail(jr::index_path(walked, seg.index) + " does not exist (" + name + " has " + std::to_string(cur->size()) +
             " elements)");
      cur = &(*cur)[seg.index];
      walked = jr::index_path(walked, seg.index);
    } else {
      if (cur->is_null())
        *cur = json::object(); // creates missing objects on the way
      if (!cur->is_object())
        fail(name + " is " + jr::describe(*cur) + ", not an object");
      cur = &(*cur)[seg.key];
      walked = jr::child_path(walked, seg.key);
    }
  }
  const std::string text = assignment.substr(eq + 1);
  try {
    *cur = parse_json_value(text, file_label, where, walked);
  } catch (const json::parse_error&) {
    *cur = text; // not JSON: the value is the text itself
  } catch (const json::exception& e) {
    fail("value " + quote(text) + ": " + json_reason(e));
  }
}

} // namespace clr
