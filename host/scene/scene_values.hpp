// Checks of a scene's values that no single key can make: products and sums
// that reach the kernels in float (the lights' peak radiance after
// attenuation) and world-space extents (objects after their transform). The
// scene loader runs them; a scene built in memory can be checked the same way.
#pragma once

#include "scene/scene.hpp"

#include <glm/glm.hpp>
#include <string>

namespace clr {

// Throws SceneError naming scene.path and the light or object
// ("lights[2]", "objects[0]") whose values cannot be represented.
void check_scene_values(const Scene& scene);

// Throws SceneError(file, where, ...) when `model`'s 3x3 part or its inverse
// has an element over value_limits::kMaxTransformScale.
void check_transform_scale(const glm::dmat4& model, const std::string& file, const std::string& where);

} // namespace clr
