// A primitive object's mesh from its JSON parameters (defaults and generators
// in primitives.hpp), under the scene's triangle budget: the triangles of all
// distinct primitive meshes of one scene may not exceed
// primitive_defaults::kMaxSceneTriangles, checked before any allocation (a
// few maximal tessellations would otherwise need tens of GB).
#pragma once

#include "scene/json_reader.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <string>

namespace clr {

class PrimitiveGenerator {
public:
  // The mesh of primitive `kind` ("plane", "cube", "sphere", "torus",
  // "cylinder") with the parameters of object `o` (already checked against
  // its key table). Fails, naming the object, when the budget is exceeded.
  Mesh generate(const json_reader::Object& o, const std::string& kind);

private:
  void spend(const json_reader::Object& o, std::uint64_t triangles);
  std::uint64_t used_ = 0; // triangles of the meshes generated so far
};

} // namespace clr
