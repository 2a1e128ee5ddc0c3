// The on-disk program cache (host/cl/program_cache.cpp): a second run of the
// same scene loads every program from disk, a changed option (a different
// -D variant) builds that program again, a changed kernel source builds
// again, and a corrupt, truncated or foreign file in the cache is rebuilt and
// replaced instead of being trusted.
//
// Why a source change invalidates: the cache file is named by
// FNV-1a(device description, FNV-1a(build options, FNV-1a(expanded source))),
// where the expanded source is the program's file with every #include
// replaced by the included file's text (cl/kernel_sources.cpp). So editing
// any .cl or .clh a program includes changes its file name; the old binary is
// never opened again. The tests below check both halves of that argument:
// the expansion really contains every included file's text, and a changed
// embedded source (the embedded table patched for the duration of one test)
// makes a fresh ProgramCache build instead of loading.
//
// The CLI tests run `clraster render --stats` as a subprocess with
// CLRASTER_CACHE_DIR pointing at a private scratch directory.
#include "cl/device.hpp"
#include "cl/kernel_sources.hpp"
#include "cl/program_cache.hpp"
#include "support/test_paths.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <regex>
#include <sstream>
#include <sys/wait.h>

namespace clr::test {
namespace {

namespace fs = std::filesystem;

fs::path private_scratch(const std::string& name) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return scratch_dir("program_cache/" + std::string(info->name()) + "/" + name);
}

std::vector<fs::path> cache_files(const fs::path& dir) {
  std::vector<fs::path> out;
  if (fs::exists(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".bin")
        out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---- the CLI ------------------------------------------------------------

struct ProgramLine {
  std::string label, how; // "shade.cl [CLR_HAS_POINT ...]", "built" | "disk-hit" | "shared-hit"
};

struct CliRun {
  int status = -1;
  std::string output;
  int built = -1, from_disk = -1;
  std::vector<ProgramLine> programs;
  int count(const std::string& how) const {
    return int(std::count_if(programs.begin(), programs.end(), [&](const ProgramLine& p) { return p.how == how; }));
  }
};

// The scene of the CLI tests: small, a specular Phong sphere on a floor under
// one point light (so render.reflection=blinn-phong changes two programs).
fs::path write_scene(const fs::path& dir) {
  fs::path path = dir / "cache-scene.json";
  write_bytes(path, R"({
  "format": "clraster-scene/1",
  "image": { "width": 48, "height": 32 },
  "camera": { "eye": [0, 1.5, 4], "target": [0, 0.5, 0] },
  "materials": { "shiny": { "kd": [0.7, 0.3, 0.2], "ks": 0.5, "ns": 30 } },
  "lights": [ { "type": "ambient", "color": 0.1 },
              { "type": "point", "position": [2, 3, 2], "intensity": 10 } ],
  "objects": [ { "primitive": "plane", "size": [4, 4] },
               { "primitive": "sphere", "radius": 0.5, "material": "shiny",
                 "transform": { "translate": [0, 0.5, 0] } } ],
  "render": { "transparency": { "method": "none" } }
})");
  return path;
}

// Runs a shell command line, output and errors together, and parses a
// render's --stats program lines.
CliRun run_cli(const std::string& cmd) {
  CliRun r;
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe)
    return r;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe))
    r.output.append(buf, n);
  int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::smatch m;
  if (std::regex_search(r.output, m, std::regex(R"(compile: [0-9.]+ ms \((\d+) built, (\d+) from disk cache)"))) {
    r.built = std::stoi(m[1]);
    r.from_disk = std::stoi(m[2]);
  }
  std::istringstream lines(r.output);
  std::string line;
  std::regex program(R"(^  program (.*) (built|disk-hit|shared-hit) \d+ ms$)");
  while (std::getline(lines, line))
    if (std::regex_match(line, m, program))
      r.programs.push_back({m[1], m[2]});
  return r;
}

