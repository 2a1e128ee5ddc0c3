/* vertex.cl - the vertex stage: object-space vertices of every object ->
 * view space and homogeneous sample space for one view (camera or light).
 * Consumes mesh_pos/mesh_nrm (SoA, 3 arrays each), block_object (the object of
 * each CLR_VERTEX_BLOCK-vertex block) and one clr_ObjectXform per object;
 * produces vtx (CLR_VTX_* records). CLR_LANES vertices per work-item in
 * floatL lanes (CLR_BLOCK_PARTS work-items per block of block_object).
 */
#include "clr_shared.h"
#include "lib/vec16.clh"

CLR_INLINE clr_v3 xform_point(__global const float* m, clr_v3 p) {
  return v3(mad(m[0], p.x, mad(m[1], p.y, mad(m[2], p.z, m[3]))), mad(m[4], p.x, mad(m[5], p.y, mad(m[6], p.z, m[7]))),
            mad(m[8], p.x, mad(m[9], p.y, mad(m[10], p.z, m[11]))));
}

CLR_INLINE clr_v3 xform_dir(__global const float* m, clr_v3 d) {
  return v3(mad(m[0], d.x, mad(m[1], d.y, m[2] * d.z)), mad(m[4], d.x, mad(m[5], d.y, m[6] * d.z)),
            mad(m[8], d.x, mad(m[9], d.y, m[10] * d.z)));
}

/* CLR_LANES records of 4 floats (lanes a, b, c, d) for work-item `item`: the
 * floats are contiguous, so four CLR_LANES-float stores after a 4-way interleave. */
CLR_INLINE void store_records(__global float* dst, uint item, floatL a, floatL b, floatL c, floatL d) {
#if CLR_LANES == 16
  floatL ab_lo = shuffle2(a, b, (uintL)(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23));
  floatL ab_hi = shuffle2(a, b, (uintL)(8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31));
  floatL cd_lo = shuffle2(c, d, (uintL)(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23));
  floatL cd_hi = shuffle2(c, d, (uintL)(8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31));
  /* (a0 b0 a1 b1 ...) and (c0 d0 c1 d1 ...) -> (a0 b0 c0 d0 a1 b1 c1 d1 ...) */
  uintL m_lo = (uintL)(0, 1, 16, 17, 2, 3, 18, 19, 4, 5, 20, 21, 6, 7, 22, 23);
  uintL m_hi = (uintL)(8, 9, 24, 25, 10, 11, 26, 27, 12, 13, 28, 29, 14, 15, 30, 31);
#else
  floatL ab_lo = shuffle2(a, b, (uintL)(0, 8, 1, 9, 2, 10, 3, 11));
  floatL ab_hi = shuffle2(a, b, (uintL)(4, 12, 5, 13, 6, 14, 7, 15));
  floatL cd_lo = shuffle2(c, d, (uintL)(0, 8, 1, 9, 2, 10, 3, 11));
  floatL cd_hi = shuffle2(c, d, (uintL)(4, 12, 5, 13, 6, 14, 7, 15));
  uintL m_lo = (uintL)(0, 1, 8, 9, 2, 3, 10, 11);
  uintL m_hi = (uintL)(4, 5, 12, 13, 6, 7, 14, 15);
#endif
  __global float* out = dst + (size_t)item * (4 * CLR_LANES);
  vstoreL(shuffle2(ab_lo, cd_lo, m_lo), 0, out);
  vstoreL(shuffle2(ab_lo, cd_lo, m_hi), 1, out);
  vstoreL(shuffle2(ab_hi, cd_hi, m_lo), 2, out);
  vstoreL(shuffle2(ab_hi, cd_hi, m_hi), 3, out);
}

