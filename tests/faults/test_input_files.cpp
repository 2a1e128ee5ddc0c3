// Odd and unreadable paths in place of scene, mesh and material files, and
// the JSON nesting bound (issue 17, "reading is bounded"): each is refused at
// once with a one-line message naming the file and the real reason, never a
// hang on a FIFO, never a read of gigabytes, never a stack overflow.
#include "scene/input_file.hpp"
#include "scene/json_reader.hpp"
#include "scene/json_text.hpp"
#include "scene/mesh_obj.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_load.hpp"
#include "support/test_paths.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <future>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

namespace clr {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::StartsWith;

fs::path scratch() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return test::scratch_dir(std::string("faults/") + info->test_suite_name() + "." + info->name());
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

const std::string triangle_obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

std::string scene_with_mesh(const std::string& mesh) {
  return R"({"format": "clraster-scene/1", "image": {"width": 8, "height": 8},
             "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}, "objects": [{"mesh": ")" +
         mesh + "\"}]}";
}

// The message of the SceneError `fn` throws ("<no error>" if none). A call
// still running after 10 s ends the test binary: it is blocked (on a FIFO
// without a writer) or reading without end (a device), and its thread could
// never be joined.
template <class Fn> std::string error_of(Fn fn) {
  auto result = std::async(std::launch::async, [fn] {
    try {
      fn();
    } catch (const SceneError& e) {
      return std::string(e.what());
    } catch (const std::exception& e) {
      return "<other: " + std::string(e.what()) + ">";
    }
    return std::string("<no error>");
  });
  if (result.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    std::fprintf(stderr, "FAILED: the load is still running after 10 s (blocked on a FIFO, or reading without end)\n");
    std::_Exit(1);
  }
  const std::string message = result.get();
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  return message;
}

// A scene with one OBJ, and the OBJ with one mtllib, for each kind of file.
struct ThreeKinds {
  fs::path dir = scratch();
  std::string label(const std::string& name) const { return (dir / name).generic_string(); }
  std::string scene(const std::string& name) const {
    return error_of([&] { load_scene_file(dir / name); });
  }
  std::string mesh(const std::string& name) const {
    write(dir / "uses_mesh.json", scene_with_mesh(name));
    return error_of([&] { load_scene_file(dir / "uses_mesh.json"); });
  }
  std::string material(const std::string& name) const {
    write(dir / "uses_mtl.obj", "mtllib " + name + "\n" + triangle_obj);
    return error_of([&] { load_obj(dir / "uses_mtl.obj", "uses_mtl.obj"); });
  }
  void expect_all(const std::string& scene_name, const std::string& mesh_name, const std::string& mtl_name,
                  const std::string& what) const {
    EXPECT_EQ(scene(scene_name), label(scene_name) + ": " + what + ", not a scene file");
    EXPECT_EQ(mesh(mesh_name),
              label("uses_mesh.json") + ": objects[0].mesh: " + label(mesh_name) + ": " + what + ", not a mesh file");
    EXPECT_EQ(material(mtl_name), "uses_mtl.obj: line 1: mtllib '" + mtl_name + "': " + what + ", not a material file");
  }
};

TEST(InputFiles, FifoIsRefusedAtOnceNeverWaitedOn) {
  ThreeKinds k;
  for (const char* name : {"pipe.json", "pipe.obj", "pipe.mtl"})
    ASSERT_EQ(::mkfifo((k.dir / name).c_str(), 0644), 0) << name;
  k.expect_all("pipe.json", "pipe.obj", "pipe.mtl", "is a FIFO (named pipe)");
}

TEST(InputFiles, DeviceIsRefused) {
  ThreeKinds k;
  for (const char* name : {"zero.json", "zero.obj", "zero.mtl"})
    fs::create_symlink("/dev/zero", k.dir / name);
  k.expect_all("zero.json", "zero.obj", "zero.mtl", "is a character device");
  EXPECT_EQ(error_of([] { load_scene_file("/dev/null"); }), "/dev/null: is a character device, not a scene file");
}

TEST(InputFiles, DirectoryIsRefused) {
  ThreeKinds k;
  for (const char* name : {"dir.json", "dir.obj", "dir.mtl"})
    fs::create_directory(k.dir / name);
  k.expect_all("dir.json", "dir.obj", "dir.mtl", "is a directory");
}

TEST(InputFiles, SymlinkLoopGivesTheOsReason) {
  ThreeKinds k;
  for (const std::string ext : {".json", ".obj", ".mtl"}) {
    fs::create_symlink("b" + ext, k.dir / ("a" + ext));
    fs::create_symlink("a" + ext, k.dir / ("b" + ext));
  }
  const std::string loop = std::strerror(ELOOP); // "Too many levels of symbolic links"
  EXPECT_EQ(k.scene("a.json"), k.label("a.json") + ": cannot open scene file: " + loop);
  EXPECT_EQ(k.mesh("a.obj"),
            k.label("uses_mesh.json") + ": objects[0].mesh: " + k.label("a.obj") + ": cannot open mesh file: " + loop);
  EXPECT_EQ(k.material("a.mtl"), "uses_mtl.obj: line 1: mtllib 'a.mtl': cannot open material file: " + loop);
}

