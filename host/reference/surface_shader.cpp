// Consumes one exact surface hit; produces its colour and AOV parts. flat:
// one evaluation at the centroid with the face normal; gouraud: one per
// vertex, interpolated; phong: at the hit with the interpolated normal.
// Shadowed lights are always multiplied by this sample's own visibility.
#include "reference/surface_shader.hpp"

#include "reference/texture_lookup.hpp"

#include <cmath>

namespace clr::ref {
namespace {

glm::dvec3 safe_normalize(const glm::dvec3& v, const glm::dvec3& fallback) {
  const double len = glm::length(v);
  return len > 1e-12 && std::isfinite(len) ? v / len : fallback;
}

} // namespace

SurfaceShader::SurfaceShader(const ShadeContext& ctx)
    : ctx_(ctx), eps_offset_(ReferenceEpsilons::kShadowOffset * ctx.world.diagonal),
      min_distance_(ReferenceEpsilons::kMinLightDistance * ctx.world.diagonal),
      on_plane_(ReferenceEpsilons::kOnPlane * ctx.world.diagonal) {}

Shading SurfaceShader::model_of(const SurfaceHit& hit) const {
  if (!ctx_.options.follow_shading_model)
    return Shading::phong;
  return ctx_.world.objects[hit.tri.object].object->shading;
}

// Interpolation weights: the hit's 3D barycentrics are the perspective-correct
// ones; with perspective_correct = false the rasterizer interpolates linearly
// in screen space, whose weights are b_i * w_i / sum(b_j * w_j) (w = view depth).
// Triangles reaching behind the near plane (clipped by a rasterizer) keep the
// 3D weights.
glm::dvec3 SurfaceShader::weights(const SurfaceHit& hit) const {
  if (!ctx_.options.follow_shading_model || ctx_.scene.render.perspective_correct || ctx_.camera.orthographic())
    return hit.bary;
  const WorldObject& wo = ctx_.world.objects[hit.tri.object];
  glm::dvec3 w;
  for (int k = 0; k < 3; ++k) {
    const double depth = ctx_.camera.depth(wo.vertex(hit.tri.prim, k));
    if (depth < ctx_.camera.near_plane())
      return hit.bary;
    w[k] = hit.bary[k] * depth;
  }
  return w / (w.x + w.y + w.z);
}

// The face normal, flipped on back faces so it faces the viewer's side.
glm::dvec3 SurfaceShader::oriented_face_normal(const SurfaceHit& hit) const {
  const glm::dvec3 n = ctx_.world.objects[hit.tri.object].face_normals[hit.tri.prim];
  return hit.front ? n : -n;
}

// A vertex normal (the face normal where the mesh has none), flipped on back faces.
glm::dvec3 SurfaceShader::vertex_normal(const SurfaceHit& hit, int corner) const {
  const WorldObject& wo = ctx_.world.objects[hit.tri.object];
  const glm::dvec3 face = wo.face_normals[hit.tri.prim];
  glm::dvec3 n = wo.normals[wo.mesh->triangles[hit.tri.prim][corner]];
  if (n == glm::dvec3(0.0))
    n = face;
  return hit.front ? n : -n;
}

SurfaceShader::Corner SurfaceShader::phong_point(const SurfaceHit& hit, const glm::dvec3& w) const {
  const WorldObject& wo = ctx_.world.objects[hit.tri.object];
  glm::dvec3 n(0.0), p(0.0);
  for (int k = 0; k < 3; ++k) {
    n += w[k] * vertex_normal(hit, k);
    p += w[k] * wo.vertex(hit.tri.prim, k);
  }
  if (w == hit.bary)
    p = hit.p; // the exact hit, not a re-interpolation of it
  n = safe_normalize(n, oriented_face_normal(hit));
  return {p, n, ctx_.camera.view_vector(p)};
}

SurfaceShader::EvalPoints SurfaceShader::eval_points(const SurfaceHit& hit, Shading model, const glm::dvec3& w) const {
  const WorldObject& wo = ctx_.world.objects[hit.tri.object];
  EvalPoints at;
  if (model == Shading::phong) {
    at.corner[0] = phong_point(hit, w);
  } else if (model == Shading::flat) {
    const glm::dvec3 c = (wo.vertex(hit.tri.prim, 0) + wo.vertex(hit.tri.prim, 1) + wo.vertex(hit.tri.prim, 2)) / 3.0;
    at.corner[0] = {c, oriented_face_normal(hit), ctx_.camera.view_vector(c)};
  } else {
    at.count = 3;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 p = wo.vertex(hit.tri.prim, k);
      at.corner[k] = {p, vertex_normal(hit, k), ctx_.camera.view_vector(p)};
      at.weight[k] = w[k];
    }
  }
  return at;
}

