// clraster_limits: this machine's limits for the roofline table of
// docs/performance.md, measured with the micro-kernels of kernels/probe/limits.cl
// on the renderer's OpenCL device (clr::ClDevice, clr::ProgramCache, clr::Launcher).
//
//   clraster_limits [--reps N] [--json FILE] [--device SPEC] [--quick]
//
// Probes (device time from profiling events; repetitions interleaved round-robin
// over all probes, so a noisy period hits every probe alike; medians printed with
// [min..max]):
//   bandwidth   float4 copy of 256 MiB, GB/s counting read + write (and a 2-thread host
//               memcpy of the same size beside it)
//   phong       1920x1080, 16 pixels per work-item in float16 lanes, L point
//               lights (L = 1, 2, 4, 8), Blinn specular x^32 by squaring; Mpix/s,
//               and the fit time/pixel = fixed + per_light * L
//   phong_powr  the same at L = 4 with the renderer's exp2/log2 polynomial x^ns
//   atomics     atom_add / atom_min on 64-bit words and atomic_add on 32-bit
//               words, one per work-item on its own address, 4M per launch; Mops/s
//   raster      8160 tiles (1920x1080) x 64 triangles, each work-item one
//               16-sample row: edge tests + depth + 64-bit key min in registers,
//               32-bit and 64-bit edge lanes; G sample tests/s
//   launch      queued empty kernel (1000 back to back), us per launch
// Output lines: "limit <name> <value> <unit> [min..max]  <note>".
//
//   clraster_limits --counts SCENE [--set path=value ...]
// prints the scene's device geometry instead (clr::build_scene_geometry, the
// arrays the vertex stage reads): "counts vertices V stride S triangles T
// objects O" (V: every object's range padded to 16, what the vertex stage runs), for
// bench/roofline.py's bytes-moved estimates.
#include "cl/device.hpp"
#include "cl/launcher.hpp"
#include "cl/program_cache.hpp"
#include "render/scene_geometry.hpp"
#include "scene/scene_load.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

struct Probe {
  std::string name;
  std::function<double()> run_ms; // device ms of one repetition
  std::vector<double> ms;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.empty())
    return 0;
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double device_ms(clr::Launcher& l) {
  double ms = 0;
  for (const clr::StageTime& s : l.collect())
    ms += s.ms;
  return ms;
}

// Host calibration: a fixed amount of scalar work on two threads vs one, as in
// pocl-notes ("ratio ~1.0 = two free cores, ~2.0 = effectively one core").
double calibration_ratio() {
  auto work = [] {
    volatile double x = 1.0;
    for (int i = 0; i < 20000000; ++i)
      x = x * 1.0000001 + 1e-9;
  };
  auto t0 = std::chrono::steady_clock::now();
  work();
  double one = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t0 = std::chrono::steady_clock::now();
  std::thread a(work), b(work);
  a.join();
  b.join();
  double two = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return two / one;
}

} // namespace