// `env` precedes the command: by default no shared cache, so that what a test
// counts does not depend on what `clraster warm` left on this machine.
CliRun run_render(const std::string& cache_env, const fs::path& scene, const fs::path& out,
                  const std::string& extra = "", const std::string& env = "CLRASTER_SHARED_CACHE_DIR=off") {
  return run_cli(env + " CLRASTER_CACHE_DIR='" + cache_env + "' '" + clraster_binary().string() + "' render '" +
                 scene.string() + "' -o '" + out.string() + "' --stats " + extra);
}

TEST(ProgramCache, SecondCliRunLoadsEveryProgramFromDisk) {
  fs::path dir = private_scratch("work"), cache = dir / "cache";
  fs::path scene = write_scene(dir), out = dir / "out.png";

  CliRun first = run_render(cache.string(), scene, out);
  ASSERT_EQ(first.status, 0) << first.output;
  ASSERT_GE(first.programs.size(), 7u) << first.output;
  int n = int(first.programs.size());
  EXPECT_EQ(first.built, n) << first.output;
  EXPECT_EQ(first.from_disk, 0) << first.output;
  EXPECT_EQ(first.count("built"), n);
  EXPECT_EQ(int(cache_files(cache).size()), n) << "one binary per distinct program";

  CliRun second = run_render(cache.string(), scene, out);
  ASSERT_EQ(second.status, 0) << second.output;
  EXPECT_EQ(second.built, 0) << second.output;
  EXPECT_EQ(second.from_disk, n) << second.output;
  EXPECT_EQ(second.count("disk-hit"), n) << second.output;
  EXPECT_EQ(int(cache_files(cache).size()), n);
  for (int i = 0; i < n; ++i)
    EXPECT_EQ(second.programs[std::size_t(i)].label, first.programs[std::size_t(i)].label);
}

TEST(ProgramCache, ChangedOptionRebuildsExactlyTheProgramsWhoseDefinesChanged) {
  fs::path dir = private_scratch("work"), cache = dir / "cache";
  fs::path scene = write_scene(dir), out = dir / "out.png";
  CliRun phong = run_render(cache.string(), scene, out);
  ASSERT_EQ(phong.status, 0) << phong.output;
  std::size_t files = cache_files(cache).size();

  // Blinn-Phong adds CLR_BLINN to the programs that evaluate the equation.
  CliRun blinn = run_render(cache.string(), scene, out, "--set render.reflection=blinn-phong");
  ASSERT_EQ(blinn.status, 0) << blinn.output;
  ASSERT_EQ(blinn.programs.size(), phong.programs.size()) << blinn.output;
  int changed = 0;
  for (const ProgramLine& p : blinn.programs) {
    bool has_blinn = p.label.find("CLR_BLINN") != std::string::npos;
    changed += has_blinn;
    EXPECT_EQ(p.how, has_blinn ? "built" : "disk-hit") << p.label;
  }
  EXPECT_GE(changed, 1) << blinn.output; // shade.cl (and today vertex.cl)
  EXPECT_EQ(blinn.built, changed);
  EXPECT_TRUE(std::any_of(blinn.programs.begin(), blinn.programs.end(), [](const ProgramLine& p) {
    return p.label.rfind("shade.cl [", 0) == 0 && p.label.find("CLR_BLINN") != std::string::npos;
  })) << blinn.output;
  EXPECT_EQ(cache_files(cache).size(), files + std::size_t(changed)) << "the Phong binaries stay";

  // Both variants are now cached.
  CliRun again = run_render(cache.string(), scene, out, "--set render.reflection=blinn-phong");
  EXPECT_EQ(again.built, 0) << again.output;
  CliRun back = run_render(cache.string(), scene, out);
  EXPECT_EQ(back.built, 0) << back.output;
}