LightTerms SurfaceShader::terms(const Emitter& e, const EvalPoints& at, double ns) const {
  LightTerms sum;
  for (int k = 0; k < at.count; ++k) {
    const Corner& c = at.corner[k];
    const LightTerms t = light_terms(e, c.p, c.n, c.v, ns, ctx_.scene.render.reflection, min_distance_);
    sum.diffuse += at.weight[k] * t.diffuse;
    sum.specular += at.weight[k] * t.specular;
  }
  return sum;
}

double SurfaceShader::visibility(const Emitter& e, const SurfaceHit& hit) const {
  if (e.shadow == ShadowMethod::none)
    return 1.0;
  if (ctx_.options.planar_shadows_on_plane_only && e.shadow == ShadowMethod::planar) {
    const glm::dvec3 abc(e.plane);
    const double len = glm::length(abc);
    if (len > 0.0 && std::abs(glm::dot(abc, hit.p) + e.plane.w) / len > on_plane_)
      return 1.0;
  }
  // Start the shadow ray a little off the surface, on the light's side of the
  // triangle's plane, so float traversal cannot re-hit the neighbourhood.
  const glm::dvec3 face = ctx_.world.objects[hit.tri.object].face_normals[hit.tri.prim];
  const ToLight from_hit = to_light(e, hit.p, face, min_distance_);
  const glm::dvec3 side = glm::dot(face, from_hit.l) >= 0.0 ? face : -face;
  const glm::dvec3 origin = hit.p + eps_offset_ * side;
  // Shadow maps honour cut-outs (their depth-only raster runs the alpha test);
  // shadow volumes and planar shadows treat masked casters as opaque.
  const EmbreeBvh::SeeThrough holes = [&](TriangleRef tri, const glm::dvec3& bary) { return cut_out_at(tri, bary); };
  const EmbreeBvh::SeeThrough* see_through = e.shadow == ShadowMethod::map ? &holes : nullptr;
  if (e.type == LightType::directional)
    return ctx_.bvh.occluded(origin, from_hit.l, INFINITY, hit.tri, see_through) ? 0.0 : 1.0;
  const glm::dvec3 d = e.position - origin;
  const double dist = glm::length(d);
  const double t_max = dist - eps_offset_; // stop short of the light itself
  if (!(t_max > 0.0))
    return 1.0;
  return ctx_.bvh.occluded(origin, d / dist, t_max, hit.tri, see_through) ? 0.0 : 1.0;
}

bool SurfaceShader::cut_out_at(TriangleRef tri, const glm::dvec3& w, CutOutPass pass) const {
  const WorldObject& wo = ctx_.world.objects[tri.object];
  if (wo.object->transparent && pass == CutOutPass::opaque_objects) // the transparency pass blends instead
    return false;
  const Material& m = ctx_.scene.materials[wo.object->material_of(tri.prim)];
  if (!m.masked())
    return false;
  glm::dvec2 uv(0.0);
  if (!wo.mesh->uvs.empty())
    for (int k = 0; k < 3; ++k)
      uv += w[k] * glm::dvec2(wo.mesh->uvs[wo.mesh->triangles[tri.prim][k]]);
  return ref::cut_out(m, uv);
}

bool SurfaceShader::cut_out(const SurfaceHit& hit, CutOutPass pass) const {
  return cut_out_at(hit.tri, weights(hit), pass);
}

glm::dvec2 SurfaceShader::uv_at(const SurfaceHit& hit, const glm::dvec3& w) const {
  const WorldObject& wo = ctx_.world.objects[hit.tri.object];
  glm::dvec2 uv(0.0);
  for (int k = 0; k < 3; ++k)
    uv += w[k] * glm::dvec2(wo.mesh->uvs[wo.mesh->triangles[hit.tri.prim][k]]);
  return uv;
}

// The material's maps at the hit's texture coordinates (the interpolation
// weights of the shading, so screen-linear mode matches too), in every
// shading model (Gouraud and flat light per vertex or face; the maps multiply
// the interpolated diffuse and specular terms per sample); with
// texture_samples, averaged over the sample's footprint.
MapValues SurfaceShader::map_values(const SurfaceHit& hit, const Material& m, const glm::dvec3& w,
                                    const SampleCell& cell) const {
  const WorldObject& wo = ctx_.world.objects[hit.tri.object];
  if (!m.maps.any() || wo.mesh->uvs.empty())
    return {};
  if (ctx_.options.texture_samples > 1)
    return footprint_map_values(hit, m.maps, cell);
  return material_map_values(m.maps, uv_at(hit, w));
}