/* Lanes of CLR_LANES consecutive records (component `k` of each). */
CLR_INLINE floatL load_record_lane(__global const float* src, uint item, int k) {
  __global const float* rec = src + (size_t)item * (4 * CLR_LANES);
  floatL r0 = vloadL(0, rec), r1 = vloadL(1, rec), r2 = vloadL(2, rec), r3 = vloadL(3, rec);
#if CLR_LANES == 16
  uintL m = (uintL)(0, 4, 8, 12, 16, 20, 24, 28, 0, 4, 8, 12, 16, 20, 24, 28) + (uint)k;
  floatL lo = shuffle2(r0, r1, m), hi = shuffle2(r2, r3, m);
  return shuffle2(lo, hi, (uintL)(0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18, 19, 20, 21, 22, 23));
#else
  uintL m = (uintL)(0, 4, 8, 12, 0, 4, 8, 12) + (uint)k;
  floatL lo = shuffle2(r0, r1, m), hi = shuffle2(r2, r3, m);
  return shuffle2(lo, hi, (uintL)(0, 1, 2, 3, 8, 9, 10, 11));
#endif
}

CLR_INLINE void vertex_transform_impl(uint item, __global const float* mesh_pos, __global const float* mesh_nrm,
                                      uint mesh_stride, __global const uint* block_object,
                                      __global const clr_ObjectXform* xforms, clr_ViewParams view, __global float* vtx,
                                      uint vtx_stride) {
  __global const clr_ObjectXform* x = xforms + block_object[item / CLR_BLOCK_PARTS];
  clr_v3 p = v3(vloadL(item, mesh_pos), vloadL(item, mesh_pos + mesh_stride), vloadL(item, mesh_pos + 2 * mesh_stride));
  clr_v3 vp = xform_point(x->mv, p);
  floatL d = -vp.z;
  floatL w = view.orthographic ? (floatL)1.0f : d;
  /* clip x, y -> homogeneous sample space: x_sample = (x_ndc + 1)/2 * width,
     y_sample = (1 - y_ndc)/2 * height, each multiplied by w */
  floatL xc = vp.x * view.proj_x, yc = vp.y * view.proj_y;
  floatL X = (xc + w) * (0.5f * (float)view.width);
  floatL Y = (w - yc) * (0.5f * (float)view.height);
  store_records(vtx + CLR_VTX_AT(CLR_VTX_X, 0, vtx_stride), item, X, Y, w, d);
#ifndef CLR_DEPTH_ONLY
  store_records(vtx + CLR_VTX_AT(CLR_VTX_PX, 0, vtx_stride), item, vp.x, vp.y, vp.z, (floatL)0.0f);
  clr_v3 n = v3(vloadL(item, mesh_nrm), vloadL(item, mesh_nrm + mesh_stride), vloadL(item, mesh_nrm + 2 * mesh_stride));
  clr_v3 vn = v3_safe_normalize(xform_dir(x->normal, n));
  store_records(vtx + CLR_VTX_AT(CLR_VTX_NX, 0, vtx_stride), item, vn.x, vn.y, vn.z, (floatL)0.0f);
#endif
}

__kernel void vertex_transform(CLR_PARAMS(vertex_transform)) {
  uint item = get_global_id(0);
  if (item < block_count * CLR_BLOCK_PARTS)
    vertex_transform_impl(item, mesh_pos, mesh_nrm, mesh_stride, block_object, xforms, view, vtx, vtx_stride);
}

#ifndef CLR_DEPTH_ONLY
#include "lib/lighting.clh"

CLR_INLINE void store_v3_block(clr_v3 c, uint item, __global float* dst, uint stride) {
  vstoreL(c.x, item, dst);
  vstoreL(c.y, item, dst + stride);
  vstoreL(c.z, item, dst + 2 * stride);
}

