// Texture sampling (kernels/lib/texture_sample.clh) and the texture
// coordinates shading interpolates (lib/material_maps.clh), through
// kernels/probe/texture_probe.cl, against double-precision evaluations on the
// host: each filter under each wrap mode on a random odd-sized texture, the
// interpolated coordinates and their analytic derivatives on a perspective
// plane, and the mip level trilinear filtering picks there against the
// analytic footprint.
#include "reference/texture_lookup.hpp"
#include "render/texture_upload.hpp"
#include "scene/texture_load.hpp"
#include "support/cl_fixture.hpp"

#include <array>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace clr::test {
namespace {

// ---- the double-precision host evaluation of docs/scene-format-extensions.md, "Textures" ----
struct Lookup {
  double u, v, dudx, dvdx, dudy, dvdy;
};

TextureWrap wrap_of(std::uint32_t code) {
  return code == CLR_WRAP_CLAMP    ? TextureWrap::clamp
         : code == CLR_WRAP_MIRROR ? TextureWrap::mirror
                                   : TextureWrap::repeat;
}

glm::dvec4 nearest(const TextureImage::Level& l, double u, double v, std::uint32_t w) {
  const double x = ref::wrap_texel(std::floor(u * l.width), l.width, wrap_of(w));
  const double y = ref::wrap_texel(std::floor((1 - v) * l.height), l.height, wrap_of(w));
  return glm::dvec4(l.texels[std::size_t(y) * std::size_t(l.width) + std::size_t(x)]);
}

glm::dvec4 bilinear(const TextureImage::Level& l, double u, double v, std::uint32_t w) {
  return ref::bilinear_lookup(l, {u, v}, wrap_of(w));
}

glm::dvec4 trilinear(const TextureImage& t, double lambda, double u, double v, std::uint32_t w) {
  const double top = double(t.levels.size() - 1), lod = std::clamp(lambda, 0.0, top);
  const double l0 = std::floor(lod), f = lod - l0;
  const glm::dvec4 a = bilinear(t.levels[std::size_t(l0)], u, v, w);
  return f == 0 ? a : glm::mix(a, bilinear(t.levels[std::size_t(std::min(l0 + 1, top))], u, v, w), f);
}

// The footprint's axes in level-0 texels.
std::pair<double, double> footprint(const TextureImage& t, const Lookup& q) {
  const double W = t.levels[0].width, H = t.levels[0].height;
  return {std::hypot(q.dudx * W, q.dvdx * H), std::hypot(q.dudy * W, q.dvdy * H)};
}

double probe_count(double rx, double ry, int aniso) {
  return std::max(1.0, std::min(std::ceil(std::max(rx, ry) / std::max(std::min(rx, ry), 1e-30)), double(aniso)));
}

glm::dvec4 reference(const TextureImage& t, const Lookup& q, std::uint32_t filter, std::uint32_t w, int aniso) {
  if (filter == CLR_FILTER_NEAREST)
    return nearest(t.levels[0], q.u, q.v, w);
  if (filter == CLR_FILTER_BILINEAR)
    return bilinear(t.levels[0], q.u, q.v, w);
  const auto [rx, ry] = footprint(t, q);
  if (filter == CLR_FILTER_TRILINEAR)
    return trilinear(t, std::log2(std::max({rx, ry, 1e-30})), q.u, q.v, w);
  const double n = probe_count(rx, ry, aniso), rmax = std::max(rx, ry);
  const double lambda = std::log2(std::max(rmax / n, 1e-30));
  const double du = rx >= ry ? q.dudx : q.dudy, dv = rx >= ry ? q.dvdx : q.dvdy;
  glm::dvec4 sum(0.0);
  for (int i = 0; i < int(n); ++i) {
    const double o = (i + 0.5) / n - 0.5;
    sum += trilinear(t, lambda, q.u + o * du, q.v + o * dv, w);
  }
  return sum / n;
}

// ---- the probes ----
class TextureSampleTest : public ClTest {
protected:
  // The device arrays of a scene whose one material's map_kd is `image`.
  TextureArrays arrays_of(const std::shared_ptr<const TextureImage>& image) {
    Scene s;
    Material m;
    m.maps.kd = image;
    s.materials.push_back(m);
    Object o; // a material no object uses has no texture in the arrays
    o.mesh = std::make_shared<Mesh>();
    o.material_override = 0;
    s.objects.push_back(o);
    const TextureArrays a = build_texture_arrays(s);
    EXPECT_EQ(a.textures.size(), 1u);
    return a;
  }