// An n x n grid of rays through the sample's cell, each meeting the plane of
// the hit's triangle (extended past its edges, so the footprint of a pixel on
// a silhouette is the triangle's own); rays parallel to the plane or meeting
// it behind the eye are left out of the mean.
MapValues SurfaceShader::footprint_map_values(const SurfaceHit& hit, const MaterialMaps& maps,
                                              const SampleCell& cell) const {
  const WorldObject& wo = ctx_.world.objects[hit.tri.object];
  const glm::dvec3 a = wo.vertex(hit.tri.prim, 0), b = wo.vertex(hit.tri.prim, 1), c = wo.vertex(hit.tri.prim, 2);
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double nn = glm::dot(n, n);
  const int grid = static_cast<int>(std::lround(std::sqrt(double(ctx_.options.texture_samples))));
  MapValues sum{glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0), 0.0};
  int count = 0;
  for (int j = 0; j < grid; ++j)
    for (int i = 0; i < grid; ++i) {
      const Ray r =
          ctx_.camera.ray_through(cell.x0 + (i + 0.5) * cell.size / grid, cell.y0 + (j + 0.5) * cell.size / grid);
      const double along = glm::dot(n, r.dir);
      const double t = std::abs(along) > 1e-300 ? glm::dot(n, a - r.origin) / along : -1.0;
      if (!(t > 0.0) || !std::isfinite(t))
        continue;
      const glm::dvec3 p = r.origin + t * r.dir;
      SurfaceHit on_plane = hit;
      on_plane.bary.x = glm::dot(glm::cross(c - b, p - b), n) / nn;
      on_plane.bary.y = glm::dot(glm::cross(a - c, p - c), n) / nn;
      on_plane.bary.z = 1.0 - on_plane.bary.x - on_plane.bary.y;
      const MapValues v = material_map_values(maps, uv_at(on_plane, weights(on_plane)));
      sum.kd += v.kd;
      sum.ks += v.ks;
      sum.ke += v.ke;
      sum.d += v.d;
      ++count;
    }
  if (count == 0)
    return material_map_values(maps, uv_at(hit, weights(hit)));
  const double inv = 1.0 / count;
  return {sum.kd * inv, sum.ks * inv, sum.ke * inv, sum.d * inv};
}

Shaded SurfaceShader::shade(const SurfaceHit& hit, bool with_shadow_aov, const SampleCell& cell) const {
  const WorldObject& wo = ctx_.world.objects[hit.tri.object];
  const Material& m = ctx_.scene.materials[wo.object->material_of(hit.tri.prim)];
  const Shading model = model_of(hit);
  const glm::dvec3 w = weights(hit);
  const MapValues maps = map_values(hit, m, w, cell);
  const glm::dvec3 kd = glm::dvec3(m.kd) * maps.kd, ks = glm::dvec3(m.ks) * maps.ks;
  Shaded out;
  out.emission = glm::dvec3(m.ke) * maps.ke;
  out.ambient = glm::dvec3(m.ka) * maps.kd * ctx_.lights.ambient;
  out.albedo = glm::dvec3(m.kd) * maps.kd;
  out.alpha = m.alpha * maps.d;
  const EvalPoints at = eval_points(hit, model, w);
  // gouraud has no single evaluation normal; its AOV normal is the interpolated one.
  out.normal = model == Shading::gouraud ? phong_point(hit, w).n : at.corner[0].n;
  double shadow_sum = 0.0;
  int shadow_count = 0;
  for (const Emitter& e : ctx_.lights.emitters) {
    const LightTerms t = terms(e, at, m.ns);
    const bool aov_light = with_shadow_aov && e.light == ctx_.lights.first_shadowed_light;
    if (!t.nonzero() && !aov_light)
      continue; // no shadow ray where the light adds nothing
    const double vis = visibility(e, hit);
    if (aov_light) {
      shadow_sum += vis;
      ++shadow_count;
    }
    out.diffuse += vis * kd * t.diffuse;
    out.specular += vis * ks * t.specular;
  }
  if (shadow_count > 0)
    out.shadow = shadow_sum / shadow_count;
  out.color = out.emission + out.ambient + out.diffuse + out.specular;
  return out;
}

} // namespace clr::ref
