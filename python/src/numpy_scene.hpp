// clraster._Scene: a clr::Scene for Python, loaded from a file or JSON text by
// the library's own loader (so every check of the format applies), to which
// objects can be added from numpy arrays (positions, triangles, optional
// normals and UVs; a material by name or index; a 4x4 transform).
#pragma once

#include "clraster/scene.hpp"

#include <pybind11/pybind11.h>

namespace clr::python {

class PyScene {
public:
  explicit PyScene(Scene scene) : scene_(std::move(scene)) {}
  const Scene& scene() const { return scene_; }
  Scene& scene() { return scene_; }

private:
  Scene scene_;
};

void bind_scene(pybind11::module_& m);

} // namespace clr::python
