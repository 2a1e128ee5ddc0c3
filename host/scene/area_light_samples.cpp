// Consumes a Light; produces the world-space positions of its area-light
// samples in the documented, deterministic order (see the header for the
// pattern). Used by the reference renderer and the rasterizer alike.
#include "scene/area_light_samples.hpp"

#include <cmath>

namespace clr {
namespace {

// Samples per row for the stratified-rows layout: R rows, the first N % R one longer.
std::vector<int> row_lengths(int samples) {
  const int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(samples))));
  if (k * k == samples)
    return std::vector<int>(static_cast<std::size_t>(k), k);
  int rows = static_cast<int>(std::floor(std::sqrt(static_cast<double>(samples))));
  // Guard floating-point sqrt for large N (floor(sqrt) can be off by one).
  while (rows * rows > samples)
    --rows;
  while ((rows + 1) * (rows + 1) <= samples)
    ++rows;
  std::vector<int> lengths(static_cast<std::size_t>(rows), samples / rows);
  for (int j = 0; j < samples % rows; ++j)
    ++lengths[static_cast<std::size_t>(j)];
  return lengths;
}

} // namespace

void area_light_axes(const glm::dvec3& direction, glm::dvec3& u, glm::dvec3& v) {
  const glm::dvec3 d = glm::normalize(direction);
  const glm::dvec3 a = std::abs(d.y) > 0.9999 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  u = glm::normalize(glm::cross(a, d));
  v = glm::cross(d, u);
}

std::vector<glm::dvec3> area_light_sample_positions(const Light& light, int samples) {
  if (light.type == LightType::ambient || light.type == LightType::directional)
    return {};
  if (!light.area || samples <= 1)
    return {light.position};
  glm::dvec3 u, v;
  area_light_axes(light.direction, u, v);
  const double w = light.area->size.x, h = light.area->size.y;
  const std::vector<int> lengths = row_lengths(samples);
  const double rows = static_cast<double>(lengths.size());
  std::vector<glm::dvec3> points;
  points.reserve(static_cast<std::size_t>(samples));
  for (std::size_t j = 0; j < lengths.size(); ++j) {
    const double fv = (static_cast<double>(j) + 0.5) / rows - 0.5;
    for (int i = 0; i < lengths[j]; ++i) {
      const double fu = (i + 0.5) / lengths[j] - 0.5;
      points.push_back(light.position + fu * w * u + fv * h * v);
    }
  }
  return points;
}

std::vector<glm::dvec3> area_light_sample_positions(const Light& light) {
  return area_light_sample_positions(light, light.area ? light.area->samples : 1);
}

} // namespace clr