int main(int argc, char** argv) {
  int reps = 7;
  std::string json_path, device_spec, counts_scene;
  std::vector<std::string> overrides;
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--reps" && i + 1 < argc)
      reps = std::max(1, std::atoi(argv[++i]));
    else if (a == "--json" && i + 1 < argc)
      json_path = argv[++i];
    else if (a == "--device" && i + 1 < argc)
      device_spec = argv[++i];
    else if (a == "--quick")
      quick = true;
    else if (a == "--counts" && i + 1 < argc)
      counts_scene = argv[++i];
    else if (a == "--set" && i + 1 < argc)
      overrides.push_back(argv[++i]);
    else {
      std::fprintf(stderr, "usage: clraster_limits [--reps N] [--json FILE] [--device SPEC] [--quick]\n"
                           "       clraster_limits --counts SCENE [--set path=value ...]\n");
      return a == "-h" || a == "--help" ? 0 : 2;
    }
  }
  if (quick)
    reps = std::min(reps, 3);
  if (!counts_scene.empty()) {
    try {
      clr::Scene scene = clr::load_scene_file(counts_scene, overrides);
      clr::SceneGeometry g = clr::build_scene_geometry(scene);
      std::uint64_t verts = 0;
      for (const clr::ObjectRange& o : g.objects)
        verts += o.vertex_count;
      std::printf("counts vertices %llu stride %u triangles %zu objects %zu\n", static_cast<unsigned long long>(verts),
                  g.vertex_stride, g.tris.size(), g.objects.size());
      return 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "clraster_limits: %s\n", e.what());
      return 1;
    }
  }
  try {
    clr::ClDevice device(device_spec);
    clr::ProgramCache cache(device, clr::ProgramCache::default_disk_dir());
    cl::Context& ctx = device.context();
    cl::CommandQueue& q = device.queue();
    const std::string file = "probe/limits.cl";
    std::printf("device: %s\n", device.info().describe().c_str());
    double calib0 = calibration_ratio();
    std::printf("# calib: 2-thread/1-thread host time ratio %.2f at start (1.0 = two free cores)\n", calib0);

    std::vector<Probe> probes;

    // Bandwidth: 256 MiB float4 copy.
    const std::size_t copy_bytes = std::size_t(256) << 20;
    cl::Buffer src(ctx, CL_MEM_READ_WRITE, copy_bytes), dst(ctx, CL_MEM_READ_WRITE, copy_bytes);
    cl::Kernel copy4 = cache.kernel(file, {}, "copy4");
    clr::set_args(copy4, src, dst);
    {
      std::vector<float> init(copy_bytes / sizeof(float), 1.0f);
      q.enqueueWriteBuffer(src, CL_TRUE, 0, copy_bytes, init.data());
      q.enqueueWriteBuffer(dst, CL_TRUE, 0, copy_bytes, init.data());
    }
    probes.push_back({"copy4",
                      [&] {
                        clr::Launcher l(q);
                        l.launch("copy", copy4, cl::NDRange(copy_bytes / 16), cl::NDRange(256));
                        return device_ms(l);
                      },
                      {}});

    // Host reference: memcpy of the same 256 MiB by two threads (pocl-notes: the copy kernel ~1.0x
    // of it).
    std::vector<char> host_a(copy_bytes, 1), host_b(copy_bytes, 2);
    probes.push_back({"memcpy2",
                      [&] {
                        auto t0 = std::chrono::steady_clock::now();
                        std::size_t half = copy_bytes / 2;
                        std::thread t([&] { std::memcpy(host_b.data(), host_a.data(), half); });
                        std::memcpy(host_b.data() + half, host_a.data() + half, half);
                        t.join();
                        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
                      },
                      {}});

    // Phong: 1920x1080, 16 pixels per work-item, work-groups of 1x8 work-items.
    const int W = 1920, H = 1080;
    cl::Buffer img(ctx, CL_MEM_READ_WRITE, std::size_t(W) * H * 4);
    std::vector<float> lights;
    for (int i = 0; i < 8; ++i) {
      float a = float(i) * 0.785f;
      float lp[4] = {3.0f * std::cos(a), 2.0f * std::sin(a), 2.0f + 0.3f * float(i), 0.0f};
      float lc[4] = {0.6f + 0.05f * float(i), 0.5f, 0.4f, 0.0f};
      lights.insert(lights.end(), lp, lp + 4);
      lights.insert(lights.end(), lc, lc + 4);
    }
    cl::Buffer light_buf(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, lights.size() * sizeof(float), lights.data());
    cl::Kernel phong = cache.kernel(file, {}, "phong16");
    cl::Kernel phong_powr = cache.kernel(file, {"PROBE_POWR"}, "phong16");
    const int phong_lights[] = {1, 2, 4, 8};
    for (int L : phong_lights) {
      probes.push_back({"phong_L" + std::to_string(L),
                        [&, L] {
                          clr::set_args(phong, img, W, H, light_buf, L, 32);
                          clr::Launcher l(q);
                          l.launch("phong", phong, cl::NDRange(W / 16, H), cl::NDRange(1, 8));
                          return device_ms(l);
                        },
                        {}});
    }
    probes.push_back({"phong_powr_L4",
                      [&] {
                        clr::set_args(phong_powr, img, W, H, light_buf, 4, 48);
                        clr::Launcher l(q);
                        l.launch("phong", phong_powr, cl::NDRange(W / 16, H), cl::NDRange(1, 8));
                        return device_ms(l);
                      },
                      {}});

    // Atomics: 4M per launch, own address each.
    const std::size_t n_atomic = std::size_t(1) << 22;
    cl::Buffer words(ctx, CL_MEM_READ_WRITE, n_atomic * 8);
    {
      std::vector<std::uint64_t> z(n_atomic, ~std::uint64_t(0) >> 1);
      q.enqueueWriteBuffer(words, CL_TRUE, 0, n_atomic * 8, z.data());
    }
    for (const char* k : {"atom_add64", "atom_min64", "atomic_add32"}) {
      cl::Kernel kernel = cache.kernel(file, {}, k);
      clr::set_args(kernel, words);
      probes.push_back({k,
                        [&, kernel]() mutable {
                          clr::Launcher l(q);
                          l.launch("atomic", kernel, cl::NDRange(n_atomic), cl::NDRange(256));
                          return device_ms(l);
                        },
                        {}});
    }

    // Raster: 8160 tiles x 64 triangles of ~20..60 samples across.
    const int tiles_x = W / 16, tiles_y = (H + 15) / 16, tiles = tiles_x * tiles_y, ntris = 64;
    std::vector<std::int32_t> tris(std::size_t(ntris) * 16, 0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(0, W), uy(0, H), ur(10, 30);
    for (int t = 0; t < ntris; ++t) {
      double cx = ux(rng), cy = uy(rng), r = ur(rng);
      std::int64_t vx[3], vy[3];
      for (int k = 0; k < 3; ++k) { // counter-clockwise in image space (y down): E >= 0 inside
        double ang = -2.0943951 * k + 0.3 * t;
        vx[k] = std::llround((cx + r * std::cos(ang)) * 256);
        vy[k] = std::llround((cy + r * std::sin(ang)) * 256);
      }
      std::int32_t* T = &tris[std::size_t(t) * 16];
      for (int e = 0; e < 3; ++e) {
        int i = (e + 1) % 3, j = (e + 2) % 3;
        std::int64_t a = vy[i] - vy[j], b = vx[j] - vx[i];
        std::int64_t c = -(a * vx[i] + b * vy[i]);
        T[e] = std::int32_t(a);
        T[3 + e] = std::int32_t(b);
        T[6 + e] = std::int32_t(c); // truncated: the probe only times the arithmetic
      }
      T[9] = t & 7;
      float z[4] = {0.3f, 0.5f, 0.7f, 1e-6f};
      std::memcpy(&T[10], z, sizeof z);
      T[14] = t;
    }
    cl::Buffer tri_buf(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, tris.size() * 4, tris.data());
    cl::Buffer raster_out(ctx, CL_MEM_READ_WRITE, std::size_t(tiles) * 256 * 8);
    for (const char* k : {"raster32", "raster64"}) {
      cl::Kernel kernel = cache.kernel(file, {}, k);
      clr::set_args(kernel, tri_buf, ntris, raster_out, tiles_x);
      probes.push_back({k,
                        [&, kernel]() mutable {
                          clr::Launcher l(q);
                          l.launch("raster", kernel, cl::NDRange(std::size_t(tiles) * 16), cl::NDRange(16));
                          return device_ms(l);
                        },
                        {}});
    }

    // Launch overhead: 1000 queued empty kernels, one finish (wall clock).
    cl::Kernel empty = cache.kernel(file, {}, "empty");
    clr::set_args(empty, img);
    probes.push_back({"launch",
                      [&] {
                        q.finish();
                        auto t0 = std::chrono::steady_clock::now();
                        for (int i = 0; i < 1000; ++i)
                          q.enqueueNDRangeKernel(empty, cl::NullRange, cl::NDRange(64), cl::NDRange(64));
                        q.finish();
                        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
                      },
                      {}});

    // Warm-up (JIT of every work-group function), then interleaved repetitions.
    for (Probe& p : probes)
      p.run_ms();
    for (int r = 0; r < reps; ++r)
      for (Probe& p : probes)
        p.ms.push_back(p.run_ms());
    double calib1 = calibration_ratio();
    std::printf("# calib: ratio %.2f at end\n", calib1);

    std::map<std::string, Probe*> by;
    for (Probe& p : probes)
      by[p.name] = &p;
    struct Limit {
      std::string name;
      double value, lo, hi;
      std::string unit, note;
    };
    std::vector<Limit> out;
    // value = k / ms: the best time gives the highest rate.
    auto rate = [&](const std::string& probe, const std::string& name, double k, const std::string& unit,
                    const std::string& note) {
      const Probe& p = *by[probe];
      double med = median(p.ms);
      double mn = *std::min_element(p.ms.begin(), p.ms.end()), mx = *std::max_element(p.ms.begin(), p.ms.end());
      out.push_back({name, k / med, k / mx, k / mn, unit, note});
    };
    rate("copy4", "bandwidth", 2.0 * double(copy_bytes) / 1e6, "GB/s", "float4 copy, 256 MiB, read + write counted");
    rate("memcpy2", "host_memcpy_2thr", 2.0 * double(copy_bytes) / 1e6, "GB/s",
         "host memcpy of 256 MiB on 2 threads (reference for the copy kernel)");
    for (int L : phong_lights)
      rate("phong_L" + std::to_string(L), "phong_L" + std::to_string(L), double(W) * H / 1e3, "Mpix/s",
           "float16 Blinn-Phong, " + std::to_string(L) + " point light(s), x^32 by squaring, 1920x1080");
    rate("phong_powr_L4", "phong_powr_L4", double(W) * H / 1e3, "Mpix/s",
         "same, 4 lights, x^48 by the exp2/log2 polynomials of lib/fastmath.clh");
    rate("atom_add64", "atom_add64", double(n_atomic) / 1e3, "Mops/s", "64-bit atom_add, own address");
    rate("atom_min64", "atom_min64", double(n_atomic) / 1e3, "Mops/s", "64-bit atom_min, own address");
    rate("atomic_add32", "atomic_add32", double(n_atomic) / 1e3, "Mops/s", "32-bit atomic_add, own address");
    double tests = double(tiles) * 256 * ntris;
    rate("raster32", "raster32", tests / 1e6, "Gtests/s",
         "16-lane int32 edge tests + depth + 64-bit key min, 64 tris x 8160 tiles");
    rate("raster64", "raster64", tests / 1e6, "Gtests/s", "same in int64 lanes (triangles > 96 samples)");
    {
      const Probe& p = *by["launch"];
      double med = median(p.ms) / 1000.0 * 1000.0; // ms per 1000 launches = us per launch
      out.push_back({"launch", med, *std::min_element(p.ms.begin(), p.ms.end()),
                     *std::max_element(p.ms.begin(), p.ms.end()), "us",
                     "queued empty kernel, 1000 back to back (wall)"});
    }
    // Phong fit: ns per pixel = fixed + per_light * L (least squares over L = 1, 2, 4, 8).
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int L : phong_lights) {
      double ns = median(by["phong_L" + std::to_string(L)]->ms) * 1e6 / (double(W) * H);
      sx += L;
      sy += ns;
      sxx += double(L) * L;
      sxy += double(L) * ns;
    }
    double n = double(std::size(phong_lights));
    double per_light = (n * sxy - sx * sy) / (n * sxx - sx * sx), fixed = (sy - per_light * sx) / n;
    out.push_back({"phong_ns_fixed", fixed, fixed, fixed, "ns/pixel", "fit: per-pixel cost without lights"});
    out.push_back({"phong_ns_per_light", per_light, per_light, per_light, "ns/pixel/light",
                   "fit: cost of one point light per pixel"});

    for (const Limit& l : out)
      std::printf("limit %-20s %10.3f %-14s [%.3f..%.3f]  %s\n", l.name.c_str(), l.value, l.unit.c_str(),
                  std::min(l.lo, l.hi), std::max(l.lo, l.hi), l.note.c_str());
    if (!json_path.empty()) {
      std::ofstream js(json_path);
      js << "{\n  \"device\": \"" << device.info().describe() << "\",\n  \"reps\": " << reps << ",\n  \"calib\": ["
         << calib0 << ", " << calib1 << "],\n  \"limits\": {\n";
      for (std::size_t i = 0; i < out.size(); ++i)
        js << "    \"" << out[i].name << "\": {\"value\": " << out[i].value
           << ", \"min\": " << std::min(out[i].lo, out[i].hi) << ", \"max\": " << std::max(out[i].lo, out[i].hi)
           << ", \"unit\": \"" << out[i].unit << "\", \"note\": \"" << out[i].note << "\"}"
           << (i + 1 < out.size() ? ",\n" : "\n");
      js << "  }\n}\n";
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "clraster_limits: %s\n", e.what());
    return 1;
  }
  return 0;
}