  // `ids`: the texture per lookup (default: texture 0 for all).
  std::vector<glm::dvec4> sample(const TextureArrays& a, const std::vector<Lookup>& qs, std::uint32_t filter,
                                 std::uint32_t wrap, std::uint32_t aniso, std::vector<std::uint32_t> ids = {}) {
    const std::size_t n = (qs.size() + CLR_BLOCK - 1) / CLR_BLOCK * CLR_BLOCK;
    std::vector<float> in(6 * n, 0.0f);
    for (std::size_t i = 0; i < qs.size(); ++i) {
      const double v[6] = {qs[i].u, qs[i].v, qs[i].dudx, qs[i].dvdx, qs[i].dudy, qs[i].dvdy};
      for (int k = 0; k < 6; ++k)
        in[std::size_t(k) * n + i] = float(v[k]);
    }
    DeviceBuffer<clr_Texture> textures("textures");
    DeviceBuffer<clr_TexLevel> levels("levels");
    DeviceBuffer<float> b_in("in"), b_out("out");
    DeviceBuffer<std::uint32_t> texels("texels");
    DeviceBuffer<std::uint32_t> tex("tex");
    upload(textures, a.textures);
    upload(levels, a.levels);
    upload(texels, a.texels);
    upload(b_in, in);
    ids.resize(n, 0u);
    upload(tex, ids);
    b_out.reserve(ctx(), 4 * n);
    const std::vector<std::string> format =
        a.float_texels ? std::vector<std::string>{"CLR_TEX_FLOAT"} : std::vector<std::string>{};
    cl::Kernel k = cache().kernel("probe/texture_probe.cl", format, "texture_sample_probe");
    set_args(k, textures.buffer(), levels.buffer(), texels.buffer(), tex.buffer(), b_in.buffer(), cl_uint(n), wrap,
             filter, aniso, b_out.buffer());
    Launcher l(queue());
    l.launch("probe", k, cl::NDRange(n / CLR_BLOCK), cl::NDRange(1));
    l.collect();
    const std::vector<float> out = download(b_out, 4 * n);
    std::vector<glm::dvec4> rgba(qs.size());
    for (std::size_t i = 0; i < qs.size(); ++i)
      rgba[i] = {out[i], out[n + i], out[2 * n + i], out[3 * n + i]};
    return rgba;
  }
};

std::shared_ptr<TextureImage> random_texture(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  TextureImage::Level base{w, h, {}};
  for (int i = 0; i < w * h; ++i)
    base.texels.emplace_back(unit(rng), unit(rng), unit(rng), unit(rng));
  auto t = std::make_shared<TextureImage>();
  t->levels = build_mip_pyramid(std::move(base));
  return t;
}

// Lookups away from the float/double decision boundaries of the filter (a
// texel edge for nearest, an integer probe count for anisotropic), where one
// rounding may pick the other side.
bool near_a_boundary(const TextureImage& t, const Lookup& q, std::uint32_t filter, int aniso) {
  auto close = [](double x) { return std::abs(x - std::round(x)) < 1e-3; };
  if (filter == CLR_FILTER_NEAREST)
    return close(q.u * t.levels[0].width) || close((1 - q.v) * t.levels[0].height);
  if (filter == CLR_FILTER_ANISOTROPIC) {
    const auto [rx, ry] = footprint(t, q);
    return close(std::max(rx, ry) / std::min(rx, ry)) && std::max(rx, ry) / std::min(rx, ry) < aniso + 1;
  }
  return false;
}

TEST_F(TextureSampleTest, EveryFilterAndWrapModeMatchesTheDoubleEvaluation) {
  const auto tex = random_texture(37, 23, 5); // odd sides: the pyramid's odd-edge path
  ASSERT_EQ(tex->levels.size(), 6u);
  const TextureArrays a = arrays_of(tex);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-2.0, 3.0), angle(0.0, 6.283185307179586), mag(-9.0, -1.0);
  std::vector<Lookup> qs;
  for (int i = 0; i < 1024; ++i) {
    // Footprints from far below a texel to a few hundred texels, any shape and orientation.
    const double a1 = angle(rng), l1 = std::exp2(mag(rng)), l2 = l1 * std::exp2(std::abs(mag(rng) + 5));
    qs.push_back({coord(rng), coord(rng), l1 * std::cos(a1), l1 * std::sin(a1), -l2 * std::sin(a1), l2 * std::cos(a1)});
  }
  for (std::uint32_t filter : {CLR_FILTER_NEAREST, CLR_FILTER_BILINEAR, CLR_FILTER_TRILINEAR, CLR_FILTER_ANISOTROPIC})
    for (std::uint32_t w : {CLR_WRAP_REPEAT, CLR_WRAP_CLAMP, CLR_WRAP_MIRROR}) {
      const int aniso = filter == CLR_FILTER_ANISOTROPIC ? 8 : 1;
      const std::vector<glm::dvec4> got = sample(a, qs, filter, w, std::uint32_t(aniso));
      int compared = 0;
      for (std::size_t i = 0; i < qs.size(); ++i) {
        if (near_a_boundary(*tex, qs[i], filter, aniso))
          continue;
        ++compared;
        const glm::dvec4 want = reference(*tex, qs[i], filter, w, aniso);
        for (int c = 0; c < 4; ++c)
          ASSERT_NEAR(got[i][c], want[c], 2e-4) << "filter " << filter << " wrap " << w << " lookup " << i << " ("
                                                << qs[i].u << ", " << qs[i].v << ") channel " << c;
      }
      EXPECT_GT(compared, 900) << "filter " << filter;
    }
}

