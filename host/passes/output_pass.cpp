#include "passes/output_pass.hpp"

namespace clr {

OutputPass::OutputPass(ProgramCache& cache)
    : rgb8_(cache.kernel("output.cl", {}, "output_rgb8")), float_(cache.kernel("output.cl", {}, "output_float")),
      rgb8_row_(cache.kernel("output.cl", {}, "output_rgb8_row")),
      float_row_(cache.kernel("output.cl", {}, "output_float_row")) {}

void OutputPass::enqueue(Launcher& l, ShadeBuffers& shade, const SampleGrid& grid, std::uint32_t samples_log2,
                         std::uint32_t width, std::uint32_t height, PixelFormat format, bool srgb) {
  if (samples_log2 == 0) { // no filter: 16 pixels per work-item
    cl::NDRange global((width + 15) / 16, height), local(1, 8);
    if (format == PixelFormat::rgb8) {
      set_args(rgb8_row_, shade.color.buffer(), cl_uint(grid.count()), cl_uint(grid.pitch), cl_uint(width),
               cl_uint(height), cl_uint(srgb ? 1 : 0), shade.out_rgb8.buffer());
      l.launch("output", rgb8_row_, global, local);
    } else {
      set_args(float_row_, shade.color.buffer(), cl_uint(grid.count()), cl_uint(grid.pitch), cl_uint(width),
               cl_uint(height), shade.out_float.buffer());
      l.launch("output", float_row_, global, local);
    }
    return;
  }
  if (format == PixelFormat::rgb8) {
    set_args(rgb8_, shade.color.buffer(), cl_uint(grid.count()), cl_uint(grid.pitch), cl_uint(samples_log2),
             cl_uint(width), cl_uint(height), cl_uint(srgb ? 1 : 0), shade.out_rgb8.buffer());
    l.launch("output", rgb8_, cl::NDRange(width, height), cl::NDRange(64, 1));
  } else {
    set_args(float_, shade.color.buffer(), cl_uint(grid.count()), cl_uint(grid.pitch), cl_uint(samples_log2),
             cl_uint(width), cl_uint(height), shade.out_float.buffer());
    l.launch("output", float_, cl::NDRange(width, height), cl::NDRange(64, 1));
  }
}

} // namespace clr
