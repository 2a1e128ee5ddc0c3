// `clraster render --frames`: sequence frames equal single renders bit for
// bit, the manifest (a torn last line ignored), --resume after a SIGKILL
// (every frame complete, none rendered twice) and after a damaged frame,
// --shard and `manifest merge`. Small images, few frames: a few seconds each.
#include "support/animated_scene.hpp"
#include "support/cli_run.hpp"
#include "support/test_paths.hpp"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace clr::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<json> manifest(const fs::path& p) {
  return json_lines(p);
}

class Sequence : public ::testing::Test {
protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = scratch_dir(std::string("sequence/") + info->name());
    scene_ = dir_ / "anim.json";
    std::ofstream(scene_) << kAnimatedScene;
  }
  std::string render(const std::string& out, const std::string& more) const {
    return "render " + quoted(scene_) + " -o " + quoted(dir_ / out) + " " + more;
  }
  fs::path dir_, scene_;
};

TEST_F(Sequence, FramesEqualSingleRendersBitForBit) {
  const CliRun seq = clraster(render("seq/f-%04d.png", "--frames 0:9:3"));
  ASSERT_EQ(seq.status, 0) << seq.output;
  for (int f : {0, 3, 6, 9})
    ASSERT_TRUE(fs::exists(dir_ / ("seq/f-000" + std::to_string(f) + ".png")));
  EXPECT_FALSE(fs::exists(dir_ / "seq/f-0001.png"));
  for (int f : {6, 9}) {
    const std::string range = std::to_string(f) + ":" + std::to_string(f);
    ASSERT_EQ(clraster(render("one/f-%03d.exr", "--frames " + range)).status, 0);
    ASSERT_EQ(clraster(render("one/f-%03d.png", "--frames " + range)).status, 0);
    EXPECT_EQ(bytes_of(dir_ / ("seq/f-000" + std::to_string(f) + ".png")),
              bytes_of(dir_ / ("one/f-00" + std::to_string(f) + ".png")));
  }
  // Frame 0 of the sequence is the scene at time 0: what a plain render gives.
  ASSERT_EQ(clraster(render("plain.png", "")).status, 0);
  EXPECT_EQ(bytes_of(dir_ / "seq/f-0000.png"), bytes_of(dir_ / "plain.png"));
  EXPECT_NE(bytes_of(dir_ / "seq/f-0000.png"), bytes_of(dir_ / "seq/f-0003.png"));
}

TEST_F(Sequence, AStillSceneGivesTheSameImageAtEveryFrame) {
  const fs::path still = source_dir() / "scenes/default.json";
  const std::string size = " --width 48 --height 32";
  ASSERT_EQ(clraster("render " + quoted(still) + " -o " + quoted(dir_ / "plain.png") + size).status, 0);
  const CliRun seq =
      clraster("render " + quoted(still) + " -o " + quoted(dir_ / "s/f-%d.png") + size + " --frames 3:5");
  ASSERT_EQ(seq.status, 0) << seq.output;
  for (const char* f : {"s/f-3.png", "s/f-4.png", "s/f-5.png"})
    EXPECT_EQ(bytes_of(dir_ / f), bytes_of(dir_ / "plain.png")) << f;
}

TEST_F(Sequence, ManifestRecordsEveryFrameAndResumeIgnoresATornLine) {
  ASSERT_EQ(clraster(render("out/f-%04d.png", "--frames 10:12")).status, 0);
  const std::vector<json> m = manifest(dir_ / "out/manifest.jsonl");
  ASSERT_EQ(m.size(), 3u);
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_EQ(m[i]["frame"], 10 + int(i));
    EXPECT_EQ(m[i]["file"], "f-00" + std::to_string(10 + i) + ".png");
    EXPECT_EQ(m[i]["size"], fs::file_size(dir_ / "out" / m[i]["file"].get<std::string>()));
    EXPECT_EQ(m[i]["hash"].get<std::string>().rfind("xxh64:", 0), 0u);
    EXPECT_EQ(m[i]["stats"]["schema"], "clraster-stats/1");
    EXPECT_GT(m[i]["time"].get<double>(), 0);
  }
  std::ofstream(dir_ / "out/manifest.jsonl", std::ios::app) << R"({"frame": 13, "file": "f-00)"; // torn
  const CliRun again = clraster(render("out/f-%04d.png", "--frames 10:13 --resume"));
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("resume: 3 of 4 frames already finished"), std::string::npos) << again.output;
  const std::vector<json> resumed = manifest(dir_ / "out/manifest.jsonl"); // the torn line is gone, not joined
  ASSERT_EQ(resumed.size(), 4u);
  EXPECT_EQ(resumed[3]["frame"], 13);
}

TEST_F(Sequence, KilledRunResumesWithEveryFrameOnceAndNoneTwice) {
  const std::string args = render("out/f-%04d.png", "--frames 0:199 --width 160 --height 120");
  const fs::path manifest_path = dir_ / "out/manifest.jsonl";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + quoted(clraster_binary()) + " " + args + " 2>/dev/null").c_str(),
            nullptr);
    ::_exit(127);
  }
  // Kill it once a few frames are finished, mid-sequence.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (manifest(manifest_path).size() < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed: make it longer";
  const std::size_t before = manifest(manifest_path).size(); // complete lines only (a torn one would not parse)
  ASSERT_LT(before, 200u);
  const CliRun resumed = clraster(args + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resume: " + std::to_string(before) + " of 200 frames already finished"),
            std::string::npos)
      << resumed.output;
  std::map<int, int> lines;
  for (const json& e : manifest(manifest_path))
    ++lines[e["frame"].get<int>()];
  EXPECT_EQ(lines.size(), 200u);
  for (const auto& [frame, count] : lines)
    EXPECT_EQ(count, 1) << "frame " << frame << " rendered " << count << " times";
  EXPECT_EQ(lines.begin()->first, 0);
  EXPECT_EQ(lines.rbegin()->first, 199);
}

