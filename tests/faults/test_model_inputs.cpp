// Odd and unreadable paths among the files of a glTF or PLY model (the model
// itself and the buffers a .gltf names), read through assimp: each goes
// through the same reader as OBJ meshes (read_input_bytes), so a FIFO, a
// device, a directory or a file over the mesh cap is refused at once with
// the reader's one-line reason, never waited on, never read without end.
#include "scene/mesh_load.hpp"
#include "scene/scene_error.hpp"
#include "support/model_files.hpp"
#include "support/test_paths.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <future>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

namespace clr {
namespace {

namespace fs = std::filesystem;
using ::testing::EndsWith;
using ::testing::HasSubstr;

fs::path scratch() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return test::scratch_dir(std::string("faults/") + info->test_suite_name() + "." + info->name());
}

// The one-line message of loading `file` as a mesh, or "<no error>"; a load
// still running after 10 s ends the binary (blocked on a FIFO, or reading a
// device without end).
std::string load_error(const fs::path& file, const ReadLimits& limits = {}) {
  auto result = std::async(std::launch::async, [file, limits] {
    try {
      load_mesh(file, file.generic_string(), limits);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  });
  if (result.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    std::fprintf(stderr, "FAILED: the load is still running after 10 s\n");
    std::_Exit(1);
  }
  const std::string message = result.get();
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  return message;
}

// A .gltf whose buffer is `bin` (a name in the same directory).
fs::path gltf_naming(const fs::path& dir, const std::string& bin) {
  test::GltfBuilder b;
  const int pos = b.append_floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  b.doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", pos}}}}}}});
  b.doc["nodes"] = {{{"mesh", 0}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  std::ofstream(dir / "m.gltf") << b.gltf_text(bin);
  std::ofstream(dir / "good.bin", std::ios::binary) << b.bin;
  return dir / "m.gltf";
}

std::string names(const fs::path& dir, const std::string& bin) {
  return "names '" + (dir / bin).generic_string() + "', which cannot be read: ";
}

TEST(ModelInputs, OddFilesAsModelsAndAsBuffersAreRefusedAtOnce) {
  const fs::path dir = scratch();
  EXPECT_EQ(load_error(gltf_naming(dir, "good.bin")), "<no error>");
  ASSERT_EQ(::mkfifo((dir / "pipe.glb").c_str(), 0644), 0);
  EXPECT_EQ(load_error(dir / "pipe.glb"),
            (dir / "pipe.glb").generic_string() + ": is a FIFO (named pipe), not a mesh file");
  fs::create_directory(dir / "dir.ply");
  EXPECT_EQ(load_error(dir / "dir.ply"), (dir / "dir.ply").generic_string() + ": is a directory, not a mesh file");
  ASSERT_EQ(::mkfifo((dir / "pipe.bin").c_str(), 0644), 0);
  EXPECT_THAT(load_error(gltf_naming(dir, "pipe.bin")),
              EndsWith(names(dir, "pipe.bin") + "is a FIFO (named pipe), not a mesh file"));
  fs::create_symlink("/dev/zero", dir / "zero.bin");
  EXPECT_THAT(load_error(gltf_naming(dir, "zero.bin")),
              EndsWith(names(dir, "zero.bin") + "is a character device, not a mesh file"));
  EXPECT_THAT(load_error(gltf_naming(dir, "none.bin")), EndsWith(names(dir, "none.bin") + "mesh file not found"));
}

TEST(ModelInputs, ModelsAndBuffersOverTheMeshCapAreRefusedBeforeReading) {
  const fs::path dir = scratch();
  std::ofstream(dir / "huge.glb").close();
  fs::resize_file(dir / "huge.glb", std::uintmax_t(3) << 30); // sparse: no disk used
  std::ofstream(dir / "huge.bin").close();
  fs::resize_file(dir / "huge.bin", std::uintmax_t(3) << 30);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THAT(load_error(dir / "huge.glb"), HasSubstr("huge.glb: the mesh file is 3221225472 bytes (3.0 GiB), over "
                                                      "the limit of 2147483648 bytes (2.0 GiB) (--max-mesh-size"));
  EXPECT_THAT(load_error(gltf_naming(dir, "huge.bin")),
              HasSubstr(names(dir, "huge.bin") + "the mesh file is 3221225472 bytes"));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
  ReadLimits small;
  small.mesh_bytes = 20; // the .gltf text is larger
  EXPECT_THAT(load_error(gltf_naming(dir, "good.bin"), small), HasSubstr("over the limit of 20 bytes"));
}

} // namespace
} // namespace clr
