/* vertex.cl - the vertex stage: object-space vertices of every object ->
 * view space and homogeneous sample space for one view (camera or light).
 * Consumes mesh_pos/mesh_nrm (SoA, 3 arrays each), block_object (the object of
 * each 16-vertex block) and one clr_ObjectXform per object; produces vtx
 * (CLR_VTX_* components). 16 vertices per work-item in float16 lanes.
 */
#include "clr_shared.h"
#include "lib/vec16.clh"

inline clr_v3 xform_point(__global const float* m, clr_v3 p) {
  return v3(mad(m[0], p.x, mad(m[1], p.y, mad(m[2], p.z, m[3]))),
            mad(m[4], p.x, mad(m[5], p.y, mad(m[6], p.z, m[7]))),
            mad(m[8], p.x, mad(m[9], p.y, mad(m[10], p.z, m[11]))));
}

inline clr_v3 xform_dir(__global const float* m, clr_v3 d) {
  return v3(mad(m[0], d.x, mad(m[1], d.y, m[2] * d.z)), mad(m[4], d.x, mad(m[5], d.y, m[6] * d.z)),
            mad(m[8], d.x, mad(m[9], d.y, m[10] * d.z)));
}

inline void vertex_transform_impl(uint block, __global const float* mesh_pos,
                                  __global const float* mesh_nrm, uint mesh_stride,
                                  __global const uint* block_object,
                                  __global const clr_ObjectXform* xforms, clr_ViewParams view,
                                  __global float* vtx, uint vtx_stride) {
  __global const clr_ObjectXform* x = xforms + block_object[block];
  clr_v3 p = v3(vload16(block, mesh_pos), vload16(block, mesh_pos + mesh_stride),
                vload16(block, mesh_pos + 2 * mesh_stride));
  clr_v3 vp = xform_point(x->mv, p);
  float16 d = -vp.z;
  float16 w = view.orthographic ? (float16)1.0f : d;
  /* clip x, y -> homogeneous sample space: x_sample = (x_ndc + 1)/2 * width,
     y_sample = (1 - y_ndc)/2 * height, each multiplied by w */
  float16 xc = vp.x * view.proj_x, yc = vp.y * view.proj_y;
  float16 X = (xc + w) * (0.5f * (float)view.width);
  float16 Y = (w - yc) * (0.5f * (float)view.height);
  vstore16(X, block, vtx + CLR_VTX_X * vtx_stride);
  vstore16(Y, block, vtx + CLR_VTX_Y * vtx_stride);
  vstore16(w, block, vtx + CLR_VTX_W * vtx_stride);
  vstore16(d, block, vtx + CLR_VTX_D * vtx_stride);
#ifndef CLR_DEPTH_ONLY
  vstore16(vp.x, block, vtx + CLR_VTX_PX * vtx_stride);
  vstore16(vp.y, block, vtx + CLR_VTX_PY * vtx_stride);
  vstore16(vp.z, block, vtx + CLR_VTX_PZ * vtx_stride);
  clr_v3 n = v3(vload16(block, mesh_nrm), vload16(block, mesh_nrm + mesh_stride),
                vload16(block, mesh_nrm + 2 * mesh_stride));
  clr_v3 vn = v3_safe_normalize(xform_dir(x->normal, n));
  vstore16(vn.x, block, vtx + CLR_VTX_NX * vtx_stride);
  vstore16(vn.y, block, vtx + CLR_VTX_NY * vtx_stride);
  vstore16(vn.z, block, vtx + CLR_VTX_NZ * vtx_stride);
#endif
}

__kernel void vertex_transform(__global const float* mesh_pos, __global const float* mesh_nrm,
                               uint mesh_stride, __global const uint* block_object,
                               __global const clr_ObjectXform* xforms, clr_ViewParams view,
                               __global float* vtx, uint vtx_stride, uint block_count) {
  uint block = get_global_id(0);
  if (block < block_count)
    vertex_transform_impl(block, mesh_pos, mesh_nrm, mesh_stride, block_object, xforms, view, vtx,
                          vtx_stride);
}

#ifndef CLR_DEPTH_ONLY
#include "lib/lighting.clh"

/* Writes the colour sets of one side for 16 items (vertices or triangles). */
inline void store_color_sets(__global const clr_Light* lights, const clr_ShadeParams* sp, clr_v3 p,
                             clr_v3 n, clr_v3 v, const clr_Mat16* m, uint side, uint block,
                             __global float* colors, uint stride) {
  for (int s = 0; s < CLR_COLOR_SETS; ++s) {
    clr_v3 c = clr_light_sum(lights, sp, s - 1, p, n, v, m);
    if (s == 0)
      c = v3_add(c, clr_ambient_emissive(m, sp));
    __global float* dst = colors + ((side * CLR_COLOR_SETS + s) * 3) * stride;
    vstore16(c.x, block, dst);
    vstore16(c.y, block, dst + stride);
    vstore16(c.z, block, dst + 2 * stride);
  }
}

inline clr_v3 load_v3_block(__global const float* vtx, uint stride, int first, uint block) {
  return v3(vload16(block, vtx + first * stride), vload16(block, vtx + (first + 1) * stride),
            vload16(block, vtx + (first + 2) * stride));
}