TEST(InputFiles, MissingFilesSayNotFound) {
  ThreeKinds k;
  EXPECT_EQ(k.scene("none.json"), k.label("none.json") + ": scene file not found");
  EXPECT_EQ(k.mesh("none.obj"),
            k.label("uses_mesh.json") + ": objects[0].mesh: " + k.label("none.obj") + ": mesh file not found");
  EXPECT_EQ(k.material("none.mtl"), "uses_mtl.obj: line 1: mtllib 'none.mtl': material file not found");
}

TEST(InputFiles, FileOverItsCapIsRefusedBeforeReading) {
  const fs::path dir = scratch();
  write(dir / "s.json", scene_with_mesh("m.obj"));
  write(dir / "m.obj", "mtllib m.mtl\n" + triangle_obj);
  write(dir / "m.mtl", "newmtl red\nKd 1 0 0\n");
  EXPECT_NO_THROW(load_scene_file(dir / "s.json"));
  auto size = [&](const char* name) { return std::to_string(fs::file_size(dir / name)) + " bytes"; };
  ReadLimits small;
  small.scene_bytes = 100;
  EXPECT_EQ(error_of([&] { load_scene_file(dir / "s.json", {}, small); }),
            (dir / "s.json").generic_string() + ": the scene file is " + size("s.json") +
                ", over the limit of 100 bytes (--max-scene-size, ReadLimits::scene_bytes)");
  small = {};
  small.mesh_bytes = 20;
  EXPECT_THAT(error_of([&] { load_scene_file(dir / "s.json", {}, small); }),
              HasSubstr("m.obj: the mesh file is " + size("m.obj") +
                        ", over the limit of 20 bytes (--max-mesh-size, ReadLimits::mesh_bytes)"));
  small = {};
  small.material_bytes = 10;
  EXPECT_THAT(error_of([&] { load_scene_file(dir / "s.json", {}, small); }),
              HasSubstr("m.obj: line 1: mtllib '" + (dir / "m.mtl").generic_string() + "': the material file is " +
                        size("m.mtl") +
                        ", over the limit of 10 bytes (--max-material-size, ReadLimits::material_bytes)"));
  // A 3 GiB mesh (sparse: no disk used) fails at once under the default cap.
  write(dir / "huge.obj", "");
  fs::resize_file(dir / "huge.obj", std::uintmax_t(3) << 30);
  write(dir / "huge.json", scene_with_mesh("huge.obj"));
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THAT(error_of([&] { load_scene_file(dir / "huge.json"); }),
              HasSubstr("huge.obj: the mesh file is 3221225472 bytes (3.0 GiB), over the limit of 2147483648 bytes "
                        "(2.0 GiB) (--max-mesh-size, ReadLimits::mesh_bytes)"));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
}

TEST(InputFiles, ByteOrderMarkIsHandledAlikeByEveryLoader) {
  const fs::path dir = scratch();
  const std::string bom = "\xEF\xBB\xBF";
  // UTF-8: dropped, so the first line is read as written in every format.
  write(dir / "m.obj", bom + "mtllib m.mtl\n" + triangle_obj + "usemtl red\nf 1 2 3\n");
  write(dir / "m.mtl", bom + "newmtl red\nKd 1 0 0\n");
  write(dir / "s.json", bom + scene_with_mesh("m.obj"));
  const Scene s = load_scene_file(dir / "s.json");
  ASSERT_EQ(s.materials.size(), 2u); // red, then the default
  EXPECT_EQ(s.materials[0].name, (dir / "m.obj").generic_string() + ":red");
  EXPECT_EQ(s.materials[0].kd, glm::vec3(1, 0, 0));
  EXPECT_TRUE(s.warnings.empty());
  write(dir / "first_v.obj", bom + triangle_obj);
  EXPECT_EQ(load_obj(dir / "first_v.obj", "first_v.obj").positions.size(), 3u);
  // UTF-16 and UTF-32: refused by every format, naming the encoding.
  for (const std::string& mark : {std::string("\xFF\xFE"), std::string("\xFE\xFF"), std::string("\xFF\xFE\0\0", 4)}) {
    const std::string encoding = mark.size() == 4 ? "UTF-32" : "UTF-16";
    const std::string reason = "is " + encoding + " text (it starts with that byte-order mark); save it as UTF-8";
    write(dir / "u.json", mark + "{}");
    write(dir / "u.obj", mark + triangle_obj);
    write(dir / "u.mtl", mark + "newmtl a\n");
    write(dir / "uses_u.obj", "mtllib u.mtl\n" + triangle_obj);
    EXPECT_EQ(error_of([&] { load_scene_file(dir / "u.json"); }), (dir / "u.json").generic_string() + ": " + reason);
    EXPECT_EQ(error_of([&] { load_obj(dir / "u.obj", "u.obj"); }), "u.obj: " + reason);
    EXPECT_EQ(error_of([&] { load_obj(dir / "uses_u.obj", "uses_u.obj"); }),
              "uses_u.obj: line 1: mtllib 'u.mtl': " + reason);
  }
}

