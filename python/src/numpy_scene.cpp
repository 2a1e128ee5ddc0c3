// Scenes for Python: loading through the library, objects from numpy arrays.
// An added mesh is copied once into the scene's vectors (the renderer then
// flattens every mesh into its own device layout, as for meshes from files).
#include "numpy_scene.hpp"

#include "clraster/clraster.hpp"
#include "scene/normals.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <memory>
#include <string>

namespace py = pybind11;

namespace clr::python {
namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::uint32_t, py::array::c_style | py::array::forcecast>;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

[[noreturn]] void fail(const std::string& where, const std::string& reason) {
  throw SceneError("numpy mesh", where, reason);
}

void check_shape(const py::array& a, py::ssize_t columns, const std::string& name) {
  if (a.ndim() != 2 || a.shape(1) != columns)
    fail(name, "an (N, " + std::to_string(columns) + ") array is needed, got " + std::to_string(a.ndim()) +
                   " dimension(s)" + (a.ndim() == 2 ? " of " + std::to_string(a.shape(1)) + " columns" : ""));
}

template <class Vec> std::vector<Vec> rows_of(const FloatArray& a, const std::string& name) {
  constexpr int n = Vec::length();
  check_shape(a, n, name);
  std::vector<Vec> out(std::size_t(a.shape(0)));
  const float* p = a.data();
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int k = 0; k < n; ++k) {
      const float v = p[i * n + std::size_t(k)];
      if (!std::isfinite(v))
        fail(name + "[" + std::to_string(i) + "]", "not a finite number");
      out[i][k] = v;
    }
  return out;
}

std::vector<glm::uvec3> triangles_of(const IndexArray& a, std::size_t vertices) {
  check_shape(a, 3, "triangles");
  std::vector<glm::uvec3> out(std::size_t(a.shape(0)));
  const std::uint32_t* p = a.data();
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = p[i * 3 + std::size_t(k)];
      if (v >= vertices)
        fail("triangles[" + std::to_string(i) + "]",
             "vertex index " + std::to_string(v) + " past the " + std::to_string(vertices) + " positions");
      out[i][k] = v;
    }
  return out;
}

NormalWeighting weighting_named(const std::string& name) {
  if (name == "average")
    return NormalWeighting::average;
  if (name == "area")
    return NormalWeighting::area;
  if (name == "angle")
    return NormalWeighting::angle;
  fail("normals", "unknown weighting '" + name + "' (one of average, area, angle)");
}

glm::dmat4 transform_of(const std::optional<DoubleArray>& t) {
  if (!t)
    return glm::dmat4(1.0);
  if (t->ndim() != 2 || t->shape(0) != 4 || t->shape(1) != 4)
    fail("transform", "a 4x4 array is needed");
  glm::dmat4 m(1.0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      const double v = t->at(r, c);
      if (!std::isfinite(v))
        fail("transform", "not a finite number");
      m[c][r] = v; // numpy rows, GLM columns
    }
  // The scene format's rules for a matrix (an object's "transform": {"matrix"}).
  if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1)
    fail("transform", "must be affine: its last row must be 0, 0, 0, 1");
  const glm::dmat3 linear(m);
  const double scale = glm::length(linear[0]) * glm::length(linear[1]) * glm::length(linear[2]);
  if (!(std::abs(glm::determinant(linear)) > 1e-12 * scale))
    fail("transform", "is singular (its 3x3 part has zero determinant)");
  return m;
}

std::uint32_t material_index(const Scene& scene, const py::object& material) {
  if (py::isinstance<py::str>(material)) {
    const std::string name = material.cast<std::string>();
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
      if (scene.materials[i].name == name)
        return std::uint32_t(i);
    fail("material", "unknown material '" + name + "'");
  }
  const long long i = material.cast<long long>();
  if (i < 0 || std::size_t(i) >= scene.materials.size())
    fail("material",
         "index " + std::to_string(i) + " past the scene's " + std::to_string(scene.materials.size()) + " materials");
  return std::uint32_t(i);
}

