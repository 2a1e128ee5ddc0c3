// Consumes a clr::Scene and ReferenceOptions; produces the ground-truth image
// (or an AOV): per pixel a regular grid of camera rays, every visible surface
// along each shaded exactly, transparent layers blended back to front over the
// nearest opaque one, box-filtered. Rows are spread over std::threads.
#include "reference/reference_renderer.hpp"

#include "reference/camera_rays.hpp"
#include "reference/embree_bvh.hpp"
#include "reference/lighting.hpp"
#include "reference/surface_hits.hpp"
#include "reference/surface_shader.hpp"
#include "reference/world_geometry.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace clr::ref {
namespace {

struct Scratch {
  std::vector<TriangleRef> refs;
  std::vector<SurfaceHit> hits;
};

// Everything one render needs, built once and shared read-only by the threads.
class Frame {
public:
  Frame(const Frame&) = delete; // its shader points into its own members
  Frame& operator=(const Frame&) = delete;
  Frame(const Scene& scene, const ReferenceOptions& options)
      : scene_(scene), options_(options), world_(build_world_geometry(scene)), bvh_(world_),
        camera_(scene.camera, scene.image.width, scene.image.height),
        lights_(expand_lights(scene, options.area_light_samples)),
        shader_(ShadeContext{scene_, world_, bvh_, camera_, lights_, options_}),
        grid_(grid_size(options.samples > 0 ? options.samples : scene.render.samples)) {
    if (options.texture_samples > 1)
      grid_size(options.texture_samples); // a square, or the error
  }

  glm::dvec3 pixel(int x, int y, Scratch& scratch) const;

private:
  static int grid_size(int samples);
  bool opaque(const SurfaceHit& hit) const;
  glm::dvec3 sample_color(const Ray& ray, const SampleCell& cell, Scratch& scratch) const;
  glm::dvec3 sample_aov(const Ray& ray, const SampleCell& cell, Scratch& scratch) const;
  void aov_surfaces(const Ray& ray, Scratch& scratch) const;
  glm::dvec3 triangle_id_at(double sx, double sy, Scratch& scratch) const;

  const Scene& scene_;
  const ReferenceOptions& options_;
  WorldGeometry world_;
  EmbreeBvh bvh_;
  CameraFrame camera_;
  LightSet lights_;
  SurfaceShader shader_;
  int grid_;
};

int Frame::grid_size(int samples) {
  const int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(samples))));
  if (samples < 1 || k * k != samples)
    throw std::invalid_argument("samples must be a square (1, 4, 16, ...), got " + std::to_string(samples));
  return k;
}

bool Frame::opaque(const SurfaceHit& hit) const {
  if (scene_.render.transparency == Transparency::none)
    return true; // alpha ignored: every surface is opaque
  const Object& object = *world_.objects[hit.tri.object].object;
  const Material& m = scene_.materials[object.material_of(hit.tri.prim)];
  return m.alpha_mode != AlphaMode::blend || m.alpha >= 1.0f;
}

// The nearest opaque surface (or the background), with the transparent
// surfaces in front of it (the max_layers nearest, if limited) blended over
// it back to front: c = alpha * c_src + (1 - alpha) * c_dst.
glm::dvec3 Frame::sample_color(const Ray& ray, const SampleCell& cell, Scratch& scratch) const {
  visible_surfaces(world_, bvh_, camera_, ray, scratch.refs, scratch.hits);
  // Cut-outs' holes show what lies behind them (the opaque pass's alpha test).
  std::erase_if(scratch.hits, [&](const SurfaceHit& h) { return shader_.cut_out(h); });
  const auto& hits = scratch.hits;
  const auto first_opaque = std::find_if(hits.begin(), hits.end(), [&](const SurfaceHit& h) { return opaque(h); });
  glm::dvec3 c = first_opaque == hits.end() ? glm::dvec3(scene_.image.background)
                                            : shader_.shade(*first_opaque, false, cell).color;
  std::size_t layers = static_cast<std::size_t>(first_opaque - hits.begin());
  if (options_.max_layers > 0)
    layers = std::min(layers, static_cast<std::size_t>(options_.max_layers));
  for (std::size_t i = layers; i-- > 0;) {
    const Shaded s = shader_.shade(hits[i], false, cell);
    c = s.alpha * s.color + (1.0 - s.alpha) * c;
  }
  return c;
}

// The surfaces an AOV sees along the ray, nearest first: cut-outs' holes
// show what lies behind them here too (every object is drawn in the one
// opaque pass, so a masked material of a transparent object is cut out as
// well).
void Frame::aov_surfaces(const Ray& ray, Scratch& scratch) const {
  visible_surfaces(world_, bvh_, camera_, ray, scratch.refs, scratch.hits);
  std::erase_if(scratch.hits, [&](const SurfaceHit& h) { return shader_.cut_out(h, CutOutPass::every_object); });
}

// AOVs describe the nearest visible surface (transparent or not), unblended;
// 0 where the ray sees no surface.
glm::dvec3 Frame::sample_aov(const Ray& ray, const SampleCell& cell, Scratch& scratch) const {
  aov_surfaces(ray, scratch);
  if (scratch.hits.empty())
    return glm::dvec3(0.0);
  const SurfaceHit& hit = scratch.hits.front();
  if (options_.aov == Aov::depth)
    return glm::dvec3(hit.depth);
  const Shaded s = shader_.shade(hit, options_.aov == Aov::shadow, cell);
  switch (options_.aov) {
  case Aov::normal:
    return camera_.to_view(s.normal) * 0.5 + 0.5;
  case Aov::albedo:
    return s.albedo;
  case Aov::diffuse:
    return s.diffuse;
  case Aov::specular:
    return s.specular;
  case Aov::ambient:
    return s.ambient;
  case Aov::emission:
    return s.emission;
  case Aov::shadow:
    return glm::dvec3(s.shadow);
  default:
    return s.color;
  }
}

