// Checked reads from a nlohmann::json scene document: JSON value + path in,
// typed values out, or a one-line clr::SceneError naming file, path and reason.
// Paths use the override syntax (a.b[2].c), so a message can be pasted into --set.
#include "scene/json_reader.hpp"

#include "scene/scene_error.hpp"
#include "scene/scene_text.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <stdexcept>

namespace clr::json_reader {

namespace {

bool is_identifier(std::string_view key) {
  return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string unknown_key_reason(std::string_view key, std::span<const KeySpec> keys) {
  std::vector<std::string_view> allowed;
  for (const KeySpec& k : keys)
    allowed.push_back(k.name);
  if (const auto best = closest(key, allowed))
    return "unknown key (did you mean " + quote(*best) + "?)";
  std::string list;
  for (const std::string_view a : allowed)
    list += (list.empty() ? "" : ", ") + std::string(a);
  return "unknown key (expected " + (list.empty() ? std::string("none") : list) +
         "; keys starting with x_ are free for extensions)";
}

// The JSON text of `value`, cut to `limit` characters ("..." at the end). Written
// without recursion and stopping at the limit, so a deeply nested or huge value
// built in memory costs no more than its first characters.
std::string short_text(const nlohmann::json& value, std::size_t limit) {
  using json = nlohmann::json;
  const auto scalar = [](const json& v) { return v.dump(-1, ' ', false, json::error_handler_t::replace); };
  struct Level {
    const json* container;
    json::const_iterator next;
  };
  std::vector<Level> stack;
  std::string out;
  const json* pending = &value;
  while (out.size() <= limit) {
    if (pending && pending->is_structured()) {
      out += pending->is_array() ? '[' : '{';
      stack.push_back({pending, pending->cbegin()});
    } else if (pending) {
      out += scalar(*pending);
    }
    pending = nullptr;
    if (stack.empty())
      break;
    Level& top = stack.back();
    if (top.next == top.container->cend()) {
      out += top.container->is_array() ? ']' : '}';
      stack.pop_back();
      continue;
    }
    if (top.next != top.container->cbegin())
      out += ',';
    if (top.container->is_object())
      out += scalar(json(top.next.key())) + ':';
    pending = &*top.next;
    ++top.next;
  }
  if (out.size() > limit)
    out = out.substr(0, limit - 3) + "...";
  return out;
}

} // namespace

std::string child_path(const std::string& parent, std::string_view key) {
  if (!is_identifier(key))
    return parent + "[" +
           nlohmann::json(std::string(key)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "]";
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string index_path(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

bool Range::contains(double v) const {
  return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

std::string Range::text() const {
  // A float's bounds print as floats (3.4028235e+38, not 3.4028234663852886e+38).
  const auto bound = [&](double b) { return as_float ? format_number(static_cast<float>(b)) : format_number(b); };
  std::string out;
  if (hi == HUGE_VAL) {
    out = lo_open ? "> " : ">= ";
    out += bound(lo);
    return out;
  }
  out = lo_open ? "(" : "[";
  out += bound(lo);
  out += ", ";
  out += bound(hi);
  out += hi_open ? ")" : "]";
  return out;
}

std::string Range::violation(double v) const {
  if (!std::isfinite(v) || !contains(v))
    return format_number(v) + " is out of range " + text();
  if (as_float && v != 0 && std::abs(v) < FLT_MIN)
    return format_number(v) + " underflows in float (the kernels compute in float): a nonzero value must be at least " +
           format_number(static_cast<float>(FLT_MIN)) + " in magnitude (range " + text() + ")";
  return "";
}

Range at_least(double lo) {
  return {lo, HUGE_VAL, false, false};
}
Range above(double lo) {
  return {lo, HUGE_VAL, true, false};
}
Range closed(double lo, double hi) {
  return {lo, hi, false, false};
}
Range open(double lo, double hi) {
  return {lo, hi, true, true};
}
Range left_open(double lo, double hi) {
  return {lo, hi, true, false};
}
Range in_float(Range r) {
  r.as_float = true;
  return r;
}

std::string describe(const nlohmann::json& v) {
  if (v.is_string())
    return "string " + quote(v.get_ref<const std::string&>());
  if (v.is_number())
    return "number " + format_number(v.get<double>());
  if (v.is_null())
    return "null";
  if (v.is_boolean())
    return v.get<bool>() ? "true" : "false";
  return std::string(v.type_name()) + " " + short_text(v, 40);
}

bool is_extension_key(std::string_view key) {
  return key.starts_with("x_");
}

std::optional<std::string_view> closest(std::string_view key, const std::vector<std::string_view>& candidates) {
  std::optional<std::string_view> best;
  std::size_t best_distance = SIZE_MAX;
  for (const std::string_view c : candidates) {
    const std::size_t d = edit_distance(key, c);
    // Suggest only close matches: 2 edits, or a third of a long name.
    if (d <= std::max<std::size_t>(2, c.size() / 3) && d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

void Node::fail(const std::string& reason) const {
  throw SceneError(*file_, path_, reason);
}

const KeySpec& Node::numeric_spec(ValueKind kind) const {
  if (!spec_ || spec_->kind != kind)
    throw std::logic_error(path_ + ": read as another kind than its key table says");
  return *spec_;
}

double Node::finite() const {
  if (!value_->is_number())
    fail("expected a number, got " + describe(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v))
    fail(format_number(v) + " is not a finite number");
  return v;
}

double Node::number() const {
  if (!spec_)
    return finite();
  return number(spec_->kind == ValueKind::number_or_numbers ? spec_->range : numeric_spec(ValueKind::number).range);
}

double Node::number(const Range& range) const {
  const double v = finite();
  if (const std::string why = range.violation(v); !why.empty())
    fail(why);
  return v;
}

long long Node::integer() const {
  const Range& r = numeric_spec(ValueKind::integer).range;
  return integer(static_cast<long long>(r.lo), static_cast<long long>(r.hi));
}

long long Node::integer(long long lo, long long hi) const {
  const double v = finite();
  if (v != std::floor(v))
    fail("expected an integer, got " + format_number(v));
  if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
    fail(format_number(v) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<long long>(v);
}

bool Node::boolean() const {
  if (!value_->is_boolean())
    fail("expected true or false, got " + describe(*value_));
  return value_->get<bool>();
}

const std::string& Node::string() const {
  if (!value_->is_string())
    fail("expected a string, got " + describe(*value_));
  return value_->get_ref<const std::string&>();
}

const std::string& Node::choice(std::initializer_list<std::string_view> options) const {
  return choice(std::span<const std::string_view>(options.begin(), options.size()));
}

const std::string& Node::choice(std::span<const std::string_view> options) const {
  const std::string& s = string();
  if (std::find(options.begin(), options.end(), s) != options.end())
    return s;
  std::string list;
  for (const std::string_view o : options)
    list += (list.empty() ? "" : ", ") + quote(o);
  fail(quote(s) + " is not one of " + list);
}

std::vector<double> Node::numbers() const {
  if (spec_ && spec_->kind == ValueKind::number_or_numbers)
    return numbers(spec_->count, spec_->range);
  const KeySpec& s = numeric_spec(ValueKind::numbers);
  return numbers(s.count, s.range);
}

std::vector<double> Node::numbers(std::size_t count, const Range& range) const {
  if (!value_->is_array() || value_->size() != count)
    fail("expected an array of " + std::to_string(count) + " numbers, got " + describe(*value_));
  std::vector<double> out;
  for (const Node& e : elements())
    out.push_back(e.number(range));
  return out;
}

glm::dvec3 Node::vec3() const {
  const std::vector<double> v = spec_ ? numbers() : numbers(3);
  if (v.size() != 3)
    throw std::logic_error(path_ + ": read as a vector of 3 but its key table says " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

glm::dvec3 Node::colour() const {
  return colour(numeric_spec(ValueKind::colour).range);
}

glm::dvec3 Node::colour(const Range& range) const {
  if (value_->is_number())
    return glm::dvec3(number(range));
  if (!value_->is_array() || value_->size() != 3)
    fail("expected a colour (a number or an array of 3 numbers), got " + describe(*value_));
  const std::vector<double> v = numbers(3, range);
  return {v[0], v[1], v[2]};
}

std::vector<Node> Node::elements() const {
  if (!value_->is_array())
    fail("expected an array, got " + describe(*value_));
  std::vector<Node> out;
  for (std::size_t i = 0; i < value_->size(); ++i)
    out.emplace_back((*value_)[i], index_path(path_, i), *file_);
  return out;
}

Object::Object(const Node& node, std::span<const KeySpec> keys) : node_(node), keys_(keys) {
  if (!node.json().is_object())
    node.fail("expected an object, got " + describe(node.json()));
  for (const auto& item : node.json().items()) {
    const std::string& key = item.key(); // a structured binding cannot be captured before C++20 (clang < 16)
    const bool known = std::any_of(keys.begin(), keys.end(), [&](const KeySpec& k) { return k.name == key; });
    if (!known && !is_extension_key(key))
      throw SceneError(node.file(), child_path(node.path(), key), unknown_key_reason(key, keys));
  }
}

const KeySpec& Object::spec(std::string_view key) const {
  for (const KeySpec& k : keys_)
    if (k.name == key)
      return k;
  throw std::logic_error(node_.path() + ": '" + std::string(key) + "' is not in the key table");
}

bool Object::has(std::string_view key) const {
  return node_.json().contains(key);
}

std::optional<Node> Object::get(std::string_view key) const {
  const auto it = node_.json().find(key);
  if (it == node_.json().end())
    return std::nullopt;
  return Node(*it, child_path(node_.path(), key), node_.file(), &spec(key));
}

Node Object::require(std::string_view key) const {
  spec(key); // a key the table does not have is a programming error, present or not
  std::optional<Node> n = get(key);
  if (!n)
    throw SceneError(node_.file(), child_path(node_.path(), key), "missing required key");
  return *n;
}

void reject_key(const Node& object, std::string_view key, const std::string& reason) {
  if (object.json().is_object() && object.json().contains(key))
    throw SceneError(object.file(), child_path(object.path(), key), reason);
}

} // namespace clr::json_reader
