// Every program the feature plan compiles, for every scene of scenes/ (and the
// bench scenes where ../shared has them), built from source with its plan's
// defines: the OpenCL compiler's log must hold no warning. PoCL prints
// "1 warning generated." to the user's terminal on a first run otherwise (a
// precedence warning in setup.cl did, unnoticed, until this test).
#include "render/feature_plan.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_load.hpp"
#include "support/cl_fixture.hpp"
#include "support/test_paths.hpp"

#include <algorithm>
#include <chrono>
#include <gtest/gtest.h>
#include <map>
#include <set>

namespace clr::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> plan_scenes() {
  std::vector<fs::path> out;
  for (const fs::path& dir :
       {source_dir() / "scenes", source_dir() / "scenes" / "lecture", shared_dir() / "bench-scenes"}) {
    if (!fs::is_directory(dir))
      continue;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().extension() == ".json")
        out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A define no other build has, so PoCL's own kernel cache cannot answer.
std::string build_log_nonce() {
  return "CLR_BUILD_LOG_CHECK=" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
}

// The program built from source; a test failure holding its log where the log has a warning.
void expect_no_warning(ProgramCache& from_source, const PlannedProgram& p, const fs::path& scene,
                       const std::string& nonce) {
  std::vector<std::string> defines = p.defines;
  defines.push_back(nonce);
  cl::Program& program = from_source.program(p.file, defines);
  std::string log = program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(cl_env().device.device());
  EXPECT_EQ(log.find("warning"), std::string::npos)
      << p.file << " at " << from_source.lanes() << " lanes for " << scene.filename() << " ("
      << ProgramCache::build_options(p.defines) << "):\n"
      << log;
}

TEST(BuildLog, EveryPlannedProgramBuildsWithoutWarnings) {
  ClEnv& env = cl_env();
  // No disk cache (a cached binary has no compiler log), and a nonce define.
  ProgramCache from_source(env.device, {});
  std::string nonce = build_log_nonce();
  std::set<std::pair<std::string, std::vector<std::string>>> seen;
  int scenes = 0;
  for (const fs::path& file : plan_scenes()) {
    Scene scene;
    try {
      scene = load_scene_file(file);
    } catch (const SceneError&) {
      continue; // a bench scene whose models are absent here
    }
    ++scenes;
    for (const PlannedProgram& p : make_feature_plan(scene).programs)
      if (seen.insert({p.file, p.defines}).second)
        expect_no_warning(from_source, p, file, nonce);
  }
  EXPECT_GT(scenes, 10);
  std::cout << seen.size() << " distinct programs from " << scenes << " scenes\n";
}

// At 8 lanes (--lanes 8) other code is compiled (row parts, 8-lane gathers and
// records): each kernel file once, with the most defines any scene plans for
// it (building every planned program twice would double this test's minutes).
TEST(BuildLog, EachKernelFileBuildsWithoutWarningsAtEightLanes) {
  ClEnv& env = cl_env();
  ProgramCache from_source(env.device, {}, {}, {}, 8);
  std::map<std::string, std::pair<PlannedProgram, fs::path>> richest;
  for (const fs::path& file : plan_scenes()) {
    Scene scene;
    try {
      scene = load_scene_file(file);
    } catch (const SceneError&) {
      continue;
    }
    for (const PlannedProgram& p : make_feature_plan(scene).programs) {
      std::string key = p.file + (p.variant.empty() ? "" : " [" + p.variant + "]");
      auto it = richest.find(key);
      if (it == richest.end() || it->second.first.defines.size() < p.defines.size())
        richest.insert_or_assign(key, std::make_pair(p, file));
    }
  }
  EXPECT_GE(richest.size(), 12u);
  std::string nonce = build_log_nonce();
  for (const auto& [key, program] : richest)
    expect_no_warning(from_source, program.first, program.second, nonce);
  std::cout << richest.size() << " kernel files and variants at 8 lanes\n";
}

} // namespace
} // namespace clr::test
