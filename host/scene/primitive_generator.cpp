#include "scene/primitive_generator.hpp"

#include "scene/primitives.hpp"

#include <vector>

namespace clr {
namespace {

namespace jr = json_reader;
namespace d = primitive_defaults;

double positive(const jr::Object& o, std::string_view key, double fallback) {
  const auto v = o.get(key);
  return v ? v->number() : fallback;
}

int count(const jr::Object& o, std::string_view key, int fallback) {
  const auto v = o.get(key);
  return v ? static_cast<int>(v->integer()) : fallback;
}

// The triangles the primitive will have, from its counts alone.
std::uint64_t triangle_count(const jr::Object& o, const std::string& kind) {
  if (kind == "plane")
    return 2;
  if (kind == "cube")
    return 12;
  const auto seg = static_cast<std::uint64_t>(count(o, "segments",
                                                    kind == "sphere"  ? d::sphere_segments
                                                    : kind == "torus" ? d::torus_segments
                                                                      : d::cylinder_segments));
  if (kind == "cylinder")
    return 4 * seg;
  const auto rings = static_cast<std::uint64_t>(count(o, "rings", kind == "sphere" ? d::sphere_rings : d::torus_rings));
  return kind == "sphere" ? 2 * seg * (rings - 1) : 2 * seg * rings;
}

Mesh plane(const jr::Object& o) {
  const auto size = o.get("size");
  if (size && size->is_number()) {
    const double s = size->number();
    return make_plane(s, s);
  }
  const std::vector<double> s = size ? size->numbers() : std::vector<double>(2, d::plane_size);
  return make_plane(s[0], s[1]);
}

Mesh cube(const jr::Object& o) {
  const auto size = o.get("size");
  if (!size)
    return make_cube(glm::dvec3(d::cube_size));
  if (size->is_number())
    return make_cube(glm::dvec3(size->number()));
  const std::vector<double> s = size->numbers();
  return make_cube({s[0], s[1], s[2]});
}

} // namespace

void PrimitiveGenerator::spend(const jr::Object& o, std::uint64_t triangles) {
  if (used_ + triangles > d::max_scene_triangles)
    o.node().fail(std::to_string(triangles) + " triangles would bring the scene's primitives to " +
                  std::to_string(used_ + triangles) + ", over the limit of " + std::to_string(d::max_scene_triangles));
  used_ += triangles;
}

Mesh PrimitiveGenerator::generate(const jr::Object& o, const std::string& kind) {
  spend(o, triangle_count(o, kind));
  if (kind == "plane")
    return plane(o);
  if (kind == "cube")
    return cube(o);
  if (kind == "sphere")
    return make_sphere(positive(o, "radius", d::sphere_radius), count(o, "segments", d::sphere_segments),
                       count(o, "rings", d::sphere_rings));
  if (kind == "torus")
    return make_torus(positive(o, "radius", d::torus_radius), positive(o, "tube", d::torus_tube),
                      count(o, "segments", d::torus_segments), count(o, "rings", d::torus_rings));
  return make_cylinder(positive(o, "radius", d::cylinder_radius), positive(o, "height", d::cylinder_height),
                       count(o, "segments", d::cylinder_segments));
}

} // namespace clr
