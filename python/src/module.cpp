// clraster._clraster: the C++ library as Python sees it. The Python package
// (python/clraster/__init__.py) builds the public API on these pieces:
//   _Scene       a loaded clr::Scene (from a file or JSON text), plus objects
//                added from numpy arrays (numpy_scene.cpp)
//   _Renderer    clr::Renderer: prepare, render_frame -> (H, W, 3) float32,
//                stats as JSON text; the GIL is released while a frame renders
//   devices(), compare_arrays(), quality_preset_names()
// C++ exceptions become the package's exception classes: clr::SceneError ->
// clraster.SceneError (a ValueError with file, path and reason),
// clr::DeviceError -> clraster.DeviceError, clr::MemoryError ->
// clraster.OutOfMemoryError (also a Python MemoryError), any other clr::Error
// -> clraster.Error.
#include "numpy_scene.hpp"

#include "clraster/clraster.hpp"
#include "compare/image_compare.hpp"
#include "image/image_write.hpp"
#include "render/memory_budget.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>
#include <string>
#include <vector>

namespace py = pybind11;

namespace clr::python {
namespace {

// The RGB floats of a render as an (H, W, 3) array that owns them (no copy).
py::array_t<float> to_array(RenderResult&& result) {
  auto* pixels = new std::vector<float>(std::move(result.rgb));
  py::capsule owner(pixels, [](void* p) { delete static_cast<std::vector<float>*>(p); });
  const auto h = py::ssize_t(result.height), w = py::ssize_t(result.width);
  return py::array_t<float>(
      {h, w, py::ssize_t(3)},
      {w * 3 * py::ssize_t(sizeof(float)), 3 * py::ssize_t(sizeof(float)), py::ssize_t(sizeof(float))}, pixels->data(),
      owner);
}

class PyRenderer {
public:
  PyRenderer(const std::string& device, const std::string& aov, bool disk_cache, const std::string& cache_dir,
             double oit_memory_mib, std::uint64_t memory_limit, std::uint32_t lanes, std::uint32_t tile_height) {
    RenderOptions o;
    o.device = device;
    o.aov = aov;
    o.disk_cache = disk_cache;
    o.cache_dir = cache_dir;
    o.oit_memory_cap = std::size_t(oit_memory_mib * 1024.0 * 1024.0);
    o.memory_limit = memory_limit;
    o.lanes = lanes;             // 0: the measured default (RenderOptions::lanes)
    o.tile_height = tile_height; // checked by the plan: 8 or 16
    renderer_ = std::make_unique<Renderer>(o);
  }
  void prepare(const PyScene& scene) {
    Scene copy = scene.scene();
    py::gil_scoped_release unlocked;
    renderer_->prepare(copy);
  }
  py::array_t<float> render_frame(const std::optional<Camera>& camera) {
    RenderResult result;
    {
      py::gil_scoped_release unlocked;
      result = renderer_->render_frame(camera ? &*camera : nullptr);
    }
    return to_array(std::move(result));
  }
  std::string stats_json() const { return renderer_->stats().to_json(); }
  std::string describe_stats() const { return renderer_->stats().describe(); }
  std::string device_description() const { return renderer_->device_description(); }

private:
  std::unique_ptr<Renderer> renderer_;
};

FloatImage to_float_image(const py::array_t<float, py::array::c_style | py::array::forcecast>& a, const char* name) {
  if (a.ndim() != 3 || a.shape(2) < 1 || a.shape(2) > 4)
    throw py::value_error(std::string(name) + ": an (H, W, C) array with 1 to 4 channels is needed");
  FloatImage image{int(a.shape(1)), int(a.shape(0)), int(a.shape(2)), {}};
  image.pixels.assign(a.data(), a.data() + a.size());
  return to_rgb(image);
}

py::dict compare_arrays(const py::array_t<float, py::array::c_style | py::array::forcecast>& a,
                        const py::array_t<float, py::array::c_style | py::array::forcecast>& b, double threshold) {
  CompareOptions options;
  options.threshold = threshold;
  FloatImage fa = to_float_image(a, "a"), fb = to_float_image(b, "b");
  CompareResult r;
  {
    py::gil_scoped_release unlocked;
    r = compare_images(fa, fb, options);
  }
  py::dict d;
  d["rmse"] = r.rmse;
  d["psnr"] = r.psnr;
  d["max_abs"] = r.max_abs;
  d["over_threshold"] = r.share_over;
  d["pixels_over"] = r.pixels_over;
  d["threshold"] = r.threshold;
  d["ssim"] = r.ssim;
  d["nan_a"] = r.nan_a;
  d["nan_b"] = r.nan_b;
  d["inf_a"] = r.inf_a;
  d["inf_b"] = r.inf_b;
  return d;
}

py::array_t<float> read_image_file(const std::filesystem::path& path) {
  FloatImage image;
  {
    py::gil_scoped_release unlocked;
    image = read_image(path);
  }
  auto* pixels = new std::vector<float>(std::move(image.pixels));
  py::capsule owner(pixels, [](void* p) { delete static_cast<std::vector<float>*>(p); });
  const auto h = py::ssize_t(image.height), w = py::ssize_t(image.width), c = py::ssize_t(image.channels);
  const auto f = py::ssize_t(sizeof(float));
  return py::array_t<float>({h, w, c}, {w * c * f, c * f, f}, pixels->data(), owner);
}

void write_image_file(const std::filesystem::path& path,
                      const py::array_t<float, py::array::c_style | py::array::forcecast>& a, bool srgb) {
  if (a.ndim() != 3 || a.shape(2) < 1 || a.shape(2) > 4)
    throw py::value_error("write_image: an (H, W, C) array with 1 to 4 channels is needed");
  py::gil_scoped_release unlocked;
  write_image(path, int(a.shape(1)), int(a.shape(0)), int(a.shape(2)), a.data(), srgb);
}

py::list devices() {
  py::list out;
  for (const DeviceInfo& d : list_devices()) {
    py::dict e;
    e["id"] = std::to_string(d.platform_index) + ":" + std::to_string(d.device_index);
    e["platform"] = d.platform_name;
    e["name"] = d.device_name;
    e["version"] = d.device_version;
    e["driver"] = d.driver_version;
    e["cpu"] = d.is_cpu;
    e["int64_atomics"] = d.has_int64_atomics;
    e["fp64"] = d.has_fp64;
    e["global_memory_bytes"] = d.global_mem_bytes;
    e["max_allocation_bytes"] = d.max_alloc_bytes;
    e["description"] = d.describe();
    out.append(e);
  }
  return out;
}

// Raises the package's exception class `name` (defined in __init__.py).
void raise_package_error(const char* name, const py::tuple& args) {
  py::object cls = py::module_::import("clraster").attr(name);
  PyErr_SetObject(cls.ptr(), cls(*args).ptr());
}

void translate_errors(std::exception_ptr p) {
  try {
    if (p)
      std::rethrow_exception(p);
  } catch (const SceneError& e) {
    raise_package_error("SceneError", py::make_tuple(e.what(), e.file(), e.where(), e.reason()));
  } catch (const MemoryError& e) {
    raise_package_error("OutOfMemoryError", py::make_tuple(e.what(), e.needed(), e.budget(), e.code()));
  } catch (const DeviceError& e) {
    raise_package_error("DeviceError", py::make_tuple(e.what(), e.code()));
  } catch (const Error& e) {
    raise_package_error("Error", py::make_tuple(e.what()));
  } catch (const std::runtime_error& e) { // image files, caches: one-line messages too
    raise_package_error("Error", py::make_tuple(e.what()));
  }
}

} // namespace
} // namespace clr::python