TEST_F(TextureSampleTest, LanesWithoutATextureGiveOneBesideTexturedLanes) {
  const auto tex = random_texture(8, 8, 1);
  const TextureArrays a = arrays_of(tex);
  std::vector<Lookup> qs;
  std::vector<std::uint32_t> ids;
  for (int i = 0; i < 32; ++i) {
    qs.push_back({0.1 + 0.02 * i, 0.3, 1e-3, 0, 0, 1e-3});
    ids.push_back(i % 3 == 0 || i >= 16 ? CLR_NO_TEXTURE : 0u); // the second block has none at all
  }
  const std::vector<glm::dvec4> got = sample(a, qs, CLR_FILTER_TRILINEAR, CLR_WRAP_REPEAT, 1, ids);
  for (std::size_t i = 0; i < qs.size(); ++i) {
    const glm::dvec4 want =
        ids[i] == CLR_NO_TEXTURE ? glm::dvec4(1.0) : reference(*tex, qs[i], CLR_FILTER_TRILINEAR, CLR_WRAP_REPEAT, 1);
    for (int c = 0; c < 4; ++c)
      ASSERT_NEAR(got[i][c], want[c], 2e-4) << "lookup " << i;
  }
}

// A floor y = -1 under a camera at the origin looking down -z, focal length
// f sample steps, centre (cx, cy); (u, v) = (x, -z) in world units. The
// sample (sx, sy) below the horizon (b = (sy - cy) / f > 0, a = (sx - cx) / f)
// sees u = a / b, v = 1 / b, so du/dx = 1 / (f b), du/dy = -a / (f b^2),
// dv/dx = 0, dv/dy = -1 / (f b^2).
struct FloorView {
  double f = 300, cx = 160, cy = 20;
  Lookup at(double sx, double sy) const {
    const double a = (sx - cx) / f, b = (sy - cy) / f;
    return {a / b, 1 / b, 1 / (f * b), 0, -a / (f * b * b), -1 / (f * b * b)};
  }
};

