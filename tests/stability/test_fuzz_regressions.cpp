// Replays the scene-loader fuzzer's regression inputs (tests/fuzz/regressions/,
// one file per input that once crashed, hung or misbehaved, in the format of
// tests/fuzz/fuzz_input.hpp) through clr::load_scene_file in normal CI: each
// must load or fail with a one-line std::exception message, quickly; where
// `<input>.expect` exists, the outcome ("loaded" or the error message) must
// contain its first line.
#include "fuzz/fuzz_input.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_load.hpp"
#include "stability_support.hpp"
#include "support/test_paths.hpp"

#include <algorithm>
#include <chrono>
#include <gtest/gtest.h>

namespace clr::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> regression_inputs() {
  std::vector<fs::path> out;
  fs::path dir = source_dir() / "tests" / "fuzz" / "regressions";
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename().string()[0] != '.' && e.path().extension() != ".md" &&
          e.path().extension() != ".expect")
        out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FuzzRegressions, EveryInputLoadsOrFailsWithOneLine) {
  std::vector<fs::path> inputs = regression_inputs();
  ASSERT_FALSE(inputs.empty()) << "no inputs in tests/fuzz/regressions";
  fs::path dir = stability_scratch();
  for (const fs::path& input : inputs) {
    SCOPED_TRACE(input.filename().string());
    fs::path scene = fuzz::write_fuzz_files(dir, read_bytes(input));
    auto t0 = std::chrono::steady_clock::now();
    std::string outcome = "loaded";
    try {
      Scene s = load_scene_file(scene);
      for (const Object& o : s.objects)
        for (const glm::vec3& p : o.mesh->positions)
          ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    } catch (const SceneError& e) {
      outcome = e.what();
      EXPECT_EQ(outcome.find('\n'), std::string::npos) << outcome;
      EXPECT_FALSE(outcome.empty());
    } catch (const std::exception& e) {
      outcome = std::string("std::exception: ") + e.what();
      EXPECT_EQ(outcome.find('\n'), std::string::npos) << outcome;
    }
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fs::path expect = input.string() + ".expect";
    if (fs::exists(expect)) {
      std::string want = read_bytes(expect);
      want = want.substr(0, want.find('\n'));
      EXPECT_NE(outcome.find(want), std::string::npos) << "expected '" << want << "', got: " << outcome;
    }
    EXPECT_LT(s, 10.0) << "slow input";
    std::cout << "  " << input.filename().string() << ": " << outcome.substr(0, 160) << "\n";
  }
}

} // namespace
} // namespace clr::test
