// Matrices in double, converted to float only once composed.
#include "render/view_setup.hpp"

#include <cmath>

namespace clr {

glm::dmat4 look_at(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up) {
  glm::dvec3 f = glm::normalize(target - eye);
  glm::dvec3 s = glm::normalize(glm::cross(f, up));
  glm::dvec3 u = glm::cross(s, f);
  glm::dmat4 m(1.0);
  for (int i = 0; i < 3; ++i) {
    m[i][0] = s[i];
    m[i][1] = u[i];
    m[i][2] = -f[i];
  }
  m[3][0] = -glm::dot(s, eye);
  m[3][1] = -glm::dot(u, eye);
  m[3][2] = glm::dot(f, eye);
  return m;
}

clr_ViewParams camera_view_params(const Camera& camera, std::uint32_t width, std::uint32_t height) {
  clr_ViewParams v{};
  double aspect = double(width) / double(height);
  if (camera.projection == Projection::orthographic) {
    v.orthographic = 1;
    v.proj_y = float(2.0 / camera.ortho_height);
    v.proj_x = float(2.0 / (camera.ortho_height * aspect));
  } else {
    double t = std::tan(glm::radians(camera.fov_y_deg) * 0.5);
    v.proj_y = float(1.0 / t);
    v.proj_x = float(1.0 / (t * aspect));
  }
  v.near = float(camera.near);
  v.far = float(camera.far);
  v.width = width;
  v.height = height;
  v.tiles_x = (width + CLR_TILE_W - 1) / CLR_TILE_W;
  v.tiles_y = (height + CLR_TILE_H - 1) / CLR_TILE_H;
  return v;
}

std::vector<clr_ObjectXform> object_xforms(const Scene& scene, const SceneGeometry& geometry,
                                           const glm::dmat4& view, bool cull_back_faces) {
  std::vector<clr_ObjectXform> out;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& obj = scene.objects[i];
    glm::dmat4 mv = view * obj.model;
    glm::dmat3 nm = glm::transpose(glm::inverse(glm::dmat3(mv)));
    clr_ObjectXform x{};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c)
        x.mv[4 * r + c] = float(mv[c][r]);
      for (int c = 0; c < 3; ++c)
        x.normal[4 * r + c] = float(nm[c][r]);
    }
    x.first_vertex = geometry.objects[i].first_vertex;
    x.vertex_count = geometry.objects[i].vertex_count;
    x.shading = obj.shading == Shading::flat      ? CLR_SHADING_FLAT
                : obj.shading == Shading::gouraud ? CLR_SHADING_GOURAUD
                                                  : CLR_SHADING_PHONG;
    x.two_sided = obj.cull == Cull::none ? 1 : 0;
    x.cull_back = cull_back_faces && obj.cull == Cull::back ? 1 : 0;
    out.push_back(x);
  }
  return out;
}

namespace {

clr_Light device_light(const Light& l, const glm::dmat4& view) {
  clr_Light d{};
  glm::dvec3 p = glm::dvec3(view * glm::dvec4(l.position, 1.0));
  glm::dvec3 dir = glm::normalize(glm::dmat3(view) * l.direction);
  glm::vec3 i = l.rgb_intensity();
  for (int c = 0; c < 3; ++c) {
    d.position[c] = float(p[c]);
    d.direction[c] = float(dir[c]);
    d.intensity[c] = i[c];
    d.attenuation[c] = float(l.attenuation[c]);
  }
  d.cos_cutoff = float(l.cos_cutoff());
  d.exponent = float(l.exponent);
  d.type = l.type == LightType::directional ? CLR_LIGHT_DIRECTIONAL
           : l.type == LightType::spot      ? CLR_LIGHT_SPOT
                                            : CLR_LIGHT_POINT;
  d.shadow_slot = -1;
  return d;
}

} // namespace

LightSetup light_setup(const Scene& scene, const glm::dmat4& view) {
  LightSetup out;
  for (LightType type : {LightType::point, LightType::spot, LightType::directional})
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
      if (scene.lights[i].type == type) {
        out.lights.push_back(device_light(scene.lights[i], view));
        out.scene_index.push_back(int(i));
        if (type == LightType::point)
          ++out.params.point_count;
        else if (type == LightType::spot)
          ++out.params.spot_count;
        else
          ++out.params.directional_count;
      }
  for (const Light& l : scene.lights)
    if (l.type == LightType::ambient)
      for (int c = 0; c < 3; ++c)
        out.params.ambient[c] += l.rgb_intensity()[c];
  for (int c = 0; c < 3; ++c)
    out.params.background[c] = scene.image.background[c];
  return out;
}

} // namespace clr
