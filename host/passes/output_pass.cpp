#include "passes/output_pass.hpp"

#include "render/capacity_policy.hpp"

namespace clr {

OutputPass::OutputPass(ProgramCache& cache)
    : rgb8_(cache, "output.cl", {}), float_(cache, "output.cl", {}), rgb8_row_(cache, "output.cl", {}),
      float_row_(cache, "output.cl", {}) {}

void OutputPass::enqueue(Launcher& l, ShadeBuffers& shade, const SampleGrid& grid, std::uint32_t samples_log2,
                         std::uint32_t width, std::uint32_t height, PixelFormat format, bool srgb) {
  kargs::output_image image{.color = shade.color,
                            .plane_stride = cl_uint(grid.count()),
                            .pitch = grid.pitch,
                            .width = width,
                            .height = height};
  cl_uint srgb_flag = srgb ? 1 : 0;
  bool rgb8 = format == PixelFormat::rgb8;
  if (samples_log2 == 0) { // no filter: lanes() pixels per work-item
    cl::NDRange global(launch::items_for(width, rgb8_row_.lanes()), height), local(1, launch::kOutputRowGroupY);
    l.launch("output",
             rgb8 ? rgb8_row_.bind({.image = image, .srgb = srgb_flag, .out = shade.out_rgb8})
                  : float_row_.bind({.image = image, .out = shade.out_float}),
             global, local);
    return;
  }
  l.launch("output",
           rgb8 ? rgb8_.bind({.image = image, .samples_log2 = samples_log2, .srgb = srgb_flag, .out = shade.out_rgb8})
                : float_.bind({.image = image, .samples_log2 = samples_log2, .out = shade.out_float}),
           cl::NDRange(width, height), cl::NDRange(launch::kPixelGroupX, 1));
}

} // namespace clr