/* Gouraud: the equation once per vertex with the vertex normal (both sides for
 * two-sided objects: the back side is lit with the flipped normal). */
__kernel void vertex_light(__global const float* vtx, uint stride, __global const uint* block_object,
                           __global const clr_ObjectXform* xforms, __global const uint* vertex_material,
                           __global const clr_Material* mats, __global const clr_Light* lights,
                           clr_ShadeParams sp, uint orthographic, __global float* vtx_colors,
                           uint block_count) {
  uint block = get_global_id(0);
  if (block >= block_count)
    return;
  __global const clr_ObjectXform* x = xforms + block_object[block];
  if (x->shading != CLR_SHADING_GOURAUD)
    return;
  clr_v3 p = load_v3_block(vtx, stride, CLR_VTX_PX, block);
  clr_v3 n = load_v3_block(vtx, stride, CLR_VTX_NX, block);
  clr_v3 v = clr_view_vector(p, orthographic);
  clr_Mat16 m = clr_material_gather(mats, vload16(block, vertex_material));
  store_color_sets(lights, &sp, p, n, v, &m, 0, block, vtx_colors, stride);
  if (x->two_sided)
    store_color_sets(lights, &sp, p, v3_neg(n), v, &m, 1, block, vtx_colors, stride);
}

/* Flat: the equation once per triangle at its centroid with the face normal. */
__kernel void face_light(__global const float* vtx, uint stride, __global const uint4* tris,
                         __global const float4* tri_normal, __global const uint* tri_material,
                         __global const clr_ObjectXform* xforms,
                         __global const clr_Material* mats, __global const clr_Light* lights,
                         clr_ShadeParams sp, uint orthographic, __global float* tri_colors,
                         uint tri_stride, uint tri_count) {
  uint block = get_global_id(0);
  if (block * CLR_VERTEX_BLOCK >= tri_count)
    return;
  uint16 lane = (uint16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  uint16 ti = min(block * CLR_VERTEX_BLOCK + lane, (uint16)(tri_count - 1));
  uint16 obj = CLR_GATHER16_U(tris, ti, w);
  if (!any(CLR_GATHER16_U(xforms, obj, shading) == (uint16)CLR_SHADING_FLAT))
    return;
  uint16 i0 = CLR_GATHER16_U(tris, ti, x), i1 = CLR_GATHER16_U(tris, ti, y), i2 = CLR_GATHER16_U(tris, ti, z);
  __global const float* px = vtx + CLR_VTX_PX * stride;
  __global const float* py = vtx + CLR_VTX_PY * stride;
  __global const float* pz = vtx + CLR_VTX_PZ * stride;
  clr_v3 p0 = v3(CLR_GATHER16_ARRAY(px, i0), CLR_GATHER16_ARRAY(py, i0), CLR_GATHER16_ARRAY(pz, i0));
  clr_v3 p1 = v3(CLR_GATHER16_ARRAY(px, i1), CLR_GATHER16_ARRAY(py, i1), CLR_GATHER16_ARRAY(pz, i1));
  clr_v3 p2 = v3(CLR_GATHER16_ARRAY(px, i2), CLR_GATHER16_ARRAY(py, i2), CLR_GATHER16_ARRAY(pz, i2));
  clr_v3 c = v3_scale(v3_add(v3_add(p0, p1), p2), (float16)(1.0f / 3.0f));
  /* The object-space face normal through each lane's normal matrix (as setup
     does): exact for axis-aligned faces, where a view-space cross product
     would leave n.l = 1e-8 instead of 0 for a light in the tangent plane. */
  clr_v3 on = v3(CLR_GATHER16(tri_normal, ti, x), CLR_GATHER16(tri_normal, ti, y), CLR_GATHER16(tri_normal, ti, z));
  clr_v3 n = v3_safe_normalize(v3(
      mad(CLR_GATHER16(xforms, obj, normal[0]), on.x, mad(CLR_GATHER16(xforms, obj, normal[1]), on.y, CLR_GATHER16(xforms, obj, normal[2]) * on.z)),
      mad(CLR_GATHER16(xforms, obj, normal[4]), on.x, mad(CLR_GATHER16(xforms, obj, normal[5]), on.y, CLR_GATHER16(xforms, obj, normal[6]) * on.z)),
      mad(CLR_GATHER16(xforms, obj, normal[8]), on.x, mad(CLR_GATHER16(xforms, obj, normal[9]), on.y, CLR_GATHER16(xforms, obj, normal[10]) * on.z))));
  clr_v3 v = clr_view_vector(c, orthographic);
  clr_Mat16 m = clr_material_gather(mats, CLR_GATHER16_ARRAY_U(tri_material, ti));
  /* Both sides: which one is seen is decided in setup from the snapped area. */
  store_color_sets(lights, &sp, c, n, v, &m, 0, block, tri_colors, tri_stride);
  store_color_sets(lights, &sp, c, v3_neg(n), v, &m, 1, block, tri_colors, tri_stride);
}
#endif