TEST_F(Sequence, DamagedFramesAreRenderedAgain) {
  ASSERT_EQ(clraster(render("out/f-%04d.png", "--frames 0:3")).status, 0);
  const std::string f1 = bytes_of(dir_ / "out/f-0001.png"), f2 = bytes_of(dir_ / "out/f-0002.png");
  fs::resize_file(dir_ / "out/f-0001.png", f1.size() / 2); // truncated
  std::string flipped = f2;
  flipped[flipped.size() / 2] ^= 0x40; // same size, other bytes
  std::ofstream(dir_ / "out/f-0002.png", std::ios::binary) << flipped;
  fs::remove(dir_ / "out/f-0003.png");
  const CliRun again = clraster(render("out/f-%04d.png", "--frames 0:3 --resume"));
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("resume: 1 of 4 frames already finished"), std::string::npos) << again.output;
  EXPECT_EQ(bytes_of(dir_ / "out/f-0001.png"), f1);
  EXPECT_EQ(bytes_of(dir_ / "out/f-0002.png"), f2);
  EXPECT_TRUE(fs::exists(dir_ / "out/f-0003.png"));
}

TEST_F(Sequence, ShardsSplitTheRangeAndMergeIntoOneManifest) {
  ASSERT_EQ(clraster(render("all/f-%04d.png", "--frames 0:8:2")).status, 0);
  ASSERT_EQ(clraster(render("sh/f-%04d.png", "--frames 0:8:2 --shard 0/2")).status, 0);
  ASSERT_EQ(clraster(render("sh/f-%04d.png", "--frames 0:8:2 --shard 1/2")).status, 0);
  auto frames_of = [](const std::vector<json>& m) {
    std::vector<int> f;
    for (const json& e : m)
      f.push_back(e["frame"]);
    return f;
  };
  EXPECT_EQ(frames_of(manifest(dir_ / "sh/manifest-0-of-2.jsonl")), (std::vector<int>{0, 4, 8}));
  EXPECT_EQ(frames_of(manifest(dir_ / "sh/manifest-1-of-2.jsonl")), (std::vector<int>{2, 6}));
  const CliRun merge =
      clraster("manifest merge " + quoted(dir_ / "sh/manifest-0-of-2.jsonl") + " " +
               quoted(dir_ / "sh/manifest-1-of-2.jsonl") + " -o " + quoted(dir_ / "sh/manifest.jsonl"));
  ASSERT_EQ(merge.status, 0) << merge.output;
  const std::vector<json> merged = manifest(dir_ / "sh/manifest.jsonl"), all = manifest(dir_ / "all/manifest.jsonl");
  ASSERT_EQ(frames_of(merged), (std::vector<int>{0, 2, 4, 6, 8}));
  for (std::size_t i = 0; i < all.size(); ++i)
    EXPECT_EQ(merged[i]["hash"], all[i]["hash"]) << "frame " << all[i]["frame"];
}

TEST_F(Sequence, BadRequestsFailWithOneLine) {
  CliRun r = clraster(render("out/f-%04d.png", "--frames 198:200"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("animation.frames: frame 200 is outside the scene's frame range 0..199"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out/f-0198.png")); // checked before any frame is rendered
  r = clraster(render("out/f-%04d.png", "--frames 5:2"));
  EXPECT_EQ(r.status, 2) << r.output;
  r = clraster(render("out/f.png", "--frames 0:1"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("a sequence needs one frame number in the file name"), std::string::npos) << r.output;
  r = clraster(render("out/f-%04d.png", "--frames 0:1 --shard 2/2"));
  EXPECT_EQ(r.status, 2) << r.output;
}

TEST_F(Sequence, VideoThroughFfmpegOrAClearMessage) {
  CliRun r = clraster(render("out/f-%04d.png", "--frames 0:4:2 --video " + quoted(dir_ / "out/v.mp4")));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--video needs every frame of the range in one run"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out/f-0000.png")); // refused before the first frame
  r = shell("PATH=/nonexistent " + quoted(clraster_binary()) + " " +
            render("out/f-%04d.png", "--frames 0:1 --video " + quoted(dir_ / "out/v.mp4")));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("cannot run ffmpeg (No such file or directory); install it (Debian package ffmpeg"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out/v.mp4"));
  if (std::system("ffprobe -version > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "ffmpeg is not installed (scripts/install-deps.sh installs it)";
  r = clraster(render("out/f-%04d.png", "--frames 0:5 --resume --video " + quoted(dir_ / "out/v.mp4")));
  ASSERT_EQ(r.status, 0) << r.output;
  const CliRun probe = shell("ffprobe -v error -count_frames -show_entries stream=nb_read_frames,width,height -of "
                             "csv=p=0 " +
                             quoted(dir_ / "out/v.mp4"));
  EXPECT_EQ(probe.output, "64,48,6\n");
}

} // namespace
} // namespace clr::test
