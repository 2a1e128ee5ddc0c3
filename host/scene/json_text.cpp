// Parsing with nlohmann's callback parser, which reports each event (object
// start, key, value, end) as it reads: the callback keeps the path from the
// root to the current value, so a duplicate key or a too deep value is named
// by its JSON path, and the too deep one is refused before it is built.
#include "scene/json_text.hpp"

#include "scene/json_reader.hpp"
#include "scene/scene_error.hpp"

#include <algorithm>
#include <memory>
#include <set>
#include <vector>

namespace clr {
namespace {

namespace jr = json_reader;
using nlohmann::json;

std::string nested_too_deep() {
  return "nested more than " + std::to_string(kMaxJsonDepth) + " levels deep (the limit for scene files)";
}

// The checks of parse_json_text, from the parser's event stream: the first
// duplicated object key (reported once the text has parsed, so a syntax error
// earlier or later in the text wins), and the depth limit (thrown at once).
class ParseChecks {
public:
  ParseChecks(const std::string& label, const std::string& context, const std::string& base_path)
      : label_(label), context_(context), base_(base_path) {}

  bool operator()(json::parse_event_t event, json& parsed) {
    switch (event) {
    case json::parse_event_t::object_start:
    case json::parse_event_t::array_start:
      if (stack_.size() >= static_cast<std::size_t>(kMaxJsonDepth))
        throw SceneError(label_, where(), nested_too_deep());
      stack_.emplace_back().array = event == json::parse_event_t::array_start;
      break;
    case json::parse_event_t::key: {
      Frame& f = stack_.back();
      f.key = parsed.get<std::string>();
      if (!f.keys.insert(f.key).second && duplicate_.empty())
        duplicate_ = where();
      break;
    }
    case json::parse_event_t::object_end:
    case json::parse_event_t::array_end:
      stack_.pop_back();
      element_done();
      break;
    case json::parse_event_t::value:
      element_done();
      break;
    }
    return true;
  }
  const std::string& duplicate() const { return duplicate_; }

private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;
    std::string key;
    std::set<std::string> keys;
  };
  void element_done() {
    if (!stack_.empty() && stack_.back().array)
      ++stack_.back().index;
  }
  std::string where() const {
    std::string p = base_;
    for (const Frame& f : stack_)
      p = f.array ? jr::index_path(p, f.index) : jr::child_path(p, f.key);
    return context_.empty() ? p : p.empty() ? context_ : context_ + ": " + p;
  }
  const std::string& label_;
  std::string context_, base_;
  std::vector<Frame> stack_;
  std::string duplicate_;
};

} // namespace

std::string json_reason(const json::exception& e) {
  std::string s = e.what();
  if (!s.empty() && s.front() == '[') {
    const std::size_t end = s.find("] ");
    if (end != std::string::npos)
      s = s.substr(end + 2);
  }
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

json parse_json_value(std::string_view text, const std::string& label, const std::string& context,
                      const std::string& base_path) {
  auto checks = std::make_shared<ParseChecks>(label, context, base_path);
  json doc =
      json::parse(text, [checks](int, json::parse_event_t event, json& parsed) { return (*checks)(event, parsed); });
  if (!checks->duplicate().empty())
    throw SceneError(label, checks->duplicate(), "duplicate key (JSON would silently keep only the last)");
  return doc;
}

json parse_json_text(std::string_view text, const std::string& label) {
  try {
    return parse_json_value(text, label, "", "");
  } catch (const json::exception& e) {
    throw SceneError(label, "", "invalid JSON: " + json_reason(e));
  }
}

void check_json_depth(const json& doc, const std::string& label) {
  struct Level {
    const json* container;
    json::const_iterator next;
    std::size_t index = 0;
  };
  std::vector<Level> stack;
  auto enter = [&](const json& value) {
    if (!value.is_structured())
      return;
    if (stack.size() >= static_cast<std::size_t>(kMaxJsonDepth)) {
      std::string path;
      for (const Level& l : stack)
        path =
            l.container->is_array() ? jr::index_path(path, l.index - 1) : jr::child_path(path, std::prev(l.next).key());
      throw SceneError(label, path, nested_too_deep());
    }
    stack.push_back({&value, value.cbegin()});
  };
  enter(doc);
  while (!stack.empty()) {
    Level& top = stack.back();
    if (top.next == top.container->cend()) {
      stack.pop_back();
      continue;
    }
    const json& child = *top.next;
    ++top.next;
    ++top.index;
    enter(child);
  }
}

} // namespace clr
