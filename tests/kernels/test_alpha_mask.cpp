// The alpha test of cut-outs (kernels/lib/alpha_mask.clh, run by raster.cl
// under CLR_ALPHA_MASK), through kernels/probe/alpha_mask_probe.cl, against
// the host's double-precision evaluation (reference/texture_lookup.hpp,
// cut_out): perspective-correct texture coordinates from the vertices'
// homogeneous coordinates, map_d bilinear from level 0, alpha * map_d <
// cutoff discarded.
#include "cl/kernel_args.hpp"
#include "cl/launcher.hpp"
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

constexpr std::uint32_t kWidth = 64, kHeight = 48;

// One triangle in homogeneous sample space (X = x w, Y = y w) with its
// texture coordinates; the vertices' w differ a lot, so the coordinates are
// far from screen-linear.
struct ProbeTriangle {
  std::array<glm::dvec3, 3> xyw{glm::dvec3(2, 3, 1), glm::dvec3(61, 8, 4), glm::dvec3(10, 46, 9)};
  std::array<glm::dvec2, 3> uv{glm::dvec2(0, 0), glm::dvec2(3, 0.5), glm::dvec2(0.5, 2.5)};
};

std::shared_ptr<TextureImage> random_mask(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  TextureImage::Level base{w, h, {}};
  for (int i = 0; i < w * h; ++i)
    base.texels.emplace_back(1.0f, 1.0f, 1.0f, unit(rng));
  auto t = std::make_shared<TextureImage>();
  t->levels = build_mip_pyramid(std::move(base));
  return t;
}

// The perspective-correct weights at sample centre (sx, sy), in double; false outside the triangle.
bool weights_at(const ProbeTriangle& t, double sx, double sy, glm::dvec3& w) {
  glm::dvec2 c[3];
  for (int k = 0; k < 3; ++k)
    c[k] = {(t.xyw[k].x - sx) * t.xyw[k].z, (t.xyw[k].y - sy) * t.xyw[k].z}; // (X - sx W, Y - sy W)
  glm::dvec3 e;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec2 a = c[(k + 1) % 3], b = c[(k + 2) % 3];
    e[k] = a.x * b.y - a.y * b.x;
  }
  const double sum = e.x + e.y + e.z;
  w = e / sum;
  return w.x > 0 && w.y > 0 && w.z > 0;
}

class AlphaMaskTest : public ClTest {
protected:
  // keep[y * kWidth + x] from the probe for triangle t with material m.
  std::vector<int> probe(const ProbeTriangle& t, const Material& m) {
    Scene s;
    s.materials.push_back(m);
    Object o;
    o.mesh = std::make_shared<Mesh>();
    o.material_override = 0;
    s.objects.push_back(o);
    const TextureArrays a = build_texture_arrays(s);
    const std::uint32_t stride = CLR_BLOCK; // three vertices, padded to a block
    std::vector<float> vtx(std::size_t(CLR_VTX_FLOATS) * stride, 0.0f), uvs(2 * stride, 0.0f);
    for (std::uint32_t k = 0; k < 3; ++k) {
      vtx[CLR_VTX_AT(CLR_VTX_X, k, stride)] = float(t.xyw[k].x * t.xyw[k].z);
      vtx[CLR_VTX_AT(CLR_VTX_Y, k, stride)] = float(t.xyw[k].y * t.xyw[k].z);
      vtx[CLR_VTX_AT(CLR_VTX_W, k, stride)] = float(t.xyw[k].z);
      uvs[k] = float(t.uv[k].x);
      uvs[stride + k] = float(t.uv[k].y);
    }
    clr_Material dm{};
    dm.alpha = m.alpha;
    dm.alpha_cutoff = m.masked() ? m.alpha_cutoff : 0.0f;
    DeviceBuffer<cl_uint4> tris("tris");
    DeviceBuffer<float> b_vtx("vtx"), b_uvs("uvs");
    DeviceBuffer<std::uint32_t> texels("texels");
    DeviceBuffer<std::uint32_t> tri_material("tri_material");
    DeviceBuffer<clr_Material> mats("mats");
    DeviceBuffer<clr_MaterialMaps> mat_maps("mat_maps");
    DeviceBuffer<clr_Texture> textures("textures");
    DeviceBuffer<clr_TexLevel> levels("levels");
    DeviceBuffer<int> keep("keep");
    upload(tris, std::vector<cl_uint4>{{{0, 1, 2, 0}}});
    upload(b_vtx, vtx);
    upload(b_uvs, uvs);
    upload(tri_material, std::vector<std::uint32_t>{0});
    upload(mats, std::vector<clr_Material>{dm});
    upload(mat_maps, a.mat_maps);
    upload(textures, a.textures.empty() ? std::vector<clr_Texture>(1) : a.textures);
    upload(levels, a.levels.empty() ? std::vector<clr_TexLevel>(1) : a.levels);
    upload(texels, a.texels.empty() ? std::vector<std::uint32_t>(4) : a.texels);
    keep.reserve(ctx(), std::size_t(kWidth) * kHeight);
    std::vector<std::string> defines = {"CLR_ALPHA_MASK", "CLR_HAS_TEXTURES"};
    if (a.float_texels)
      defines.push_back("CLR_TEX_FLOAT");
    cl::Kernel k = cache().kernel("probe/alpha_mask_probe.cl", defines, "alpha_mask_probe");
    const kargs::alpha_mask_inputs in{.mask_tris = tris,
                                      .mask_vtx = b_vtx,
                                      .mask_vtx_stride = stride,
                                      .mask_tri_material = tri_material,
                                      .mask_mats = mats,
                                      .mask_uvs = b_uvs,
                                      .mask_mat_maps = mat_maps,
                                      .mask_textures = textures,
                                      .mask_tex_levels = levels,
                                      .mask_tex_texels = texels};
    cl_uint index = 0;
    in.bind(k, index);
    k.setArg(index++, cl_uint(0));
    k.setArg(index++, kWidth);
    k.setArg(index++, keep.buffer());
    Launcher l(queue());
    l.launch("probe", k, cl::NDRange(kWidth / CLR_BLOCK, kHeight), cl::NDRange(1, 1));
    l.collect();
    return download(keep, std::size_t(kWidth) * kHeight);
  }
};

