// The shading equation of shared/docs/scene-format.md at one surface hit, for
// every shading model, with exact shadow-ray visibility per emitter. Returns
// the colour and its parts (the AOVs of docs/aov.md).
#pragma once

#include "reference/camera_rays.hpp"
#include "reference/embree_bvh.hpp"
#include "reference/lighting.hpp"
#include "reference/reference_renderer.hpp"
#include "reference/surface_hits.hpp"
#include "reference/texture_lookup.hpp"
#include "reference/world_geometry.hpp"

#include <glm/glm.hpp>

namespace clr::ref {

struct Shaded {
  glm::dvec3 color{0.0};      // ke + ka*I_a + diffuse + specular
  glm::dvec3 emission{0.0};   // ke
  glm::dvec3 ambient{0.0};    // ka * I_a
  glm::dvec3 diffuse{0.0};    // sum of vis * att * spot * I_l * kd * max(0, n.l)
  glm::dvec3 specular{0.0};   // sum of vis * att * spot * I_l * ks * spec
  glm::dvec3 albedo{0.0};     // kd
  glm::dvec3 normal{0, 0, 1}; // the shading normal (world, unit, towards the viewer's side)
  double shadow = 1.0;        // mean vis of the first shadowed light's emitters (1: none)
  double alpha = 1.0;
};

// The image-space square a camera sample stands for: its cell of the pixel's
// sample grid, from (x0, y0), size pixels wide (ReferenceOptions::texture_samples).
struct SampleCell {
  double x0 = 0.0, y0 = 0.0, size = 1.0;
};

struct ShadeContext {
  const Scene& scene;
  const WorldGeometry& world;
  const EmbreeBvh& bvh;
  const CameraFrame& camera;
  const LightSet& lights;
  const ReferenceOptions& options;
};

// Which objects' cut-outs a pass tests.
enum class CutOutPass { opaque_objects, every_object };

class SurfaceShader {
public:
  explicit SurfaceShader(const ShadeContext& ctx);
  // `with_shadow_aov`: also trace the first shadowed light where it adds
  // nothing. `cell`: the sample's footprint, for texture_samples.
  Shaded shade(const SurfaceHit& hit, bool with_shadow_aov, const SampleCell& cell) const;
  // Exact visibility (0 or 1) of one emitter from the hit point.
  double visibility(const Emitter& e, const SurfaceHit& hit) const;
  // True where the hit lies in a hole of a cut-out (alpha_mode mask) that the
  // renderer's opaque pass tests: an opaque object's masked material, or
  // with CutOutPass::every_object (the AOVs, which draw every object in that pass) any
  // object's.
  bool cut_out(const SurfaceHit& hit, CutOutPass pass = CutOutPass::opaque_objects) const;

private:
  struct Corner { // one evaluation point of the equation
    glm::dvec3 p, n, v;
  };
  Shading model_of(const SurfaceHit& hit) const;
  // The alpha test at weights w of triangle tri.
  bool cut_out_at(TriangleRef tri, const glm::dvec3& w, CutOutPass pass = CutOutPass::opaque_objects) const;
  glm::dvec3 weights(const SurfaceHit& hit) const;
  MapValues map_values(const SurfaceHit& hit, const Material& m, const glm::dvec3& w, const SampleCell& cell) const;
  glm::dvec2 uv_at(const SurfaceHit& hit, const glm::dvec3& w) const;
  MapValues footprint_map_values(const SurfaceHit& hit, const MaterialMaps& maps, const SampleCell& cell) const;
  glm::dvec3 vertex_normal(const SurfaceHit& hit, int corner) const;
  glm::dvec3 oriented_face_normal(const SurfaceHit& hit) const;
  // Where the equation is evaluated: the centroid (flat), the hit (phong) or
  // the three vertices with their interpolation weights (gouraud).
  struct EvalPoints {
    Corner corner[3];
    double weight[3] = {1.0, 0.0, 0.0};
    int count = 1;
  };
  Corner phong_point(const SurfaceHit& hit, const glm::dvec3& w) const;
  EvalPoints eval_points(const SurfaceHit& hit, Shading model, const glm::dvec3& w) const;
  LightTerms terms(const Emitter& e, const EvalPoints& at, double ns) const;

  ShadeContext ctx_;
  double eps_offset_, min_distance_, on_plane_;
};

} // namespace clr::ref
