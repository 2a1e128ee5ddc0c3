// The bounds that keep every accepted value representable where the kernels
// use it (issue 17.3): they compute in float, so a value must survive the
// conversion, and so must the products and sums the shading equation forms
// from it. docs/scene-format-extensions.md ("Numbers in float") explains each;
// tests/faults/test_numeric_keys.cpp renders values across the whole range.
#pragma once

#include <cfloat>

namespace clr::value_limits {

// Smallest magnitude of a nonzero value converted to float: below it the
// value underflows (to a denormal, which the kernels may flush, or to 0).
constexpr double kMinFloat = FLT_MIN;
constexpr double kMaxFloat = FLT_MAX;

// Radiance-like values (light colours and intensities, the background) and
// the lights' summed peak radiance: sums over lights, samples and
// transparency layers then stay finite in float with a factor 3e8 to spare.
constexpr double kMaxRadiance = 1e30;

// World-space coordinates (the camera, lights, every object's extent) and
// world-space lengths: squared distances (1e30) stay finite in float, and
// so do projections of them.
constexpr double kMaxCoordinate = 1e15;

// Largest element of an object transform's 3x3 part and of its inverse (the
// normal transform): normals stay finite in float.
constexpr double kMaxTransformScale = 1e15;

// The distance below which the shader clamps a point light's distance
// (CLR_MIN_LIGHT_DISTANCE in kernels/lib/lighting.clh): attenuation is
// largest there.
constexpr double kMinLightDistance = 1e-6;

} // namespace clr::value_limits
