// Scene files (shared/docs/scene-format.md, "clraster-scene/1") in, a validated
// clr::Scene out: every key and value checked, contract defaults applied, OBJ
// meshes loaded once and shared (mesh_load.hpp), files read by the shared
// reader (input_file.hpp). Also the "path=value" overrides of the CLI.
// Every problem is a one-line clr::SceneError "<file>: <json.path>: <reason>".
#include "scene/input_file.hpp"
#include "scene/json_reader.hpp"
#include "scene/mesh_load.hpp"
#include "scene/primitives.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_load.hpp"
#include "scene/scene_text.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <set>

namespace clr {
namespace {

namespace fs = std::filesystem;
namespace jr = json_reader;
using nlohmann::json;

constexpr const char* format_id = "clraster-scene/1";
constexpr long long max_image_side = 16384;
constexpr long long max_image_samples = 1LL << 28; // width * height * samples

// ------------------------------------------------------------ vector helpers

double max_abs(const glm::dvec3& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// The unit vector along v, scaled first so huge or tiny components neither
// overflow nor underflow; fails on a zero vector.
glm::dvec3 unit_vector(const jr::Node& node, const glm::dvec3& v) {
  const double m = max_abs(v);
  if (!(m > 0))
    node.fail("has zero length");
  if (!std::isfinite(m))
    node.fail("is too large to normalise");
  const glm::dvec3 s = v / m;
  return s / glm::length(s);
}

// ------------------------------------------------------------ image, camera, render

Image parse_image(const jr::Node& node) {
  const jr::Object o(node, {"width", "height", "background"});
  Image image;
  image.width = static_cast<int>(o.require("width").integer(1, max_image_side));
  image.height = static_cast<int>(o.require("height").integer(1, max_image_side));
  if (const auto bg = o.get("background"))
    image.background = glm::vec3(bg->colour(jr::at_least(0)));
  return image;
}

void check_image_size(const jr::Node& node, const Image& image, const Render& render) {
  const long long samples = 1LL * image.width * image.height * render.samples;
  if (samples > max_image_samples)
    node.fail(std::to_string(image.width) + " x " + std::to_string(image.height) + " pixels x " +
              std::to_string(render.samples) + " samples is an absurd image size (" + std::to_string(samples) +
              " samples; at most 2^28 = " + std::to_string(max_image_samples) + ")");
}

void parse_projection(const jr::Object& o, Camera& c) {
  const std::string projection =
      o.has("projection") ? o.require("projection").choice({"perspective", "orthographic"}) : "perspective";
  // Both keys are validated whatever the projection, so an override that
  // switches `projection` keeps the file valid.
  if (const auto fov = o.get("fov_y"))
    c.fov_y_deg = fov->number(jr::open(0, 180));
  if (const auto height = o.get("height"))
    c.ortho_height = height->number(jr::above(0));
  if (projection == "orthographic") {
    c.projection = Projection::orthographic;
    o.require("height"); // the contract: orthographic comes "with height"
  }
}

void parse_clip_planes(const jr::Object& o, Camera& c) {
  const auto near = o.get("near"), far = o.get("far");
  if (near)
    c.near = near->number(jr::above(0));
  if (far)
    c.far = far->number(jr::above(0));
  if (!(c.far > c.near)) {
    const jr::Node& at = far ? *far : *near;
    at.fail("near (" + format_number(c.near) + ") must be less than far (" + format_number(c.far) + ")" +
            (far ? "" : "; far defaults to 100"));
  }
}

void check_view(const jr::Object& o, const Camera& c) {
  const jr::Node target = o.require("target");
  const glm::dvec3 dir = c.target - c.eye;
  if (!std::isfinite(max_abs(dir)))
    target.fail("target - eye overflows");
  if (max_abs(dir) == 0)
    target.fail("equals eye, so the camera has no view direction");
  const jr::Node up =
      o.has("up") ? o.require("up") : jr::Node(o.node().json(), jr::child_path(o.node().path(), "up"), o.node().file());
  const glm::dvec3 u = unit_vector(up, c.up);
  const glm::dvec3 d = unit_vector(target, dir);
  if (glm::length(glm::cross(u, d)) < 1e-6)
    up.fail("is parallel to the view direction (target - eye)");
}

Camera parse_camera(const jr::Node& node) {
  const jr::Object o(node, {"eye", "target", "up", "projection", "fov_y", "height", "near", "far"});
  Camera c;
  c.eye = o.require("eye").vec3();
  c.target = o.require("target").vec3();
  if (const auto up = o.get("up"))
    c.up = up->vec3();
  parse_projection(o, c);
  parse_clip_planes(o, c);
  check_view(o, c);
  return c;
}

Render parse_render(const jr::Node& node) {
  const jr::Object o(node, {"reflection", "transparency", "samples", "perspective_correct"});
  Render r;
  if (const auto refl = o.get("reflection"))
    r.reflection = refl->choice({"phong", "blinn-phong"}) == "phong" ? Reflection::phong : Reflection::blinn_phong;
  if (const auto t = o.get("transparency")) {
    const jr::Object to(*t, {"method", "max_layers"});
    if (const auto m = to.get("method")) {
      const std::string& s = m->choice({"linked-list", "sorted", "weighted", "none"});
      r.transparency = s == "linked-list" ? Transparency::linked_list
                       : s == "sorted"    ? Transparency::sorted
                       : s == "weighted"  ? Transparency::weighted
                                          : Transparency::none;
    }
    if (const auto layers = to.get("max_layers"))
      r.max_layers = static_cast<int>(layers->integer(1, 256));
  }
  if (const auto s = o.get("samples")) {
    r.samples = static_cast<int>(s->integer(INT_MIN, INT_MAX));
    if (r.samples != 1 && r.samples != 4 && r.samples != 16)
      s->fail(std::to_string(r.samples) + " is not one of 1, 4, 16");
  }
  if (const auto pc = o.get("perspective_correct"))
    r.perspective_correct = pc->boolean();
  return r;
}

// ------------------------------------------------------------ materials

Material parse_material(const jr::Node& node, const std::string& name) {
  const jr::Object o(node, {"ka", "kd", "ks", "ke", "ns", "alpha"});
  const jr::Range unit = jr::closed(0, 1);
  Material m;
  m.name = name;
  if (const auto kd = o.get("kd"))
    m.kd = glm::vec3(kd->colour(unit));
  m.ka = m.kd; // the contract: ka defaults to kd
  if (const auto ka = o.get("ka"))
    m.ka = glm::vec3(ka->colour(unit));
  if (const auto ks = o.get("ks"))
    m.ks = glm::vec3(ks->colour(unit));
  if (const auto ke = o.get("ke"))
    m.ke = glm::vec3(ke->colour(unit));
  if (const auto ns = o.get("ns"))
    m.ns = static_cast<float>(ns->number(jr::at_least(0)));
  if (const auto alpha = o.get("alpha"))
    m.alpha = static_cast<float>(alpha->number(unit));
  return m;
}

// ------------------------------------------------------------ lights

const std::vector<std::string_view> all_light_keys = {"type",   "color",    "intensity",   "position", "direction",
                                                      "cutoff", "exponent", "attenuation", "shadow",   "area"};

std::vector<std::string_view> light_keys(LightType type) {
  switch (type) {
  case LightType::ambient:
    return {"type", "color", "intensity"};
  case LightType::point:
    return {"type", "color", "intensity", "position", "attenuation", "shadow", "area"};
  case LightType::directional:
    return {"type", "color", "intensity", "direction", "shadow"};
  case LightType::spot:
    break;
  }
  return all_light_keys;
}

AreaLight parse_area(const jr::Node& node, LightType type) {
  if (type != LightType::point && type != LightType::spot)
    node.fail("an area light needs a position (point or spot light)");
  const jr::Object o(node, {"size", "samples"});
  const std::vector<double> size = o.require("size").numbers(2, jr::above(0));
  AreaLight a;
  a.size = {size[0], size[1]};
  a.samples = 16;
  if (const auto s = o.get("samples"))
    a.samples = static_cast<int>(s->integer(1, 256));
  return a;
}

Shadow parse_shadow(const jr::Node& node, LightType type, std::optional<AreaLight>& area) {
  const jr::Object o(node, {"method", "resolution", "bias", "pcf", "plane", "area"});
  Shadow s;
  const std::string& method = o.require("method").choice({"none", "map", "volume", "planar"});
  s.method = method == "none"     ? ShadowMethod::none
             : method == "map"    ? ShadowMethod::map
             : method == "volume" ? ShadowMethod::volume
                                  : ShadowMethod::planar;
  // Keys of the other methods are validated but unused, so an override that
  // switches `method` (e.g. map -> volume) keeps the file valid.
  if (const auto r = o.get("resolution"))
    s.resolution = static_cast<int>(r->integer(16, 16384));
  if (const auto b = o.get("bias"))
    s.bias = b->number(jr::at_least(0));
  if (const auto p = o.get("pcf"))
    s.pcf = static_cast<int>(p->integer(1, 32));
  if (s.method == ShadowMethod::planar)
    o.require("plane");
  if (const auto p = o.get("plane")) {
    const std::vector<double> v = p->numbers(4);
    const glm::dvec3 n(v[0], v[1], v[2]);
    const double m = max_abs(n);
    if (!(m > 0))
      p->fail("the plane normal (a, b, c) has zero length");
    const double len = m * glm::length(n / m);
    s.plane = glm::dvec4(n / len, v[3] / len);
  }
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
  const std::string& t = type.choice({"ambient", "point", "directional", "spot"});
  return t == "ambient"       ? LightType::ambient
         : t == "point"       ? LightType::point
         : t == "directional" ? LightType::directional
                              : LightType::spot;
}

const char* light_type_name(LightType t) {
  return t == LightType::ambient       ? "an ambient"
         : t == LightType::point       ? "a point"
         : t == LightType::directional ? "a directional"
                                       : "a spot";
}

void parse_light_geometry(const jr::Object& o, Light& l) {
  if (l.type == LightType::point || l.type == LightType::spot)
    l.position = o.require("position").vec3();
  if (l.type == LightType::directional || l.type == LightType::spot) {
    const jr::Node d = o.require("direction");
    l.direction = unit_vector(d, d.vec3());
  }
  if (l.type == LightType::spot) {
    l.cutoff_deg = o.require("cutoff").number(jr::left_open(0, 90));
    if (const auto e = o.get("exponent"))
      l.exponent = e->number(jr::at_least(0));
  }
  if (const auto att = o.get("attenuation")) {
    const std::vector<double> a = att->numbers(3, jr::at_least(0));
    if (a[0] == 0 && a[1] == 0 && a[2] == 0)
      att->fail("[0, 0, 0] would make the light infinitely bright (at least one must be > 0)");
    l.attenuation = {a[0], a[1], a[2]};
  }
}

Light parse_light(const jr::Node& node) {
  Light l;
  l.type = parse_light_type(node);
  const std::vector<std::string_view> allowed = light_keys(l.type);
  for (const std::string_view key : all_light_keys)
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      jr::reject_key(node, key, "does not apply to " + std::string(light_type_name(l.type)) + " light");
  const jr::Object o(node, allowed);
  if (const auto c = o.get("color"))
    l.color = glm::vec3(c->colour(jr::at_least(0)));
  if (const auto i = o.get("intensity"))
    l.intensity = static_cast<float>(i->number(jr::at_least(0)));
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

// ------------------------------------------------------------ transforms

glm::dmat4 parse_matrix(const jr::Node& node) {
  const std::vector<double> v = node.numbers(16);
  glm::dmat4 m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      m[c][r] = v[4 * c + r]; // column-major, as the contract says
  if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1)
    node.fail("must be affine: its last row (elements 3, 7, 11, 15) must be 0, 0, 0, 1");
  const glm::dmat3 linear(m);
  const double scale = glm::length(linear[0]) * glm::length(linear[1]) * glm::length(linear[2]);
  if (!(std::abs(glm::determinant(linear)) > 1e-12 * scale))
    node.fail("is singular (its 3x3 part has zero determinant)");
  return m;
}

glm::dvec3 parse_scale(const jr::Node& node) {
  const glm::dvec3 s = node.is_number() ? glm::dvec3(node.number()) : node.vec3();
  if (s.x == 0 || s.y == 0 || s.z == 0)
    node.fail("a zero scale makes the object degenerate");
  return s;
}

glm::dmat4 parse_transform(const jr::Node& node) {
  const jr::Object o(node, {"translate", "rotate", "scale", "matrix"});
  if (const auto m = o.get("matrix")) {
    if (o.has("translate") || o.has("rotate") || o.has("scale"))
      m->fail("cannot be combined with translate, rotate or scale");
    return parse_matrix(*m);
  }
  glm::dmat4 model(1.0);
  if (const auto t = o.get("translate"))
    model = glm::translate(model, t->vec3());
  if (const auto r = o.get("rotate")) {
    const std::vector<double> v = r->numbers(4);
    const glm::dvec3 axis = unit_vector(*r, {v[0], v[1], v[2]});
    model = glm::rotate(model, glm::radians(v[3]), axis);
  }
  if (const auto s = o.get("scale"))
    model = glm::scale(model, parse_scale(*s)); // T * R * S: scale, then rotate, then translate
  return model;
}

// ------------------------------------------------------------ objects and meshes

const std::vector<std::string_view> object_keys = {"mesh",    "primitive", "material", "transform",
                                                   "shading", "normals",   "cull",     "casts_shadows"};
const std::vector<std::string_view> primitive_param_keys = {"size", "radius", "tube", "height", "segments", "rings"};

std::vector<std::string_view> primitive_params(const std::string& kind) {
  if (kind == "plane" || kind == "cube")
    return {"size"};
  if (kind == "sphere")
    return {"radius", "segments", "rings"};
  if (kind == "torus")
    return {"radius", "tube", "segments", "rings"};
  if (kind == "cylinder")
    return {"radius", "height", "segments"};
  return {};
}

NormalSource parse_normals(const jr::Node& node) {
  const std::string& s = node.choice({"mesh", "average", "area", "angle"});
  return s == "mesh"      ? NormalSource::mesh
         : s == "average" ? NormalSource::average
         : s == "area"    ? NormalSource::area
                          : NormalSource::angle;
}

const char* normals_name(NormalSource n) {
  switch (n) {
  case NormalSource::file_or_area:
    return "default";
  case NormalSource::mesh:
    return "mesh";
  case NormalSource::average:
    return "average";
  case NormalSource::area:
    return "area";
  case NormalSource::angle:
    break;
  }
  return "angle";
}

// An object parsed but not yet given its final mesh: the index of the default
// material is known only once every OBJ has added its MTL materials.
struct PendingObject {
  std::string path;     // JSON path, for messages
  std::string geometry; // key into SceneBuilder::geometry_
  NormalSource normals = NormalSource::file_or_area;
  std::optional<std::uint32_t> material; // scene-level override
  std::optional<Cull> cull;
  std::optional<bool> casts_shadows;
  Object object;
};

// Geometry shared between objects: a loaded OBJ (its MTL materials start at
// material_base in Scene::materials) or a generated primitive.
struct Geometry {
  std::optional<MeshData> obj;
  std::uint32_t material_base = 0;
  std::optional<Mesh> primitive; // tri_material = MeshData::default_material
};

class SceneBuilder {
public:
  SceneBuilder(const fs::path& base_dir, const std::string& file, const ReadLimits& limits)
      : base_dir_(base_dir), file_(file), limits_(limits) {
    scene_.path = file;
  }

  Scene& scene() { return scene_; }

  void parse_materials(const jr::Node& node) {
    if (!node.json().is_object())
      node.fail("expected an object of named materials, got " + jr::describe(node.json()));
    for (const auto& [name, value] : node.json().items()) {
      if (jr::is_extension_key(name))
        continue; // free for extensions and comments here too
      const jr::Node m(value, jr::child_path(node.path(), name), file_);
      if (name.empty())
        m.fail("a material needs a non-empty name");
      material_index_[name] = static_cast<std::uint32_t>(scene_.materials.size());
      scene_.materials.push_back(parse_material(m, name));
    }
  }

  void parse_object(const jr::Node& node) {
    if (!node.json().is_object())
      node.fail("expected an object, got " + jr::describe(node.json()));
    const bool has_mesh = node.json().contains("mesh"), has_primitive = node.json().contains("primitive");
    if (has_mesh == has_primitive)
      node.fail(has_mesh ? "has both 'mesh' and 'primitive' (choose one)" : "needs either 'mesh' or 'primitive'");
    const std::string kind = has_primitive ? primitive_kind(node) : "";
    std::vector<std::string_view> allowed = object_keys;
    const std::vector<std::string_view> params = primitive_params(kind);
    allowed.insert(allowed.end(), params.begin(), params.end());
    for (const std::string_view key : primitive_param_keys)
      if (std::find(params.begin(), params.end(), key) == params.end())
        jr::reject_key(node, key, has_mesh ? "applies only to primitives" : "does not apply to a " + kind);
    const jr::Object o(node, allowed);
    PendingObject p = parse_object_settings(o);
    p.geometry = has_mesh ? load_mesh(o, p.normals) : make_primitive(o, kind, p.normals);
    pending_.push_back(std::move(p));
  }

  void finish() {
    default_material_ = static_cast<std::uint32_t>(scene_.materials.size());
    Material fallback;
    fallback.name = "(default)";
    scene_.materials.push_back(fallback);
    for (PendingObject& p : pending_) {
      p.object.mesh = final_mesh(p);
      if (p.material)
        p.object.material_override = static_cast<std::int32_t>(*p.material);
      else
        warn_unknown_usemtl(p);
      p.object.transparent = is_transparent(p.object);
      p.object.cull = p.cull.value_or(p.object.transparent ? Cull::none : Cull::back);
      p.object.casts_shadows = p.casts_shadows.value_or(!p.object.transparent);
      scene_.objects.push_back(std::move(p.object));
    }
  }

private:
  std::string primitive_kind(const jr::Node& node) const {
    const jr::Node k(node.json()["primitive"], jr::child_path(node.path(), "primitive"), file_);
    return k.choice({"plane", "cube", "sphere", "torus", "cylinder"});
  }

  PendingObject parse_object_settings(const jr::Object& o) {
    PendingObject p;
    p.path = o.node().path();
    if (const auto m = o.get("material"))
      p.material = material_reference(*m);
    if (const auto t = o.get("transform"))
      p.object.model = parse_transform(*t);
    if (const auto s = o.get("shading")) {
      const std::string& v = s->choice({"flat", "gouraud", "phong"});
      p.object.shading = v == "flat" ? Shading::flat : v == "gouraud" ? Shading::gouraud : Shading::phong;
    }
    if (const auto n = o.get("normals"))
      p.normals = parse_normals(*n);
    if (const auto c = o.get("cull"))
      p.cull = c->choice({"back", "none"}) == "back" ? Cull::back : Cull::none;
    if (const auto c = o.get("casts_shadows"))
      p.casts_shadows = c->boolean();
    return p;
  }

  std::uint32_t material_reference(const jr::Node& node) const {
    const std::string& name = node.string();
    const auto it = material_index_.find(name);
    if (it != material_index_.end())
      return it->second;
    std::vector<std::string_view> names;
    for (const auto& [n, i] : material_index_)
      names.push_back(n);
    if (const auto best = jr::closest(name, names))
      node.fail("unknown material " + quote(name) + " (did you mean " + quote(*best) + "?)");
    std::string list;
    for (const std::string_view n : names)
      list += (list.empty() ? "" : ", ") + quote(n);
    node.fail("unknown material " + quote(name) +
              (names.empty() ? " (the scene defines no materials)" : " (the scene defines " + list + ")"));
  }

  // Loads the OBJ once per file and returns its geometry key.
  std::string load_mesh(const jr::Object& o, NormalSource normals) {
    const jr::Node node = o.require("mesh");
    const std::string& rel = node.string();
    if (rel.empty())
      node.fail("empty mesh path");
    const fs::path path = fs::path(rel).is_absolute() ? fs::path(rel) : base_dir_ / rel;
    const std::string label = path.lexically_normal().generic_string();
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(path, ec);
    const std::string key = "obj:" + (ec ? label : canonical.generic_string());
    if (!geometry_.count(key))
      add_obj(node, path, label, key);
    const MeshData& obj = *geometry_.at(key).obj;
    if (normals == NormalSource::mesh && !obj.all_corners_have_normals())
      o.require("normals").fail(obj.label + ": " + obj.first_corner_without_normal +
                                ": a face corner has no normal (vn), but \"mesh\" needs one on every corner");
    return key;
  }

  void add_obj(const jr::Node& node, const fs::path& path, const std::string& label, const std::string& key) {
    Geometry g;
    try {
      g.obj = clr::load_mesh(path, label, limits_);
    } catch (const SceneError& e) {
      node.fail(e.what()); // "<scene>: objects[i].mesh: <obj>: line n: reason"
    }
    g.material_base = static_cast<std::uint32_t>(scene_.materials.size());
    for (const Material& m : g.obj->materials)
      scene_.materials.push_back(m);
    for (const std::string& name : g.obj->unknown_materials)
      unknown_usemtl_[key].push_back(name);
    geometry_.emplace(key, std::move(g));
  }

  std::string make_primitive(const jr::Object& o, const std::string& kind, NormalSource normals) {
    std::string key = "primitive:" + kind;
    for (const std::string_view param : primitive_params(kind))
      if (const auto v = o.get(param))
        key += " " + std::string(param) + "=" + v->json().dump(-1, ' ', false, json::error_handler_t::replace);
    key += std::string(" normals=") + normals_name(normals);
    if (!geometry_.count(key)) {
      Geometry g;
      g.primitive = generate(o, kind, primitive_triangles_);
      if (normals != NormalSource::file_or_area && normals != NormalSource::mesh)
        weld_and_recompute_normals(*g.primitive, weighting_of(normals));
      std::fill(g.primitive->tri_material.begin(), g.primitive->tri_material.end(), MeshData::default_material);
      geometry_.emplace(key, std::move(g));
    }
    return key;
  }

  // Generates a primitive's mesh; `budget_used` counts the triangles of every
  // distinct primitive mesh of the scene so far, which may not exceed
  // primitive_defaults::max_scene_triangles (checked before any allocation: a
  // few maximal tessellations would otherwise need tens of GB).
  static Mesh generate(const jr::Object& o, const std::string& kind, std::uint64_t& budget_used) {
    namespace d = primitive_defaults;
    auto positive = [&](std::string_view key, double fallback) {
      const auto v = o.get(key);
      return v ? v->number(jr::above(0)) : fallback;
    };
    auto count = [&](std::string_view key, int min, int fallback) {
      const auto v = o.get(key);
      return v ? static_cast<int>(v->integer(min, d::max_segments)) : fallback;
    };
    auto spend = [&](std::uint64_t triangles) {
      if (budget_used + triangles > d::max_scene_triangles)
        o.node().fail(std::to_string(triangles) + " triangles would bring the scene's primitives to " +
                      std::to_string(budget_used + triangles) + ", over the limit of " +
                      std::to_string(d::max_scene_triangles));
      budget_used += triangles;
    };
    if (kind == "sphere" || kind == "torus" || kind == "cylinder") {
      const std::uint64_t seg = static_cast<std::uint64_t>(count("segments", 3,
                                                                 kind == "sphere"  ? d::sphere_segments
                                                                 : kind == "torus" ? d::torus_segments
                                                                                   : d::cylinder_segments));
      const std::uint64_t rings =
          kind == "cylinder" ? 0
                             : static_cast<std::uint64_t>(count("rings", kind == "sphere" ? 2 : 3,
                                                                kind == "sphere" ? d::sphere_rings : d::torus_rings));
      spend(kind == "sphere" ? 2 * seg * (rings - 1) : kind == "torus" ? 2 * seg * rings : 4 * seg);
    } else {
      spend(kind == "plane" ? 2 : 12);
    }
    if (kind == "plane") {
      const auto size = o.get("size");
      if (size && size->is_number()) {
        const double s = size->number(jr::above(0));
        return make_plane(s, s);
      }
      const std::vector<double> s = size ? size->numbers(2, jr::above(0)) : std::vector<double>(2, d::plane_size);
      return make_plane(s[0], s[1]);
    }
    if (kind == "cube") {
      const auto size = o.get("size");
      if (!size)
        return make_cube(glm::dvec3(d::cube_size));
      if (size->is_number())
        return make_cube(glm::dvec3(size->number(jr::above(0))));
      const std::vector<double> s = size->numbers(3, jr::above(0));
      return make_cube({s[0], s[1], s[2]});
    }
    if (kind == "sphere")
      return make_sphere(positive("radius", d::sphere_radius), count("segments", 3, d::sphere_segments),
                         count("rings", 2, d::sphere_rings));
    if (kind == "torus")
      return make_torus(positive("radius", d::torus_radius), positive("tube", d::torus_tube),
                        count("segments", 3, d::torus_segments), count("rings", 3, d::torus_rings));
    return make_cylinder(positive("radius", d::cylinder_radius), positive("height", d::cylinder_height),
                         count("segments", 3, d::cylinder_segments));
  }

  // The object's mesh, shared by every object with the same geometry and
  // normals mode: tri_material holds the MTL materials (or the default) as
  // Scene::materials indices; a scene-level `material` is the object's
  // material_override and leaves the shared mesh alone.
  std::shared_ptr<const Mesh> final_mesh(const PendingObject& p) {
    const std::string key = p.geometry + " normals=" + normals_name(p.normals);
    if (const auto it = meshes_.find(key); it != meshes_.end())
      return it->second;
    const Geometry& g = geometry_.at(p.geometry);
    Mesh mesh = g.obj ? build_mesh(*g.obj, p.normals) : *g.primitive;
    for (std::uint32_t& m : mesh.tri_material)
      m = m == MeshData::default_material ? default_material_ : g.material_base + m;
    auto shared = std::make_shared<const Mesh>(std::move(mesh));
    meshes_.emplace(key, shared);
    return shared;
  }

  void warn_unknown_usemtl(const PendingObject& p) {
    const auto it = unknown_usemtl_.find(p.geometry);
    if (it == unknown_usemtl_.end())
      return;
    for (const std::string& name : it->second) {
      const std::string w = file_ + ": " + p.path + ".mesh: " + geometry_.at(p.geometry).obj->label + ": usemtl " +
                            quote(name) +
                            " names no material of its mtllib files; those faces use the default material";
      if (warned_.insert(p.geometry + "\n" + name).second) // once per file and name
        scene_.warnings.push_back(w);
    }
  }

  // The contract: an object is transparent when any of its materials has alpha < 1.
  bool is_transparent(const Object& object) const {
    if (object.material_override >= 0)
      return scene_.materials[static_cast<std::size_t>(object.material_override)].alpha < 1.0f;
    const std::vector<std::uint32_t>& tri = object.mesh->tri_material;
    std::set<std::uint32_t> used(tri.begin(), tri.end());
    return std::any_of(used.begin(), used.end(), [&](std::uint32_t m) { return scene_.materials[m].alpha < 1.0f; });
  }

  fs::path base_dir_;
  std::string file_;
  ReadLimits limits_;
  Scene scene_;
  std::map<std::string, std::uint32_t> material_index_;
  std::map<std::string, Geometry> geometry_;
  std::map<std::string, std::vector<std::string>> unknown_usemtl_;
  std::map<std::string, std::shared_ptr<const Mesh>> meshes_;
  std::set<std::string> warned_;
  std::vector<PendingObject> pending_;
  std::uint64_t primitive_triangles_ = 0; // of every distinct primitive mesh (see generate)
  std::uint32_t default_material_ = 0;
};

void check_format(const jr::Node& root) {
  const auto it = root.json().find("format");
  const jr::Node f(it == root.json().end() ? root.json() : *it, "format", root.file());
  if (it == root.json().end())
    f.fail("missing required key (expected \"" + std::string(format_id) + "\")");
  const std::string& s = f.string();
  if (s != format_id)
    f.fail(quote(s) + " is not a supported format (expected \"" + std::string(format_id) + "\")");
}

// ------------------------------------------------------------ file text and overrides

// Records the first duplicated object key (nlohmann keeps the last silently)
// with its JSON path, from the parser's event stream.
class DuplicateKeyCheck {
public:
  bool operator()(int, json::parse_event_t event, json& parsed) {
    switch (event) {
    case json::parse_event_t::object_start:
      stack_.emplace_back().array = false;
      break;
    case json::parse_event_t::array_start:
      stack_.emplace_back().array = true;
      break;
    case json::parse_event_t::key: {
      Frame& f = stack_.back();
      f.key = parsed.get<std::string>();
      if (!f.keys.insert(f.key).second && duplicate_.empty())
        duplicate_ = path();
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
  std::string path() const {
    std::string p;
    for (const Frame& f : stack_)
      p = f.array ? jr::index_path(p, f.index) : jr::child_path(p, f.key);
    return p;
  }
  std::vector<Frame> stack_;
  std::string duplicate_;
};

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
std::string json_reason(const json::exception& e) {
  std::string s = e.what();
  if (!s.empty() && s.front() == '[') {
    const std::size_t end = s.find("] ");
    if (end != std::string::npos)
      s = s.substr(end + 2);
  }
  return one_line(s);
}

json parse_scene_text(const std::string& text, const std::string& label) {
  auto check = std::make_shared<DuplicateKeyCheck>();
  json doc;
  try {
    doc = json::parse(
        text, [check](int depth, json::parse_event_t event, json& parsed) { return (*check)(depth, event, parsed); });
  } catch (const json::exception& e) {
    throw SceneError(label, "", "invalid JSON: " + json_reason(e));
  }
  if (!check->duplicate().empty())
    throw SceneError(label, check->duplicate(), "duplicate key (JSON would silently keep only the last)");
  return doc;
}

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
    *cur = json::parse(text);
  } catch (const json::parse_error&) {
    *cur = text; // not JSON: the value is the text itself
  } catch (const json::exception& e) {
    fail("value " + quote(text) + ": " + json_reason(e));
  }
}

Scene load_scene_json(const json& doc, const fs::path& base_dir, const std::string& file_label,
                      const ReadLimits& limits) {
  const jr::Node root(doc, "", file_label);
  if (!doc.is_object())
    root.fail("a scene must be a JSON object, got " + jr::describe(doc));
  check_format(root);
  const jr::Object o(root, {"format", "image", "camera", "materials", "lights", "objects", "render"});
  SceneBuilder b(base_dir, file_label, limits);
  Scene& scene = b.scene();
  const jr::Node image = o.require("image");
  scene.image = parse_image(image);
  if (const auto r = o.get("render"))
    scene.render = parse_render(*r);
  check_image_size(image, scene.image, scene.render);
  scene.camera = parse_camera(o.require("camera"));
  if (const auto m = o.get("materials"))
    b.parse_materials(*m);
  if (const auto lights = o.get("lights"))
    for (const jr::Node& l : lights->elements())
      scene.lights.push_back(parse_light(l));
  if (const auto objects = o.get("objects"))
    for (const jr::Node& obj : objects->elements())
      b.parse_object(obj);
  b.finish();
  return std::move(scene);
}

Scene load_scene_file(const fs::path& path, const std::vector<std::string>& overrides, const ReadLimits& limits) {
  const std::string label = path.generic_string();
  json doc = parse_scene_text(read_input_file(path, label, InputKind::scene, limits), label);
  for (const std::string& o : overrides)
    apply_override(doc, o, label);
  return load_scene_json(doc, path.parent_path(), label, limits);
}

} // namespace clr
