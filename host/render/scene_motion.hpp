// What a moved scene (an animated scene at another time, Renderer::update)
// changes for a prepared render: whether only the camera, the lights and the
// object transforms differ, whether the plan keeps its programs, passes and
// buffers, and whether the shadow maps stay valid.
#pragma once

#include "render/feature_plan.hpp"
#include "scene/scene.hpp"

namespace clr {

// `next` equals `prepared` but for the camera, the lights' position,
// direction, colour and intensity, and object transforms that keep their
// handedness (the geometry's winding follows it).
bool differs_only_in_motion(const Scene& prepared, const Scene& next);

// The same programs, passes and buffers, and the same planar receivers.
bool same_plan_structure(const FeaturePlan& a, const FeaturePlan& b);

// Per shadow slot: whether the maps rendered for `a` are the ones `b` needs
// (the same light views of every face, and every shadow-casting object where
// it was). Only map slots have maps; the others read true.
std::vector<bool> unchanged_shadow_maps(const Scene& a, const FeaturePlan& plan_a, const Scene& b,
                                        const FeaturePlan& plan_b);

} // namespace clr
