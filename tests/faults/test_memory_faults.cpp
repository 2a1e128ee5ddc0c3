// Memory has a budget (issue 17 item 4, docs/reliability.md "Memory"): a
// render over it fails before it allocates, with one line naming the largest
// buffer, its size, the budget and the knob; --memory-limit is parsed
// strictly; a limit at the need renders and one byte below fails; growth after
// an overflow stays within the budget; the reference renderer has a memory
// budget and a bound on work. Small scenes (40 x 30 and 64 x 64): seconds.
#include "faults/fault_support.hpp"

#include "clraster/clraster.hpp"

#include <chrono>
#include <gtest/gtest.h>
#include <regex>

namespace clr::faults {
namespace {

// Renders `scene` with `limit` (bytes, 0: none) in a fresh renderer.
RenderResult render_with_limit(const Scene& scene, std::uint64_t limit, RenderStats* stats = nullptr) {
  RenderOptions o;
  o.memory_limit = limit;
  Renderer r(o);
  RenderResult image = r.render(scene);
  if (stats)
    *stats = r.stats();
  return image;
}

// What `scene` needs by the budget: the figure a limit of one byte reports.
std::uint64_t needed_bytes(const Scene& scene) {
  try {
    render_with_limit(scene, 1);
  } catch (const MemoryError& e) {
    return e.needed();
  }
  ADD_FAILURE() << "a 1-byte limit rendered";
  return 0;
}

void expect_one_line_naming(const Outcome& r, int exit_code, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.exit_code, exit_code) << r.all();
  EXPECT_EQ(line_count(r.err), 1) << r.all();
  for (const std::string& p : parts)
    EXPECT_NE(r.err.find(p), std::string::npos) << "'" << p << "' in: " << r.err;
}

// 16384 x 16384 (the format's largest sample grid): about 12 GiB planned.
// Under a 1 GiB limit it fails at once (no kernel is built, nothing is
// allocated: the budget is checked before the first upload), naming the
// largest buffer and the knob that sizes it, and writes nothing.
TEST(MemoryBudget, OverBudgetRenderFailsBeforeAllocating) {
  const fs::path dir = scratch();
  const fs::path scene = write_small_scene(dir);
  const auto start = std::chrono::steady_clock::now();
  const Outcome r = clraster({"render", scene.string(), "-o", (dir / "out.png").string(), "--width", "16384",
                              "--height", "16384", "--no-cache", "--memory-limit", "1G"});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  expect_one_line_naming(r, 1,
                         {"render needs ", "(host + device) but the budget is 1.00 GiB",
                          "the memory limit, --memory-limit", "the largest is buffer color, 3.00 GiB",
                          "sized by image size x samples", "render.samples"});
  EXPECT_LT(seconds, 10.0) << "the budget is checked before the programs are built";
  EXPECT_EQ(entries(dir), std::vector<std::string>{"scene.json"});
}

// Without --memory-limit the machine is the budget: under RLIMIT_AS the
// address space left is, and the message says so (not a crash in the runtime).
TEST(MemoryBudget, AddressSpaceLimitIsPartOfTheBudget) {
  const fs::path dir = scratch();
  const fs::path scene = write_small_scene(dir);
  RunOptions o;
  o.address_space_limit = 8ll << 30; // the render plans about 12 GiB
  const Outcome r = clraster(
      {"render", scene.string(), "-o", (dir / "out.exr").string(), "--width", "16384", "--height", "16384"}, o);
  expect_one_line_naming(r, 1, {"render needs ", "RLIMIT_AS", "the largest is buffer color"});
  EXPECT_EQ(r.signal, 0);
}

TEST(MemoryBudget, LimitAtTheNeedRendersOneByteBelowFails) {
  const Scene scene = load_scene_file(write_small_scene(scratch()));
  const std::uint64_t need = needed_bytes(scene);
  ASSERT_GT(need, 40u * 30 * 12);
  RenderResult image = render_with_limit(scene, need);
  EXPECT_EQ(image.rgb.size(), 40u * 30 * 3);
  try {
    render_with_limit(scene, need - 1);
    ADD_FAILURE() << "rendered one byte under the need";
  } catch (const MemoryError& e) {
    EXPECT_EQ(e.needed(), need);
    EXPECT_EQ(e.budget(), need - 1);
  }
  // The same through the command line, the limit in bytes and with a suffix.
  const fs::path dir = scratch();
  const fs::path path = write_small_scene(dir);
  EXPECT_EQ(clraster({"render", path.string(), "-o", (dir / "at.png").string(), "--memory-limit", std::to_string(need)})
                .exit_code,
            0);
  expect_one_line_naming(clraster({"render", path.string(), "-o", (dir / "below.png").string(), "--memory-limit",
                                   std::to_string(need - 1)}),
                         1, {"but the budget is"});
  EXPECT_FALSE(fs::exists(dir / "below.png"));
  EXPECT_EQ(clraster({"render", path.string(), "-o", (dir / "suffix.png").string(), "--memory-limit", "1G"}).exit_code,
            0);
}

// Four full-screen transparent planes: 4 fragments a sample, over the node
// pool's first estimate (1 a sample), so the pool grows and the frame is
// rendered again. With room for the first estimate only, the growth fails
// with one line instead of allocating; with room for the growth it renders.
Scene layered_scene() {
  return load_scene_text(R"({"format": "clraster-scene/1", "image": {"width": 64, "height": 64},
    "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [0, 0, -1]}],
    "materials": {"glass": {"kd": [0.5, 0.6, 0.7], "alpha": 0.5}},
    "objects": [
      {"primitive": "plane", "size": [20, 20], "material": "glass", "transform": {"rotate": [1, 0, 0, 90]}},
      {"primitive": "plane", "size": [20, 20], "material": "glass",
       "transform": {"rotate": [1, 0, 0, 90], "translate": [0, 0, 0.5]}},
      {"primitive": "plane", "size": [20, 20], "material": "glass",
       "transform": {"rotate": [1, 0, 0, 90], "translate": [0, 0, 1]}},
      {"primitive": "plane", "size": [20, 20], "material": "glass",
       "transform": {"rotate": [1, 0, 0, 90], "translate": [0, 0, 1.5]}}],
    "render": {"transparency": {"method": "linked-list"}}})",
                         ".", "layers.json");
}

