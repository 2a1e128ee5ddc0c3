// The index checks of a scene built in memory (tests, tools, library users):
// the loaders check what they read, but a Scene can also be assembled by hand,
// and the renderers index device and host arrays with these numbers, so an
// out-of-range index must be an error, not a read past the end.
#pragma once

#include "scene/scene.hpp"

namespace clr {

// Throws SceneError ("<scene path>: objects[i] (<mesh source>): <reason>")
// when an object's mesh has triangle vertex indices, per-triangle materials or
// normals that do not match its arrays, or a material index (the object's
// override or the mesh's) is not an index into scene.materials.
void validate_scene_indices(const Scene& scene);

} // namespace clr
