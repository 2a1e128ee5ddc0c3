// The image-file plugin, libclraster_image_oiio.so: OpenImageIO behind the
// interface of image/image_plugin.hpp, loaded by the renderer library on its
// first image read or write. It only translates calls: the callers
// (image/image_write.cpp, scene/texture_load.cpp) check paths and sizes,
// quantize pixels, word the messages and write files atomically.
#include "image/image_plugin.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <vector>

namespace clr::image_plugin {
namespace {

class OiioReader final : public ImageReader {
public:
  explicit OiioReader(std::unique_ptr<OIIO::ImageInput> in) : in_(std::move(in)) {}
  ~OiioReader() override { in_->close(); }

  ImageHeader header() const override {
    const OIIO::ImageSpec& spec = in_->spec();
    return {spec.width, spec.height, spec.depth, spec.nchannels, spec.format.basetype == OIIO::TypeDesc::UINT8};
  }
  bool read_pixels(float* pixels) override {
    return in_->read_image(0, 0, 0, in_->spec().nchannels, OIIO::TypeDesc::FLOAT, pixels);
  }
  std::string error() override { return in_->geterror(); }

private:
  std::unique_ptr<OIIO::ImageInput> in_;
};

class OiioCodec final : public ImageCodec {
public:
  int interface_version() const override { return kInterfaceVersion; }

  std::unique_ptr<ImageReader> open(const std::string& path, std::string& error) const override {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
      error = OIIO::geterror();
      return nullptr;
    }
    return std::make_unique<OiioReader>(std::move(in));
  }

  std::string check_encodable(const std::string& path) const override {
    std::string why;
    memory_writer(path, why);
    return why;
  }

  bool encode(const std::string& path, int width, int height, int channels, bool float_pixels, const void* pixels,
              std::string& bytes, std::string& error) const override {
    auto out = memory_writer(path, error);
    if (!out)
      return false;
    const OIIO::TypeDesc format = float_pixels ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput memory(encoded);
    out->set_ioproxy(&memory);
    const OIIO::ImageSpec spec(width, height, channels, format);
    const bool ok = out->open(path, spec) && out->write_image(format, pixels);
    const bool closed = out->close();
    if (!ok || !closed) {
      error = "encoding failed: " + out->geterror();
      return false;
    }
    bytes.assign(encoded.begin(), encoded.end());
    return true;
  }

private:
  // A writer for `path`'s format that encodes in memory (OpenImageIO's own
  // file writers do not report every failed write: a PNG on a full disk
  // "succeeded" as a truncated file), or null with the reason.
  static std::unique_ptr<OIIO::ImageOutput> memory_writer(const std::string& path, std::string& why) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
      OIIO::geterror(); // clear OpenImageIO's pending message: this one says it
      why = "no image format for extension '" + std::filesystem::path(path).extension().string() + "'";
      return nullptr;
    }
    if (!out->supports("ioproxy")) {
      why = std::string("the ") + out->format_name() +
            " writer cannot encode in memory, so it cannot be written safely (use .png, .exr, .tif, .jpg, .bmp, "
            ".hdr, ...)";
      return nullptr;
    }
    return out;
  }
};

} // namespace
} // namespace clr::image_plugin

extern "C" __attribute__((visibility("default"))) const clr::image_plugin::ImageCodec* clraster_image_plugin() {
  static const clr::image_plugin::OiioCodec codec;
  return &codec;
}
