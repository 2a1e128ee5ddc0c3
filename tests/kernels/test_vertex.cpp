// Vertex stage against GLM in double: view-space position and normal,
// homogeneous sample-space coordinates, for several objects with different
// transforms (including a mirrored one) and a perspective and an orthographic view.
#include "passes/vertex_pass.hpp"
#include "render/scene_geometry.hpp"
#include "render/view_setup.hpp"
#include "support/cl_fixture.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <random>

namespace clr::test {
namespace {

std::shared_ptr<Mesh> random_mesh(std::mt19937& rng, int n) {
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  auto m = std::make_shared<Mesh>();
  for (int i = 0; i < n; ++i) {
    m->positions.emplace_back(u(rng), u(rng), u(rng));
    m->normals.push_back(glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0.01f)));
  }
  for (int i = 0; i + 2 < n; i += 3)
    m->triangles.emplace_back(i, i + 1, i + 2);
  m->tri_material.assign(m->triangles.size(), 0);
  return m;
}

Scene test_scene(std::mt19937& rng, bool ortho) {
  Scene s;
  s.image = {40, 30, glm::vec3(0.0f)};
  s.camera.eye = {1, 2, 9};
  s.camera.target = {0, 0.5, 0};
  s.camera.projection = ortho ? Projection::orthographic : Projection::perspective;
  s.camera.ortho_height = 6;
  s.materials.push_back(Material{});
  glm::dmat4 transforms[3] = {glm::dmat4(1.0),
                              glm::rotate(glm::translate(glm::dmat4(1.0), {1, -2, 0.5}), 0.7, glm::dvec3(0.3, 1, 0.2)),
                              glm::scale(glm::dmat4(1.0), {-1.5, 0.5, 2.0})}; // mirrored, non-uniform
  for (const glm::dmat4& t : transforms) {
    Object o;
    o.mesh = random_mesh(rng, 37); // not a multiple of the 16-vertex block
    o.model = t;
    s.objects.push_back(o);
  }
  return s;
}

class VertexTest : public ClTest, public ::testing::WithParamInterface<bool> {};

TEST_P(VertexTest, MatchesGlmInDouble) {
  std::mt19937 rng(7);
  bool ortho = GetParam();
  Scene scene = test_scene(rng, ortho);
  SceneGeometry g = build_scene_geometry(scene);
  SceneBuffers sb;
  ViewBuffers vb;
  upload(sb.mesh_pos, g.positions);
  upload(sb.mesh_nrm, g.normals);
  upload(sb.block_object, g.block_object);
  sb.vertex_stride = g.vertex_stride;
  sb.block_count = g.vertex_stride / CLR_VERTEX_BLOCK;
  glm::dmat4 view = look_at(scene.camera.eye, scene.camera.target, scene.camera.up);
  upload(vb.xforms, object_xforms(scene, g, view, true));
  vb.counters.reserve(ctx(), kCounterStride);
  vb.select_view(0, scene.objects.size());
  vb.vtx.reserve(ctx(), std::size_t(CLR_VTX_FLOATS) * g.vertex_stride);
  clr_ViewParams params = camera_view_params(scene.camera, 40, 30);
  FeaturePlan plan = make_feature_plan(scene);
  VertexPass pass(cache(), plan, false);
  Launcher l(queue());
  pass.transform(l, sb, vb, params);
  l.collect();
  std::vector<float> vtx = download(vb.vtx, std::size_t(CLR_VTX_FLOATS) * g.vertex_stride);
  std::size_t stride = g.vertex_stride;
  double t = std::tan(glm::radians(scene.camera.fov_y_deg) / 2), aspect = 40.0 / 30.0;
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    glm::dmat4 mv = view * scene.objects[o].model;
    glm::dmat3 nm = glm::transpose(glm::inverse(glm::dmat3(mv)));
    const Mesh& mesh = *scene.objects[o].mesh;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      std::size_t v = g.objects[o].first_vertex + i;
      glm::dvec3 p = glm::dvec3(mv * glm::dvec4(glm::dvec3(mesh.positions[i]), 1.0));
      glm::dvec3 n = glm::normalize(nm * glm::dvec3(mesh.normals[i]));
      double d = -p.z, w = ortho ? 1.0 : d;
      double xc = ortho ? p.x * 2 / (6 * aspect) : p.x / (t * aspect);
      double yc = ortho ? p.y * 2 / 6 : p.y / t;
      double want[CLR_VTX_COMPONENTS] = {(xc + w) * 20, (w - yc) * 15, w, d, p.x, p.y, p.z, n.x, n.y, n.z};
      for (int k = 0; k < CLR_VTX_COMPONENTS; ++k) {
        double scale = k < 2 ? 40.0 * std::max(1.0, std::abs(w)) : std::max(1.0, std::abs(want[k]));
        ASSERT_NEAR(vtx[CLR_VTX_AT(k, v, stride)], want[k], 2e-6 * scale * 8)
            << "object " << o << " vertex " << i << " component " << k;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Projection, VertexTest, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Orthographic" : "Perspective"; });

} // namespace
} // namespace clr::test