TEST(ProgramCache, CorruptOrTruncatedCacheFilesAreRebuiltAndReplaced) {
  fs::path dir = private_scratch("work"), cache = dir / "cache";
  fs::path scene = write_scene(dir), out = dir / "out.png";
  CliRun first = run_render(cache.string(), scene, out);
  ASSERT_EQ(first.status, 0) << first.output;
  std::vector<fs::path> files = cache_files(cache);
  ASSERT_EQ(files.size(), first.programs.size());
  std::string good = read_bytes(files[0]);
  for (std::size_t i = 0; i < files.size(); ++i)
    write_bytes(files[i], i % 2 ? std::string() : std::string("not an OpenCL binary\n", 21));

  CliRun rebuilt = run_render(cache.string(), scene, out);
  ASSERT_EQ(rebuilt.status, 0) << rebuilt.output;
  EXPECT_EQ(rebuilt.count("built"), int(files.size())) << rebuilt.output;
  EXPECT_EQ(rebuilt.from_disk, 0) << rebuilt.output;
  for (const fs::path& f : files)
    EXPECT_GT(fs::file_size(f), 100u) << f << " was not replaced";
  CliRun after = run_render(cache.string(), scene, out);
  EXPECT_EQ(after.count("disk-hit"), int(files.size())) << after.output;
}

TEST(ProgramCache, CacheOffAndNoCacheNeverTouchTheDisk) {
  fs::path dir = private_scratch("work"), cache = dir / "cache";
  fs::path scene = write_scene(dir), out = dir / "out.png";
  CliRun no_cache = run_render(cache.string(), scene, out, "--no-cache");
  ASSERT_EQ(no_cache.status, 0) << no_cache.output;
  EXPECT_EQ(no_cache.from_disk, 0);
  EXPECT_TRUE(cache_files(cache).empty());
  CliRun off = run_render("off", scene, out);
  ASSERT_EQ(off.status, 0) << off.output;
  EXPECT_EQ(off.from_disk, 0);
  EXPECT_EQ(off.count("built"), int(off.programs.size()));
  EXPECT_FALSE(fs::exists(fs::current_path() / "off")) << "'off' is not a directory name";
}

// `clraster warm` fills a cache that another user's first render reads (its
// own cache empty, PoCL's too): every program comes from the shared cache, and
// nothing is compiled, not even PoCL's per-work-group-size kernels, because
// the binaries are written after the first frame and carry them. With
// POCL_DEBUG=timing PoCL logs "llvm_workgroup_ir_func_gen" for each such
// compile; the warm run's log has it, the new user's must not.
TEST(ProgramCache, WarmFillsTheSharedCacheSoANewUserCompilesNothing) {
  fs::path dir = private_scratch("work"), shared = dir / "shared", user = dir / "user";
  fs::path scene = write_scene(dir), out = dir / "out.png", plain = dir / "plain.png";
  const std::string work_group_compile = "llvm_workgroup_ir_func_gen";
  CliRun warm =
      run_cli("CLRASTER_CACHE_DIR='" + (dir / "warm-user").string() + "' POCL_DEBUG=timing '" +
              clraster_binary().string() + "' warm --cache-dir '" + shared.string() + "' '" + scene.string() + "'");
  ASSERT_EQ(warm.status, 0) << warm.output;
  ASSERT_NE(warm.output.find("warm: " + scene.string() + ": "), std::string::npos) << warm.output;
  const bool pocl = warm.output.find("POCL") != std::string::npos;
  if (pocl) {
    EXPECT_NE(warm.output.find(work_group_compile), std::string::npos) << "the marker is PoCL's";
  }
  ASSERT_GE(cache_files(shared).size(), 7u);

  CliRun first = run_render(user.string(), scene, out, "",
                            "CLRASTER_SHARED_CACHE_DIR='" + shared.string() + "' POCL_DEBUG=timing");
  ASSERT_EQ(first.status, 0) << first.output;
  ASSERT_GE(first.programs.size(), 7u) << first.output;
  EXPECT_EQ(first.count("shared-hit"), int(first.programs.size())) << first.output;
  EXPECT_EQ(first.built, 0);
  if (pocl) {
    EXPECT_EQ(first.output.find(work_group_compile), std::string::npos) << "a kernel was compiled in the first frame";
  }
  EXPECT_TRUE(cache_files(user).empty()) << "the shared binaries are not copied";

  // A shared cache that is not there is no error: the programs are built,
  // and they render the image the shared binaries rendered.
  CliRun missing = run_render((dir / "user2").string(), scene, plain, "",
                              "CLRASTER_SHARED_CACHE_DIR='" + (dir / "none").string() + "'");
  ASSERT_EQ(missing.status, 0) << missing.output;
  EXPECT_EQ(missing.count("built"), int(missing.programs.size())) << missing.output;
  EXPECT_EQ(read_bytes(out), read_bytes(plain));
}

