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
                                                    kind == "sphere"  ? d::kSphereSegments
                                                    : kind == "torus" ? d::kTorusSegments
                                                                      : d::kCylinderSegments));
  if (kind == "cylinder")
    return 4 * seg;
  const auto rings = static_cast<std::uint64_t>(count(o, "rings", kind == "sphere" ? d::kSphereRings : d::kTorusRings));
  return kind == "sphere" ? 2 * seg * (rings - 1) : 2 * seg * rings;
}

Mesh plane(const jr::Object& o) {
  const auto size = o.get("size");
  if (size && size->is_number()) {
    const double s = size->number();
    return make_plane(s, s);
  }
  const std::vector<double> s = size ? size->numbers() : std::vector<double>(2, d::kPlaneSize);
  return make_plane(s[0], s[1]);
}

Mesh cube(const jr::Object& o) {
  const auto size = o.get("size");
  if (!size)
    return make_cube(glm::dvec3(d::kCubeSize));
  if (size->is_number())
    return make_cube(glm::dvec3(size->number()));
  const std::vector<double> s = size->numbers();
  return make_cube({s[0], s[1], s[2]});
}

} // namespace

void PrimitiveGenerator::spend(const jr::Object& o, std::uint64_t triangles) {
  if (used_ + triangles > d::kMaxSceneTriangles)
    o.node().fail(std::to_string(triangles) + " triangles would bring the scene's primitives to " +
                  std::to_string(used_ + triangles) + ", over the limit of " + std::to_string(d::kMaxSceneTriangles));
  used_ += triangles;
}

Mesh PrimitiveGenerator::generate(const jr::Object& o, const std::string& kind) {
  spend(o, triangle_count(o, kind));
  if (kind == "plane")
    return plane(o);
  if (kind == "cube")
    return cube(o);
  if (kind == "sphere")
    return make_sphere(positive(o, "radius", d::kSphereRadius), count(o, "segments", d::kSphereSegments),
                       count(o, "rings", d::kSphereRings));
  if (kind == "torus")
    return make_torus(positive(o, "radius", d::kTorusRadius), positive(o, "tube", d::kTorusTube),
                      count(o, "segments", d::kTorusSegments), count(o, "rings", d::kTorusRings));
  return make_cylinder(positive(o, "radius", d::kCylinderRadius), positive(o, "height", d::kCylinderHeight),
                       count(o, "segments", d::kCylinderSegments));
}

} // namespace clr
