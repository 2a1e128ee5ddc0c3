// libFuzzer target: the scene parser and the OBJ/MTL loader (host/scene/*.cpp
// only, no OpenCL). Input: tests/fuzz/fuzz_input.hpp. Every input must either
// load or fail with a clr::SceneError (or another std::exception) carrying a
// one-line message; a crash, a hang, a sanitizer report, a non-std exception or
// a multi-line message is a bug.
//
//   cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
//         -DCLRASTER_FUZZ=ON -DCLRASTER_BUILD_TESTS=OFF -DCLRASTER_BUILD_BENCH=OFF
//   ninja -C build/fuzz fuzz_scene
//   python3 tests/fuzz/make_corpus.py . build/fuzz/seed
//   build/fuzz/fuzz_scene -max_total_time=300 -timeout=30 -rss_limit_mb=4096 \
//         -dict=tests/fuzz/scene.dict build/fuzz/corpus build/fuzz/seed tests/fuzz/regressions
// (tests/ci/fuzz.sh does all of this; ctest runs it as ci.fuzz_scene_60s.)
#include "fuzz_input.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_load.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace {

const std::filesystem::path& work_dir() {
  static const std::filesystem::path dir = [] {
    std::string templ = (std::filesystem::temp_directory_path() / "clraster-fuzz-XXXXXX").string();
    if (!mkdtemp(templ.data())) {
      std::perror("mkdtemp");
      std::abort();
    }
    return std::filesystem::path(templ);
  }();
  return dir;
}

void check_message(const char* kind, const std::string& msg) {
  if (msg.empty() || msg.find('\n') != std::string::npos) {
    std::fprintf(stderr, "%s with a message that is not one line: [%s]\n", kind, msg.c_str());
    std::abort();
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  std::filesystem::path scene = clr::fuzz::write_fuzz_files(work_dir(), input);
  try {
    clr::Scene s = clr::load_scene_file(scene);
    (void)s;
  } catch (const clr::SceneError& e) {
    check_message("SceneError", e.what());
  } catch (const std::exception& e) {
    check_message("std::exception", e.what());
  } catch (...) {
    std::fprintf(stderr, "non-std exception\n");
    std::abort();
  }
  return 0;
}