TEST(MemoryBudget, GrowthAfterAnOverflowRespectsTheCap) {
  const Scene scene = layered_scene();
  const std::uint64_t need = needed_bytes(scene);
  RenderStats stats;
  render_with_limit(scene, need + (4 << 20), &stats);
  ASSERT_GE(stats.retries, 1) << "the scene must overflow the first node pool for this test to test anything";
  EXPECT_EQ(stats.counters.oit_dropped, 0u);
  EXPECT_GT(stats.counters.oit_pool_bytes, (64u * 64 + 1024) * 32);
  try {
    render_with_limit(scene, need + 1024);
    ADD_FAILURE() << "the pool grew past the budget";
  } catch (const MemoryError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("render (growing oit_nodes to "), std::string::npos) << m;
    EXPECT_NE(m.find("--memory-limit"), std::string::npos) << m;
    EXPECT_EQ(e.budget(), need + 1024);
    EXPECT_GT(e.needed(), need + 1024);
  }
}

TEST(MemoryBudget, OitMemoryAboveTheLimitIsAUsageError) {
  const fs::path dir = scratch();
  const fs::path scene = write_small_scene(dir);
  expect_one_line_naming(clraster({"render", scene.string(), "-o", (dir / "o.png").string(), "--memory-limit", "64M",
                                   "--oit-memory", "128"}),
                         2, {"--oit-memory 128 MiB is above --memory-limit 64.0 MiB"});
  EXPECT_EQ(clraster({"render", scene.string(), "-o", (dir / "o.png").string(), "--memory-limit", "64M", "--oit-memory",
                      "32"})
                .exit_code,
            0);
}

// Every subcommand that renders takes --memory-limit and refuses a bad value
// as a usage error (exit 2, one line), before it reads the scene.
TEST(MemoryBudget, BadLimitsAreUsageErrorsInEverySubcommand) {
  const fs::path dir = scratch();
  const std::string scene = write_small_scene(dir).string(), out = (dir / "o.png").string();
  const std::vector<std::vector<std::string>> commands = {
      {"render", scene, "-o", out}, {"bench", scene, "--frames", "1"}, {"reference", scene, "-o", out}};
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"0", "must be above zero"},          {"-5M", "not '-5M'"},   {"1.5G", "unknown size suffix"},
      {"12X", "unknown size suffix"},       {"lots", "not 'lots'"}, {"20000000T", "too large"},
      {"99999999999999999999", "too large"}};
  for (std::size_t c = 0; c < commands.size(); ++c)
    for (std::size_t v = 0; v < bad.size(); ++v) {
      if (c > 0 && v % 3 != c - 1)
        continue; // every value on render; a third of them each on bench and reference (0.5 s a process)
      std::vector<std::string> args = commands[c];
      SCOPED_TRACE(args[0] + " --memory-limit " + bad[v].first);
      args.insert(args.end(), {"--memory-limit", bad[v].first});
      expect_one_line_naming(clraster(args), 2, {"--memory-limit", bad[v].second});
    }
  EXPECT_EQ(entries(dir), std::vector<std::string>{"scene.json"});
}

