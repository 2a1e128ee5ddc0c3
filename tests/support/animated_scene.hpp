// The animated scene of the sequence tests: 200 frames at 8 fps of a camera
// orbit, a point light moving (with a shadow map) and a sphere moving over a
// plane; 64 x 48 unless a test asks for more.
#pragma once

namespace clr::test {

inline constexpr const char* kAnimatedScene = R"({
  "format": "clraster-scene/1",
  "image": { "width": 64, "height": 48 },
  "animation": { "fps": 8, "frames": [0, 199] },
  "camera": { "orbit": { "radius": 5, "height": 2, "turns": 1 } },
  "lights": [
    { "type": "ambient", "intensity": 0.1 },
    { "type": "point", "position": [2, 4, 2], "shadow": { "method": "map", "resolution": 64 },
      "keys": [ { "time": 0, "position": [2, 4, 2] }, { "time": 1, "position": [-2, 4, 2], "intensity": 2 } ] }
  ],
  "objects": [
    { "primitive": "sphere", "radius": 0.6, "segments": 16, "rings": 8, "transform": {
      "keys": [ { "time": 0, "translate": [0, 0, 0] }, { "time": 1, "translate": [0.5, 0.5, 0] } ] } },
    { "primitive": "plane", "size": [8, 8], "transform": { "translate": [0, -0.6, 0] } }
  ]
})";

} // namespace clr::test
