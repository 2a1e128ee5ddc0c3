/* texture_probe.cl - test probe (tests/kernels/test_texture_sample.cpp): the
 * filtered lookups of lib/texture_sample.clh at arbitrary coordinates, and
 * the texture coordinates and derivatives shading interpolates
 * (lib/material_maps.clh), 16 samples per work-item. Not used by the renderer.
 */
#define CLR_HAS_TEXTURES 1
#define CLR_HAS_PHONG 1
#include "lib/shade_sample.clh"

/* rgba = texture_sample(tex[i], uv[i], derivatives[i]); `in` holds u, v,
 * du/dx, dv/dx, du/dy, dv/dy as 6 arrays of n; `out` r, g, b, a as 4. */
__kernel void texture_sample_probe(__global const clr_Texture* textures, __global const clr_TexLevel* tex_levels,
                                   __global const uint* tex_texels, __global const uint* tex, __global const float* in,
                                   uint n, uint wrap, uint filter, uint aniso, __global float* out) {
  uint block = get_global_id(0);
  if (block * CLR_LANES >= n)
    return;
  TexInputs t = {textures, tex_levels, tex_texels};
  floatL c[6];
  for (int k = 0; k < 6; ++k)
    c[k] = vloadL(block, in + k * n);
  TexColor r = texture_sample(&t, vloadL(block, tex), c[0], c[1], c[2], c[3], c[4], c[5], (uintL)wrap, (uintL)filter,
                              (uintL)aniso);
  vstoreL(r.r, block, out);
  vstoreL(r.g, block, out + n);
  vstoreL(r.b, block, out + 2 * n);
  vstoreL(r.a, block, out + 3 * n);
}

/* Texture coordinates at sample positions (sx, sy) on triangles tri: `out`
 * holds u, du/dx, du/dy, v, dv/dx, dv/dy as 6 arrays of n. */
__kernel void uv_probe(__global const uint4* tris, __global const clr_ObjectXform* xforms, __global const float* vtx,
                       uint vtx_stride, __global const float4* tri_normal, __global const uint* tri_material,
                       __global const float* vtx_uvs, __global const clr_MaterialMaps* mat_maps,
                       __global const uint* tri, __global const float* pos, uint n, __global float* out) {
  uint block = get_global_id(0);
  if (block * CLR_LANES >= n)
    return;
  ShadeInputs in;
  in.tris = tris;
  in.xforms = xforms;
  in.vtx = vtx;
  in.vtx_stride = vtx_stride;
  in.tri_normal = tri_normal;
  in.tri_material = tri_material;
  in.uvs = vtx_uvs;
  in.mat_maps = mat_maps;
  TriLanes L = tri_lanes(vloadL(block, tri), (intL)0, vloadL(block, pos), vloadL(block, pos + n), &in);
  for (int c = 0; c < 2; ++c) {
    floatL x, dx, dy;
    interpolate_uv(&L, &in, c, &x, &dx, &dy);
    vstoreL(x, block, out + (3 * c) * n);
    vstoreL(dx, block, out + (3 * c + 1) * n);
    vstoreL(dy, block, out + (3 * c + 2) * n);
  }
}
