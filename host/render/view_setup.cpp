// Matrices in double, converted to float only once composed.
#include "render/view_setup.hpp"

#include "render/buffer_sizes.hpp"
#include "scene/area_light_samples.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace clr {

glm::dmat4 look_at(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up) {
  glm::dvec3 f = glm::normalize(target - eye);
  glm::dvec3 s = glm::normalize(glm::cross(f, up));
  glm::dvec3 u = glm::cross(s, f);
  glm::dmat4 m(1.0);
  for (int i = 0; i < 3; ++i) {
    m[i][0] = s[i];
    m[i][1] = u[i];
    m[i][2] = -f[i];
  }
  m[3][0] = -glm::dot(s, eye);
  m[3][1] = -glm::dot(u, eye);
  m[3][2] = glm::dot(f, eye);
  return m;
}

clr_ViewParams camera_view_params(const Camera& camera, std::uint32_t width, std::uint32_t height,
                                  std::uint32_t tile_h_log2) {
  clr_ViewParams v{};
  double aspect = double(width) / double(height);
  if (camera.projection == Projection::orthographic) {
    v.orthographic = 1;
    v.proj_y = float(2.0 / camera.ortho_height);
    v.proj_x = float(2.0 / (camera.ortho_height * aspect));
  } else {
    double t = std::tan(glm::radians(camera.fov_y_deg) * 0.5);
    v.proj_y = float(1.0 / t);
    v.proj_x = float(1.0 / (t * aspect));
  }
  v.near = float(camera.near);
  v.far = float(camera.far);
  v.width = width;
  v.height = height;
  v.tiles_x = tiles_across(width, CLR_TILE_W);
  v.tiles_y = tiles_across(height, 1u << tile_h_log2);
  v.tile_h_log2 = tile_h_log2;
  return v;
}

std::vector<clr_ObjectXform> object_xforms(const Scene& scene, const SceneGeometry& geometry, const glm::dmat4& view,
                                           bool cull_back_faces) {
  std::vector<clr_ObjectXform> out;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& obj = scene.objects[i];
    glm::dmat4 mv = view * obj.model;
    glm::dmat3 nm = glm::transpose(glm::inverse(glm::dmat3(mv)));
    clr_ObjectXform x{};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c)
        x.mv[4 * r + c] = float(mv[c][r]);
      for (int c = 0; c < 3; ++c)
        x.normal[4 * r + c] = float(nm[c][r]);
    }
    x.first_vertex = geometry.objects[i].first_vertex;
    x.vertex_count = geometry.objects[i].vertex_count;
    x.shading = obj.shading == Shading::flat      ? CLR_SHADING_FLAT
                : obj.shading == Shading::gouraud ? CLR_SHADING_GOURAUD
                                                  : CLR_SHADING_PHONG;
    x.two_sided = obj.cull == Cull::none ? 1 : 0;
    x.cull_back = cull_back_faces && obj.cull == Cull::back ? 1 : 0;
    out.push_back(x);
  }
  return out;
}

