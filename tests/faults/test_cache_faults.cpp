// Fault injection on the two compiler caches a render uses: ours (program
// binaries, cl/program_cache.cpp) and PoCL's own (its kernel cache under
// CLRASTER_CACHE_DIR/pocl, which clraster owns). Every kind of file in each
// is truncated and garbled; the render must succeed with the same image and
// the cache must be repaired, with no file deleted by hand. A cache directory
// that cannot be used costs one warning and a render without caching.
//
// One cold render fills a cache (the suite's one slow step, ~20 s); every
// case then works on a copy of it.
#include "faults/fault_support.hpp"
#include "image/image_write.hpp"

#include "support/test_paths.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <random>
#include <sys/file.h>
#include <unistd.h>

namespace clr::faults {
namespace {

struct GoodCache {
  fs::path dir, scene, image;
};

RunOptions cache_env(const fs::path& cache) {
  RunOptions o;
  o.env = {{"CLRASTER_CACHE_DIR", cache.string()}, {"CLRASTER_SHARED_CACHE_DIR", "off"}};
  o.timeout_s = 300;
  return o;
}

// The good cache of the clraster binary under test, filled by the first test
// process that needs it and reused by the rest: ctest runs every case in a
// process of its own, two at a time, so the suite directory is keyed by the
// binary (a rebuilt clraster fills a new one) and filled under a file lock.
fs::path suite_dir() {
  const fs::path binary = test::clraster_binary();
  const auto stamp = fs::last_write_time(binary).time_since_epoch().count();
  return fs::path(CLRASTER_TEST_OUT) / "faults" /
         ("cache-suite-" + std::to_string(fs::file_size(binary)) + "-" + std::to_string(stamp));
}

class FileLock {
public:
  explicit FileLock(const fs::path& file) : fd_(::open(file.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644)) {
    if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0)
      throw std::runtime_error("cannot lock " + file.string() + ": " + std::strerror(errno));
  }
  ~FileLock() { ::close(fd_); } // closing releases the lock
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

private:
  int fd_;
};

const GoodCache& good_cache() {
  static const GoodCache cache = [] {
    const fs::path dir = suite_dir();
    fs::create_directories(dir.parent_path());
    FileLock lock(dir.parent_path() / "cache-suite.lock");
    GoodCache c{dir / "good", dir / "scene.json", dir / "good.exr"};
    if (fs::exists(dir / "complete"))
      return c;
    fs::remove_all(dir);
    fs::create_directories(dir);
    write_small_scene(dir);
    const Outcome r = clraster({"render", c.scene.string(), "-o", c.image.string()}, cache_env(c.dir));
    if (r.exit_code != 0)
      ADD_FAILURE() << r.all();
    else
      write_bytes(dir / "complete", "");
    return c;
  }();
  return cache;
}

std::vector<fs::path> files_named(const fs::path& dir, const std::string& suffix) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.size() >= suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void truncate_file(const fs::path& f) {
  write_bytes(f, read_bytes(f).substr(0, std::size_t(fs::file_size(f) / 3)));
}

void garble_file(const fs::path& f) {
  std::string bytes = read_bytes(f);
  std::mt19937 random(7);
  for (std::size_t i = bytes.size() / 4; i < bytes.size() / 4 + 256 && i < bytes.size(); ++i)
    bytes[i] = char(random());
  write_bytes(f, bytes);
}

void garble_header(const fs::path& f) {
  std::string bytes = read_bytes(f);
  for (std::size_t i = 0; i < 16 && i < bytes.size(); ++i)
    bytes[i] = char(0xA5 ^ i);
  write_bytes(f, bytes);
}

// A copy of the good cache with `damage` done to the first (or every) file
// whose name ends in `suffix`; the render must give the good image.
void expect_repaired(const std::string& suffix, void (*damage)(const fs::path&), bool every = false) {
  const GoodCache& good = good_cache();
  const fs::path work = scratch(), cache = work / "cache";
  fs::copy(good.dir, cache, fs::copy_options::recursive);
  std::vector<fs::path> victims = files_named(cache, suffix);
  ASSERT_FALSE(victims.empty()) << "no " << suffix << " file in the cache";
  if (!every)
    victims.resize(1);
  for (const fs::path& f : victims)
    damage(f);
  const fs::path out = work / "out.exr";
  const Outcome r = clraster({"render", good.scene.string(), "-o", out.string()}, cache_env(cache));
  ASSERT_EQ(r.exit_code, 0) << r.all();
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(read_image(out).pixels, read_image(good.image).pixels) << "not the same image";
  // Repaired: a second render uses the cache and gives the image again.
  const Outcome again = clraster({"render", good.scene.string(), "-o", out.string(), "--stats"}, cache_env(cache));
  ASSERT_EQ(again.exit_code, 0) << again.all();
  EXPECT_NE(again.out.find("(0 built"), std::string::npos) << again.out;
  EXPECT_EQ(read_image(out).pixels, read_image(good.image).pixels);
}

TEST(CorruptCache, OurProgramBinaryTruncated) {
  expect_repaired(".bin", truncate_file, true);
}
TEST(CorruptCache, OurProgramBinaryGarbled) {
  expect_repaired(".bin", garble_file, true);
}
TEST(CorruptCache, OurProgramBinaryEmpty) {
  expect_repaired(".bin", [](const fs::path& f) { write_bytes(f, ""); });
}
TEST(CorruptCache, PoclKernelObjectTruncated) {
  expect_repaired(".so", truncate_file);
}
TEST(CorruptCache, PoclKernelObjectGarbled) {
  expect_repaired(".so", garble_file);
}
TEST(CorruptCache, PoclKernelObjectHeaderGarbled) {
  expect_repaired(".so", garble_header);
}
TEST(CorruptCache, PoclBitcodeTruncated) {
  expect_repaired("program.bc", truncate_file);
}
TEST(CorruptCache, PoclBitcodeGarbled) {
  expect_repaired("program.bc", garble_file);
}
TEST(CorruptCache, PoclSealGarbled) {
  expect_repaired("pocl.seal", garble_file);
}

TEST(CorruptCache, PoclFileChangedWithoutASealIsCheckedByItsStructure) {
  // No seal: every file is new to the check, and only its structure can tell.
  expect_repaired("pocl.seal", [](const fs::path& seal) {
    fs::remove(seal);
    truncate_file(files_named(seal.parent_path() / "pocl", ".so").front());
  });
}

TEST(UnusableCacheDir, OneWarningAndARenderWithoutCaching) {
  const GoodCache& good = good_cache();
  const fs::path work = scratch();
  write_bytes(work / "a-file", "not a directory");
  for (const fs::path& cache : {work / "a-file" / "cache"}) {
    SCOPED_TRACE(cache.string());
    const fs::path out = work / "out.exr";
    const Outcome r = clraster({"render", good.scene.string(), "-o", out.string()}, cache_env(cache));
    ASSERT_EQ(r.exit_code, 0) << r.all();
    EXPECT_EQ(line_count(r.err), 1) << "one warning: " << r.err;
    EXPECT_NE(r.err.find("warning: cache directory " + cache.string() + " cannot be used"), std::string::npos) << r.err;
    EXPECT_EQ(read_image(out).pixels, read_image(good.image).pixels);
  }
}

} // namespace
} // namespace clr::faults