PYBIND11_MODULE(_clraster, m) {
  using namespace clr::python;
  m.doc() = "clraster's C++ core; use the clraster package";
  py::register_exception_translator(translate_errors);
  bind_scene(m);
  py::class_<PyRenderer>(m, "_Renderer")
      .def(py::init<const std::string&, const std::string&, bool, const std::string&, double, std::uint64_t,
                    std::uint32_t, std::uint32_t>(),
           py::arg("device"), py::arg("aov"), py::arg("disk_cache"), py::arg("cache_dir"), py::arg("oit_memory_mib"),
           py::arg("memory_limit"), py::arg("lanes"), py::arg("tile_height"))
      .def("prepare", &PyRenderer::prepare)
      .def("render_frame", &PyRenderer::render_frame, py::arg("camera") = std::nullopt)
      .def("stats_json", &PyRenderer::stats_json)
      .def("describe_stats", &PyRenderer::describe_stats)
      .def("device_description", &PyRenderer::device_description);
  m.def("devices", &devices);
  m.def("read_image", &read_image_file, py::arg("path"));
  m.def("write_image", &write_image_file, py::arg("path"), py::arg("image"), py::arg("srgb"));
  m.def("compare_arrays", &compare_arrays, py::arg("a"), py::arg("b"), py::arg("threshold"));
  m.def("quality_preset_names", &clr::quality_preset_names);
  m.def("parse_memory_size", &clr::parse_memory_size, py::arg("text")); // std::invalid_argument -> ValueError
  m.attr("STATS_SCHEMA") = clr::kStatsSchema;
}
