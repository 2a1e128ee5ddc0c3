// OitPass: transparency, by the scene's method.
//   linked-list (oit_insert.cl, resolve.cl): fragments in front of the opaque
//     surface shaded into per-pixel lists; after shading, the max_layers
//     nearest per sample sorted and blended over the opaque colour.
//   sorted (oit_sorted.cl): tile lists sorted back to front, blended in order.
//   weighted (oit_weighted.cl): weighted blended OIT, accumulate + composite.
// before_shade runs once the transparent triangles are binned; after_shade
// blends into the shaded opaque colour.
#pragma once

#include "passes/pass.hpp"

namespace clr {

struct OitFrame {
  const SceneBuffers& scene;
  ShadeBuffers& shade;
  const ShadowBuffers& shadows;
  ViewBuffers& view;
  const clr_ViewParams& params;
  const clr_ShadeParams& sp;
  const SampleGrid& grid;
  std::uint32_t node_capacity; // linked-list pool size
};

class OitPass {
public:
  OitPass(ProgramCache& cache, const FeaturePlan& plan);
  void before_shade(Launcher& l, const OitFrame& f);
  void after_shade(Launcher& l, const OitFrame& f);

private:
  Transparency method_;
  StageKernel<kargs::oit_insert> insert_;
  StageKernel<kargs::resolve_sort_blend> resolve_;
  StageKernel<kargs::tile_sort> sort_;
  StageKernel<kargs::sorted_blend> blend_;
  StageKernel<kargs::weighted_accumulate> accumulate_;
  StageKernel<kargs::weighted_composite> composite_;
};

} // namespace clr