/* Writes the colour sets of one side for CLR_LANES items (vertices or triangles). */
CLR_INLINE void store_color_sets(__global const clr_Light* lights, const clr_ShadeParams* sp, clr_v3 p, clr_v3 n,
                                 clr_v3 v, const clr_MatL* m, uint side, uint item, __global float* colors,
                                 uint stride) {
  for (int s = 0; s < CLR_COLOR_SETS; ++s) {
#if CLR_COLOR_PARTS == 2
    clr_v3 diffuse, specular;
    clr_light_sum_parts(lights, sp, s - 1, p, n, v, m, &diffuse, &specular);
    if (s == 0)
      diffuse = v3_add(diffuse, clr_ambient(m, sp));
    store_v3_block(diffuse, item, colors + CLR_COLOR_ROW(side, s, 0, 0) * stride, stride);
    store_v3_block(specular, item, colors + CLR_COLOR_ROW(side, s, 1, 0) * stride, stride);
#else
    clr_v3 c = clr_light_sum(lights, sp, s - 1, p, n, v, m);
    if (s == 0)
      c = v3_add(c, clr_ambient_emissive(m, sp));
    store_v3_block(c, item, colors + CLR_COLOR_ROW(side, s, 0, 0) * stride, stride);
#endif
  }
}

/* store_color_sets for side 0 (normal n) and side 1 (-n), bit for bit, with
 * the lights' directions and powers shared (clr_light_sum_both_sides). */
CLR_INLINE void store_color_sets_both_sides(__global const clr_Light* lights, const clr_ShadeParams* sp, clr_v3 p,
                                            clr_v3 n, clr_v3 v, const clr_MatL* m, uint item, __global float* colors,
                                            uint stride) {
  for (int s = 0; s < CLR_COLOR_SETS; ++s) {
#if CLR_COLOR_PARTS == 2
    clr_v3 diffuse[2], specular[2];
    clr_light_sum_parts_both_sides(lights, sp, s - 1, p, n, v, m, diffuse, specular);
    for (uint side = 0; side < 2; ++side) {
      if (s == 0)
        diffuse[side] = v3_add(diffuse[side], clr_ambient(m, sp));
      store_v3_block(diffuse[side], item, colors + CLR_COLOR_ROW(side, s, 0, 0) * stride, stride);
      store_v3_block(specular[side], item, colors + CLR_COLOR_ROW(side, s, 1, 0) * stride, stride);
    }
#else
    clr_v3 c[2];
    clr_light_sum_both_sides(lights, sp, s - 1, p, n, v, m, c);
    for (uint side = 0; side < 2; ++side) {
      if (s == 0)
        c[side] = v3_add(c[side], clr_ambient_emissive(m, sp));
      store_v3_block(c[side], item, colors + CLR_COLOR_ROW(side, s, 0, 0) * stride, stride);
    }
#endif
  }
}

CLR_INLINE clr_v3 load_v3_block(__global const float* vtx, uint stride, int first, uint item) {
  __global const float* rec = vtx + CLR_VTX_AT(first, 0, stride);
  return v3(load_record_lane(rec, item, 0), load_record_lane(rec, item, 1), load_record_lane(rec, item, 2));
}

/* Gouraud: the equation once per vertex with the vertex normal (both sides for
 * two-sided objects: the back side is lit with the flipped normal). */
__kernel void vertex_light(CLR_PARAMS(vertex_light)) {
  uint item = get_global_id(0);
  if (item >= block_count * CLR_BLOCK_PARTS)
    return;
  __global const clr_ObjectXform* x = xforms + block_object[item / CLR_BLOCK_PARTS];
  if (x->shading != CLR_SHADING_GOURAUD)
    return;
  clr_v3 p = load_v3_block(vtx, stride, CLR_VTX_PX, item);
  clr_v3 n = load_v3_block(vtx, stride, CLR_VTX_NX, item);
  clr_v3 v = clr_view_vector(p, orthographic);
  clr_MatL m = clr_material_gather(mats, vloadL(item, vertex_material));
  if (x->two_sided)
    store_color_sets_both_sides(lights, &sp, p, n, v, &m, item, vtx_colors, stride);
  else
    store_color_sets(lights, &sp, p, n, v, &m, 0, item, vtx_colors, stride);
}

