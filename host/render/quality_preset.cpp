// Consumes a loaded Scene and a preset name; produces the same scene with its
// accuracy knobs rewritten (quality_preset.hpp lists them).
#include "render/quality_preset.hpp"

#include <algorithm>
#include <stdexcept>

namespace clr {
namespace {

bool shadowed(const Light& l) {
  return l.type != LightType::ambient && l.shadow.method != ShadowMethod::none;
}

void set_transparency(Scene& s, Transparency method, int max_layers) {
  if (s.render.transparency == Transparency::none)
    return; // alpha ignored by the scene's own choice
  s.render.transparency = method;
  s.render.max_layers = max_layers;
}

void draft(Scene& s) {
  s.render.samples = 1;
  // The scene-wide filter only: a material naming its own filter or
  // anisotropy keeps it (part of what that asset means, like a pixel-art
  // texture's nearest), as materials override render.texture_filter.
  s.render.texture_filter = TextureFilter::bilinear;
  for (Light& l : s.lights)
    if (shadowed(l)) {
      l.shadow.method = ShadowMethod::map;
      l.shadow.resolution = 1024;
      l.shadow.pcf = 1;
    }
  set_transparency(s, Transparency::weighted, s.render.max_layers);
}

void balanced(Scene& s) {
  s.render.samples = 4;
  s.render.texture_filter = TextureFilter::trilinear;
  s.render.perspective_correct = true;
  for (Light& l : s.lights)
    if (shadowed(l)) {
      int res = l.shadow.method == ShadowMethod::map ? l.shadow.resolution : 2048;
      l.shadow.method = ShadowMethod::map;
      l.shadow.resolution = std::max(res, 2048);
      l.shadow.pcf = 3;
    }
  set_transparency(s, Transparency::linked_list, 16);
}

void exact(Scene& s) {
  s.render.samples = 16;
  s.render.texture_filter = TextureFilter::anisotropic;
  s.render.anisotropy = 16;
  s.render.perspective_correct = true;
  for (Object& o : s.objects)
    o.shading = Shading::phong;
  for (Light& l : s.lights)
    if (shadowed(l))
      l.shadow.method = ShadowMethod::volume;
  set_transparency(s, Transparency::linked_list, 256);
}

} // namespace

const std::vector<std::string>& quality_preset_names() {
  static const std::vector<std::string> names{"draft", "balanced", "exact"};
  return names;
}

void apply_quality_preset(Scene& scene, std::string_view preset) {
  if (preset == "draft")
    draft(scene);
  else if (preset == "balanced")
    balanced(scene);
  else if (preset == "exact")
    exact(scene);
  else
    throw std::invalid_argument("unknown quality preset '" + std::string(preset) + "' (one of draft, balanced, exact)");
}

} // namespace clr