// id + 1 as three bytes, low byte in red (0 = background), so it survives
// an 8-bit PNG exactly: ((id + 1) >> 8k & 255) / 255 in channel k.
glm::dvec3 Frame::triangle_id_at(double sx, double sy, Scratch& scratch) const {
  aov_surfaces(camera_.ray_through(sx, sy), scratch);
  if (scratch.hits.empty())
    return glm::dvec3(0.0);
  const std::uint32_t code = scratch.hits.front().id + 1u;
  return glm::dvec3(code & 255u, (code >> 8) & 255u, (code >> 16) & 255u) / 255.0;
}

glm::dvec3 Frame::pixel(int x, int y, Scratch& scratch) const {
  if (options_.aov == Aov::triangle_id) // ids do not average: the pixel centre decides
    return triangle_id_at(x + 0.5, y + 0.5, scratch);
  glm::dvec3 sum(0.0);
  for (int j = 0; j < grid_; ++j)
    for (int i = 0; i < grid_; ++i) {
      const SampleCell cell{x + double(i) / grid_, y + double(j) / grid_, 1.0 / grid_};
      const Ray ray = camera_.ray_through(x + (i + 0.5) / grid_, y + (j + 0.5) / grid_);
      sum += options_.aov == Aov::color ? sample_color(ray, cell, scratch) : sample_aov(ray, cell, scratch);
    }
  return sum / static_cast<double>(grid_ * grid_);
}

void render_rows(const Frame& frame, FloatImage& image, std::atomic<int>& next_row) {
  Scratch scratch;
  for (int y = next_row++; y < image.height; y = next_row++)
    for (int x = 0; x < image.width; ++x) {
      const glm::dvec3 c = frame.pixel(x, y, scratch);
      for (int k = 0; k < 3; ++k)
        image.at(x, y, k) = static_cast<float>(c[k]);
    }
}

} // namespace

std::vector<PlannedBuffer> reference_buffers(const Scene& scene) {
  std::uint64_t verts = 0, tris = 0;
  for (const Object& o : scene.objects)
    if (o.mesh) {
      verts += o.mesh->positions.size();
      tris += o.mesh->triangles.size();
    }
  const char* mesh_knob = "the triangle and vertex counts of the meshes";
  const std::uint64_t pixels = std::uint64_t(scene.image.width) * std::uint64_t(scene.image.height);
  // World geometry: positions and normals in double, weld ids and rings
  // (world_geometry.hpp); the BVH: Embree's copy of the vertices and indices
  // plus its nodes, measured at under 160 bytes a triangle (high quality).
  return {
      {"world geometry", verts * (2 * 24 + 8) + tris * (24 + 12), "double positions, normals, rings", mesh_knob, true},
      {"Embree BVH", verts * 16 + tris * (12 + 160), "vertices, indices and nodes (estimate)", mesh_knob, true},
      {"image", pixels * 3 * sizeof(float), "linear float RGB",
       "image size (image.width/height or --set image.width=...)", true}};
}

std::uint64_t reference_work(const Scene& scene, const ReferenceOptions& options) {
  const std::uint64_t pixels = std::uint64_t(scene.image.width) * std::uint64_t(scene.image.height);
  const std::uint64_t samples =
      options.aov == Aov::triangle_id ? 1 : std::uint64_t(options.samples > 0 ? options.samples : scene.render.samples);
  const std::uint64_t light_samples = expand_lights(scene, options.area_light_samples).emitters.size();
  std::uint64_t work = 0; // saturating: --samples and the light count are each bounded, their product is not
  if (__builtin_mul_overflow(pixels, samples, &work) || __builtin_mul_overflow(work, 1 + light_samples, &work))
    return UINT64_MAX;
  return work;
}

namespace {
void check_reference_caps(const Scene& scene, const ReferenceOptions& options) {
  const std::uint64_t work = reference_work(scene, options);
  if (work > options.max_work)
    throw std::invalid_argument(std::to_string(work) +
                                " ray casts (pixels x samples x (1 + light samples)) are over the limit " +
                                std::to_string(options.max_work) +
                                " (--max-work); lower the image size, --samples or area.samples, or raise "
                                "--max-work");
  MemoryCaps caps;
  if (options.memory_limit)
    caps.total = {options.memory_limit, "the memory limit, --memory-limit"};
  caps.total = tighter(caps.total, machine_memory());
  check_memory_budget("the render", reference_buffers(scene), caps); // "clraster reference: the render needs ..."
}
} // namespace

FloatImage render_reference(const Scene& scene, const ReferenceOptions& options) {
  check_reference_caps(scene, options);
  const Frame frame(scene, options);
  FloatImage image = make_float_image(scene.image.width, scene.image.height, 3);
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const int count =
      std::clamp(options.threads > 0 ? options.threads : static_cast<int>(hw), 1, std::max(1, image.height));
  std::atomic<int> next_row{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  std::vector<std::thread> threads;
  for (int t = 0; t < count; ++t)
    threads.emplace_back([&] {
      try {
        render_rows(frame, image, next_row);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        error = std::current_exception();
        next_row = image.height; // stop the others early
      }
    });
  for (std::thread& t : threads)
    t.join();
  if (error)
    std::rethrow_exception(error);
  return image;
}

} // namespace clr::ref
