// Every error path of scene loading: a valid base scene is broken one way per
// case, and the SceneError must be one line "test.json: <json.path>: <reason>".
// Then file-level failures: malformed JSON text, duplicate keys, missing files,
// broken OBJ/MTL files referenced from a scene.
#include "scene/scene_load.hpp"

#include "scene_test_util.hpp"

#include <cmath>
#include <functional>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace clr {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::error_of;
using test::write_file;
using ::testing::HasSubstr;
using ::testing::StartsWith;

json base_scene() {
  return json::parse(R"({
    "format": "clraster-scene/1",
    "image": { "width": 64, "height": 48 },
    "camera": { "eye": [0, 0, 5], "target": [0, 0, 0] },
    "materials": { "red": { "kd": [0.8, 0.1, 0.1] }, "glass": { "alpha": 0.5 } },
    "lights": [
      { "type": "point", "position": [0, 4, 0] },
      { "type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "cutoff": 25 },
      { "type": "directional", "direction": [0, -1, 0] }
    ],
    "objects": [ { "primitive": "sphere", "material": "red" }, { "primitive": "cube" } ]
  })");
}

using Mutation = std::function<void(json&)>;

Mutation set_all(std::vector<std::string> overrides) {
  return [overrides](json& doc) {
    for (const std::string& o : overrides)
      apply_override(doc, o, "test.json");
  };
}
Mutation set(const std::string& o) {
  return set_all({o});
}

Mutation erase(const std::string& pointer) {
  return [pointer](json& doc) {
    const json::json_pointer p(pointer);
    doc[p.parent_pointer()].erase(p.back());
  };
}

