// Built-in primitives of scene-format.md (`"primitive": ...`): parameters in,
// an object-space clr::Mesh out, counter-clockwise seen from outside (front),
// analytic normals, every triangle's material index 0 (the caller sets them).
// Parameters are validated by the scene loader; generators assume valid ones.
#pragma once

#include "scene/normals.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

namespace clr {

// Defaults (docs/scene-format-extensions.md): every default primitive exactly
// fills the cube [-1, 1]^3, and tessellation limits keep meshes sane.
namespace primitive_defaults {
constexpr double kPlaneSize = 2.0; // [sx, sz]
constexpr double kCubeSize = 2.0;  // edge length per axis
constexpr double kSphereRadius = 1.0;
constexpr int kSphereSegments = 32;   // slices around the y axis
constexpr int kSphereRings = 16;      // bands from pole to pole
constexpr double kTorusRadius = 0.75; // axis (y) to the centre of the tube
constexpr double kTorusTube = 0.25;   // radius of the tube
constexpr int kTorusSegments = 48;    // steps around the y axis
constexpr int kTorusRings = 16;       // steps around the tube
constexpr double kCylinderRadius = 1.0;
constexpr double kCylinderHeight = 2.0; // centred: y in [-height/2, height/2]
constexpr int kCylinderSegments = 32;
constexpr int kMaxSegments = 4096; // upper bound for segments and rings
// Upper bound for the triangles of all distinct primitive meshes of one scene:
// any single primitive fits (a 4096 x 4096 torus has exactly 2^25), several
// maximal ones do not (each needs ~1.5 GB while loading).
constexpr unsigned long long kMaxSceneTriangles = 1ull << 25;
} // namespace primitive_defaults

// y = 0 plane, normal +y, x in [-sx/2, sx/2], z in [-sz/2, sz/2]: 4 vertices, 2 triangles.
Mesh make_plane(double sx, double sz);
// Axis-aligned box centred on the origin with edge lengths `size`: 24 vertices
// (4 per face, face normals), 12 triangles.
Mesh make_cube(const glm::dvec3& size);
// UV sphere, poles on y: one vertex per pole, (rings - 1) * segments others,
// 2 * segments * (rings - 1) triangles. Needs segments >= 3, rings >= 2.
Mesh make_sphere(double radius, int segments, int rings);
// Torus around the y axis: segments * rings vertices, 2 * segments * rings
// triangles. Needs segments >= 3, rings >= 3.
Mesh make_torus(double radius, double tube, int segments, int rings);
// Cylinder along y centred on the origin, with caps: 2 * segments side vertices
// (radial normals) plus segments + 1 per cap (flat normals), 4 * segments triangles.
Mesh make_cylinder(double radius, double height, int segments);

// Replaces a primitive's analytic normals by computed ones, with the OBJ
// semantics of scene-format.md: corners at the same position are merged first
// (normals are per position), so a recomputed cube has smooth corner normals.
void weld_and_recompute_normals(Mesh& mesh, NormalWeighting weighting);

} // namespace clr
