// Fault injection on the write path (image/atomic_file.cpp) through the real
// binary: a full disk (a small tmpfs, mounted when the test may, as CI's root
// may), failing system calls (the LD_PRELOAD shim write_fault_preload.c),
// a SIGKILL in the middle of a write, a lowered address-space limit, odd and
// forbidden output paths, and concurrent writers. `clraster compare --diff`
// writes the images here (it needs no OpenCL, so each case takes
// milliseconds); `clraster render` is run where its own writer is the point.
// Every case ends with the same three checks: a non-zero exit with one line
// naming the user's path and the OS reason, the old file byte for byte, and
// no temporary file left in the directory.
#include "faults/fault_support.hpp"
#include "image/image_write.hpp"

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <thread>

namespace clr::faults {
namespace {

// A directory holding two different noise images and an "old" output file.
struct Work {
  fs::path dir, a, b, out;
  std::string old_bytes;
};

Work make_work(const std::string& ext, int size = 200) {
  Work w;
  w.dir = scratch();
  w.a = w.dir / ("a" + ext);
  w.b = w.dir / ("b" + ext);
  write_noise_image(w.a, size, size, 1);
  write_noise_image(w.b, size, size, 2);
  w.out = w.dir / ("out" + ext);
  write_noise_image(w.out, 16, 16, 3);
  w.old_bytes = read_bytes(w.out);
  return w;
}

Outcome write_diff(const Work& w, const RunOptions& options = {}) {
  return clraster({"compare", w.a.string(), w.b.string(), "--no-flip", "--diff", w.out.string()}, options);
}

void expect_failed_cleanly(const Outcome& r, const Work& w, const std::string& reason) {
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_EQ(line_count(r.err), 1) << r.all();
  EXPECT_NE(r.err.find(w.out.string()), std::string::npos) << "names the user's path: " << r.err;
  EXPECT_EQ(r.err.find(".tmp-"), std::string::npos) << "never the temporary name: " << r.err;
  EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
  EXPECT_TRUE(read_bytes(w.out) == w.old_bytes) << "the old file is not byte for byte as it was";
  EXPECT_EQ(entries(w.dir), (std::vector<std::string>{"a" + w.out.extension().string(),
                                                      "b" + w.out.extension().string(), w.out.filename().string()}))
      << "a temporary file was left";
}

RunOptions with_fault(const Work& w, const std::string& mode) {
  RunOptions o;
  o.env = {{"LD_PRELOAD", preload_library()}, {"CLR_FAULT_DIR", w.dir.string()}, {"CLR_FAULT_MODE", mode}};
  return o;
}

class WriteFault : public ::testing::TestWithParam<std::string> {};

TEST_P(WriteFault, FailingCallsLoseNothing) {
  for (const auto& [mode, reason] :
       std::vector<std::pair<std::string, std::string>>{{"enospc-after:0", "No space left on device"},
                                                        {"enospc-after:1000", "No space left on device"},
                                                        {"eio-fsync", "Input/output error"},
                                                        {"eio-close", "Input/output error"},
                                                        {"exdev-rename", "Invalid cross-device link"}}) {
    SCOPED_TRACE(mode);
    const Work w = make_work(GetParam());
    expect_failed_cleanly(write_diff(w, with_fault(w, mode)), w, reason);
  }
}

TEST_P(WriteFault, ShortWritesStillWriteTheWholeFile) {
  const Work w = make_work(GetParam(), 64);
  const Outcome normal = write_diff(w);
  ASSERT_EQ(normal.exit_code, 0) << normal.all();
  const fs::path first = w.dir / ("first" + GetParam());
  fs::rename(w.out, first);
  const Outcome slow = write_diff(w, with_fault(w, "short-writes"));
  ASSERT_EQ(slow.exit_code, 0) << slow.all();
  // Pixels and length: an EXR's header holds its write time (capDate), so two
  // writes a second apart differ in a few bytes.
  EXPECT_EQ(fs::file_size(w.out), fs::file_size(first));
  EXPECT_EQ(read_image(w.out).pixels, read_image(first).pixels);
}

TEST_P(WriteFault, KilledMidWriteLeavesTheOldFileAndNoTemporary) {
  const Work w = make_work(GetParam());
  for (const char* mode : {"kill-after:0", "kill-after:1000"}) {
    const Outcome r = write_diff(w, with_fault(w, mode));
    EXPECT_EQ(r.signal, SIGKILL) << r.all();
    EXPECT_TRUE(read_bytes(w.out) == w.old_bytes);
    EXPECT_EQ(entries(w.dir).size(), 3u) << "a temporary file was left";
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, WriteFault, ::testing::Values(".png", ".exr"),
                         [](const auto& info) { return info.param.substr(1); });

// A real full disk: a 256 KiB tmpfs, filled to a few KiB. Needs the right to
// mount (CI runs as root); the shim above covers the same calls without it.
class TmpfsDisk {
public:
  explicit TmpfsDisk(const fs::path& at) : at_(at) {
    fs::create_directories(at);
    mounted_ = ::mount("tmpfs", at.c_str(), "tmpfs", 0, "size=256k") == 0;
  }
  ~TmpfsDisk() {
    if (mounted_)
      ::umount2(at_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }

private:
  fs::path at_;
  bool mounted_ = false;
};

TEST(FullDisk, RealTmpfsKeepsTheOldImageInEveryFormat) {
  const fs::path dir = scratch();
  TmpfsDisk disk(dir / "disk");
  if (!disk.mounted())
    GTEST_SKIP() << "cannot mount a tmpfs here (not root); WriteFault covers the same calls";
  for (const std::string ext : {".png", ".exr", ".tif"}) {
    SCOPED_TRACE(ext);
    const fs::path a = dir / ("a" + ext), b = dir / ("b" + ext), out = dir / "disk" / ("out" + ext);
    write_noise_image(a, 256, 256, 1); // a diff image of noise: ~100 KiB or more in every format
    write_noise_image(b, 256, 256, 2);
    write_noise_image(out, 8, 8, 3);
    const std::string old_bytes = read_bytes(out);
    write_bytes(dir / "disk" / "filler", std::string(200 * 1024, 'x'));
    const Outcome r =
        clraster({"compare", a.string(), b.string(), "--no-flip", "--diff-max", "1", "--diff", out.string()});
    EXPECT_EQ(r.exit_code, 1) << r.all();
    EXPECT_NE(r.err.find("cannot write " + out.string() + ": No space left on device"), std::string::npos) << r.err;
    EXPECT_TRUE(read_bytes(out) == old_bytes);
    EXPECT_EQ(entries(dir / "disk"), (std::vector<std::string>{"filler", "out" + ext}));
    fs::remove(dir / "disk" / "filler");
    fs::remove(out);
  }
}

TEST(FullDisk, RenderOutputOnAFullTmpfs) {
  const fs::path dir = scratch();
  TmpfsDisk disk(dir / "disk");
  if (!disk.mounted())
    GTEST_SKIP() << "cannot mount a tmpfs here (not root)";
  const fs::path scene = write_small_scene(dir), out = dir / "disk" / "out.exr";
  write_bytes(out, "old");
  write_bytes(dir / "disk" / "filler", std::string(250 * 1024, 'x'));
  const Outcome r = clraster({"render", scene.string(), "-o", out.string(), "--width", "200", "--height", "200"});
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_NE(r.err.find("cannot write " + out.string() + ": No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(read_bytes(out), "old");
  EXPECT_EQ(entries(dir / "disk"), (std::vector<std::string>{"filler", "out.exr"}));
}

// Under any address-space limit at which the program can start at all,
// compare either completes or fails with one line and exit 1: never a
// signal, never a partial diff image. The limits run from the lowest at
// which `clraster --version` starts to 768 MiB above it, so some fail.
TEST(OutOfMemory, LoweredAddressSpaceGivesACleanError) {
  const fs::path dir = scratch();
  write_noise_image(dir / "a.exr", 1500, 1500, 1);
  write_noise_image(dir / "b.exr", 1500, 1500, 2);
  long long start_mib = 128;
  for (; start_mib < 4096; start_mib += 64) {
    RunOptions o;
    o.address_space_limit = start_mib << 20;
    if (clraster({"--version"}, o).exit_code == 0)
      break;
  }
  int failed = 0, passed = 0;
  for (long long mib = start_mib; mib <= start_mib + 768; mib += 96) {
    SCOPED_TRACE(std::to_string(mib) + " MiB");
    RunOptions o;
    o.address_space_limit = mib << 20;
    const fs::path out = dir / ("diff-" + std::to_string(mib) + ".png");
    const Outcome r = clraster(
        {"compare", (dir / "a.exr").string(), (dir / "b.exr").string(), "--no-flip", "--diff", out.string()}, o);
    EXPECT_EQ(r.signal, 0) << r.all();
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.all();
    if (r.exit_code == 1) {
      ++failed;
      EXPECT_EQ(line_count(r.err), 1) << r.all();
      EXPECT_FALSE(fs::exists(out));
    } else {
      ++passed;
    }
  }
  EXPECT_GE(failed, 1) << "no limit was low enough to fail: the test tests nothing";
  EXPECT_GE(passed, 1) << "no limit was high enough to pass";
}

TEST(OddOutputPaths, RefusedWithTheirRealReason) {
  const Work w = make_work(".png", 32);
  auto refused = [&](const fs::path& out, const std::string& reason, const RunOptions& o = {}) {
    SCOPED_TRACE(out.string());
    const Outcome r = clraster({"compare", w.a.string(), w.b.string(), "--no-flip", "--diff", out.string()}, o);
    EXPECT_EQ(r.exit_code, 1) << r.all();
    EXPECT_EQ(line_count(r.err), 1) << r.all();
    EXPECT_NE(r.err.find("cannot write " + out.string() + ": " + reason), std::string::npos) << r.err;
  };
  fs::create_directory(w.dir / "dir.png");
  refused(w.dir / "dir.png", "it is a directory");
  ASSERT_EQ(::mkfifo((w.dir / "fifo.png").c_str(), 0644), 0);
  refused(w.dir / "fifo.png", "it is a FIFO"); // and does not block: the run has a timeout
  fs::create_symlink("/dev/full", w.dir / "full.png");
  refused(w.dir / "full.png", "it is a character device");
  fs::create_symlink("loop2.png", w.dir / "loop1.png");
  fs::create_symlink("loop1.png", w.dir / "loop2.png");
  refused(w.dir / "loop1.png", "Too many levels of symbolic links");
  refused(w.dir / "missing-dir" / "x.png", "No such file or directory");
  refused(w.dir / "a.png" / "x.png", "Not a directory");
  // Permission: a directory only root may write, tried as nobody (setpriv).
  RunOptions nobody;
  nobody.as_nobody = true;
  fs::create_directory(w.dir / "root-only");
  fs::permissions(w.dir / "root-only", fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                           fs::perms::others_read | fs::perms::others_exec);
  if (::geteuid() == 0)
    refused(w.dir / "root-only" / "x.png", "Permission denied", nobody);
  // A symlink to a regular file: the file is replaced, the link stays a link.
  fs::create_symlink("out.png", w.dir / "link.png");
  const Outcome r =
      clraster({"compare", w.a.string(), w.b.string(), "--no-flip", "--diff", (w.dir / "link.png").string()});
  EXPECT_EQ(r.exit_code, 0) << r.all();
  EXPECT_TRUE(fs::is_symlink(w.dir / "link.png"));
  EXPECT_TRUE(read_bytes(w.out) != w.old_bytes);
  EXPECT_EQ(read_image(w.out).width, 32);
}

TEST(OddOutputPaths, NeverOverAnInputOfTheCommand) {
  const fs::path dir = scratch();
  // Scene and mesh named like images, so only the input check can refuse them.
  write_bytes(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  fs::create_symlink("tri.obj", dir / "mesh.png");
  write_bytes(dir / "scene.png", R"({"format": "clraster-scene/1", "image": {"width": 8, "height": 8},
    "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]}, "objects": [{"mesh": "tri.obj"}]})");
  fs::create_hard_link(dir / "scene.png", dir / "hardlink.png");
  const std::string scene_bytes = read_bytes(dir / "scene.png"), mesh_bytes = read_bytes(dir / "tri.obj");
  for (const char* command : {"render", "reference"})
    for (const char* out : {"scene.png", "./scene.png", "hardlink.png", "mesh.png"}) {
      SCOPED_TRACE(std::string(command) + " -o " + out);
      const Outcome r = clraster({command, (dir / "scene.png").string(), "-o", (dir / out).string()});
      EXPECT_EQ(r.exit_code, 1) << r.all();
      EXPECT_NE(r.err.find("a file this command reads"), std::string::npos) << r.err;
    }
  write_noise_image(dir / "a.png", 8, 8, 1);
  const Outcome r = clraster(
      {"compare", (dir / "a.png").string(), (dir / "a.png").string(), "--no-flip", "--diff", (dir / "a.png").string()});
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_TRUE(read_bytes(dir / "scene.png") == scene_bytes);
  EXPECT_TRUE(read_bytes(dir / "tri.obj") == mesh_bytes);
}

TEST(OddInputPaths, FifoDirectoryAndNonImageFailAtOnce) {
  const Work w = make_work(".png", 16);
  ASSERT_EQ(::mkfifo((w.dir / "fifo.png").c_str(), 0644), 0);
  fs::create_directory(w.dir / "dir.png");
  write_bytes(w.dir / "text.png", "this is not an image\n");
  for (const char* name : {"fifo.png", "dir.png", "text.png", "missing.png"}) {
    SCOPED_TRACE(name);
    RunOptions o;
    o.timeout_s = 20;
    const Outcome r = clraster({"compare", (w.dir / name).string(), w.a.string(), "--no-flip"}, o);
    EXPECT_EQ(r.exit_code, 1) << r.all();
    EXPECT_EQ(line_count(r.err), 1) << r.all();
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
  }
}

// Writers racing on one path always leave one complete image, and no temporary.
TEST(ConcurrentWriters, OnePathAlwaysHoldsOneCompleteImage) {
  const fs::path dir = scratch();
  const fs::path out = dir / "out.png";
  for (int i = 0; i < 6; ++i) { // processes
    write_noise_image(dir / ("in" + std::to_string(i) + ".png"), 40 + 10 * i, 30, unsigned(i));
  }
  std::vector<std::thread> threads;
  std::vector<Outcome> runs(6);
  for (int i = 0; i < 6; ++i)
    threads.emplace_back([&, i] {
      const std::string in = (dir / ("in" + std::to_string(i) + ".png")).string();
      runs[std::size_t(i)] = clraster({"compare", in, in, "--no-flip", "--diff", out.string()});
    });
  for (int round = 0; round < 20; ++round) { // and threads of this process, at the same time
    std::vector<std::thread> writers;
    for (int t = 0; t < 4; ++t)
      writers.emplace_back([&, t] { write_image(out, make_float_image(8 + t, 8, 3, 0.5f)); });
    for (std::thread& t : writers)
      t.join();
  }
  for (std::thread& t : threads)
    t.join();
  for (const Outcome& r : runs)
    EXPECT_EQ(r.exit_code, 0) << r.all();
  const FloatImage final_image = read_image(out);
  EXPECT_TRUE(final_image.height == 30 || final_image.height == 8) << final_image.height;
  EXPECT_EQ(final_image.pixels.size(), final_image.pixel_count() * 3);
  EXPECT_EQ(entries(dir).size(), 7u) << "six inputs and the output, no temporary file";
}

} // namespace
} // namespace clr::faults
