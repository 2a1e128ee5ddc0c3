// Renders a scene built in memory through the installed library and checks
// two pixels: a red quad lit head-on in the middle, the background in a corner.
// Exit 0 when both are as expected; prints what it saw otherwise.
#include <clraster/clraster.hpp>

#include <cstdio>
#include <memory>

int main() {
  clr::Scene scene;
  scene.path = "consumer";
  scene.image.width = 32;
  scene.image.height = 32;
  scene.image.background = glm::vec3(0.0f, 0.0f, 1.0f);
  scene.camera.eye = {0, 0, 3};
  clr::Material red;
  red.name = "red";
  red.ka = glm::vec3(0.0f);
  red.kd = glm::vec3(1.0f, 0.0f, 0.0f);
  scene.materials.push_back(red);
  clr::Light light; // a point light at the eye: N.L = 1 at the quad's centre
  light.position = {0, 0, 3};
  light.attenuation = {1, 0, 0}; // no fall-off
  scene.lights.push_back(light);
  auto quad = std::make_shared<clr::Mesh>();
  quad->source = "in-memory quad";
  quad->positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  quad->normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  quad->triangles = {{0, 1, 2}, {0, 2, 3}};
  clr::Object object;
  object.mesh = quad;
  object.material_override = 0;
  scene.objects.push_back(object);
  try {
    clr::Renderer renderer;
    clr::RenderResult image = renderer.render(scene);
    auto pixel = [&](int x, int y) { return &image.rgb[3 * (std::size_t(y) * image.width + x)]; };
    const float* centre = pixel(16, 16);
    const float* corner = pixel(0, 0);
    std::printf("consumer: %s\n  centre %.4f %.4f %.4f, corner %.4f %.4f %.4f\n", renderer.device_description().c_str(),
                centre[0], centre[1], centre[2], corner[0], corner[1], corner[2]);
    bool ok = centre[0] > 0.9f && centre[1] == 0.0f && centre[2] == 0.0f && corner[0] == 0.0f && corner[2] == 1.0f;
    return ok ? 0 : 1;
  } catch (const clr::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
