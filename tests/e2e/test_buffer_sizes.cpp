// The feature plan's buffer sizes (what `clraster plan` prints) are what the
// renderer allocates: every bench scene (../shared/bench-scenes, those whose
// models are here) is planned as the CLI plans it (the geometry layout
// counted from the scene) and rendered once by the renderer's pipeline, and
// every planned buffer must be held at exactly the planned bytes (the buffers
// that grow on overflow: at least those, and exactly when no frame grew).
// Rendered at 160 x 90, so the padded sample grid differs from the image.
#include "render/feature_plan.hpp"
#include "render/render_pipeline.hpp"
#include "scene/scene_error.hpp"
#include "support/test_paths.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <map>

namespace clr::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> bench_scenes() {
  std::vector<fs::path> out;
  fs::path dir = shared_dir() / "bench-scenes";
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().extension() == ".json")
        out.push_back(e.path());
  std::sort(out.begin(), out.end());
  out.push_back(source_dir() / "scenes" / "checker-floor.json"); // textures: tex_texels, vtx_uvs
  return out;
}

bool grows_on_overflow(const std::string& name) {
  return name == "setup_tris" || name == "bin_tri_ids" || name == "oit_nodes";
}

class BufferSizes : public ::testing::TestWithParam<fs::path> {};

TEST_P(BufferSizes, PlanReportsWhatTheRendererAllocates) {
  Scene scene;
  try {
    scene = load_scene_file(GetParam(), {"image.width=160", "image.height=90"});
  } catch (const SceneError& e) {
    GTEST_SKIP() << "does not load here: " << e.what();
  }
  FeaturePlan plan = make_feature_plan(scene); // as `clraster plan` makes it
  RenderPipeline pipeline(RenderOptions{});
  pipeline.prepare(scene);
  pipeline.render_frame(scene.camera, {});
  SCOPED_TRACE(plan.describe());
  std::map<std::string, std::uint64_t> held;
  for (const AllocatedBuffer& b : pipeline.allocated_buffers()) {
    EXPECT_EQ(held.count(b.name), 0u) << "two buffers named " << b.name;
    held[b.name] = b.bytes;
  }
  ASSERT_FALSE(plan.buffers.empty());
  for (const PlannedBuffer& b : plan.buffers) {
    // The budget's aggregate entries and the host copies bear no buffer's name.
    if (b.host || b.name == kPlannedSceneGeometry || b.name == kPlannedOutputImage)
      continue;
    ASSERT_EQ(held.count(b.name), 1u) << "planned but not allocated: " << b.name;
    if (grows_on_overflow(b.name) && pipeline.stats().retries > 0)
      EXPECT_GE(held[b.name], b.bytes) << b.name;
    else
      EXPECT_EQ(held[b.name], b.bytes) << b.name;
  }
  // The renderer's own plan (from the built geometry) says the same.
  ASSERT_EQ(pipeline.plan().buffers.size(), plan.buffers.size());
  for (std::size_t i = 0; i < plan.buffers.size(); ++i) {
    EXPECT_EQ(pipeline.plan().buffers[i].name, plan.buffers[i].name);
    EXPECT_EQ(pipeline.plan().buffers[i].bytes, plan.buffers[i].bytes) << plan.buffers[i].name;
  }
}

INSTANTIATE_TEST_SUITE_P(BenchScenes, BufferSizes, ::testing::ValuesIn(bench_scenes()),
                         [](const ::testing::TestParamInfo<fs::path>& i) {
                           std::string s = i.param.stem().string();
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

} // namespace
} // namespace clr::test