Material masked(std::shared_ptr<const TextureImage> d, float alpha, float cutoff, TextureWrap wrap) {
  Material m;
  m.alpha = alpha;
  m.alpha_mode = AlphaMode::mask;
  m.alpha_cutoff = cutoff;
  m.maps.d = std::move(d);
  m.maps.wrap = wrap;
  return m;
}

TEST_F(AlphaMaskTest, KeepsExactlyTheSamplesTheDoubleEvaluationKeeps) {
  const ProbeTriangle t;
  const auto mask = random_mask(13, 9, 3); // odd sides, repeated about 3 times across the triangle
  for (TextureWrap wrap : {TextureWrap::repeat, TextureWrap::clamp, TextureWrap::mirror})
    for (float cutoff : {0.25f, 0.5f, 0.8f}) {
      const Material m = masked(mask, 0.9f, cutoff, wrap);
      const std::vector<int> got = probe(t, m);
      int inside = 0, kept = 0, compared = 0;
      for (std::uint32_t y = 0; y < kHeight; ++y)
        for (std::uint32_t x = 0; x < kWidth; ++x) {
          glm::dvec3 w;
          if (!weights_at(t, x + 0.5, y + 0.5, w))
            continue;
          ++inside;
          const glm::dvec2 uv = w.x * t.uv[0] + w.y * t.uv[1] + w.z * t.uv[2];
          const double d = ref::bilinear_lookup(mask->levels[0], uv, wrap).w;
          if (std::abs(0.9 * d - cutoff) < 1e-4) // float and double may decide either way
            continue;
          ++compared;
          const bool want = !ref::cut_out(m, uv);
          kept += want;
          ASSERT_EQ(got[y * kWidth + x] != 0, want)
              << "sample (" << x << ", " << y << ") uv (" << uv.x << ", " << uv.y << ") cutoff " << cutoff;
        }
      EXPECT_GT(compared, inside * 99 / 100);
      EXPECT_GT(kept, 0) << "cutoff " << cutoff; // both outcomes occur
      EXPECT_LT(kept, compared) << "cutoff " << cutoff;
    }
}

TEST_F(AlphaMaskTest, WithoutAMapTheMaterialAlphaDecidesAndUnmaskedMaterialsKeepAll) {
  const ProbeTriangle t;
  for (float alpha : {0.3f, 0.7f}) {
    const std::vector<int> got = probe(t, masked(nullptr, alpha, 0.5f, TextureWrap::repeat));
    for (int k : got)
      ASSERT_EQ(k != 0, alpha >= 0.5f) << "alpha " << alpha;
  }
  Material blend; // not masked: the probe never tests it
  blend.alpha = 0.1f;
  for (int k : probe(t, blend))
    ASSERT_EQ(k, 1);
}

} // namespace
} // namespace clr::test
