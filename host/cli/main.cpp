// clraster command line: a thin front end over the library.
//   clraster render SCENE -o OUT.png|OUT.exr [--width W --height H] [--stats] ...
//   clraster devices
// Every error is one line on stderr and a non-zero exit; no partial output file.
#include "image/render_output.hpp"
#include "clraster/clraster.hpp"
#include "scene/scene_error.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

namespace {

struct RenderArgs {
  std::string scene, out, device, aov;
  int width = 0, height = 0;
  bool stats = false, srgb = false, no_cache = false;
  std::vector<std::string> overrides;
};

int run_render(const RenderArgs& a) {
  std::vector<std::string> overrides = a.overrides;
  if (a.width > 0)
    overrides.push_back("image.width=" + std::to_string(a.width));
  if (a.height > 0)
    overrides.push_back("image.height=" + std::to_string(a.height));
  clr::Scene scene = clr::load_scene_file(a.scene, overrides);
  clr::ImageKind kind = clr::image_kind_for(a.out); // checks the extension before any work
  clr::RenderOptions options;
  options.device = a.device;
  options.aov = a.aov;
  options.srgb = a.srgb;
  options.disk_cache = !a.no_cache;
  options.format = kind == clr::ImageKind::png8 ? clr::OutputFormat::rgb8 : clr::OutputFormat::float_rgb;
  clr::Renderer renderer(options);
  clr::RenderResult image = renderer.render(scene);
  clr::write_render_result(a.out, image);
  if (a.stats)
    std::cout << renderer.stats().describe();
  return 0;
}

int run_devices() {
  for (const clr::DeviceInfo& d : clr::list_devices())
    std::cout << d.describe() << (d.is_cpu ? "  [cpu]" : "") << "\n";
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"clraster: a rasterizing renderer in OpenCL kernels"};
  app.require_subcommand(1);
  RenderArgs render;
  CLI::App* cmd_render = app.add_subcommand("render", "render a scene file to an image");
  cmd_render->add_option("scene", render.scene, "scene file (clraster-scene/1 JSON)")->required();
  cmd_render->add_option("-o,--output", render.out, "output image (.png 8-bit or .exr float)")->required();
  cmd_render->add_option("--width", render.width, "override image.width");
  cmd_render->add_option("--height", render.height, "override image.height");
  cmd_render->add_option("--set", render.overrides, "override a scene value: json.path=value");
  cmd_render->add_option("--device", render.device, "OpenCL device: platform:device or a name substring");
  cmd_render->add_option("--aov", render.aov, "write one quantity instead of the colour");
  cmd_render->add_flag("--stats", render.stats, "print per-stage device times and counters");
  cmd_render->add_flag("--srgb", render.srgb, "sRGB-encode an 8-bit output");
  cmd_render->add_flag("--no-cache", render.no_cache, "do not use the on-disk program cache");
  CLI::App* cmd_devices = app.add_subcommand("devices", "list OpenCL devices");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*cmd_render)
      return run_render(render);
    if (*cmd_devices)
      return run_devices();
  } catch (const std::exception& e) {
    std::string msg = e.what();
    std::cerr << "clraster: " << msg << (msg.empty() || msg.back() != '\n' ? "\n" : "");
    return 1;
  }
  return 0;
}