// ---- ProgramCache directly ----------------------------------------------

ClDevice& device() {
  static ClDevice d("");
  return d;
}

// Replaces one embedded kernel source for the lifetime of the guard. The
// table is `static const` but its elements live in the vector's own heap
// storage (not const objects), so this is a well-defined test-only patch.
class PatchedSource {
public:
  PatchedSource(const std::string& file, const std::string& appended) {
    for (const EmbeddedFile& f : embedded_kernel_files())
      if (f.name == file)
        file_ = const_cast<EmbeddedFile*>(&f);
    if (file_) {
      saved_ = file_->text;
      file_->text += appended;
    }
  }
  ~PatchedSource() {
    if (file_)
      file_->text = saved_;
  }
  bool ok() const { return file_ != nullptr; }
  PatchedSource(const PatchedSource&) = delete;
  PatchedSource& operator=(const PatchedSource&) = delete;

private:
  EmbeddedFile* file_ = nullptr;
  std::string saved_;
};

TEST(ProgramCache, ChangedKernelSourceBuildsAgainAndTheOriginalStaysCached) {
  fs::path dir = private_scratch("cache");
  {
    ProgramCache c(device(), dir);
    c.program("clear.cl", {});
    c.save_pending_binaries(); // what the renderer does after a frame
    EXPECT_EQ(c.stats().built_from_source, 1);
  }
  ASSERT_EQ(cache_files(dir).size(), 1u);
  {
    ProgramCache c(device(), dir);
    c.program("clear.cl", {});
    EXPECT_EQ(c.stats().loaded_from_disk, 1) << "unchanged source: loaded";
  }
  {
    PatchedSource patch("clear.cl", "\n/* edited: a comment changes nothing but the text */\n");
    ASSERT_TRUE(patch.ok());
    ProgramCache c(device(), dir);
    c.kernel("clear.cl", {}, "clear_u32");
    c.save_pending_binaries();
    EXPECT_EQ(c.stats().built_from_source, 1) << "changed source: built, not loaded";
    EXPECT_EQ(c.stats().loaded_from_disk, 0);
  }
  EXPECT_EQ(cache_files(dir).size(), 2u) << "a new file for the new source";
  {
    ProgramCache c(device(), dir);
    c.program("clear.cl", {});
    EXPECT_EQ(c.stats().loaded_from_disk, 1) << "the original source's binary is still there";
  }
}

TEST(ProgramCache, ChangedIncludedHeaderChangesTheKeyOfEveryIncluder) {
  // raster.cl includes lib/depth.clh (a cheap program to build twice).
  fs::path dir = private_scratch("cache");
  {
    ProgramCache c(device(), dir);
    c.program("raster.cl", {});
    c.save_pending_binaries();
  }
  std::size_t before = cache_files(dir).size();
  std::string expanded = expand_kernel_source("raster.cl");
  std::smatch m;
  std::string header;
  if (std::regex_search(expanded, m, std::regex("#line 1 \"(lib/[^\"]+)\"")))
    header = m[1];
  if (header.empty())
    GTEST_SKIP() << "raster.cl includes no lib/ header";
  PatchedSource patch(header, "\n/* edited header */\n");
  ASSERT_TRUE(patch.ok());
  ProgramCache c(device(), dir);
  c.program("raster.cl", {});
  c.save_pending_binaries(); // what the renderer does after a frame
  EXPECT_EQ(c.stats().built_from_source, 1) << header << " changed: raster.cl built again";
  EXPECT_EQ(cache_files(dir).size(), before + 1);
}