/* Flat: the equation once per triangle at its centroid with the face normal. */
__kernel void face_light(CLR_PARAMS(face_light)) {
  uint item = get_global_id(0);
  if (item * CLR_LANES >= tri_count)
    return;
  uintL ti = min(item * CLR_LANES + convert_uintL(CLR_LANE_INDEX), (uintL)(tri_count - 1));
  /* A whole item reads its CLR_LANES consecutive triangle records with four vector
     loads each (the buffers hold tri_count records: the last, partial item
     gathers); the lanes nearly always share one object: its matrix is loaded
     once. */
  int whole = (item + 1) * CLR_LANES <= tri_count;
  __global const float* tri_rec = (__global const float*)tris;
  uintL obj = whole ? as_uintL(load_record_lane(tri_rec, item, 3)) : CLR_GATHER_U(tris, ti, w);
  int one_obj = clr_all(obj == (uintL)obj.s0);
  uintL shading = one_obj ? (uintL)xforms[obj.s0].shading : CLR_GATHER_U(xforms, obj, shading);
  if (!clr_any(shading == (uintL)CLR_SHADING_FLAT))
    return;
  uintL i0, i1, i2;
  clr_v3 on;
  uintL material;
  if (whole) {
    i0 = as_uintL(load_record_lane(tri_rec, item, 0));
    i1 = as_uintL(load_record_lane(tri_rec, item, 1));
    i2 = as_uintL(load_record_lane(tri_rec, item, 2));
    __global const float* nrm = (__global const float*)tri_normal;
    on = v3(load_record_lane(nrm, item, 0), load_record_lane(nrm, item, 1), load_record_lane(nrm, item, 2));
    material = vloadL(item, tri_material);
  } else {
    i0 = CLR_GATHER_U(tris, ti, x);
    i1 = CLR_GATHER_U(tris, ti, y);
    i2 = CLR_GATHER_U(tris, ti, z);
    on = v3(CLR_GATHER(tri_normal, ti, x), CLR_GATHER(tri_normal, ti, y), CLR_GATHER(tri_normal, ti, z));
    material = CLR_GATHER_ARRAY_U(tri_material, ti);
  }
  __global const float4* pos = (__global const float4*)(vtx + CLR_VTX_AT(CLR_VTX_PX, 0, stride));
  clr_v3 p0 = v3(CLR_GATHER(pos, i0, x), CLR_GATHER(pos, i0, y), CLR_GATHER(pos, i0, z));
  clr_v3 p1 = v3(CLR_GATHER(pos, i1, x), CLR_GATHER(pos, i1, y), CLR_GATHER(pos, i1, z));
  clr_v3 p2 = v3(CLR_GATHER(pos, i2, x), CLR_GATHER(pos, i2, y), CLR_GATHER(pos, i2, z));
  clr_v3 c = v3_scale(v3_add(v3_add(p0, p1), p2), (floatL)(1.0f / 3.0f));
  /* The object-space face normal through each lane's normal matrix (as setup
     does): exact for axis-aligned faces, where a view-space cross product
     would leave n.l = 1e-8 instead of 0 for a light in the tangent plane. */
  floatL nm[9];
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k)
      nm[3 * r + k] = one_obj ? (floatL)xforms[obj.s0].normal[4 * r + k] : CLR_GATHER(xforms, obj, normal[4 * r + k]);
  clr_v3 n = v3_safe_normalize(v3(mad(nm[0], on.x, mad(nm[1], on.y, nm[2] * on.z)),
                                  mad(nm[3], on.x, mad(nm[4], on.y, nm[5] * on.z)),
                                  mad(nm[6], on.x, mad(nm[7], on.y, nm[8] * on.z))));
  clr_v3 v = clr_view_vector(c, orthographic);
  clr_MatL m = clr_material_gather(mats, material);
  /* Both sides: which one is seen is decided in setup from the snapped area. */
  store_color_sets_both_sides(lights, &sp, c, n, v, &m, item, tri_colors, tri_stride);
}
#endif
