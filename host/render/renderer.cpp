// The public Renderer: a pimpl over RenderPipeline (render/render_pipeline.hpp),
// which runs the planned passes of each frame.
#include "clraster/clraster.hpp"

#include "render/render_pipeline.hpp"

#include <new>
#include <sstream>
#include <stdexcept>

namespace clr {

struct Renderer::Impl {
  explicit Impl(const RenderOptions& o) : pipeline(o) {}
  RenderPipeline pipeline;
};

namespace {
// The host's own allocations fail as the device's do: a clr::MemoryError.
template <class F> decltype(auto) host_memory_checked(F&& f) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    throw MemoryError("render: out of host memory (std::bad_alloc); lower the image size, samples or the meshes' "
                      "size, or raise what the process may use");
  }
}
} // namespace

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::prepare(const Scene& scene) {
  host_memory_checked([&] { impl_->pipeline.prepare(scene); });
}

void Renderer::update(const Scene& scene) {
  host_memory_checked([&] { impl_->pipeline.update(scene); });
}

RenderResult Renderer::render_frame(const Camera* camera) {
  return render_frame(camera, FrameOptions{});
}

RenderResult Renderer::render_frame(const Camera* camera, const FrameOptions& frame) {
  RenderPipeline& p = impl_->pipeline;
  if (!p.prepared())
    throw std::logic_error("Renderer::render_frame before prepare");
  return host_memory_checked([&] { return p.render_frame(camera ? *camera : p.scene().camera, frame); });
}

RenderResult Renderer::render(const Scene& scene) {
  prepare(scene);
  return render_frame();
}

const RenderStats& Renderer::stats() const {
  return impl_->pipeline.stats();
}
std::string Renderer::device_description() const {
  return impl_->pipeline.device_description();
}

std::string RenderStats::describe() const {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  s << "device: " << device << "; " << lanes << " lanes\n";
  s << "compile: " << compile.compile_ms << " ms (" << compile.built_from_source << " built, "
    << compile.loaded_from_disk << " from disk cache, " << compile.loaded_from_shared << " from the shared cache, "
    << compile.reused_in_memory << " reused in memory)\n";
  for (const std::string& p : compile.programs)
    s << "  program " << p << "\n";
  s << "prepare: " << prepare_ms << " ms (upload, plan, passes; includes compile)\n";
  s << "frame: " << frame_device_ms << " ms device, " << frame_wall_ms << " ms wall";
  if (retries)
    s << ", " << retries << " re-render(s) after buffer growth";
  s << "\n";
  auto line = [&s](const StageTime& st, const char* indent) {
    s << indent << st.stage << ": " << st.ms << " ms (" << st.launches << " launch" << (st.launches == 1 ? "" : "es")
      << ")\n";
  };
  for (const StageTime& st : stages) {
    line(st, "  ");
    for (const StageTime& part : st.parts)
      line(part, "    ");
  }
  s << "triangles: " << counters.triangles_in << " in, " << counters.culled << " culled, " << counters.outside
    << " outside, " << counters.clipped << " clipped, " << counters.raster_triangles << " rasterised\n";
  s << "bin entries: " << counters.bin_entries << ", fragments tested: " << counters.fragments << "\n";
  if (counters.oit_pool_bytes)
    s << "transparency: " << counters.oit_stored << " fragments stored ("
      << double(counters.oit_stored) / double(std::max<std::uint64_t>(1, counters.image_samples))
      << " per sample, at most " << counters.oit_max_list << " at one), " << counters.oit_dropped
      << " dropped (memory cap), pool " << counters.oit_pool_bytes / (1024 * 1024) << " MiB\n";
  return s.str();
}

} // namespace clr
