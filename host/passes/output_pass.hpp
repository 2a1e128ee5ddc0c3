// OutputPass (kernels/output.cl): box filter and pixel format on the device,
// so the host only copies finished pixels into the image file.
#pragma once

#include "passes/pass.hpp"

namespace clr {

enum class PixelFormat { rgb8, float_rgb };

class OutputPass {
public:
  explicit OutputPass(ProgramCache& cache);
  void enqueue(Launcher& l, ShadeBuffers& shade, const SampleGrid& grid, std::uint32_t samples_log2,
               std::uint32_t width, std::uint32_t height, PixelFormat format, bool srgb);

private:
  StageKernel<kargs::output_rgb8> rgb8_;
  StageKernel<kargs::output_float> float_;
  StageKernel<kargs::output_rgb8_row> rgb8_row_;
  StageKernel<kargs::output_float_row> float_row_;
};

} // namespace clr