void add_mesh(PyScene& self, const FloatArray& positions, const IndexArray& triangles,
              const std::optional<FloatArray>& normals, const std::optional<FloatArray>& uvs,
              const py::object& material, const std::optional<DoubleArray>& transform, const std::string& shading,
              const std::string& cull, bool casts_shadows, const std::string& normal_weighting) {
  Scene& scene = self.scene();
  auto mesh = std::make_shared<Mesh>();
  mesh->source = "numpy mesh";
  mesh->positions = rows_of<glm::vec3>(positions, "positions");
  mesh->triangles = triangles_of(triangles, mesh->positions.size());
  if (normals) {
    mesh->normals = rows_of<glm::vec3>(*normals, "normals");
    if (mesh->normals.size() != mesh->positions.size())
      fail("normals", "one per position is needed");
  } else {
    mesh->normals = compute_vertex_normals(mesh->positions, mesh->triangles, weighting_named(normal_weighting));
  }
  if (uvs) {
    mesh->uvs = rows_of<glm::vec2>(*uvs, "uvs");
    if (mesh->uvs.size() != mesh->positions.size())
      fail("uvs", "one per position is needed");
  }
  Object o;
  o.mesh = mesh;
  o.model = transform_of(transform);
  o.material_override = std::int32_t(material_index(scene, material));
  o.transparent = scene.materials[std::size_t(o.material_override)].alpha < 1.0f;
  if (shading == "flat")
    o.shading = Shading::flat;
  else if (shading == "gouraud")
    o.shading = Shading::gouraud;
  else if (shading == "phong")
    o.shading = Shading::phong;
  else
    fail("shading", "unknown shading '" + shading + "' (one of flat, gouraud, phong)");
  if (cull == "back")
    o.cull = Cull::back;
  else if (cull == "none")
    o.cull = Cull::none;
  else
    fail("cull", "unknown cull '" + cull + "' (one of back, none)");
  o.casts_shadows = casts_shadows;
  scene.objects.push_back(std::move(o));
}

std::vector<std::string> material_names(const PyScene& s) {
  std::vector<std::string> out;
  for (const Material& m : s.scene().materials)
    out.push_back(m.name);
  return out;
}

} // namespace

void bind_scene(py::module_& m) {
  py::class_<Camera>(m, "_Camera");
  py::class_<PyScene>(m, "_Scene")
      .def_static(
          "load_file",
          [](const std::filesystem::path& path, const std::vector<std::string>& overrides) {
            return PyScene(load_scene_file(path, overrides));
          },
          py::arg("path"), py::arg("overrides"))
      .def_static(
          "load_text",
          [](const std::string& text, const std::filesystem::path& base_dir, const std::string& label,
             const std::vector<std::string>& overrides) {
            return PyScene(load_scene_text(text, base_dir, label, overrides));
          },
          py::arg("text"), py::arg("base_dir"), py::arg("label"), py::arg("overrides"))
      .def("add_mesh", &add_mesh, py::arg("positions"), py::arg("triangles"), py::arg("normals"), py::arg("uvs"),
           py::arg("material"), py::arg("transform"), py::arg("shading"), py::arg("cull"), py::arg("casts_shadows"),
           py::arg("normal_weighting"))
      .def("apply_quality", [](PyScene& s, const std::string& preset) { apply_quality_preset(s.scene(), preset); })
      .def_property_readonly("width", [](const PyScene& s) { return s.scene().image.width; })
      .def_property_readonly("height", [](const PyScene& s) { return s.scene().image.height; })
      .def_property_readonly("object_count", [](const PyScene& s) { return s.scene().objects.size(); })
      .def_property_readonly("material_names", &material_names)
      .def_property_readonly("warnings", [](const PyScene& s) { return s.scene().warnings; })
      .def_property_readonly("camera", [](const PyScene& s) { return s.scene().camera; })
      .def("copy", [](const PyScene& s) { return PyScene(s.scene()); });
}

} // namespace clr::python