// A JSON array nested `depth` deep around 1, built without recursion.
json nested(int depth) {
  json v = 1;
  for (int i = 0; i < depth; ++i)
    v = json::array({std::move(v)});
  return v;
}

TEST(InputFiles, DeepNestingIsBoundedEverywhere) {
  const fs::path dir = scratch();
  const std::string deep_text = std::string(100000, '[') + std::string(100000, ']');
  write(dir / "deep.json", deep_text);
  const std::string limit = "nested more than 64 levels deep (the limit for scene files)";
  std::string deepest_path;
  for (int i = 0; i < 64; ++i)
    deepest_path += "[0]";
  EXPECT_EQ(error_of([&] { load_scene_file(dir / "deep.json"); }),
            (dir / "deep.json").generic_string() + ": " + deepest_path + ": " + limit);
  // Built in memory: refused before any section parser quotes it in a message
  // (quoting it with nlohmann's recursive dump overflowed the stack).
  json doc = json::parse(scene_with_mesh("m.obj"));
  doc["image"] = nested(100000);
  EXPECT_THAT(error_of([&] { load_scene_json(doc, dir, "mem.json"); }), StartsWith("mem.json: image[0][0][0]"));
  EXPECT_THAT(error_of([&] { load_scene_json(doc, dir, "mem.json"); }), EndsWith(limit));
  // Quoting a deep value is bounded in length and in work.
  EXPECT_EQ(json_reader::describe(nested(100000)), "array [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[...");
  // Overrides: a deep value and a deep path.
  json small = json::parse(scene_with_mesh("m.obj"));
  EXPECT_THAT(error_of([&] { apply_override(small, "x_a=" + deep_text, "o.json"); }),
              ::testing::AllOf(StartsWith("o.json: override 'x_a=[[[["), EndsWith(limit)));
  std::string path = "x_a";
  for (int i = 0; i < 100000; ++i)
    path += ".b";
  EXPECT_THAT(error_of([&] { apply_override(small, path + "=1", "o.json"); }),
              EndsWith("the path has more than 64 parts (the nesting limit for scene files)"));
  // 64 levels are accepted (in an extension key, which may hold any JSON).
  doc = json::parse(scene_with_mesh("m.obj"));
  doc.erase("objects");
  doc["x_deep"] = nested(63);
  EXPECT_NO_THROW(load_scene_json(doc, dir, "mem.json"));
}

// Permission problems, as an unprivileged user (the tests run as root, who
// may read any file): through the CLI under setpriv.
TEST(InputFiles, PermissionDeniedGivesTheOsReason) {
  if (::geteuid() != 0)
    GTEST_SKIP() << "needs root to switch to an unprivileged user";
  if (std::system("setpriv --version > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "setpriv (util-linux) is not installed";
  const fs::path dir = scratch();
  fs::permissions(dir, fs::perms::all); // the unprivileged user must reach the files
  write(dir / "locked.json", scene_with_mesh("m.obj"));
  write(dir / "mesh.json", scene_with_mesh("locked.obj"));
  write(dir / "locked.obj", triangle_obj);
  write(dir / "mtl.json", scene_with_mesh("m.obj"));
  write(dir / "m.obj", "mtllib locked.mtl\n" + triangle_obj);
  write(dir / "locked.mtl", "newmtl a\n");
  for (const char* name : {"locked.json", "locked.obj", "locked.mtl"})
    fs::permissions(dir / name, fs::perms::none);
  auto plan_as_nobody = [&](const std::string& scene) {
    const std::string command = "setpriv --reuid=65534 --regid=65534 --clear-groups " +
                                test::clraster_binary().string() + " plan " + (dir / scene).string() + " 2>&1";
    std::string out;
    FILE* p = ::popen(command.c_str(), "r");
    char buf[4096];
    while (p && std::fgets(buf, sizeof buf, p))
      out += buf;
    const int status = p ? ::pclose(p) : -1;
    EXPECT_NE(status, 0) << out;
    return out;
  };
  const std::string denied = std::strerror(EACCES); // "Permission denied"
  EXPECT_EQ(plan_as_nobody("locked.json"),
            "clraster: " + (dir / "locked.json").generic_string() + ": cannot open scene file: " + denied + "\n");
  EXPECT_EQ(plan_as_nobody("mesh.json"), "clraster: " + (dir / "mesh.json").generic_string() +
                                             ": objects[0].mesh: " + (dir / "locked.obj").generic_string() +
                                             ": cannot open mesh file: " + denied + "\n");
  EXPECT_EQ(plan_as_nobody("mtl.json"), "clraster: " + (dir / "mtl.json").generic_string() +
                                            ": objects[0].mesh: " + (dir / "m.obj").generic_string() +
                                            ": line 1: mtllib '" + (dir / "locked.mtl").generic_string() +
                                            "': cannot open material file: " + denied + "\n");
}

} // namespace
} // namespace clr