bool box_outside_view(const glm::vec3& lo, const glm::vec3& hi, const glm::dmat4& mv, const clr_ViewParams& view) {
  if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z)
    return true; // no vertices, no triangles
  // The six planes of setup's test as f(p) = a + b < 0 (outside), with the
  // scale |a| + |b| for the margin: X < 0, X > width W, Y < 0, Y > height W
  // in sample space (vertex.cl), D < near, D > far.
  constexpr int planes = 6;
  bool outside[planes] = {true, true, true, true, true, true};
  for (int corner = 0; corner < 8; ++corner) {
    glm::dvec3 c((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
    glm::dvec4 p = mv * glm::dvec4(c, 1.0);
    double d = -p.z, w = view.orthographic ? 1.0 : d;
    double xc = p.x * double(view.proj_x), yc = p.y * double(view.proj_y);
    const double a[planes] = {xc, w, w, yc, d, double(view.far)};
    const double b[planes] = {w, -xc, -yc, w, -double(view.near), -d};
    for (int k = 0; k < planes; ++k) {
      double f = a[k] + b[k], margin = 1e-5 * (std::abs(a[k]) + std::abs(b[k]));
      if (!(f < -margin) || !std::isfinite(margin))
        outside[k] = false;
    }
  }
  for (bool o : outside)
    if (o)
      return true;
  return false;
}

// Vertices this far (relative to the scene's size) beyond the plane count as
// on it: meshes resting on a floor sink their lowest vertices into it by
// modelling or rounding (bunny-shadow's bunny by 1.4e-5 of its scene's size,
// heavy's meshes by 6.7e-5). Those points are hidden by the floor from any
// camera on the light's side, and the default map bias (several texels of
// depth) already leaves them lit.
constexpr double kRestingTolerance = 1e-4;

bool PlaneShadowTest::shadows_nothing(const Scene& scene, const SceneGeometry& geometry, std::size_t o,
                                      const Emitter& e) {
  const ObjectRange& r = geometry.objects[o];
  if (!r.planar)
    return false;
  const glm::dmat4& model = scene.objects[o].model;
  glm::dmat3 linear(model);
  if (!(std::abs(glm::determinant(linear)) > 0.0))
    return false;
  glm::dvec3 point = glm::dvec3(model * glm::dvec4(r.plane_point, 1.0));
  glm::dvec3 normal = glm::normalize(glm::transpose(glm::inverse(linear)) * r.plane_normal);
  if (!std::isfinite(glm::dot(normal, point)))
    return false;
  std::size_t objects = scene.objects.size();
  if (extents_.size() != objects)
    extents_.assign(objects, {});
  std::vector<Extent>& extents = extents_[o];
  extents.resize(objects);
  double lo = 0.0, hi = 0.0, scale = 0.0; // over every other object's vertices
  for (std::size_t q = 0; q < objects; ++q) {
    if (q == o)
      continue;
    Extent& x = extents[q];
    if (!x.valid || x.model_o != model || x.model_q != scene.objects[q].model ||
        x.positions != geometry.positions.data())
      x = extent(geometry, q, scene.objects[q].model, point, normal, model);
    if (!std::isfinite(x.lo) || !std::isfinite(x.hi))
      return false;
    lo = std::min(lo, x.lo), hi = std::max(hi, x.hi), scale = std::max(scale, x.reach);
  }
  if (!std::isfinite(lo) || !std::isfinite(hi) || !std::isfinite(scale))
    return false;
  scale = std::max(scale, 1e-30);
  // The light's side of the plane: +1 or -1 (0: on it, or parallel to it).
  double light =
      e.type == LightType::directional ? -glm::dot(normal, e.direction) : glm::dot(normal, e.position - point) / scale;
  if (!(std::abs(light) > 1e-9))
    return false;
  double beyond = light > 0 ? -lo : hi; // the farthest vertex past the plane, away from the light
  return beyond <= kRestingTolerance * scale;
}

PlaneShadowTest::Extent PlaneShadowTest::extent(const SceneGeometry& geometry, std::size_t q, const glm::dmat4& model_q,
                                                const glm::dvec3& point, const glm::dvec3& normal,
                                                const glm::dmat4& model_o) {
  const ObjectRange& r = geometry.objects[q];
  Extent x{model_o, model_q, geometry.positions.data(), 0.0, 0.0, 0.0, true};
  const std::size_t stride = geometry.vertex_stride;
  const float* p = geometry.positions.data();
  for (std::size_t v = r.first_vertex; v < std::size_t(r.first_vertex) + r.used_vertices; ++v) {
    glm::dvec3 w = glm::dvec3(model_q * glm::dvec4(p[v], p[stride + v], p[2 * stride + v], 1.0)) - point;
    double d = glm::dot(normal, w);
    if (!std::isfinite(d)) { // NaN or infinite vertices: never left out
      x.lo = x.hi = std::numeric_limits<double>::quiet_NaN();
      return x;
    }
    x.lo = std::min(x.lo, d), x.hi = std::max(x.hi, d), x.reach = std::max(x.reach, glm::length(w));
  }
  return x;
}

glm::dvec4 emitter_in_view(const Emitter& e, const glm::dmat4& view) {
  if (e.type == LightType::directional)
    return glm::dvec4(glm::normalize(glm::dmat3(view) * e.direction), 0.0);
  return view * glm::dvec4(e.position, 1.0);
}

clr_f32x4 to_f32x4(const glm::dvec4& v) {
  return {{float(v.x), float(v.y), float(v.z), float(v.w)}};
}

namespace {

clr_Light device_light(const Light& l, const Emitter& e, float intensity_scale, const glm::dmat4& view) {
  clr_Light d{};
  glm::dvec3 p = glm::dvec3(view * glm::dvec4(e.position, 1.0));
  glm::dvec3 dir = glm::normalize(glm::dmat3(view) * e.direction);
  glm::vec3 i = l.rgb_intensity() * intensity_scale;
  for (int c = 0; c < 3; ++c) {
    d.position[c] = float(p[c]);
    d.direction[c] = float(dir[c]);
    d.intensity[c] = i[c];
    d.attenuation[c] = float(l.attenuation[c]);
  }
  d.cos_cutoff = float(l.cos_cutoff());
  d.exponent = float(l.exponent);
  d.type = e.type == LightType::directional ? CLR_LIGHT_DIRECTIONAL
           : e.type == LightType::spot      ? CLR_LIGHT_SPOT
                                            : CLR_LIGHT_POINT;
  d.shadow_slot = e.slot;
  return d;
}

int sample_count(const Light& l) {
  return l.area && l.type != LightType::directional ? std::max(1, l.area->samples) : 1;
}

} // namespace

std::vector<Emitter> scene_emitters(const Scene& scene) {
  // Slots in scene order first, so slot numbers do not depend on the type sort.
  std::vector<int> first_slot(scene.lights.size(), -1);
  int slots = 0;
  for (std::size_t i = 0; i < scene.lights.size(); ++i)
    if (scene.lights[i].type != LightType::ambient && scene.lights[i].shadow.method != ShadowMethod::none) {
      first_slot[i] = slots;
      slots += sample_count(scene.lights[i]);
    }
  std::vector<Emitter> out;
  for (LightType type : {LightType::point, LightType::spot, LightType::directional})
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
      const Light& l = scene.lights[i];
      if (l.type != type)
        continue;
      std::vector<glm::dvec3> positions =
          type == LightType::directional ? std::vector<glm::dvec3>{l.position} : area_light_sample_positions(l);
      for (std::size_t k = 0; k < positions.size(); ++k) {
        Emitter e;
        e.type = type;
        e.position = positions[k];
        e.direction = glm::normalize(l.direction);
        e.scene_light = int(i);
        e.sample = int(k);
        e.slot = first_slot[i] < 0 ? -1 : first_slot[i] + int(k);
        out.push_back(e);
      }
    }
  return out;
}

