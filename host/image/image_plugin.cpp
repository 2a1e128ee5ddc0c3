// Finds and loads the image-file plugin (image/image_plugin.hpp says why it
// is one): the file CLRASTER_IMAGE_PLUGIN names, else
// libclraster_image_oiio.so in the directory of the library holding this code
// (libclraster.so: build/host/, PREFIX/lib/, the Python package).
#include "image/image_plugin.hpp"

#include "image/message_text.hpp"

#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <future>
#include <mutex>
#include <stdexcept>

namespace clr::image_plugin {
namespace {

constexpr const char* kPluginFile = "libclraster_image_oiio.so";

std::filesystem::path plugin_path() {
  if (const char* named = std::getenv("CLRASTER_IMAGE_PLUGIN"); named && *named)
    return named;
  Dl_info self{};
  if (::dladdr(reinterpret_cast<void*>(&plugin_path), &self) == 0 || !self.dli_fname)
    throw std::runtime_error("cannot find the image plugin " + std::string(kPluginFile) +
                             ": the renderer library's own path is unknown");
  return std::filesystem::path(self.dli_fname).parent_path() / kPluginFile;
}

[[noreturn]] void fail_to_load(const std::filesystem::path& path, const std::string& reason) {
  throw std::runtime_error("cannot load the image plugin " + path_for_message(path.string()) + " (" +
                           shorten_for_message(reason) + "; it reads and writes image files, " +
                           "and is installed beside libclraster.so)");
}

const ImageCodec* load_plugin() {
  const std::filesystem::path path = plugin_path();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    fail_to_load(path, "no such file");
  // RTLD_LOCAL: OpenImageIO's hundreds of libraries stay out of the global
  // namespace; the handle is kept for the life of the process on purpose.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle)
    fail_to_load(path, ::dlerror());
  using Entry = const ImageCodec* (*)();
  auto entry = reinterpret_cast<Entry>(::dlsym(handle, "clraster_image_plugin"));
  if (!entry)
    fail_to_load(path, "it exports no clraster_image_plugin");
  const ImageCodec* codec = entry();
  if (!codec || codec->interface_version() != kInterfaceVersion)
    fail_to_load(path, "it was built for another version of clraster");
  return codec;
}

// The one load of the process: started by start_loading on a thread of its
// own, or run by the first image_codec() call. A failed load is not retried:
// its message names the file, and every later call repeats it.
std::shared_future<const ImageCodec*> plugin_load(std::launch policy) {
  static std::mutex mutex;
  static std::shared_future<const ImageCodec*> load;
  std::lock_guard lock(mutex);
  if (!load.valid())
    load = std::async(policy, load_plugin).share();
  return load;
}

} // namespace

void start_loading() {
  plugin_load(std::launch::async);
}

const ImageCodec& image_codec() {
  return *plugin_load(std::launch::deferred).get();
}

} // namespace clr::image_plugin
