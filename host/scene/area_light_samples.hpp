// The sample pattern of area lights ("area": {"size": [w, h], "samples": N}),
// shared by the reference renderer and the rasterizer so both see the same
// point lights.
//
// The rectangle is centred on the light's `position` and faces its
// `direction` d (unit). Its width axis is U = normalize(cross(a, d)) and its
// height axis V = cross(d, U), with a = +y, or a = +z when |d.y| > 0.9999
// (d nearly vertical); so a light pointing straight down (d = -y) spans
// U = +x by V = +z, and a horizontal light gets a horizontal U and V = +y.
//
// Pattern for N samples (deterministic, no randomness):
// - N = k*k: a regular k x k grid of cell centres,
//   offset ((i + 0.5) / k - 0.5) * w * U + ((j + 0.5) / k - 0.5) * h * V;
// - otherwise "stratified rows": R = floor(sqrt(N)) rows, the first N % R
//   rows hold floor(N / R) + 1 samples and the others floor(N / R); row j
//   sits at ((j + 0.5) / R - 0.5) * h along V and its n_j samples at
//   ((i + 0.5) / n_j - 0.5) * w along U.
// Order: row by row (j outer, along V), i inner (along U).
// Each sample is a point (or spot) light with intensity I_l / N and its own
// shadow test. Directional lights have no position: `area` does not apply
// to them and the function returns no samples.
#pragma once

#include "scene/scene.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace clr {

// The light's own pattern: area->samples points (one point, at `position`,
// when the light has no area). Empty for ambient and directional lights.
std::vector<glm::dvec3> area_light_sample_positions(const Light& light);

// The same pattern with `samples` points instead of the light's own count
// (the reference uses it for the many-sample limit).
std::vector<glm::dvec3> area_light_sample_positions(const Light& light, int samples);

// The rectangle's width and height axes (U, V above) for a light direction.
void area_light_axes(const glm::dvec3& direction, glm::dvec3& u, glm::dvec3& v);

} // namespace clr
