// `mpirun -np 2 clraster render --frames` on this machine: the frames of one
// process bit for bit, one manifest with every frame once, one progress
// line; a rank killed mid-sequence (SIGKILL) ends the job and --resume under
// mpirun finishes it with every frame once; --shard under mpirun; other
// commands refused with one line. Small images, few frames: seconds each.
// Skipped (with the reason) in a build with CLRASTER_MPI=OFF.
#include "support/animated_scene.hpp"
#include "support/cli_run.hpp"
#include "support/test_paths.hpp"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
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

std::map<int, int> lines_per_frame(const fs::path& jsonl) {
  std::map<int, int> count;
  for (const json& e : json_lines(jsonl))
    ++count[e["frame"].get<int>()];
  return count;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

// The pid of the process started with `marker` in its command line and
// OMPI_COMM_WORLD_RANK=`rank` in its environment; 0 when there is none.
pid_t rank_process(int rank, const std::string& marker) {
  const std::string wanted = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const fs::directory_entry& d : fs::directory_iterator("/proc")) {
    const std::string name = d.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const std::string cmdline = bytes_of(d.path() / "cmdline"), env = '\0' + bytes_of(d.path() / "environ");
    if (cmdline.find(marker) != std::string::npos && env.find('\0' + wanted + '\0') != std::string::npos)
      return pid_t(std::stoi(name));
  }
  return 0;
}

class SequenceMpi : public ::testing::Test {
protected:
  void SetUp() override {
#ifndef CLRASTER_MPIEXEC
    GTEST_SKIP() << "this build has MPI off (cmake -DCLRASTER_MPI=ON, with libopenmpi-dev and openmpi-bin)";
#else
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = scratch_dir(std::string("sequence-mpi/") + info->name());
    scene_ = dir_ / "anim.json";
    std::ofstream(scene_) << kAnimatedScene;
#endif
  }
  // clraster under mpirun with two ranks on this machine (as root in CI).
  std::string mpirun() const {
#ifdef CLRASTER_MPIEXEC
    return std::string(CLRASTER_MPIEXEC) + " --allow-run-as-root --oversubscribe -np 2 " + quoted(clraster_binary());
#else
    return "false";
#endif
  }
  std::string render(const std::string& out, const std::string& more) const {
    return " render " + quoted(scene_) + " -o " + quoted(dir_ / out) + " " + more;
  }
  fs::path dir_, scene_;
};

TEST_F(SequenceMpi, TwoRanksWriteTheFramesOfOneProcessAndOneManifest) {
  const std::string frames = "--frames 0:11 --width 96 --height 72";
  const CliRun mpi = shell(mpirun() + render("mpi/f-%04d.png", frames));
  ASSERT_EQ(mpi.status, 0) << mpi.output;
  ASSERT_EQ(clraster(render("one/f-%04d.png", frames)).status, 0);
  for (int f = 0; f <= 11; ++f) {
    const std::string name = "f-00" + std::string(f < 10 ? "0" : "") + std::to_string(f) + ".png";
    ASSERT_TRUE(fs::exists(dir_ / "mpi" / name)) << name;
    EXPECT_EQ(bytes_of(dir_ / "mpi" / name), bytes_of(dir_ / "one" / name)) << name;
  }
  std::set<std::string> jsonl;
  for (const fs::directory_entry& d : fs::directory_iterator(dir_ / "mpi"))
    if (d.path().extension() == ".jsonl")
      jsonl.insert(d.path().filename());
  EXPECT_EQ(jsonl, (std::set<std::string>{"claims.jsonl", "manifest.jsonl"}));
  const std::map<int, int> finished = lines_per_frame(dir_ / "mpi/manifest.jsonl");
  ASSERT_EQ(finished.size(), 12u);
  for (const auto& [frame, count] : finished)
    EXPECT_EQ(count, 1) << "frame " << frame;
  std::set<int> ranks;
  for (const json& c : json_lines(dir_ / "mpi/claims.jsonl")) {
    ranks.insert(c["rank"].get<int>());
    EXPECT_FALSE(c["host"].get<std::string>().empty());
    EXPECT_EQ(c["time"].get<std::string>().size(), std::string("2026-01-01T00:00:00.000Z").size());
  }
  // Both rendered: rank 1's first request waits for rank 0 before it starts.
  EXPECT_EQ(ranks, (std::set<int>{0, 1}));
  EXPECT_EQ(lines_per_frame(dir_ / "mpi/claims.jsonl"), finished);    // each frame handed out once
  EXPECT_EQ(occurrences(mpi.output, "12/12 done"), 1u) << mpi.output; // one progress, from rank 0
}

