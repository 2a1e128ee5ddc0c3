// The boundary between the renderer library and its image-file plugin,
// libclraster_image_oiio.so (host/plugins/image_oiio.cpp), which does all
// reading and encoding of image files with OpenImageIO.
//
// Why a plugin: Debian's OpenImageIO pulls in 261 shared libraries (OpenCV,
// GDAL, HDF5, FFmpeg, ...) whose symbol binding costs about 0.5 s of every
// process start, whether or not the process touches an image file. Loaded
// with dlopen on the first image read or write, that cost is paid only by
// processes that need it (a render to a file pays it once, after its frame
// has been queued; the CLI starts the load at once, beside its other work:
// start_loading), and not at all by `clraster --version` or `plan`, the
// Python module's numpy renders, or a test process that touches no file.
//
// The plugin lives beside libclraster.so (build/host/, PREFIX/lib/, the
// Python package's directory); CLRASTER_IMAGE_PLUGIN names another file.
// Both sides are built by one build with one compiler and standard library,
// so the interface is a C++ abstract class; no exception crosses it (errors
// come back as text), and the objects it hands out are owned by the caller.
#pragma once

#include <memory>
#include <string>

namespace clr::image_plugin {

// Bumped whenever ImageCodec or ImageReader changes: a stale plugin is refused.
inline constexpr int kInterfaceVersion = 1;

struct ImageHeader {
  int width = 0;
  int height = 0;
  int depth = 1;
  int channels = 0;
  bool eight_bit = false; // stored as 8-bit unsigned integers (sRGB for colour maps)
};

// One open image file: its header first, then (if the caller wants them) its pixels.
class ImageReader {
public:
  virtual ~ImageReader() = default;
  virtual ImageHeader header() const = 0;
  // Every channel of the first subimage as float into `pixels`
  // (width * height * channels values, row 0 at the top; 8-bit v becomes v / 255).
  virtual bool read_pixels(float* pixels) = 0;
  virtual std::string error() = 0; // why the last call failed
};

class ImageCodec {
public:
  virtual ~ImageCodec() = default;
  virtual int interface_version() const = 0;
  // Null with `error` set when `path` is no image the plugin can read.
  virtual std::unique_ptr<ImageReader> open(const std::string& path, std::string& error) const = 0;
  // Empty when the format `path`'s extension names can be encoded in memory, else why not.
  virtual std::string check_encodable(const std::string& path) const = 0;
  // The bytes of `path`'s format for `channels` interleaved values per pixel,
  // 8-bit unsigned (`float_pixels` false) or 32-bit float; false with `error` set.
  virtual bool encode(const std::string& path, int width, int height, int channels, bool float_pixels,
                      const void* pixels, std::string& bytes, std::string& error) const = 0;
};

// The plugin, loaded on first use and kept for the life of the process (never
// unloaded: OpenImageIO's static objects outlive any caller). Throws
// std::runtime_error with one line naming the plugin file when it is missing,
// cannot be loaded, or was built for another interface version.
const ImageCodec& image_codec();

// Starts loading the plugin on a thread of its own, for a process that will
// write an image after other work (the CLI's render: scene parsing and the
// cache check then overlap the 0.5 s of symbol binding); image_codec() waits
// for it. Errors surface at image_codec(), not here.
void start_loading();

} // namespace clr::image_plugin

// The one symbol the plugin exports.
extern "C" const clr::image_plugin::ImageCodec* clraster_image_plugin();
