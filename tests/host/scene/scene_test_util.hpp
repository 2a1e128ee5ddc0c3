// Helpers for the scene-loading tests: scratch files, a minimal valid scene,
// and capturing the one-line SceneError message of a failing call.
#pragma once

#include "scene/scene_error.hpp"
#include "scene/scene_load.hpp"
#include "support/test_paths.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>

namespace clr::test {

inline std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

// A fresh scratch directory private to the running test (ctest runs tests in
// parallel processes, so a directory shared between tests would race).
inline std::filesystem::path test_scratch(const std::string& name = "") {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string id = std::string(info->test_suite_name()) + "." + info->name();
  std::replace(id.begin(), id.end(), '/', '_'); // parameterised names hold '/'
  id = "scene/" + id;
  return scratch_dir(name.empty() ? id : id + "/" + name);
}

// The message of the SceneError `fn` throws, or "<no error>" / "<other: ...>".
template <class Fn> std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const SceneError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("<other: ") + e.what() + ">";
  }
  return "<no error>";
}

// The smallest valid scene: format, image and camera.
inline nlohmann::json minimal_scene() {
  return nlohmann::json::parse(R"({
    "format": "clraster-scene/1",
    "image": { "width": 64, "height": 48 },
    "camera": { "eye": [0, 0, 5], "target": [0, 0, 0] }
  })");
}

inline Scene load_json(const nlohmann::json& doc, const std::filesystem::path& dir = {}) {
  return load_scene_json(doc, dir, "test.json");
}

// A unit right triangle in z = 0 plus a quad: small, valid OBJ text.
inline const char* small_obj() {
  return "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
}

} // namespace clr::test
