#include "render/shadow_passes.hpp"

// The planar and volume passes are built only with CLRASTER_WITH_SHADOWS
// (their calls below); their classes are declared either way.
#include "passes/shadow_planar_pass.hpp"
#include "passes/shadow_volume_pass.hpp"
#include "render/capacity_policy.hpp"
#include "render/shadow_setup.hpp"
#include "render/view_setup.hpp"
#if CLR_WITH_SHADOWS
#include "render/volume_adjacency.hpp"
#endif

namespace clr {
namespace {

std::string map_stage_name(const Scene& scene, const ShadowSlot& s) {
  std::string name = "shadow map: light " + std::to_string(s.emitter.scene_light);
  if (scene.lights[std::size_t(s.emitter.scene_light)].area)
    name += " (area samples)";
  return name;
}

std::string light_stage_name(const char* what, const ShadowSlot& s) {
  return std::string(what) + ": light " + std::to_string(s.emitter.scene_light);
}

std::vector<std::uint32_t> casters_of(const Scene& scene) {
  std::vector<std::uint32_t> c(scene.objects.size());
  for (std::size_t o = 0; o < c.size(); ++o)
    c[o] = scene.objects[o].casts_shadows ? 1 : 0;
  return c;
}

} // namespace

ShadowPasses::ShadowPasses(ProgramCache& cache, const FeaturePlan& plan) : plan_(plan), cache_(cache) {
  if (plan.shadow_maps) {
    depth_vertex_ = std::make_unique<VertexPass>(cache, plan, true);
    depth_setup_ = std::make_unique<SetupPass>(cache, plan, true);
    depth_raster_ =
        std::make_unique<RasterPass>(cache, RasterMode::depth_only, plan.program("raster.cl", "depth-only").defines);
  }
}

ShadowPasses::~ShadowPasses() = default;

void ShadowPasses::prepare(cl::Context& ctx, cl::CommandQueue& q, const Scene& scene, const SceneGeometry& geometry,
                           std::uint32_t tri_count) {
  maps_valid_.clear();
  map_stages_.clear();
  for (const ShadowSlot& s : plan_.shadows.slots)
    map_stages_.push_back(map_stage_name(scene, s));
  buffers_.maps.reserve(ctx, plan_.shadows.map_texels);
  if (plan_.shadows.map_texels)
    prepare_map_tile_state(ctx, q);
  prepare_planar(ctx, q, scene, tri_count);
  prepare_volumes(ctx, q, scene, geometry, tri_count);
}

// Every face's tile states, at 128-byte-aligned offsets (sub-buffers), all 1:
// the atlas's content is not known after a (re)allocation or a new layout.
void ShadowPasses::prepare_map_tile_state(cl::Context& ctx, cl::CommandQueue& q) {
  std::vector<std::size_t>& offsets = buffers_.map_tile_offsets;
  offsets.clear();
  std::size_t total = 0;
  for (const ShadowSlot& s : plan_.shadows.slots)
    for (const ShadowFace& f : s.faces) {
      offsets.push_back(total);
      total += (std::size_t(f.params.tiles_x) * f.params.tiles_y + 31) / 32 * 32;
    }
  buffers_.map_tile_state.upload(ctx, q, std::vector<std::uint32_t>(std::max<std::size_t>(total, 1), 1u));
}

// Planar slots: casters (every caster but the slot's receivers) and receiver bits per object.
void ShadowPasses::prepare_planar(cl::Context& ctx, cl::CommandQueue& q, const Scene& scene, std::uint32_t tri_count) {
  std::vector<std::uint32_t> receivers(scene.objects.size(), 0);
  std::vector<std::vector<std::uint32_t>> casters;
  for (const ShadowSlot& s : plan_.shadows.slots) {
    if (s.method != ShadowMethod::planar)
      continue;
    std::vector<std::uint32_t> c = casters_of(scene);
    for (int r : s.receivers) {
      c[std::size_t(r)] = 0; // a receiver lies in the plane: it cannot shadow it
      receivers[std::size_t(r)] |= 1u << s.planar_bit;
    }
    casters.push_back(c);
  }
  buffers_.object_receivers.upload(ctx, q, receivers);
#if CLR_WITH_SHADOWS
  if (plan_.planar_shadows) {
    planar_ = std::make_unique<ShadowPlanarPass>(cache_, plan_);
    planar_->prepare(ctx, q, casters, tri_count);
  }
#else
  (void)tri_count;
#endif
}

void ShadowPasses::prepare_volumes(cl::Context& ctx, cl::CommandQueue& q, const Scene& scene,
                                   const SceneGeometry& geometry, std::uint32_t tri_count) {
#if CLR_WITH_SHADOWS
  if (!plan_.shadow_volumes)
    return;
  volume_ = std::make_unique<ShadowVolumePass>(cache_, plan_);
  std::vector<cl_int4> adjacency = triangle_adjacency(geometry);
  volume_->prepare(ctx, q, adjacency, casters_of(scene), closed_objects(geometry, adjacency), tri_count);
#else
  (void)ctx, (void)q, (void)scene, (void)geometry, (void)tri_count;
#endif
}

void ShadowPasses::upload_records(cl::Context& ctx, cl::CommandQueue& q, const glm::dmat4& camera_view) {
  std::vector<clr_ShadowLight> lights;
  std::vector<clr_ShadowView> views;
  shadow_records(plan_.shadows, camera_view, lights, views);
  lights_.send(ctx, q, buffers_.lights, std::move(lights));
  views_.send(ctx, q, buffers_.views, std::move(views));
}

void ShadowPasses::reserve(cl::Context& ctx, const FrameBufferSizes& sizes) {
  buffers_.planar_mask.reserve(ctx, sizes.planar_mask);
  buffers_.volume_stencil.reserve(ctx, sizes.volume_stencil);
}

// Depth-only pipeline for every shadow-map face, into its part of the atlas.
void ShadowPasses::enqueue_maps(const ShadowFrame& f, const FrameCapacities& caps) {
  if (!depth_vertex_)
    return;
  std::size_t face_index = 0;
  for (std::size_t slot = 0; slot < plan_.shadows.slots.size(); ++slot) {
    if (slot < maps_valid_.size() && maps_valid_[slot]) {
      face_index += plan_.shadows.slots[slot].faces.size();
      continue;
    }
    for (const ShadowFace& face : plan_.shadows.slots[slot].faces) {
      f.views.select_view(f.layout.shadow_face(face_index), f.objects);
      clr_ViewParams params = with_capacities(face.params, f.scene.tri_count, caps);
      std::size_t texels = (std::size_t(face.params.width) * face.params.tiles_y) << face.params.tile_h_log2;
      cl::Buffer target = buffers_.maps.sub(face.map_offset, texels);
      cl::Buffer tile_state = buffers_.map_tile_state.sub(buffers_.map_tile_offsets[face_index],
                                                          std::size_t(face.params.tiles_x) * face.params.tiles_y);
      Launcher::Scope scope(f.l, map_stages_[slot]); // its counters: cleared with every view's at the frame's start
      depth_vertex_->transform(f.l, f.scene, f.views, params);
      depth_setup_->enqueue(f.l, f.scene, f.views, params);
      f.bin.enqueue(f.l, f.clear, f.views, params);
      depth_raster_->enqueue(f.l, f.views, params, target, face.params.width, nullptr, &tile_state, &f.scene);
      ++face_index;
    }
  }
}

// After the camera's vertex stage: each planar slot's projected casters into planar_mask.
void ShadowPasses::enqueue_planar(const ShadowFrame& f, const clr_ViewParams& camera, const glm::dmat4& camera_view) {
#if CLR_WITH_SHADOWS
  if (!planar_)
    return;
  SampleGrid grid = sample_grid(camera);
  f.clear.u32(f.l, buffers_.planar_mask.buffer(), grid.count(), 0);
  std::size_t index = 0;
  for (const ShadowSlot& s : plan_.shadows.slots) {
    if (s.method != ShadowMethod::planar)
      continue;
    f.views.select_view(f.layout.planar_slot(index), f.objects);
    PlanarSlotInputs in;
    glm::dvec3 n = glm::normalize(glm::dmat3(camera_view) * glm::dvec3(s.plane));
    glm::dvec3 on_plane = glm::dvec3(camera_view * glm::dvec4(-s.plane.w * glm::dvec3(s.plane), 1.0));
    in.plane_view = glm::dvec4(n, -glm::dot(n, on_plane));
    in.light_view = emitter_in_view(s.emitter, camera_view);
    in.bit = 1u << s.planar_bit;
    Launcher::Scope scope(f.l, light_stage_name("planar shadow", s));
    planar_->enqueue(f.l, f.clear, f.bin, index++, in, f.scene, f.views, camera, buffers_.planar_mask.buffer(),
                     grid.pitch);
  }
#else
  (void)f, (void)camera, (void)camera_view;
#endif
}

// After the camera's raster: each volume slot's z-fail count into its stencil plane.
void ShadowPasses::enqueue_volumes(const ShadowFrame& f, const clr_ViewParams& camera, const glm::dmat4& camera_view,
                                   const cl::Buffer& camera_vis) {
#if CLR_WITH_SHADOWS
  if (!volume_)
    return;
  SampleGrid grid = sample_grid(camera);
  f.clear.u32(f.l, buffers_.volume_stencil.buffer(), grid.count() * std::size_t(plan_.shadow_volumes), 0);
  std::size_t index = 0;
  for (const ShadowSlot& s : plan_.shadows.slots) {
    if (s.method != ShadowMethod::volume)
      continue;
    f.views.select_view(f.layout.volume_slot(index++), f.objects);
    VolumeSlotInputs in;
    in.light_view = emitter_in_view(s.emitter, camera_view);
    in.reach = s.volume_reach;
    // A plane transforms by the inverse transpose of the point transform.
    if (s.volume_far_plane != glm::dvec4(0.0))
      in.far_plane = glm::transpose(glm::inverse(camera_view)) * s.volume_far_plane;
    cl::Buffer plane = buffers_.volume_stencil.sub(std::size_t(s.volume_plane) * grid.count(), grid.count());
    Launcher::Scope scope(f.l, light_stage_name("shadow volume", s));
    volume_->enqueue(f.l, f.clear, f.bin, in, f.scene, f.views, camera, plane, camera_vis, grid.pitch);
  }
#else
  (void)f, (void)camera, (void)camera_view, (void)camera_vis;
#endif
}

void ShadowPasses::report(std::vector<AllocatedBuffer>& out) const {
  buffers_.report(out);
#if CLR_WITH_SHADOWS
  if (planar_)
    planar_->report_buffers(out);
  if (volume_)
    volume_->report_buffers(out);
#endif
}

} // namespace clr
