// Fitting of shadow-map views to lights and scene bounds.
#include "render/shadow_setup.hpp"

#include "render/buffer_sizes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace clr {
namespace {

constexpr double kCubeCutoffDeg = 60; // wider spots use a cube like point lights

// The largest distance from p to the box, and the smallest (0 inside).
void box_distances(const Bounds& b, const glm::dvec3& p, double& nearest, double& farthest) {
  glm::dvec3 q = glm::clamp(p, b.lo, b.hi);
  nearest = glm::length(q - p);
  farthest = 0;
  for (int i = 0; i < 8; ++i) {
    glm::dvec3 c((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
    farthest = std::max(farthest, glm::length(c - p));
  }
}

// The plane a shadow volume's far points are extruded onto (n.x + w = 0, n
// an outward face normal of the receivers' box moved out by `margin`), or 0
// when no face plane serves. A face serves when the light lies inside its
// half-space and every caster vertex moves towards it along the light's ray
// (for a point light: the casters' box lies strictly between the light and
// the face along its normal). Every receiver then lies on the light's side of
// the plane, and the far cap and far edges lie in it, so a volume ending there
// encloses every receiver point its caster shadows (a far cap on a sphere
// would be a chord and could cut a receiver off; a plane cannot). The face
// with the shortest extrusion bound is taken, if that bound is under `reach`:
// the volume's faces then end just beyond the receivers instead of far below
// them, where z-fail still had to count them.
glm::dvec4 volume_far_plane(const Emitter& e, const Bounds& receivers, const Bounds& casters, double margin,
                            double reach) {
  const glm::dvec4 none(0.0);
  if (receivers.empty || casters.empty)
    return none;
  double best = reach;
  glm::dvec4 plane = none;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      glm::dvec3 n(0.0);
      n[axis] = side;
      const double far = side > 0 ? receivers.hi[axis] + margin : margin - receivers.lo[axis]; // n.x at the plane
      const double casters_near = side > 0 ? casters.lo[axis] : -casters.hi[axis];             // min of n.x
      double bound = 0;
      if (e.type == LightType::directional) {
        const double toward = glm::dot(n, e.direction);
        if (toward < 1e-3)
          continue;
        bound = (far - casters_near) / toward;
      } else {
        const double light = glm::dot(n, e.position);
        const double gap = casters_near - light; // how far every caster lies beyond the light along n
        if (gap < margin || light >= far)
          continue;
        double farthest = 0, nearest = 0;
        box_distances(casters, e.position, nearest, farthest);
        // A caster vertex's ray meets the plane after (far - light) / cos(angle to n),
        // and cos >= gap / farthest.
        bound = (far - light) * farthest / gap;
      }
      if (bound < best) {
        best = bound;
        plane = glm::dvec4(n, -far);
      }
    }
  return plane;
}

glm::dvec3 up_for(const glm::dvec3& dir) {
  return std::abs(dir.y) > 0.99 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
}

ShadowFace perspective_face(const glm::dvec3& pos, const glm::dvec3& dir, const glm::dvec3& up, double half_fov_deg,
                            const Bounds& b) {
  ShadowFace f;
  f.light_view = look_at(pos, pos + dir, up);
  double t = std::tan(glm::radians(half_fov_deg));
  f.params.proj_x = f.params.proj_y = float(1.0 / t);
  double nearest, farthest;
  box_distances(b, pos, nearest, farthest);
  f.params.far = float(std::max(farthest * 1.01, 1e-3));
  // 1/d depth keeps its precision at any near/far ratio, so near can be tiny
  // (casters close to the light are not clipped).
  f.params.near = float(std::max(double(f.params.far) * 1e-6, nearest * 0.9));
  return f;
}

ShadowFace directional_face(const glm::dvec3& dir, const Bounds& b) {
  ShadowFace f;
  glm::dvec3 c = b.centre();
  double r = std::max(b.radius(), 1e-3);
  f.light_view = look_at(c - dir * (2.0 * r), c, up_for(dir));
  double hx = 0, hy = 0, dmin = 1e300, dmax = 0;
  for (int i = 0; i < 8; ++i) {
    glm::dvec3 corner((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
    glm::dvec3 q = glm::dvec3(f.light_view * glm::dvec4(corner, 1.0));
    hx = std::max(hx, std::abs(q.x));
    hy = std::max(hy, std::abs(q.y));
    dmin = std::min(dmin, -q.z);
    dmax = std::max(dmax, -q.z);
  }
  f.params.orthographic = 1;
  f.params.proj_x = float(1.0 / std::max(hx * 1.01, 1e-6));
  f.params.proj_y = float(1.0 / std::max(hy * 1.01, 1e-6));
  f.params.near = float(std::max(dmin - 0.01 * r, 1e-3 * r));
  f.params.far = float(dmax + 0.01 * r);
  return f;
}

std::vector<ShadowFace> map_faces(const Emitter& e, const Light& l, const Bounds& b) {
  if (e.type == LightType::directional)
    return {directional_face(e.direction, b)};
  if (e.type == LightType::spot && l.cutoff_deg <= kCubeCutoffDeg)
    return {perspective_face(e.position, e.direction, up_for(e.direction), l.cutoff_deg, b)};
  static const glm::dvec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<ShadowFace> faces;
  for (const glm::dvec3& a : axes)
    faces.push_back(perspective_face(e.position, a, up_for(a), 45.0, b));
  return faces;
}

} // namespace

std::vector<int> objects_in_plane(const Scene& scene, const glm::dvec4& plane) {
  Bounds b = scene_bounds(scene, false);
  double eps = 1e-5 * std::max(glm::length(b.hi - b.lo), 1e-9);
  glm::dvec3 n(plane);
  std::vector<int> out;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    bool on = !o.mesh->positions.empty();
    for (const glm::vec3& p : o.mesh->positions) {
      glm::dvec3 w = glm::dvec3(o.model * glm::dvec4(glm::dvec3(p), 1.0));
      on &= std::abs(glm::dot(n, w) + plane.w) <= eps;
      if (!on)
        break;
    }
    if (on)
      out.push_back(int(i));
  }
  return out;
}

std::size_t ShadowPlan::face_count() const {
  std::size_t n = 0;
  for (const ShadowSlot& s : slots)
    n += s.faces.size();
  return n;
}

ShadowPlan plan_shadows(const Scene& scene, const std::vector<Emitter>& emitters, std::uint32_t tile_h_log2) {
  ShadowPlan plan;
  Bounds bounds = scene_bounds(scene, false), caster_bounds = scene_bounds(scene, true);
  int slot_count = 0, planar_bits = 0, volume_planes = 0;
  for (const Emitter& e : emitters)
    slot_count = std::max(slot_count, e.slot + 1);
  plan.slots.resize(std::size_t(slot_count));
  for (const Emitter& e : emitters) {
    if (e.slot < 0)
      continue;
    const Light& l = scene.lights[std::size_t(e.scene_light)];
    ShadowSlot& s = plan.slots[std::size_t(e.slot)];
    s.emitter = e;
    s.method = l.shadow.method;
    s.plane = l.shadow.plane;
    if (s.method == ShadowMethod::planar) {
      s.planar_bit = planar_bits++;
      if (s.planar_bit >= 32)
        throw std::runtime_error(scene.path + ": lights[" + std::to_string(e.scene_light) +
                                 "].shadow: more than 32 planar-shadow lights (and area samples)");
      s.receivers = objects_in_plane(scene, s.plane);
    }
    if (s.method == ShadowMethod::volume) {
      s.volume_plane = volume_planes++;
      double nearest, farthest, diag = glm::length(bounds.hi - bounds.lo);
      box_distances(bounds, e.position, nearest, farthest);
      // Far enough that even a large triangle's back cap (a chord, nearer to
      // the light than its corners) lies beyond every receiver.
      s.volume_reach = e.type == LightType::directional ? 4.0 * diag + 1.0 : 4.0 * farthest + diag + 1.0;
      s.volume_far_plane = volume_far_plane(e, bounds, caster_bounds, 1e-2 * diag + 1e-6, s.volume_reach);
    }
    if (s.method != ShadowMethod::map)
      continue;
    s.resolution = (l.shadow.resolution + CLR_TILE_W - 1) / CLR_TILE_W * CLR_TILE_W;
    s.pcf = l.shadow.pcf;
    s.bias = l.shadow.bias ? *l.shadow.bias : -1.0;
    s.faces = map_faces(e, l, bounds);
    for (ShadowFace& f : s.faces) {
      f.params.width = f.params.height = std::uint32_t(s.resolution);
      f.params.tiles_x = f.params.width / CLR_TILE_W;
      f.params.tiles_y = tiles_across(f.params.height, 1u << tile_h_log2);
      f.params.tile_h_log2 = tile_h_log2;
      f.map_offset = std::uint32_t(plan.map_texels);
      plan.map_texels += std::uint64_t(s.resolution) * (std::uint64_t(f.params.tiles_y) << tile_h_log2);
    }
  }
  return plan;
}

void shadow_records(const ShadowPlan& plan, const glm::dmat4& camera_view, std::vector<clr_ShadowLight>& lights,
                    std::vector<clr_ShadowView>& views) {
  lights.clear();
  views.clear();
  glm::dmat4 view_to_world = glm::inverse(camera_view);
  glm::dmat3 rot = glm::dmat3(view_to_world);
  for (std::size_t k = 0; k < plan.slots.size(); ++k) {
    const ShadowSlot& s = plan.slots[k];
    clr_ShadowLight r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r.to_world[4 * i + j] = float(rot[j][i]);
    glm::dvec3 lp = glm::dvec3(camera_view * glm::dvec4(s.emitter.position, 1.0));
    for (int c = 0; c < 3; ++c)
      r.light_pos[c] = float(lp[c]);
    r.method = s.method == ShadowMethod::map      ? CLR_SHADOW_MAP
               : s.method == ShadowMethod::volume ? CLR_SHADOW_VOLUME
                                                  : CLR_SHADOW_PLANAR;
    r.first_view = std::uint32_t(views.size());
    r.view_count = std::uint32_t(s.faces.size());
    r.resolution = std::uint32_t(s.resolution);
    r.pcf = s.pcf;
    r.bias = float(s.bias);
    r.method_index = std::uint32_t(std::max(std::max(s.planar_bit, s.volume_plane), 0));
    for (const ShadowFace& f : s.faces) {
      glm::dmat4 m = f.light_view * view_to_world; // camera view -> light view, in double
      clr_ShadowView v{};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j)
          v.m[4 * i + j] = float(m[j][i]);
      v.proj_x = f.params.proj_x;
      v.proj_y = f.params.proj_y;
      v.orthographic = f.params.orthographic;
      v.map_offset = f.map_offset;
      views.push_back(v);
    }
    lights.push_back(r);
  }
}

} // namespace clr