struct Case {
  std::string name;
  Mutation mutate;
  std::string path;   // the JSON path the message must name
  std::string reason; // a part of the reason
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

class SceneBadInput : public ::testing::TestWithParam<Case> {};

TEST(SceneBadInputBase, BaseSceneIsValid) {
  EXPECT_NO_THROW(test::load_json(base_scene()));
}

TEST_P(SceneBadInput, Rejects) {
  const Case& c = GetParam();
  json doc = base_scene();
  c.mutate(doc);
  const fs::path dir = test::test_scratch();
  const std::string message = error_of([&] { load_scene_json(doc, dir, "test.json"); });
  EXPECT_THAT(message, StartsWith("test.json: " + c.path + ": "));
  EXPECT_THAT(message, HasSubstr(c.reason));
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
}

const std::string identity = "[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]";

const Case cases[] = {
    {"format_missing", erase("/format"), "format", "missing required key"},
    {"format_wrong", set("format=clraster-scene/2"), "format", "'clraster-scene/2' is not a supported format"},
    {"format_number", set("format=1"), "format", "expected a string, got number 1"},
    {"root_unknown_key", set("colour=1"), "colour", "unknown key"},
    {"image_missing", erase("/image"), "image", "missing required key"},
    {"image_typo", set("image.widht=3"), "image.widht", "unknown key (did you mean 'width'?)"},
    {"width_missing", erase("/image/width"), "image.width", "missing required key"},
    {"width_zero", set("image.width=0"), "image.width", "0 is out of range [1, 16384]"},
    {"width_fraction", set("image.width=1.5"), "image.width", "expected an integer, got 1.5"},
    {"width_string", set("image.width=\"64\""), "image.width", "expected a number, got string '64'"},
    {"height_big", set("image.height=16385"), "image.height", "16385 is out of range [1, 16384]"},
    {"absurd_size", set_all({"image.width=16384", "image.height=16384", "render.samples=4"}), "image",
     "16384 x 16384 pixels x 4 samples is an absurd image size"},
    {"background_negative", set("image.background=-1"), "image.background", "-1 is out of range [0, 1e+30]"},
    {"background_pair", set("image.background=[1,2]"), "image.background", "expected a colour"},
    {"camera_missing", erase("/camera"), "camera", "missing required key"},
    {"eye_missing", erase("/camera/eye"), "camera.eye", "missing required key"},
    {"eye_short", set("camera.eye=[0,0]"), "camera.eye", "expected an array of 3 numbers"},
    {"eye_null", set("camera.eye=null"), "camera.eye", "expected an array of 3 numbers, got null"},
    {"flag_true", set("camera.fov_y=true"), "camera.fov_y", "expected a number, got true"},
    {"eye_text", set("camera.eye=[0,\"a\",0]"), "camera.eye[1]", "expected a number, got string 'a'"},
    {"eye_equals_target", set("camera.target=[0,0,5]"), "camera.target", "equals eye"},
    {"eye_far_away", set("camera.eye=[1e308,0,0]"), "camera.eye[0]", "1e+308 is out of range [-1e+15, 1e+15]"},
    {"up_zero", set("camera.up=[0,0,0]"), "camera.up", "has zero length"},
    {"up_parallel", set("camera.up=[0,0,-3]"), "camera.up", "is parallel to the view direction"},
    {"fov_zero", set("camera.fov_y=0"), "camera.fov_y", "0 is out of range (0, 180)"},
    {"fov_180", set("camera.fov_y=180"), "camera.fov_y", "180 is out of range (0, 180)"},
    {"near_zero", set("camera.near=0"), "camera.near", "0 is out of range (0, 3.4028235e+38]"},
    {"far_below_near", set("camera.far=0.05"), "camera.far", "near (0.1) must be less than far (0.05)"},
    {"near_beyond_default_far", set("camera.near=200"), "camera.near", "far defaults to 100"},
    {"projection_bad", set("camera.projection=fisheye"), "camera.projection",
     "'fisheye' is not one of 'perspective', 'orthographic'"},
    {"ortho_without_height", set("camera.projection=orthographic"), "camera.height", "missing required key"},
    {"ortho_height_negative", set_all({"camera.projection=orthographic", "camera.height=-1"}), "camera.height",
     "-1 is out of range (0, 1e+15]"},
    {"camera_unknown", set("camera.fov=40"), "camera.fov", "unknown key (did you mean 'fov_y'?)"},
    {"fov_nan", [](json& d) { d["camera"]["fov_y"] = NAN; }, "camera.fov_y", "nan is not a finite number"},
    {"fov_nan_text", set("camera.fov_y=NaN"), "camera.fov_y", "expected a number, got string 'NaN'"},
    {"position_inf", [](json& d) { d["lights"][0]["position"][1] = INFINITY; }, "lights[0].position[1]",
     "inf is not a finite number"},
    {"materials_array", set("materials=[1]"), "materials", "expected an object of named materials"},
    {"kd_big", set("materials.red.kd=1.5"), "materials.red.kd", "1.5 is out of range [0, 1]"},
    {"ka_component", set("materials.red.ka=[0.1,2,0]"), "materials.red.ka[1]", "2 is out of range [0, 1]"},
    {"ks_negative", set("materials.red.ks=-0.5"), "materials.red.ks", "-0.5 is out of range [0, 1]"},
    {"ke_big", set("materials.red.ke=[0,0,1.01]"), "materials.red.ke[2]", "1.01 is out of range [0, 1]"},
    {"ns_negative", set("materials.red.ns=-1"), "materials.red.ns", "-1 is out of range [0, 3.4028235e+38]"},
    {"alpha_big", set("materials.glass.alpha=1.1"), "materials.glass.alpha", "1.1 is out of range [0, 1]"},
    {"material_key", set("materials.red.kx=1"), "materials.red.kx", "unknown key (did you mean 'ka'?)"},
    {"alpha_mode_bad", set("materials.red.alpha_mode=cutout"), "materials.red.alpha_mode",
     "'cutout' is not one of 'blend', 'opaque', 'mask'"},
    {"alpha_mode_number", set("materials.red.alpha_mode=1"), "materials.red.alpha_mode",
     "expected a string, got number 1"},
    {"alpha_cutoff_unmasked", set("materials.red.alpha_cutoff=0.5"), "materials.red.alpha_cutoff",
     "alpha_cutoff needs alpha_mode \"mask\""},
    {"alpha_cutoff_zero", set_all({"materials.red.alpha_mode=mask", "materials.red.alpha_cutoff=0"}),
     "materials.red.alpha_cutoff", "0 is out of range (0, 1]"},
    {"alpha_cutoff_big", set_all({"materials.red.alpha_mode=mask", "materials.red.alpha_cutoff=1.5"}),
     "materials.red.alpha_cutoff", "1.5 is out of range (0, 1]"},
    {"alpha_cutoff_nan",
     [](json& d) { d["materials"]["red"]["alpha_mode"] = "mask", d["materials"]["red"]["alpha_cutoff"] = NAN; },
     "materials.red.alpha_cutoff", "nan is not a finite number"},
    {"object_alpha_mode_on_primitive", set("objects[1].alpha_mode=mask"), "objects[1].alpha_mode",
     "applies only to mesh objects"},
    {"alpha_mask_typo", set("materials.red.alpha_cutof=0.5"), "materials.red.alpha_cutof",
     "unknown key (did you mean 'alpha_cutoff'?)"},
    {"material_string", set("materials.red=shiny"), "materials.red", "expected an object, got string 'shiny'"},
    {"material_odd_name", set("materials[\"a b\"].kd=2"), "materials[\"a b\"].kd", "2 is out of range"},
    {"lights_object", set("lights={}"), "lights", "expected an array"},
    {"light_not_object", set("lights[0]=3"), "lights[0]", "expected a light object"},
    {"light_type_missing", erase("/lights/0/type"), "lights[0].type", "missing required key"},
    {"light_type_bad", set("lights[0].type=area"), "lights[0].type", "'area' is not one of"},
    {"point_without_position", erase("/lights/0/position"), "lights[0].position", "missing required key"},
    {"spot_without_cutoff", erase("/lights/1/cutoff"), "lights[1].cutoff", "missing required key"},
    {"spot_without_direction", erase("/lights/1/direction"), "lights[1].direction", "missing required key"},
    {"cutoff_95", set("lights[1].cutoff=95"), "lights[1].cutoff", "95 is out of range (0, 90]"},
    {"cutoff_zero", set("lights[1].cutoff=0"), "lights[1].cutoff", "0 is out of range (0, 90]"},
    {"exponent_negative", set("lights[1].exponent=-1"), "lights[1].exponent", "-1 is out of range [0, 3.4028235e+38]"},
    {"attenuation_zero", set("lights[0].attenuation=[0,0,0]"), "lights[0].attenuation", "infinitely bright"},
    {"attenuation_negative", set("lights[0].attenuation=[-1,0,1]"), "lights[0].attenuation[0]",
     "-1 is out of range [0, 3.4028235e+38]"},
    {"attenuation_two", set("lights[0].attenuation=[1,0]"), "lights[0].attenuation", "array of 3 numbers"},
    {"direction_zero", set("lights[2].direction=[0,0,0]"), "lights[2].direction", "has zero length"},
    {"spot_direction_zero", set("lights[1].direction=[0,0,0]"), "lights[1].direction", "has zero length"},
    {"directional_position", set("lights[2].position=[0,1,0]"), "lights[2].position",
     "does not apply to a directional light"},
    {"point_cutoff", set("lights[0].cutoff=10"), "lights[0].cutoff", "does not apply to a point light"},
    {"point_direction", set("lights[0].direction=[0,1,0]"), "lights[0].direction", "does not apply to a point light"},
    {"ambient_position", set("lights[0].type=ambient"), "lights[0].position", "does not apply to an ambient light"},
    {"light_unknown", set("lights[0].colour=1"), "lights[0].colour", "unknown key (did you mean 'color'?)"},
    {"intensity_negative", set("lights[0].intensity=-1"), "lights[0].intensity", "-1 is out of range [0, 1e+30]"},
    {"color_negative", set("lights[0].color=[-1,0,0]"), "lights[0].color[0]", "-1 is out of range [0, 1e+30]"},
    {"color_word", set("lights[0].color=white"), "lights[0].color", "expected a colour"},
    {"shadow_not_object", set("lights[0].shadow=map"), "lights[0].shadow", "expected an object"},
    {"shadow_without_method", set("lights[0].shadow={}"), "lights[0].shadow.method", "missing required key"},
    {"shadow_method_bad", set("lights[0].shadow.method=raytrace"), "lights[0].shadow.method",
     "'raytrace' is not one of 'none', 'map', 'volume', 'planar'"},
    {"resolution_small", set_all({"lights[0].shadow.method=map", "lights[0].shadow.resolution=8"}),
     "lights[0].shadow.resolution", "8 is out of range [16, 16384]"},
    {"pcf_zero", set_all({"lights[0].shadow.method=map", "lights[0].shadow.pcf=0"}), "lights[0].shadow.pcf",
     "0 is out of range [1, 32]"},
    {"pcf_fraction", set_all({"lights[0].shadow.method=map", "lights[0].shadow.pcf=2.5"}), "lights[0].shadow.pcf",
     "expected an integer, got 2.5"},
    {"bias_negative", set_all({"lights[0].shadow.method=map", "lights[0].shadow.bias=-0.1"}), "lights[0].shadow.bias",
     "-0.1 is out of range [0, 1e+15]"},
    {"planar_without_plane", set("lights[0].shadow.method=planar"), "lights[0].shadow.plane", "missing required key"},
    {"plane_zero_normal", set_all({"lights[0].shadow.method=planar", "lights[0].shadow.plane=[0,0,0,1]"}),
     "lights[0].shadow.plane", "the plane normal (a, b, c) has zero length"},
    {"plane_three", set_all({"lights[0].shadow.method=planar", "lights[0].shadow.plane=[0,1,0]"}),
     "lights[0].shadow.plane", "expected an array of 4 numbers"},
    {"shadow_unknown", set_all({"lights[0].shadow.method=map", "lights[0].shadow.resolutoin=1"}),
     "lights[0].shadow.resolutoin", "did you mean 'resolution'?"},
    {"area_size_zero", set("lights[0].area={\"size\": [0, 1]}"), "lights[0].area.size[0]",
     "0 is out of range (0, 1e+15]"},
    {"area_without_size", set("lights[0].area={}"), "lights[0].area.size", "missing required key"},
    {"area_samples_zero", set("lights[0].area={\"size\": [1, 1], \"samples\": 0}"), "lights[0].area.samples",
     "0 is out of range [1, 256]"},
    {"area_samples_big", set("lights[0].area={\"size\": [1, 1], \"samples\": 257}"), "lights[0].area.samples",
     "257 is out of range [1, 256]"},
    {"area_directional", set("lights[2].area={\"size\": [1, 1]}"), "lights[2].area",
     "does not apply to a directional light"},
    {"area_directional_shadow", set("lights[2].shadow={\"method\": \"map\", \"area\": {\"size\": [1, 1]}}"),
     "lights[2].shadow.area", "needs a position"},
    {"area_twice",
     set_all(
         {"lights[0].area={\"size\": [1, 1]}", "lights[0].shadow={\"method\": \"map\", \"area\": {\"size\": [1, 1]}}"}),
     "lights[0].area", "given both here and in shadow.area"},
    {"objects_object", set("objects={}"), "objects", "expected an array"},
    {"object_empty", set("objects[0]={}"), "objects[0]", "needs either 'mesh' or 'primitive'"},
    {"object_both", set("objects[0].mesh=a.obj"), "objects[0]", "has both 'mesh' and 'primitive'"},
    {"primitive_bad", set("objects[0].primitive=cone"), "objects[0].primitive", "'cone' is not one of"},
    {"unknown_material", set("objects[0].material=glas"), "objects[0].material",
     "unknown material 'glas' (did you mean 'glass'?)"},
    {"unknown_material_far", set("objects[0].material=granite"), "objects[0].material",
     "unknown material 'granite' (the scene defines 'glass', 'red')"},
    {"material_number", set("objects[0].material=3"), "objects[0].material", "expected a string, got number 3"},
    {"object_unknown", set("objects[0].materail=red"), "objects[0].materail", "did you mean 'material'?"},
    {"size_on_sphere", set("objects[0].size=1"), "objects[0].size", "does not apply to a sphere"},
    {"tube_on_cube", set("objects[1].tube=1"), "objects[1].tube", "does not apply to a cube"},
    {"radius_zero", set("objects[0].radius=0"), "objects[0].radius", "0 is out of range (0, 1e+15]"},
    {"segments_two", set("objects[0].segments=2"), "objects[0].segments", "2 is out of range [3, 4096]"},
    {"segments_huge", set("objects[0].segments=5000"), "objects[0].segments", "5000 is out of range [3, 4096]"},
    {"rings_one", set("objects[0].rings=1"), "objects[0].rings", "1 is out of range [2, 4096]"},
    {"torus_rings_two", set_all({"objects[1].primitive=torus", "objects[1].rings=2"}), "objects[1].rings",
     "2 is out of range [3, 4096]"},
    {"torus_tube_negative", set_all({"objects[1].primitive=torus", "objects[1].tube=-1"}), "objects[1].tube",
     "-1 is out of range (0, 1e+15]"},
    {"cylinder_height_zero", set_all({"objects[1].primitive=cylinder", "objects[1].height=0"}), "objects[1].height",
     "0 is out of range (0, 1e+15]"},
    {"cube_size_zero", set("objects[1].size=[1,0,1]"), "objects[1].size[1]", "0 is out of range (0, 1e+15]"},
    {"plane_size_three", set_all({"objects[1].primitive=plane", "objects[1].size=[1,1,1]"}), "objects[1].size",
     "expected an array of 2 numbers"},
    {"shading_bad", set("objects[0].shading=smooth"), "objects[0].shading", "'smooth' is not one of"},
    {"normals_bad", set("objects[0].normals=vertex"), "objects[0].normals", "'vertex' is not one of"},
    {"cull_bad", set("objects[0].cull=front"), "objects[0].cull", "'front' is not one of 'back', 'none'"},
    {"casts_bad", set("objects[0].casts_shadows=yes"), "objects[0].casts_shadows",
     "expected true or false, got string 'yes'"},
    {"transform_not_object", set("objects[0].transform=[1,2,3]"), "objects[0].transform", "expected an object"},
    {"transform_unknown", set("objects[0].transform.translation=[1,2,3]"), "objects[0].transform.translation",
     "did you mean 'translate'?"},
    {"rotate_zero_axis", set("objects[0].transform.rotate=[0,0,0,45]"), "objects[0].transform.rotate",
     "has zero length"},
    {"rotate_three", set("objects[0].transform.rotate=[0,1,0]"), "objects[0].transform.rotate",
     "expected an array of 4 numbers"},
    {"scale_zero", set("objects[0].transform.scale=0"), "objects[0].transform.scale", "a zero scale"},
    {"scale_component_zero", set("objects[0].transform.scale=[1,0,1]"), "objects[0].transform.scale", "a zero scale"},
    {"matrix_and_translate",
     set_all({"objects[0].transform.matrix=" + identity, "objects[0].transform.translate=[1,0,0]"}),
     "objects[0].transform.matrix", "cannot be combined with translate, rotate or scale"},
    {"matrix_short", set("objects[0].transform.matrix=[1,0,0]"), "objects[0].transform.matrix",
     "expected an array of 16 numbers"},
    {"matrix_singular", set("objects[0].transform.matrix=[1,0,0,0, 0,0,0,0, 0,0,1,0, 0,0,0,1]"),
     "objects[0].transform.matrix", "is singular"},
    {"matrix_projective", set("objects[0].transform.matrix=[1,0,0,0, 0,1,0,0, 0,0,1,-1, 0,0,0,1]"),
     "objects[0].transform.matrix", "must be affine"},
    {"mesh_missing", set("objects[0]={\"mesh\": \"nothing.obj\"}"), "objects[0].mesh",
     "nothing.obj: mesh file not found"},
    {"mesh_unknown_format", set("objects[0]={\"mesh\": \"model.stl\"}"), "objects[0].mesh",
     "model.stl: unsupported mesh format '.stl' (meshes are read from '.obj' (Wavefront OBJ), '.gltf' (glTF 2.0), "
     "'.glb' (binary glTF 2.0), '.ply' (PLY))"},
    {"mesh_empty", set("objects[0]={\"mesh\": \"\"}"), "objects[0].mesh", "empty mesh path"},
    {"mesh_number", set("objects[0]={\"mesh\": 5}"), "objects[0].mesh", "expected a string"},
    {"radius_on_mesh", set("objects[0]={\"mesh\": \"x.obj\", \"radius\": 1}"), "objects[0].radius",
     "applies only to primitives"},
    {"render_not_object", set("render=fast"), "render", "expected an object"},
    {"render_unknown", set("render.sample=4"), "render.sample", "did you mean 'samples'?"},
    {"samples_two", set("render.samples=2"), "render.samples", "2 is not one of 1, 4, 16"},
    {"samples_32", set("render.samples=32"), "render.samples", "32 is not one of 1, 4, 16"},
    {"max_layers_zero", set("render.transparency.max_layers=0"), "render.transparency.max_layers",
     "0 is out of range [1, 256]"},
    {"max_layers_big", set("render.transparency.max_layers=257"), "render.transparency.max_layers",
     "257 is out of range [1, 256]"},
    {"transparency_method", set("render.transparency.method=depth-peeling"), "render.transparency.method",
     "'depth-peeling' is not one of 'linked-list', 'sorted', 'weighted', 'none'"},
    {"transparency_string", set("render.transparency=sorted"), "render.transparency", "expected an object"},
    {"reflection_bad", set("render.reflection=lambert"), "render.reflection", "'lambert' is not one of"},
    {"perspective_number", set("render.perspective_correct=1"), "render.perspective_correct",
     "expected true or false, got number 1"},
    // Values that pass as doubles but not where the kernels use them (floats).
    {"fov_underflows", set("camera.fov_y=1e-40"), "camera.fov_y",
     "1e-40 underflows in float (the kernels compute in float): a nonzero value must be at least 1.1754944e-38 in "
     "magnitude (range (0, 180))"},
    {"intensity_overflows", set("lights[0].intensity=1e39"), "lights[0].intensity", "1e+39 is out of range [0, 1e+30]"},
    {"ks_underflows", set("materials.red.ks=[0,1e-39,0]"), "materials.red.ks[1]", "1e-39 underflows in float"},
    {"lights_sum_over_float", set_all({"lights[0].intensity=6e17", "lights[1].intensity=6e17"}), "lights[1]",
     "the lights' peak radiance (color x intensity x attenuation at the shader's minimum distance 1e-06, summed over "
     "the lights so far) reaches 1.2e+30, over the limit of 1e+30"},
    {"attenuation_gain_over_float", set("lights[0].attenuation=[0,0,1e-20]"), "lights[0]", "reaches 1e+32"},
    {"eye_beyond_coordinates", set("camera.eye=[0,0,2e15]"), "camera.eye[2]", "2e+15 is out of range [-1e+15, 1e+15]"},
    {"object_beyond_coordinates", set("objects[0].transform.translate=[1e15,0,0]"), "objects[0]",
     "reaches 1000000000000001 in world space, beyond the limit of +-1e+15"},
    {"scale_shrinks_normals_overflow", set("objects[0].transform.scale=1e-300"), "objects[0].transform",
     "shrinks so much that its inverse (the normal transform) has an element of 1e+300, over the limit of 1e+15"},
    {"matrix_scales_too_much", set("objects[0].transform.matrix=[1e20,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]"),
     "objects[0].transform", "scales by up to 1e+20, over the limit of 1e+15"},
    {"plane_beyond_coordinates", set_all({"lights[2].shadow={\"method\": \"planar\", \"plane\": [0, 1e-20, 0, 1]}"}),
     "lights[2].shadow.plane", "the plane lies 1e+20 from the origin, beyond the limit of 1e+15"},
};

INSTANTIATE_TEST_SUITE_P(Scene, SceneBadInput, ::testing::ValuesIn(cases),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

// ---------------------------------------------------------------- whole files

struct Files {
  fs::path dir = test::test_scratch();
  std::string label(const std::string& name) const { return (dir / name).generic_string(); }
  std::string load(const std::string& name, const std::string& text) const {
    write_file(dir / name, text);
    return error_of([&] { load_scene_file(dir / name); });
  }
};

TEST(SceneBadInputFiles, MalformedJsonText) {
  Files f;
  EXPECT_THAT(f.load("comma.json", "{\n  \"format\": \"clraster-scene/1\",\n}\n"),
              StartsWith(f.label("comma.json") + ": invalid JSON: parse error at line 3, column 1"));
  EXPECT_THAT(f.load("empty.json", ""), StartsWith(f.label("empty.json") + ": invalid JSON: "));
  EXPECT_THAT(f.load("trailing.json", "{} x"), HasSubstr("invalid JSON"));
  EXPECT_THAT(f.load("newline.json", "{\"a\": \"x\ny\"}"), HasSubstr("invalid JSON"));
  EXPECT_EQ(f.load("newline.json", "{\"a\": \"x\ny\"}").find('\n'), std::string::npos);
  EXPECT_THAT(f.load("huge.json", "{\"a\": 1e999}"), HasSubstr("invalid JSON: number overflow"));
  EXPECT_EQ(f.load("array.json", "[1, 2]"), f.label("array.json") + ": a scene must be a JSON object, got array [1,2]");
}

TEST(SceneBadInputFiles, DuplicateKeysNameThePath) {
  Files f;
  json doc = test::minimal_scene();
  doc["objects"] = json::array({json::object(), json::object()});
  std::string text = doc.dump();
  // objects[1] gets two "primitive" keys.
  text.replace(text.rfind("{}"), 2, R"({"primitive": "cube", "primitive": "sphere"})");
  EXPECT_EQ(f.load("dup.json", text),
            f.label("dup.json") + ": objects[1].primitive: duplicate key (JSON would silently keep only the last)");
}

TEST(SceneBadInputFiles, MissingSceneFile) {
  Files f;
  EXPECT_EQ(error_of([&] { load_scene_file(f.dir / "none.json"); }), f.label("none.json") + ": scene file not found");
  EXPECT_EQ(error_of([&] { load_scene_file(f.dir); }), f.dir.generic_string() + ": is a directory, not a scene file");
}

std::string scene_with_mesh(const std::string& mesh, const std::string& extra = "") {
  json doc = test::minimal_scene();
  doc["objects"] = json::array({json::parse("{\"mesh\": \"" + mesh + "\"" + extra + "}")});
  return doc.dump();
}

TEST(SceneBadInputFiles, BrokenObjNamesSceneObjectObjFileAndLine) {
  Files f;
  write_file(f.dir / "models/bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 9\n");
  EXPECT_EQ(f.load("obj.json", scene_with_mesh("models/bad.obj")),
            f.label("obj.json") + ": objects[0].mesh: " + f.label("models/bad.obj") +
                ": line 5: face refers to vertex 9 but only 3 are defined before it");
}

TEST(SceneBadInputFiles, BadMtlNamesMtlFileAndMaterial) {
  Files f;
  write_file(f.dir / "models/m.obj", std::string("mtllib m.mtl\n") + test::small_obj());
  write_file(f.dir / "models/m.mtl", "newmtl shiny\nKd 1.5 0 0\n");
  EXPECT_EQ(f.load("mtl.json", scene_with_mesh("models/m.obj")),
            f.label("mtl.json") + ": objects[0].mesh: " + f.label("models/m.mtl") +
                ": line 2: material 'shiny': Kd 1.5 is out of range [0, 1]");
}

TEST(SceneBadInputFiles, MissingMtlNamesObjLine) {
  Files f;
  write_file(f.dir / "models/lost.obj", std::string(test::small_obj()) + "mtllib lost.mtl\n");
  EXPECT_EQ(f.load("lost.json", scene_with_mesh("models/lost.obj")),
            f.label("lost.json") + ": objects[0].mesh: " + f.label("models/lost.obj") + ": line 6: mtllib '" +
                f.label("models/lost.mtl") + "': material file not found");
}

TEST(SceneBadInputFiles, MeshNormalsWithoutVn) {
  Files f;
  write_file(f.dir / "models/plain.obj", test::small_obj());
  EXPECT_EQ(f.load("vn.json", scene_with_mesh("models/plain.obj", ", \"normals\": \"mesh\"")),
            f.label("vn.json") + ": objects[0].normals: " + f.label("models/plain.obj") +
                ": line 5: a face corner has no normal (vn), but \"mesh\" needs one on every corner");
}

TEST(SceneBadInputFiles, AssimpInvalidModelsInAScene) {
  const fs::path invalid = "/usr/share/assimp/models/invalid";
  if (!fs::exists(invalid))
    GTEST_SKIP() << "assimp-testmodels not installed";
  for (const char* model : {"malformed.obj", "malformed2.obj", "empty.obj"}) {
    json doc = test::minimal_scene();
    doc["objects"] = json::array({{{"mesh", (invalid / model).string()}}});
    const std::string message = error_of([&] { load_scene_json(doc, "", "s.json"); });
    EXPECT_THAT(message, StartsWith("s.json: objects[0].mesh: " + (invalid / model).string() + ": ")) << model;
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
}

} // namespace
} // namespace clr
