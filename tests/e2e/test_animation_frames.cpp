// Animated scenes through one Renderer moved frame to frame (Renderer::update)
// against a fresh render of the same frame, bit for bit, and what a move
// re-renders: a still light keeps its shadow map, a moving light or a moving
// caster rebuilds it.
#include "clraster/clraster.hpp"
#include "support/test_paths.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <string>

namespace clr {
namespace {

// Lights 1 and 2 cast shadow maps; light 2 moves (from 0.5 s), so do the
// camera and, from 1 s, the sphere. 10 fps: frames 0-4 move only the camera.
const char* scene_text = R"({
  "format": "clraster-scene/1",
  "image": { "width": 48, "height": 32 },
  "animation": { "fps": 10, "frames": [0, 20] },
  "camera": { "orbit": { "radius": 5, "height": 2, "turns": 0.5 } },
  "lights": [
    { "type": "ambient", "intensity": 0.1 },
    { "type": "point", "position": [2, 4, 2], "intensity": 0.6, "shadow": { "method": "map", "resolution": 64 } },
    { "type": "spot", "position": [-2, 4, 1], "direction": [0.4, -1, -0.2], "cutoff": 45, "intensity": 0.8,
      "shadow": { "method": "map", "resolution": 64 },
      "keys": [ { "time": 0.5, "position": [-2, 4, 1], "color": [1, 1, 1] },
                { "time": 1.5, "position": [1, 4, -1], "color": [1, 0.5, 0.2] } ] }
  ],
  "objects": [
    { "primitive": "sphere", "radius": 0.6, "segments": 16, "rings": 8, "transform": { "translate": [0, 0, 0],
      "keys": [ { "time": 1, "translate": [0, 0, 0], "rotate": [0, 1, 0, 0] },
                { "time": 2, "translate": [0.5, 0.3, 0], "rotate": [0, 1, 0, 90] } ] } },
    { "primitive": "plane", "size": [8, 8], "transform": { "translate": [0, -0.6, 0] } }
  ]
})";

Scene animated() {
  return load_scene_text(scene_text, ".", "animated.json");
}

std::vector<std::string> map_stages(const RenderStats& stats) {
  std::vector<std::string> out;
  for (const StageTime& t : stats.stages)
    if (t.stage.rfind("shadow map", 0) == 0)
      out.push_back(t.stage);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(AnimationFrames, MovedRendererEqualsFreshRenderBitForBit) {
  const Scene s = animated();
  Renderer moved;
  moved.prepare(scene_at_frame(s, 0));
  for (int f : {0, 3, 7, 12, 15, 20}) {
    const Scene at = scene_at_frame(s, f);
    moved.update(at);
    const RenderResult a = moved.render_frame();
    Renderer fresh;
    const RenderResult b = fresh.render(at);
    ASSERT_EQ(a.rgb.size(), b.rgb.size());
    EXPECT_TRUE(std::equal(a.rgb.begin(), a.rgb.end(), b.rgb.begin())) << "frame " << f;
  }
}

TEST(AnimationFrames, OnlyMovedLightsAndCastersRebuildTheirMaps) {
  const Scene s = animated();
  Renderer r;
  r.prepare(scene_at_frame(s, 0));
  r.render_frame();
  EXPECT_EQ(map_stages(r.stats()), (std::vector<std::string>{"shadow map: light 1", "shadow map: light 2"}));
  r.update(scene_at_frame(s, 3)); // the camera moved: light views are in world space
  r.render_frame();
  EXPECT_TRUE(map_stages(r.stats()).empty());
  r.update(scene_at_frame(s, 7)); // light 2 moved
  r.render_frame();
  EXPECT_EQ(map_stages(r.stats()), (std::vector<std::string>{"shadow map: light 2"}));
  r.update(scene_at_frame(s, 7)); // nothing moved
  r.render_frame();
  EXPECT_TRUE(map_stages(r.stats()).empty());
  r.update(scene_at_frame(s, 16)); // the sphere moved: every map
  r.render_frame();
  EXPECT_EQ(map_stages(r.stats()), (std::vector<std::string>{"shadow map: light 1", "shadow map: light 2"}));
}

// examples/turntable: every frame of its range is valid, and it moves.
TEST(AnimationFrames, ExampleTurntable) {
  if (!test::have_model("spot.obj"))
    GTEST_SKIP() << "needs ../shared/models/spot.obj";
  const Scene s = load_scene_file(test::source_dir() / "examples/turntable/turntable.json",
                                  {"image.width=64", "image.height=36", "render.samples=1"});
  ASSERT_TRUE(s.animation);
  EXPECT_EQ(s.animation->first_frame, 0);
  EXPECT_EQ(s.animation->last_frame, 95);
  for (int f = 0; f <= 95; ++f)
    EXPECT_NO_THROW(scene_at_frame(s, f)) << "frame " << f;
  Renderer r;
  const RenderResult first = r.render(scene_at_frame(s, 0));
  r.update(scene_at_frame(s, 48));
  const RenderResult half = r.render_frame();
  EXPECT_NE(first.rgb, half.rgb);
  EXPECT_EQ(map_stages(r.stats()), (std::vector<std::string>{"shadow map: light 2"}));
}

} // namespace
} // namespace clr
