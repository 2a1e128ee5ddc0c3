// The one in-memory image type of clraster: linear float pixels, row 0 at the
// top, channels interleaved (RGB or RGBA). The reference renderer, the image
// compare tool and the rasterizer's read-back all use it.
#pragma once

#include <cstddef>
#include <vector>

namespace clr {

struct FloatImage {
  int width = 0, height = 0, channels = 3;
  std::vector<float> pixels; // width * height * channels, row-major, top row first

  std::size_t index(int x, int y, int c = 0) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
               static_cast<std::size_t>(channels) +
           static_cast<std::size_t>(c);
  }
  float& at(int x, int y, int c) { return pixels[index(x, y, c)]; }
  float at(int x, int y, int c) const { return pixels[index(x, y, c)]; }
  std::size_t pixel_count() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
};

// A width x height image with every value set to `fill`.
inline FloatImage make_float_image(int width, int height, int channels = 3, float fill = 0.0f) {
  FloatImage image{width, height, channels, {}};
  image.pixels.assign(image.pixel_count() * static_cast<std::size_t>(channels), fill);
  return image;
}

} // namespace clr
