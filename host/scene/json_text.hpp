// JSON text in, a nlohmann::json document out, with the checks JSON parsers
// leave out: a key given twice in one object is an error (nlohmann keeps the
// last silently), and nesting is bounded so that nothing later (copies,
// messages quoting a value) recurses without bound. Errors are one-line
// SceneErrors naming the file and, where there is one, the JSON path.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace clr {

// Deepest nesting of arrays and objects a scene document may have (the
// contract's deepest key, objects[i].transform.matrix[k], is at depth 4).
constexpr int kMaxJsonDepth = 64;

// Parses `text`; `label` names it in messages ("<label>: invalid JSON: ...").
nlohmann::json parse_json_text(std::string_view text, const std::string& label);

// The same for a value that goes to `base_path` of a document (an override):
// text that is not JSON throws nlohmann::json::exception (parse_error for
// syntax), a duplicate key or a too deep value throws
// SceneError(label, "<context>: <base_path + path>", reason).
nlohmann::json parse_json_value(std::string_view text, const std::string& label, const std::string& context,
                                const std::string& base_path);

// Fails when `doc` (built in memory or changed by overrides) nests deeper than
// kMaxJsonDepth. Walks the document without recursion.
void check_json_depth(const nlohmann::json& doc, const std::string& label);

// A nlohmann exception's message without its "[json.exception.x.y] " prefix, on one line.
std::string json_reason(const nlohmann::json::exception& e);

} // namespace clr
