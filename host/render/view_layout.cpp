#include "render/view_layout.hpp"

#include "render/view_setup.hpp"

namespace clr {

ViewLayout::ViewLayout(const FeaturePlan& plan)
    : faces_(plan.shadows.face_count()), planar_(std::size_t(plan.planar_shadows)),
      volumes_(std::size_t(plan.shadow_volumes)), transparent_(plan.transparency != Transparency::none) {}

std::vector<clr_ObjectXform> ViewLayout::object_records(const Scene& scene, const SceneGeometry& geometry,
                                                        const ShadowPlan& shadows, const glm::dmat4& camera_view,
                                                        const clr_ViewParams* camera_params) const {
  std::size_t objects = scene.objects.size();
  std::vector<clr_ObjectXform> camera = object_xforms(scene, geometry, camera_view, true);
  std::vector<bool> unseen(objects, false); // by the camera: skipped by its opaque and transparent views
  for (std::size_t o = 0; camera_params && o < objects; ++o)
    unseen[o] = box_outside_view(geometry.objects[o].box_lo, geometry.objects[o].box_hi,
                                 camera_view * scene.objects[o].model, *camera_params);
  std::vector<clr_ObjectXform> out;
  out.reserve(count() * objects);
  // The opaque pass skips the transparent objects; the transparent pass the others.
  out.insert(out.end(), camera.begin(), camera.end());
  for (std::size_t o = 0; o < objects; ++o)
    out[o].skip = unseen[o] || (transparent_ && scene.objects[o].transparent) ? 1 : 0;
  std::vector<std::vector<bool>> shadows_nothing; // per slot and object
  for (const ShadowSlot& s : shadows.slots) {
    // Only under the default depth tolerance, which lets no plane shadow its
    // own points (lib/shadow_lookup.clh): a scene's own bias asks for the
    // map as it is, acne included (scenes/lecture/23-*).
    std::vector<bool> nothing(objects, false);
    for (std::size_t o = 0; o < objects && s.method == ShadowMethod::map && s.bias < 0; ++o)
      nothing[o] = planes_.shadows_nothing(scene, geometry, o, s.emitter);
    shadows_nothing.push_back(std::move(nothing));
  }
  for (const ShadowSlot& s : shadows.slots)
    for (const ShadowFace& f : s.faces) {
      // Shadow views: no back-face culling (open meshes and back faces cast);
      // casters only, and of those only the ones whose box meets the face's
      // frustum (a cube map's face sees a part of the scene).
      // A plane with the whole scene on the light's side (a floor) shadows
      // nothing: left out of every face of the light (PlaneShadowTest, render/view_setup.hpp).
      std::vector<clr_ObjectXform> face = object_xforms(scene, geometry, f.light_view, false);
      for (std::size_t o = 0; o < objects; ++o) {
        const ObjectRange& r = geometry.objects[o];
        bool seen = !box_outside_view(r.box_lo, r.box_hi, f.light_view * scene.objects[o].model, f.params);
        bool casts = scene.objects[o].casts_shadows && !shadows_nothing[&s - shadows.slots.data()][o];
        face[o].skip = casts && seen ? 0 : 1;
      }
      out.insert(out.end(), face.begin(), face.end());
    }
  // Planar and volume views rasterise their own triangles as object 0: no culling.
  out.resize(transparent() * objects, clr_ObjectXform{});
  if (transparent_) {
    for (std::size_t o = 0; o < objects; ++o)
      camera[o].skip = scene.objects[o].transparent && !unseen[o] ? 0 : 1;
    out.insert(out.end(), camera.begin(), camera.end());
  }
  return out;
}

} // namespace clr
