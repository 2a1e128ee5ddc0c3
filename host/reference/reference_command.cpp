// Consumes a scene path, an output path and options; produces the reference
// image file (via image_write's temp-then-rename) and an exit code with a
// one-line summary or error.
#include "reference/reference_command.hpp"

#include "image/atomic_file.hpp"
#include "image/image_write.hpp"
#include "image/message_text.hpp"
#include "scene/scene_load.hpp"

#include <chrono>
#include <exception>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace clr {

int run_reference_command(const std::filesystem::path& scene_path, const std::filesystem::path& out_path,
                          const ReferenceCommandOptions& options, std::ostream& out, std::ostream& err) {
  try {
    check_image_format(out_path); // before a render that may take minutes
    const Scene scene = load_scene_file(scene_path, options.overrides, options.read_limits);
    refuse_to_overwrite_inputs(out_path, scene.source_files);
    for (const std::string& w : scene.warnings)
      err << "warning: " << w << "\n";
    const auto start = std::chrono::steady_clock::now();
    const FloatImage image = ref::render_reference(scene, options.render);
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    write_image(out_path, image, options.srgb);
    const int samples = options.render.samples > 0 ? options.render.samples : scene.render.samples;
    std::size_t triangles = 0;
    for (const Object& o : scene.objects)
      triangles += o.mesh ? o.mesh->triangles.size() : 0;
    std::ostringstream line;
    line << "reference: wrote " << path_for_message(out_path.string()) << " (" << image.width << "x" << image.height
         << ", " << triangles << " triangles, " << ref::aov_name(options.render.aov) << ", " << samples << " spp, "
         << std::fixed << std::setprecision(2) << took.count() << " s)\n";
    out << line.str();
    return 0;
  } catch (const std::exception& e) {
    err << "clraster reference: " << shorten_for_message(e.what(), kMaxMessageChars) << "\n";
    return 1;
  }
}

int run_reference_command(const std::filesystem::path& scene_path, const std::filesystem::path& out_path,
                          const ReferenceCommandOptions& options) {
  return run_reference_command(scene_path, out_path, options, std::cout, std::cerr);
}

} // namespace clr