class FloorUvTest : public TextureSampleTest {
protected:
  // The probe's (u, v) and derivatives at the samples, on one floor triangle.
  std::vector<Lookup> interpolate(const FloorView& view, const std::vector<glm::dvec2>& samples) {
    const std::uint32_t stride = CLR_BLOCK;
    std::vector<float> vtx(CLR_VTX_FLOATS * stride, 0.0f), uvs(2 * stride, 0.0f);
    const glm::dvec3 p[3] = {{-60, -1, -0.5}, {60, -1, -0.5}, {0, -1, -1000}};
    for (std::uint32_t v = 0; v < 3; ++v) {
      const double d = -p[v].z;
      vtx[CLR_VTX_AT(CLR_VTX_X, v, stride)] = float(view.cx * d + view.f * p[v].x);
      vtx[CLR_VTX_AT(CLR_VTX_Y, v, stride)] = float(view.cy * d - view.f * p[v].y);
      vtx[CLR_VTX_AT(CLR_VTX_W, v, stride)] = float(d);
      vtx[CLR_VTX_AT(CLR_VTX_D, v, stride)] = float(d);
      uvs[v] = float(p[v].x);
      uvs[stride + v] = float(-p[v].z);
    }
    clr_ObjectXform x{};
    x.shading = CLR_SHADING_PHONG;
    const std::size_t n = (samples.size() + CLR_BLOCK - 1) / CLR_BLOCK * CLR_BLOCK;
    std::vector<float> pos(2 * n, 0.0f);
    for (std::size_t i = 0; i < samples.size(); ++i)
      pos[i] = float(samples[i].x), pos[n + i] = float(samples[i].y);
    DeviceBuffer<cl_uint4> tris("tris");
    DeviceBuffer<clr_ObjectXform> xforms("xforms");
    DeviceBuffer<float> b_vtx("vtx"), b_uvs("uvs"), b_pos("pos"), b_out("out");
    DeviceBuffer<cl_float4> normals("tri_normal");
    DeviceBuffer<std::uint32_t> mats("tri_material"), tri("tri");
    DeviceBuffer<clr_MaterialMaps> maps("mat_maps");
    clr_MaterialMaps textured{}; // material 0 has a map_kd: tri_lanes interpolates its coordinates
    textured.tex[CLR_MAP_KD] = 0;
    textured.tex[CLR_MAP_KS] = textured.tex[CLR_MAP_KE] = textured.tex[CLR_MAP_D] = CLR_NO_TEXTURE;
    upload(maps, {textured});
    upload(tris, {cl_uint4{{0, 1, 2, 0}}});
    upload(xforms, {x});
    upload(b_vtx, vtx);
    upload(b_uvs, uvs);
    upload(normals, {cl_float4{{0, 1, 0, 0}}});
    upload(mats, {0u});
    upload(tri, std::vector<std::uint32_t>(n, 0u));
    upload(b_pos, pos);
    b_out.reserve(ctx(), 6 * n);
    cl::Kernel k = cache().kernel("probe/texture_probe.cl", {}, "uv_probe");
    set_args(k, tris.buffer(), xforms.buffer(), b_vtx.buffer(), stride, normals.buffer(), mats.buffer(), b_uvs.buffer(),
             maps.buffer(), tri.buffer(), b_pos.buffer(), cl_uint(n), b_out.buffer());
    Launcher l(queue());
    l.launch("probe", k, cl::NDRange(n / CLR_BLOCK), cl::NDRange(1));
    l.collect();
    const std::vector<float> out = download(b_out, 6 * n);
    std::vector<Lookup> got;
    for (std::size_t i = 0; i < samples.size(); ++i)
      got.push_back({out[i], out[3 * n + i], out[n + i], out[4 * n + i], out[2 * n + i], out[5 * n + i]});
    return got;
  }

