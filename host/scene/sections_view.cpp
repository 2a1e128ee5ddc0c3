// The sections that set up the view: image, camera and render.
#include "scene/material_maps.hpp"
#include "scene/scene_keys.hpp"
#include "scene/scene_sections.hpp"
#include "scene/scene_text.hpp"

namespace clr::scene_sections {
namespace {

namespace keys = scene_keys;

constexpr long long kMaxImageSamples = 1LL << 28; // width * height * samples

void parse_projection(const jr::Object& o, Camera& c) {
  const auto projection = o.get("projection");
  const Projection p = projection ? projection->choose<Projection>({{"perspective", Projection::perspective},
                                                                    {"orthographic", Projection::orthographic}})
                                  : Projection::perspective;
  // Both keys are validated whatever the projection, so an override that
  // switches `projection` keeps the file valid.
  if (const auto fov = o.get("fov_y"))
    c.fov_y_deg = fov->number();
  if (const auto height = o.get("height"))
    c.ortho_height = height->number();
  if (p == Projection::orthographic) {
    c.projection = Projection::orthographic;
    o.require("height"); // the contract: orthographic comes "with height"
  }
}

void parse_clip_planes(const jr::Object& o, Camera& c) {
  const auto near = o.get("near"), far = o.get("far");
  if (near)
    c.near = near->number();
  if (far)
    c.far = far->number();
  if (!(c.far > c.near)) {
    const jr::Node& at = far ? *far : *near;
    at.fail("near (" + format_number(c.near) + ") must be less than far (" + format_number(c.far) + ")" +
            (far ? "" : "; far defaults to 100"));
  }
}

void check_view(const jr::Object& o, const Camera& c) {
  const jr::Node target = o.require("target");
  const glm::dvec3 dir = c.target - c.eye;
  if (!std::isfinite(max_abs(dir)))
    target.fail("target - eye overflows");
  if (max_abs(dir) == 0)
    target.fail("equals eye, so the camera has no view direction");
  const jr::Node up =
      o.has("up") ? o.require("up") : jr::Node(o.node().json(), jr::child_path(o.node().path(), "up"), o.node().file());
  const glm::dvec3 u = unit_vector(up, c.up);
  const glm::dvec3 d = unit_vector(target, dir);
  if (glm::length(glm::cross(u, d)) < 1e-6)
    up.fail("is parallel to the view direction (target - eye)");
}

Transparency parse_transparency_method(const jr::Node& node) {
  return node.choose<Transparency>({{"linked-list", Transparency::linked_list},
                                    {"sorted", Transparency::sorted},
                                    {"weighted", Transparency::weighted},
                                    {"none", Transparency::none}});
}

} // namespace

Image parse_image(const jr::Node& node) {
  const jr::Object o(node, keys::image);
  Image image;
  image.width = static_cast<int>(o.require("width").integer());
  image.height = static_cast<int>(o.require("height").integer());
  if (const auto bg = o.get("background"))
    image.background = glm::vec3(bg->colour());
  return image;
}

void check_image_size(const jr::Node& node, const Image& image, const Render& render) {
  const long long samples = 1LL * image.width * image.height * render.samples;
  if (samples > kMaxImageSamples)
    node.fail(std::to_string(image.width) + " x " + std::to_string(image.height) + " pixels x " +
              std::to_string(render.samples) + " samples is an absurd image size (" + std::to_string(samples) +
              " samples; at most 2^28 = " + std::to_string(kMaxImageSamples) + ")");
}

Camera parse_camera(const jr::Node& node) {
  const jr::Object o(node, keys::camera);
  Camera c;
  // An orbit sets eye and target at every time (scene_animation.hpp), and
  // its view is checked there.
  const bool orbit = o.has("orbit");
  if (orbit) {
    jr::reject_key(o.node(), "eye", "is set by camera.orbit (leave it out)");
    jr::reject_key(o.node(), "target", "is set by camera.orbit (leave it out)");
  } else {
    c.eye = o.require("eye").vec3();
    c.target = o.require("target").vec3();
  }
  if (const auto up = o.get("up"))
    c.up = up->vec3();
  parse_projection(o, c);
  parse_clip_planes(o, c);
  if (!orbit)
    check_view(o, c);
  return c;
}

Render parse_render(const jr::Node& node) {
  const jr::Object o(node, keys::render);
  Render r;
  if (const auto refl = o.get("reflection"))
    r.reflection = refl->choose<Reflection>({{"phong", Reflection::phong}, {"blinn-phong", Reflection::blinn_phong}});
  if (const auto t = o.get("transparency")) {
    const jr::Object to(*t, keys::transparency);
    if (const auto m = to.get("method"))
      r.transparency = parse_transparency_method(*m);
    if (const auto layers = to.get("max_layers"))
      r.max_layers = static_cast<int>(layers->integer());
  }
  if (const auto s = o.get("samples")) {
    r.samples = static_cast<int>(s->integer());
    if (r.samples != 1 && r.samples != 4 && r.samples != 16)
      s->fail(std::to_string(r.samples) + " is not one of 1, 4, 16");
  }
  if (const auto pc = o.get("perspective_correct"))
    r.perspective_correct = pc->boolean();
  if (const auto f = o.get("texture_filter"))
    r.texture_filter = parse_texture_filter(*f);
  if (const auto a = o.get("anisotropy"))
    r.anisotropy = parse_anisotropy(*a);
  return r;
}

} // namespace clr::scene_sections