TEST_F(SequenceMpi, AKilledRankEndsTheJobAndResumeFinishesIt) {
  const std::string args = render("out/f-%04d.png", "--frames 0:199 --width 160 --height 120");
  const fs::path manifest = dir_ / "out/manifest.jsonl", claims = dir_ / "out/claims.jsonl";
  const pid_t job = ::fork();
  if (job == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + mpirun() + args + " >/dev/null 2>&1").c_str(), nullptr);
    ::_exit(127);
  }
  // Kill rank 1 once it renders and a few frames are finished.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  pid_t rank1 = 0;
  auto rank1_claimed = [&] {
    for (const json& c : json_lines(claims))
      if (c["rank"] == 1)
        return true;
    return false;
  };
  while ((json_lines(manifest).size() < 3 || !rank1_claimed() || !(rank1 = rank_process(1, dir_.string()))) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_NE(rank1, 0) << "rank 1 never started rendering";
  ASSERT_EQ(::kill(rank1, SIGKILL), 0);
  int status = 0;
  ::waitpid(job, &status, 0);
  ASSERT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the job ended well before the kill: make it longer";
  const std::map<int, int> before = lines_per_frame(manifest);
  ASSERT_LT(before.size(), 200u);
  std::vector<int> in_flight; // handed out, not finished
  for (const auto& [frame, count] : lines_per_frame(claims))
    if (!before.count(frame))
      in_flight.push_back(frame);

  const CliRun resumed = shell(mpirun() + args + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resume: " + std::to_string(before.size()) + " of 200 frames already finished"),
            std::string::npos)
      << resumed.output;
  if (!in_flight.empty()) {
    EXPECT_NE(resumed.output.find("frames handed out before were not finished: " + std::to_string(in_flight[0])),
              std::string::npos)
        << resumed.output;
  }
  const std::map<int, int> after = lines_per_frame(manifest);
  EXPECT_EQ(after.size(), 200u);
  for (const auto& [frame, count] : after)
    EXPECT_EQ(count, 1) << "frame " << frame << " rendered " << count << " times";
  // The frames in flight at the kill, rendered again, are those of one process.
  for (int f : {in_flight.empty() ? 199 : in_flight[0], 199}) {
    const std::string range = std::to_string(f) + ":" + std::to_string(f);
    ASSERT_EQ(clraster(render("one/f-%04d.png", "--frames " + range + " --width 160 --height 120")).status, 0);
    char name[32];
    std::snprintf(name, sizeof name, "f-%04d.png", f);
    EXPECT_EQ(bytes_of(dir_ / "out" / name), bytes_of(dir_ / "one" / name)) << name;
  }
}

TEST_F(SequenceMpi, AShardUnderMpirunHasItsOwnManifestAndClaimLog) {
  const std::string args = render("sh/f-%04d.png", "--frames 0:7 --shard 1/2");
  const CliRun first = shell(mpirun() + args);
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_EQ(lines_per_frame(dir_ / "sh/manifest-1-of-2.jsonl"), (std::map<int, int>{{1, 1}, {3, 1}, {5, 1}, {7, 1}}));
  EXPECT_EQ(lines_per_frame(dir_ / "sh/claims-1-of-2.jsonl").size(), 4u);
  const CliRun again = shell(mpirun() + args + " --resume");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("resume: 4 of 4 frames already finished"), std::string::npos) << again.output;
  EXPECT_EQ(json_lines(dir_ / "sh/manifest-1-of-2.jsonl").size(), 4u); // nothing rendered again
}

TEST_F(SequenceMpi, OtherCommandsUnderMpirunAreRefusedWithOneLine) {
  const CliRun r = shell(mpirun() + render("still.png", ""));
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(occurrences(r.output, "clraster: under mpirun only `render --frames` is spread over the ranks"), 1u)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "still.png"));
}

} // namespace
} // namespace clr::test
