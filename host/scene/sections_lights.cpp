// The lights section: each light's type decides which keys it may have; its
// shadow and area objects are checked here too.
#include "scene/scene_keys.hpp"
#include "scene/scene_sections.hpp"
#include "scene/scene_text.hpp"
#include "scene/value_limits.hpp"

namespace clr::scene_sections {
namespace {

namespace keys = scene_keys;

AreaLight parse_area(const jr::Node& node, LightType type) {
  if (type != LightType::point && type != LightType::spot)
    node.fail("an area light needs a position (point or spot light)");
  const jr::Object o(node, keys::area);
  const std::vector<double> size = o.require("size").numbers();
  AreaLight a;
  a.size = {size[0], size[1]};
  a.samples = 16;
  if (const auto s = o.get("samples"))
    a.samples = static_cast<int>(s->integer());
  return a;
}

ShadowMethod parse_shadow_method(const jr::Node& node) {
  return node.choose<ShadowMethod>({{"none", ShadowMethod::none},
                                    {"map", ShadowMethod::map},
                                    {"volume", ShadowMethod::volume},
                                    {"planar", ShadowMethod::planar}});
}

// a x + b y + c z + d = 0, scaled so that |(a, b, c)| = 1.
glm::dvec4 parse_plane(const jr::Node& node) {
  const std::vector<double> v = node.numbers();
  const glm::dvec3 n(v[0], v[1], v[2]);
  const double m = max_abs(n);
  if (!(m > 0))
    node.fail("the plane normal (a, b, c) has zero length");
  const double len = m * glm::length(n / m);
  const double d = v[3] / len; // the plane's distance from the origin
  if (!(std::abs(d) <= value_limits::kMaxCoordinate))
    node.fail("the plane lies " + format_number(std::abs(d)) + " from the origin, beyond the limit of " +
              format_number(value_limits::kMaxCoordinate) + " for coordinates");
  return glm::dvec4(n / len, d);
}

Shadow parse_shadow(const jr::Node& node, LightType type, std::optional<AreaLight>& area) {
  const jr::Object o(node, keys::shadow);
  Shadow s;
  s.method = parse_shadow_method(o.require("method"));
  // Keys of the other methods are validated but unused, so an override that
  // switches `method` (e.g. map -> volume) keeps the file valid.
  if (const auto r = o.get("resolution"))
    s.resolution = static_cast<int>(r->integer());
  if (const auto b = o.get("bias"))
    s.bias = b->number();
  if (const auto p = o.get("pcf"))
    s.pcf = static_cast<int>(p->integer());
  if (s.method == ShadowMethod::planar)
    o.require("plane");
  if (const auto p = o.get("plane"))
    s.plane = parse_plane(*p);
  if (const auto a = o.get("area"))
    area = parse_area(*a, type);
  return s;
}

LightType parse_light_type(const jr::Node& node) {
  if (!node.json().is_object())
    node.fail("expected a light object, got " + jr::describe(node.json()));
  const auto it = node.json().find("type");
  const jr::Node type(it == node.json().end() ? node.json() : *it, jr::child_path(node.path(), "type"), node.file());
  if (it == node.json().end())
    type.fail("missing required key (ambient, point, directional or spot)");
  return type.choose<LightType>({{"ambient", LightType::ambient},
                                 {"point", LightType::point},
                                 {"directional", LightType::directional},
                                 {"spot", LightType::spot}});
}

std::string_view light_type_name(LightType t) {
  return t == LightType::ambient       ? "ambient"
         : t == LightType::point       ? "point"
         : t == LightType::directional ? "directional"
                                       : "spot";
}

void parse_light_geometry(const jr::Object& o, Light& l) {
  if (l.type == LightType::point || l.type == LightType::spot)
    l.position = o.require("position").vec3();
  if (l.type == LightType::directional || l.type == LightType::spot) {
    const jr::Node d = o.require("direction");
    l.direction = unit_vector(d, d.vec3());
  }
  if (l.type == LightType::spot) {
    l.cutoff_deg = o.require("cutoff").number();
    if (const auto e = o.get("exponent"))
      l.exponent = e->number();
  }
  if (const auto att = o.get("attenuation")) {
    const std::vector<double> a = att->numbers();
    if (a[0] == 0 && a[1] == 0 && a[2] == 0)
      att->fail("[0, 0, 0] would make the light infinitely bright (at least one must be > 0)");
    l.attenuation = {a[0], a[1], a[2]};
  }
}

} // namespace

Light parse_light(const jr::Node& node) {
  Light l;
  l.type = parse_light_type(node);
  const std::string_view type = light_type_name(l.type);
  const std::span<const jr::KeySpec> allowed = keys::light(type);
  for (const jr::KeySpec& key : keys::any_light)
    if (std::none_of(allowed.begin(), allowed.end(), [&](const jr::KeySpec& k) { return k.name == key.name; }))
      jr::reject_key(node, key.name,
                     "does not apply to " + std::string(l.type == LightType::ambient ? "an " : "a ") +
                         std::string(type) + " light");
  const jr::Object o(node, allowed);
  if (const auto c = o.get("color"))
    l.color = glm::vec3(c->colour());
  if (const auto i = o.get("intensity"))
    l.intensity = static_cast<float>(i->number());
  parse_light_geometry(o, l);
  if (const auto s = o.get("shadow"))
    l.shadow = parse_shadow(*s, l.type, l.area);
  if (const auto a = o.get("area")) {
    if (l.area)
      a->fail("given both here and in shadow.area");
    l.area = parse_area(*a, l.type);
  }
  return l;
}

} // namespace clr::scene_sections