TEST(ProgramCache, ExpandedSourceContainsEveryIncludedFile) {
  std::regex include(R"re(^\s*#include\s+"([^"]+)")re");
  for (const EmbeddedFile& f : embedded_kernel_files()) {
    if (f.name.size() < 3 || f.name.substr(f.name.size() - 3) != ".cl")
      continue;
    std::string expanded = expand_kernel_source(f.name);
    std::istringstream lines(f.text);
    std::string line;
    while (std::getline(lines, line)) {
      std::smatch m;
      if (!std::regex_search(line, m, include))
        continue;
      std::string header = m[1];
      EXPECT_NE(expanded.find("#line 1 \"" + header + "\""), std::string::npos) << f.name << " -> " << header;
      // Every line of the header that is not itself an #include is in the text that is hashed.
      for (const EmbeddedFile& h : embedded_kernel_files()) {
        if (h.name != header)
          continue;
        std::istringstream hl(h.text);
        std::string l;
        while (std::getline(hl, l))
          if (!std::regex_search(l, include)) {
            EXPECT_NE(expanded.find(l + "\n"), std::string::npos) << f.name << " lacks a line of " << header;
          }
      }
    }
  }
}

TEST(ProgramCache, DefinesArePartOfTheKey) {
  fs::path dir = private_scratch("cache");
  ProgramCache c(device(), dir);
  c.program("clear.cl", {});
  c.program("clear.cl", {"CLR_TEST_UNUSED_DEFINE=1"}); // changes no code, still another program
  c.program("clear.cl", {});                           // same options: reused in memory
  c.save_pending_binaries();
  EXPECT_EQ(c.stats().built_from_source + c.stats().loaded_from_disk, 2);
  EXPECT_EQ(c.stats().reused_in_memory, 1);
  EXPECT_EQ(cache_files(dir).size(), 2u);
  EXPECT_EQ(ProgramCache::build_options({"A", "B=2"}), "-cl-std=CL1.2 -DA -DB=2");
}

// Each cache file's header names its program's key: a file holding ANOTHER
// program's valid binary (tampering, or a hash collision) is rebuilt, never
// run. Without the header check this fails with CL_INVALID_KERNEL_NAME; a
// swapped variant with the same kernel names would silently run wrong code.
TEST(ProgramCache, ForeignBinaryUnderAProgramsNameIsNotTrusted) {
  // Two programs' binaries, then each file holds the other's: a stale or
  // foreign binary (kernel names missing) must not be used.
  fs::path dir = private_scratch("cache");
  {
    ProgramCache c(device(), dir);
    c.program("clear.cl", {});
    c.program("output.cl", {});
    c.save_pending_binaries();
  }
  std::vector<fs::path> files = cache_files(dir);
  ASSERT_EQ(files.size(), 2u);
  std::string a = read_bytes(files[0]), b = read_bytes(files[1]);
  write_bytes(files[0], b);
  write_bytes(files[1], a);
  ProgramCache c(device(), dir);
  EXPECT_NO_THROW(c.kernel("clear.cl", {}, "clear_u32"));
  EXPECT_NO_THROW(c.kernel("output.cl", {}, "output_rgb8"));
  EXPECT_EQ(c.stats().loaded_from_disk, 0);
  EXPECT_EQ(c.stats().built_from_source, 2);
}

} // namespace
} // namespace clr::test
