// Typed, path-aware access to a JSON document for the scene loader: a value
// plus its JSON path (e.g. lights[1].cutoff) in, checked C++ values out; every
// type, range or key problem throws a one-line SceneError "<file>: <path>: <reason>".
#pragma once

#include <glm/glm.hpp>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace clr::json_reader {

// "a.b" / "a[\"odd key\"]" and "a[3]": the path notation of messages and overrides.
std::string child_path(const std::string& parent, std::string_view key);
std::string index_path(const std::string& parent, std::size_t index);

// An interval of allowed numbers, printed as in the contract: (0, 90], [0, 1], >= 0.
// A number the kernels use as a float also may not underflow there: a nonzero
// magnitude below FLT_MIN is refused (as_float).
struct Range {
  double lo = -HUGE_VAL, hi = HUGE_VAL;
  bool lo_open = false, hi_open = false;
  bool as_float = false;
  bool contains(double v) const;
  std::string text() const;
  // Why `v` is not accepted ("-1 is out of range [0, 1]", or that it underflows
  // in float), or empty when it is.
  std::string violation(double v) const;
};
Range at_least(double lo);             // [lo, inf)
Range above(double lo);                // (lo, inf)
Range closed(double lo, double hi);    // [lo, hi]
Range open(double lo, double hi);      // (lo, hi)
Range left_open(double lo, double hi); // (lo, hi]
Range in_float(Range r);               // r, for a number the kernels use as a float

// A short human description of a JSON value for "expected X, got Y" messages
// (bounded in length and in work, whatever the value's size and depth).
std::string describe(const nlohmann::json& value);

// What a key holds (scene_keys.hpp lists every key of the format this way);
// the numeric kinds come first (KeySpec::is_numeric).
enum class ValueKind {
  number,            // a number in `range`
  integer,           // an integral number in `range`
  colour,            // a number c (= [c, c, c]) or 3 numbers, each in `range`
  numbers,           // an array of `count` numbers, each in `range`
  number_or_numbers, // a number or an array of `count` numbers, each in `range`
  text,              // a string (choices are checked by the section's parser)
  boolean,
  object,
  array,
};

struct KeySpec {
  std::string_view name;
  ValueKind kind = ValueKind::object;
  Range range = {};
  std::size_t count = 0; // numbers, number_or_numbers: the array's length
  bool is_numeric() const { return kind <= ValueKind::number_or_numbers; }
};

class Node {
public:
  Node(const nlohmann::json& value, std::string path, const std::string& file, const KeySpec* spec = nullptr)
      : value_(&value), path_(std::move(path)), file_(&file), spec_(spec) {}

  const nlohmann::json& json() const { return *value_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  [[noreturn]] void fail(const std::string& reason) const;

  // A node read from an Object knows its key's KeySpec; number(), integer(),
  // colour() and numbers() then take the range (and count) from it.
  const KeySpec* spec() const { return spec_; }
  double number() const; // in the key's range; without a spec any finite number
  double number(const Range& range) const;
  long long integer() const;                           // integral, in the key's range
  long long integer(long long lo, long long hi) const; // integral value in [lo, hi]
  bool boolean() const;
  const std::string& string() const;
  // One of `options`; the message lists them otherwise.
  const std::string& choice(std::initializer_list<std::string_view> options) const;
  const std::string& choice(std::span<const std::string_view> options) const;
  // The value paired with the name the node holds (one of the names).
  template <class T> T choose(std::initializer_list<std::pair<std::string_view, T>> options) const {
    std::vector<std::string_view> names;
    for (const auto& o : options)
      names.push_back(o.first);
    const std::string& s = choice(std::span<const std::string_view>(names));
    for (const auto& o : options)
      if (o.first == s)
        return o.second;
    return options.begin()->second; // not reached: choice() failed
  }
  std::vector<double> numbers() const; // the key's count, each in its range
  std::vector<double> numbers(std::size_t count, const Range& range = {}) const;
  glm::dvec3 vec3() const; // 3 numbers (in the key's range, if it has a spec)
  // A colour: a number c (= [c, c, c]) or a 3-array, every component in the key's range.
  glm::dvec3 colour() const;
  glm::dvec3 colour(const Range& range) const;
  std::vector<Node> elements() const; // of an array
  bool is_array() const { return value_->is_array(); }
  bool is_number() const { return value_->is_number(); }

private:
  double finite() const; // any finite number
  const KeySpec& numeric_spec(ValueKind kind) const;
  const nlohmann::json* value_;
  std::string path_;
  const std::string* file_;
  const KeySpec* spec_;
};

// A JSON object whose keys must be in `keys` or start with "x_" (free for
// extensions and comments); the constructor checks both, before any value is
// read, so a misspelt key is reported as such rather than as a missing one.
// `keys` must outlive the Object (they are the static tables of scene_keys.hpp).
class Object {
public:
  Object(const Node& node, std::span<const KeySpec> keys);
  const Node& node() const { return node_; }
  bool has(std::string_view key) const;
  std::optional<Node> get(std::string_view key) const;
  Node require(std::string_view key) const; // fails "missing required key" when absent

private:
  const KeySpec& spec(std::string_view key) const; // a key of the table (else a logic_error)
  Node node_;
  std::span<const KeySpec> keys_;
};

// Fails when the object node has `key`, with `reason` (for keys that are valid
// elsewhere but not here, e.g. "cutoff" on a point light).
void reject_key(const Node& object, std::string_view key, const std::string& reason);

bool is_extension_key(std::string_view key);

// The candidate `key` most likely misspells (edit distance <= max(2, length / 3)), if any.
std::optional<std::string_view> closest(std::string_view key, const std::vector<std::string_view>& candidates);

} // namespace clr::json_reader