std::uint64_t number_before(const std::string& text, const std::string& word) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("([0-9]+) " + word)))
    return 0;
  return std::stoull(m[1]);
}

// The reference renderer's bound on work: the count it reports is exact (a
// --max-work of it renders, one less fails), and a sample count that would
// run for hours is refused at once, naming the knobs.
TEST(ReferenceCaps, WorkIsBoundedAndTheBoundIsExact) {
  const fs::path dir = scratch();
  const std::string scene = write_small_scene(dir).string();
  const Outcome probe = clraster({"reference", scene, "-o", (dir / "p.png").string(), "--max-work", "1"});
  expect_one_line_naming(probe, 1, {"ray casts (pixels x samples x (1 + light samples))", "--max-work", "--samples"});
  const std::uint64_t work = number_before(probe.err, "ray casts");
  EXPECT_EQ(work, 40u * 30 * 1 * (1 + 1)) << probe.err; // one sample, one light
  EXPECT_EQ(
      clraster({"reference", scene, "-o", (dir / "at.png").string(), "--max-work", std::to_string(work)}).exit_code, 0);
  EXPECT_EQ(clraster({"reference", scene, "-o", (dir / "below.png").string(), "--max-work", std::to_string(work - 1)})
                .exit_code,
            1);
  const auto start = std::chrono::steady_clock::now();
  expect_one_line_naming(clraster({"reference", scene, "-o", (dir / "hours.png").string(), "--set", "image.width=4096",
                                   "--set", "image.height=4096", "--samples", "1048576"}),
                         1, {"are over the limit 4294967296 (--max-work)"});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  EXPECT_FALSE(fs::exists(dir / "hours.png"));
  EXPECT_FALSE(fs::exists(dir / "below.png"));
  for (const char* bad : {"0", "-1", "many", "1K", "18446744073709551616"})
    EXPECT_EQ(clraster({"reference", scene, "-o", (dir / "x.png").string(), "--max-work", bad}).exit_code, 2) << bad;
}

TEST(ReferenceCaps, MemoryBudgetNamesTheLargestArray) {
  const fs::path dir = scratch();
  const std::string scene = write_small_scene(dir).string();
  expect_one_line_naming(clraster({"reference", scene, "-o", (dir / "o.exr").string(), "--memory-limit", "8K"}), 1,
                         {"the render needs ", "but the budget is 8.00 KiB (the memory limit, --memory-limit)",
                          "the largest is host buffer image, 14.1 KiB, sized by image size"});
  EXPECT_EQ(clraster({"reference", scene, "-o", (dir / "o.exr").string(), "--memory-limit", "1M"}).exit_code, 0);
}

} // namespace
} // namespace clr::faults

namespace clr::faults {
namespace {

// The read caps (ReadLimits) on the command line: every subcommand that loads
// a scene takes them, a file over its cap is an input error naming the option,
// a bad size is a usage error.
TEST(ReadLimitsOption, EverySubcommandCapsTheFilesItReads) {
  const fs::path dir = scratch();
  const std::string scene = write_small_scene(dir).string(), out = (dir / "o.png").string();
  const std::vector<std::vector<std::string>> commands = {{"render", scene, "-o", out},
                                                          {"bench", scene, "--frames", "1"},
                                                          {"reference", scene, "-o", out},
                                                          {"plan", scene}};
  for (std::vector<std::string> args : commands) {
    SCOPED_TRACE(args[0]);
    args.insert(args.end(), {"--max-scene-size", "100"});
    expect_one_line_naming(clraster(args), 1, {"scene.json: the scene file is", "--max-scene-size"});
  }
  for (const char* option : {"--max-scene-size", "--max-mesh-size", "--max-material-size"})
    expect_one_line_naming(clraster({"plan", scene, option, "12X"}), 2, {option, "unknown size suffix"});
  const Outcome ok = clraster({"plan", scene, "--max-scene-size", "1M", "--max-mesh-size", "1K"});
  EXPECT_EQ(ok.exit_code, 0) << ok.all();
  EXPECT_EQ(entries(dir), std::vector<std::string>{"scene.json"});
}

} // namespace
} // namespace clr::faults
