// Determinism: every project scene (scenes/*.json, scenes/lecture/*.json) and
// every benchmark scene (../shared/bench-scenes/*.json) renders bit-identically
//  - across repeated frames of one Renderer and a fresh Renderer (float bits),
//  - across PoCL worker-thread counts: the clraster CLI run as a subprocess
//    with POCL_MAX_PTHREAD_COUNT=1 and =2 (PoCL reads it at initialisation,
//    so it needs a new process) writes EXRs whose pixels are bit-identical to
//    the in-process float render (the EXR bytes differ only in the capDate
//    header), and, for the covering scenes, byte-identical PNGs,
//  - across work-group sizes: every launch whose kernel does not read its
//    group or local id with one work-item per group and with 4x the standard
//    group (WorkGroupSizes), for the scenes of tests/covering-scenes.txt
//    (between them every kernel variant; each size costs a compile of every
//    kernel for it, so not for every scene),
// Scenes are rendered at 160 x 90 (overrides image.width/height) to keep the
// 1080p benchmark scenes fast. A scene that does not load (missing models) or
// uses a feature this build rejects ("not implemented") is skipped with the
// reason.
// The tile height is a render option (RenderOptions::tile_height, 16 or 8):
// ci.tile_size_16x8 (tests/ci/tile_size.sh) renders the covering scenes with
// both and compares the images.
#include "image/image_write.hpp"
#include "scene/scene_error.hpp"
#include "stability_support.hpp"
#include "support/test_paths.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>

namespace clr::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> determinism_scenes() {
  std::vector<fs::path> out;
  for (const fs::path& dir :
       {source_dir() / "scenes", source_dir() / "scenes" / "lecture", shared_dir() / "bench-scenes"}) {
    if (!fs::is_directory(dir))
      continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().extension() == ".json")
        files.push_back(e.path());
    std::sort(files.begin(), files.end());
    out.insert(out.end(), files.begin(), files.end());
  }
  return out;
}

std::string test_name(const fs::path& p) {
  std::string dir = p.parent_path().filename().string(), name = p.stem().string();
  std::string s = dir + "_" + name;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)))
      c = '_';
  return s;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

const std::vector<std::string> kSize = {"image.width=160", "image.height=90"};

// tests/covering-scenes.txt: paths relative to the project root, # comments.
bool in_covering_scenes(const fs::path& file) {
  std::ifstream list(source_dir() / "tests" / "covering-scenes.txt");
  std::string line;
  while (std::getline(list, line))
    if (!line.empty() && line[0] != '#' && fs::weakly_canonical(source_dir() / line) == fs::weakly_canonical(file))
      return true;
  return false;
}

class Determinism : public ::testing::TestWithParam<fs::path> {};

TEST_P(Determinism, SceneRendersBitIdentically) {
  const fs::path& file = GetParam();
  Scene scene;
  try {
    scene = load_scene_file(file, kSize);
  } catch (const SceneError& e) {
    GTEST_SKIP() << "does not load here: " << e.what();
  }
  RenderOptions o;
  o.format = OutputFormat::float_rgb;
  Renderer renderer(o);
  RenderResult first;
  try {
    first = renderer.render(scene);
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).find("not implemented") != std::string::npos)
      GTEST_SKIP() << e.what();
    throw;
  }
  ASSERT_EQ(count_non_finite(first.rgb), 0u);
  for (int frame = 0; frame < 3; ++frame)
    ASSERT_TRUE(same_bits(renderer.render_frame().rgb, first.rgb)) << "frame " << frame + 2 << " differs";
  {
    Renderer fresh(o);
    ASSERT_TRUE(same_bits(fresh.render(scene).rgb, first.rgb)) << "a fresh Renderer differs";
  }
  const bool covering = in_covering_scenes(file);
  const std::vector<WorkGroupSizes> other_sizes =
      covering ? std::vector{WorkGroupSizes::single_item, WorkGroupSizes::quadrupled} : std::vector<WorkGroupSizes>{};
  for (WorkGroupSizes sizes : other_sizes) {
    RenderOptions resized = o;
    resized.work_groups = sizes;
    Renderer other(resized);
    ASSERT_TRUE(same_bits(other.render(scene).rgb, first.rgb))
        << (sizes == WorkGroupSizes::single_item ? "one-item" : "4x") << " work-groups give another image";
  }

  // Through the CLI with 1 and 2 PoCL threads: the EXR's pixels for every
  // scene, the PNG's bytes (the 8-bit output kernel, the encoder) for the
  // covering scenes, which run every output kernel (a process each: the
  // suite's time).
  fs::path dir = stability_scratch();
  std::string pngs[2];
  for (int threads : {1, 2}) {
    std::string png = (dir / ("t" + std::to_string(threads) + ".png")).string();
    std::string exr = (dir / ("t" + std::to_string(threads) + ".exr")).string();
    std::vector<std::string> outputs = {exr};
    if (covering)
      outputs.push_back(png);
    for (const std::string& out : outputs) {
      std::string cmd = "POCL_MAX_PTHREAD_COUNT=" + std::to_string(threads) + " \"" + clraster_binary().string() +
                        "\" render \"" + file.string() + "\" -o \"" + out + "\" --width 160 --height 90 > \"" +
                        (dir / "log.txt").string() + "\" 2>&1";
      ASSERT_EQ(run_command(cmd), 0) << cmd << "\n" << read_bytes(dir / "log.txt");
    }
    if (covering)
      pngs[threads - 1] = read_bytes(png);
    // EXR files carry a capDate header (the write time): compare their pixels.
    FloatImage img = read_image(exr);
    EXPECT_TRUE(same_bits(img.pixels, first.rgb))
        << threads << " PoCL thread(s): EXR pixels differ from the in-process render";
  }
  if (covering) {
    EXPECT_FALSE(pngs[0].empty());
    EXPECT_TRUE(pngs[0] == pngs[1]) << "PNG bytes differ between 1 and 2 PoCL threads";
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Determinism, ::testing::ValuesIn(determinism_scenes()),
                         [](const ::testing::TestParamInfo<fs::path>& info) { return test_name(info.param); });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Determinism);

} // namespace
} // namespace clr::test