LightSetup light_setup(const Scene& scene, const glm::dmat4& view) {
  LightSetup out;
  out.emitters = scene_emitters(scene);
  for (const Emitter& e : out.emitters) {
    const Light& l = scene.lights[std::size_t(e.scene_light)];
    out.lights.push_back(device_light(l, e, 1.0f / float(sample_count(l)), view));
    if (e.type == LightType::point)
      ++out.params.point_count;
    else if (e.type == LightType::spot)
      ++out.params.spot_count;
    else
      ++out.params.directional_count;
    if (e.slot >= 0)
      ++out.params.shadowed_count;
  }
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& l = scene.lights[i];
    if (l.type == LightType::ambient)
      for (int c = 0; c < 3; ++c)
        out.params.ambient[c] += l.rgb_intensity()[c];
    if (out.params.aov_shadow_count == 0 && l.type != LightType::ambient && l.shadow.method != ShadowMethod::none) {
      for (const Emitter& e : out.emitters)
        if (e.scene_light == int(i) && e.sample == 0)
          out.params.aov_shadow_first = std::uint32_t(e.slot);
      out.params.aov_shadow_count = std::uint32_t(sample_count(l));
    }
  }
  for (int c = 0; c < 3; ++c)
    out.params.background[c] = scene.image.background[c];
  return out;
}

Bounds scene_bounds(const Scene& scene, bool casters_only) {
  Bounds b;
  for (const Object& o : scene.objects) {
    if (casters_only && !o.casts_shadows)
      continue;
    for (const glm::vec3& p : o.mesh->positions) {
      glm::dvec3 w = glm::dvec3(o.model * glm::dvec4(glm::dvec3(p), 1.0));
      b.lo = b.empty ? w : glm::min(b.lo, w);
      b.hi = b.empty ? w : glm::max(b.hi, w);
      b.empty = false;
    }
  }
  return b;
}

} // namespace clr