  std::vector<glm::dvec2> floor_samples(const FloorView& view) {
    std::vector<glm::dvec2> s;
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) // rows from just below the horizon (grazing) to steep
        s.push_back({20.5 + 18.0 * x, view.cy + 0.7 + 14.0 * y * y / 15.0});
    return s;
  }
};

TEST_F(FloorUvTest, CoordinatesArePerspectiveCorrectAndDerivativesAnalytic) {
  const FloorView view;
  const std::vector<glm::dvec2> samples = floor_samples(view);
  const std::vector<Lookup> got = interpolate(view, samples);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Lookup want = view.at(samples[i].x, samples[i].y);
    const double scale = std::abs(want.v); // every value is at most v (u) or v^2 / f (derivatives) in size
    EXPECT_NEAR(got[i].u, want.u, 2e-5 * scale) << "sample " << i;
    EXPECT_NEAR(got[i].v, want.v, 2e-5 * scale) << "sample " << i;
    const double dscale = scale * scale / view.f;
    EXPECT_NEAR(got[i].dudx, want.dudx, 1e-4 * dscale) << "sample " << i;
    EXPECT_NEAR(got[i].dvdx, want.dvdx, 1e-4 * dscale) << "sample " << i;
    EXPECT_NEAR(got[i].dudy, want.dudy, 1e-4 * dscale) << "sample " << i;
    EXPECT_NEAR(got[i].dvdy, want.dvdy, 1e-4 * dscale) << "sample " << i;
  }
}

// A 256^2 pyramid whose level k is k everywhere: a trilinear lookup returns
// the level of detail itself, clamped to [0, 8].
std::shared_ptr<TextureImage> level_index_texture() {
  auto t = std::make_shared<TextureImage>();
  for (int k = 0, side = 256; side >= 1; ++k, side /= 2)
    t->levels.push_back({side, side, std::vector<glm::vec4>(std::size_t(side) * side, glm::vec4(float(k), 0, 0, 1))});
  return t;
}

TEST_F(FloorUvTest, MipLevelFollowsTheAnalyticFootprint) {
  const FloorView view;
  const std::vector<glm::dvec2> samples = floor_samples(view);
  const std::vector<Lookup> uv = interpolate(view, samples);
  const auto tex = level_index_texture();
  const TextureArrays a = arrays_of(tex);
  const std::vector<glm::dvec4> tri = sample(a, uv, CLR_FILTER_TRILINEAR, CLR_WRAP_REPEAT, 1);
  const std::vector<glm::dvec4> an = sample(a, uv, CLR_FILTER_ANISOTROPIC, CLR_WRAP_REPEAT, 16);
  int clamped = 0, between = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Lookup want = view.at(samples[i].x, samples[i].y);
    const auto [rx, ry] = footprint(*tex, want);
    const double lambda = std::log2(std::max(rx, ry));
    EXPECT_NEAR(tri[i].x, std::clamp(lambda, 0.0, 8.0), 2e-3) << "sample " << i << " footprint " << rx << " x " << ry;
    const double n = probe_count(rx, ry, 16);
    if (std::abs(std::max(rx, ry) / std::min(rx, ry) - std::round(std::max(rx, ry) / std::min(rx, ry))) > 1e-3) {
      EXPECT_NEAR(an[i].x, std::clamp(std::log2(std::max(rx, ry) / n), 0.0, 8.0), 2e-3) << "sample " << i;
    }
    clamped += lambda > 8;
    between += lambda > 0.5 && lambda < 7.5;
  }
  EXPECT_GT(between, 100); // the rows span the pyramid, not just its ends
  EXPECT_GT(clamped, 0);
}

} // namespace
} // namespace clr::test
