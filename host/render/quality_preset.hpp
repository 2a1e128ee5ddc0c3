// Quality presets: one name that rewrites a loaded scene's accuracy knobs
// (shading model, interpolation, supersampling, shadow method, transparency
// method, texture filter) to a known point on the accuracy/time curve.
// docs/accuracy.md says what each preset sets, why, and what it costs on the
// study scenes.
//
//   draft    samples 1; texture_filter bilinear; every shadowed light: map
//            1024, PCF 1; transparency weighted; shading models and
//            perspective_correct kept
//   balanced samples 4; perspective_correct on; texture_filter trilinear;
//            every shadowed light: map at max(its resolution, 2048), PCF 3;
//            transparency linked-list, 16 layers; shading models kept
//   exact    samples 16; perspective_correct on; texture_filter anisotropic
//            with 16 probes; every object phong (per sample); every
//            shadowed light: volume (exact hard shadows); transparency
//            linked-list, 256 layers
//
// Common to all: lights without a shadow stay without one, area lights keep
// their sample count (they define the soft shadow being approximated), a
// scene with transparency "none" (alpha ignored, part of what the scene
// means) keeps it, and a material that names its own texture_filter or
// anisotropy keeps them. Shadow bias is left to the scene / renderer default.
#pragma once

// quality_preset_names() and apply_quality_preset() are public (clraster.hpp).
#include "clraster/clraster.hpp"
