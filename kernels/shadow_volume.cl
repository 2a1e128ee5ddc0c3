/* shadow_volume.cl - stencil shadow volumes (Heidmann 1991), z-fail.
 * volume_extrude: for each caster triangle (camera view space, from
 * vertex.cl), oriented to face the light: a front cap (the triangle itself,
 * bit-identical to the camera's own copy so its depth ties exactly), a back
 * cap (extruded beyond every receiver, reversed), and a side quad for each
 * edge unless the neighbour across it has the opposite traversal after its
 * own orientation (the two quads would cancel: interior edges of a closed
 * mesh). Boundary edges of open meshes always get their quad, so every
 * triangle's prism is closed: the documented behaviour for open meshes is
 * that each triangle shadows as a two-sided sheet. A closed mesh (every edge
 * shared by exactly two consistently wound triangles of the object) needs
 * only its light-facing half: the classic volume, caps of the light-facing
 * triangles and one quad per silhouette edge, half the geometry to fill. 8 output triangles per
 * input triangle at fixed slots; unused slots are degenerate (culled by setup).
 * raster.cl (CLR_RASTER_STENCIL) then counts, per sample, volume faces at or
 * behind the visible surface: back faces +1, front faces -1 (Carmack's
 * reverse); a non-zero count is shadow, also with the camera inside a volume.
 */
#include "clr_shared.h"

CLR_INLINE float3 view_pos(__global const float* vtx, uint stride, uint v) {
  return (float3)(vtx[CLR_VTX_AT(CLR_VTX_PX, v, stride)], vtx[CLR_VTX_AT(CLR_VTX_PY, v, stride)],
                  vtx[CLR_VTX_AT(CLR_VTX_PZ, v, stride)]);
}
CLR_INLINE float4 clip_vertex(__global const float* vtx, uint stride, uint v) {
  return (float4)(vtx[CLR_VTX_AT(CLR_VTX_X, v, stride)], vtx[CLR_VTX_AT(CLR_VTX_Y, v, stride)],
                  vtx[CLR_VTX_AT(CLR_VTX_W, v, stride)], vtx[CLR_VTX_AT(CLR_VTX_D, v, stride)]);
}

/* Camera view space -> homogeneous sample space (as vertex_transform). */
CLR_INLINE float4 to_sample_space(float3 p, const clr_ViewParams* view) {
  float d = -p.z, w = view->orthographic ? 1.0f : d;
  return (float4)((p.x * view->proj_x + w) * (0.5f * (float)view->width),
                  (w - p.y * view->proj_y) * (0.5f * (float)view->height), w, d);
}

/* Does the triangle face away from the light (so it is flipped to face it)? */
CLR_INLINE bool faces_away(float3 p0, float3 p1, float3 p2, float4 light) {
  float3 n = cross(p1 - p0, p2 - p0);
  float3 to_light = light.w != 0.0f ? light.xyz - p0 : -light.xyz;
  return dot(n, to_light) < 0.0f;
}

/* The point beyond every receiver on the light's ray through p: on the far
 * plane where the host found one (every caster moves towards it, so the
 * ray's parameter is positive; host/render/shadow_setup.cpp), else at
 * distance `reach` from the light. */
CLR_INLINE float3 extrude(float3 p, float4 light, float reach, float4 far_plane) {
  if (any(far_plane.xyz != 0.0f)) {
    float3 d = light.w != 0.0f ? p - light.xyz : light.xyz;
    return p + d * (-(dot(far_plane.xyz, p) + far_plane.w) / dot(far_plane.xyz, d));
  }
  if (light.w == 0.0f)
    return p + light.xyz * reach;
  float3 d = p - light.xyz;
  return light.xyz + d * (reach / fmax(length(d), 1e-30f));
}

CLR_INLINE void store_tri(__global float* out, uint stride, uint slot, float4 a, float4 b, float4 c) {
  float4 v[3] = {a, b, c};
  for (int j = 0; j < 3; ++j) {
    uint i = 3 * slot + j;
    out[CLR_VTX_AT(CLR_VTX_X, i, stride)] = v[j].x;
    out[CLR_VTX_AT(CLR_VTX_Y, i, stride)] = v[j].y;
    out[CLR_VTX_AT(CLR_VTX_W, i, stride)] = v[j].z;
    out[CLR_VTX_AT(CLR_VTX_D, i, stride)] = v[j].w;
  }
}

/* adjacency[t] = (neighbour across edge 0, 1, 2 (edge k = v_k -> v_k+1), flags):
 * neighbour -1 = boundary or non-manifold edge; flags bit k = the neighbour
 * runs edge k in the same direction as t (inconsistent winding). */
__kernel void volume_extrude(CLR_PARAMS(volume_extrude)) {
  uint tri = get_global_id(0);
  if (tri >= tri_count)
    return;
  uint4 t = tris[tri];
  float4 none = (float4)(0.0f, 0.0f, 1.0f, 1.0f); /* degenerate: culled by setup */
  uint base = CLR_VOLUME_TRIS * tri;
  if (!caster[t.w]) {
    for (int k = 0; k < CLR_VOLUME_TRIS; ++k)
      store_tri(out, out_stride, base + k, none, none, none);
    return;
  }
  uint vi[3] = {t.x, t.y, t.z};
  float3 p[3];
  float4 near_v[3], far_v[3];
  for (int k = 0; k < 3; ++k) {
    p[k] = view_pos(vtx, stride, vi[k]);
    near_v[k] = clip_vertex(vtx, stride, vi[k]); /* the camera's own copy: exact depth ties */
    far_v[k] = to_sample_space(extrude(p[k], light, reach, far_plane), &view);
  }
  bool flip = faces_away(p[0], p[1], p[2], light);
  bool one_sided = closed[t.w] != 0;
  if (one_sided && flip) { /* closed mesh: the light-facing half bounds the volume */
    for (int k = 0; k < CLR_VOLUME_TRIS; ++k)
      store_tri(out, out_stride, base + k, none, none, none);
    return;
  }
  /* Caps: v0 first in both orders, so setup orients them like the camera's triangle. */
  if (flip) {
    store_tri(out, out_stride, base + 0, near_v[0], near_v[2], near_v[1]);
    store_tri(out, out_stride, base + 1, far_v[0], far_v[1], far_v[2]);
  } else {
    store_tri(out, out_stride, base + 0, near_v[0], near_v[1], near_v[2]);
    store_tri(out, out_stride, base + 1, far_v[0], far_v[2], far_v[1]);
  }
  int4 adj = adjacency[tri];
  int nb[3] = {adj.x, adj.y, adj.z};
  for (int k = 0; k < 3; ++k) {
    uint slot = base + 2 + 2 * k;
    int n = nb[k];
    if (n >= 0) {
      uint4 tn = tris[n];
      bool flip_n = caster[tn.w] && faces_away(view_pos(vtx, stride, tn.x), view_pos(vtx, stride, tn.y),
                                               view_pos(vtx, stride, tn.z), light);
      bool same_dir = (adj.w >> k) & 1;
      /* The oriented edges run opposite ways: the two quads cancel exactly.
         Closed mesh: only silhouette edges (the neighbour faces away) bound the volume. */
      bool cancel = one_sided ? !flip_n : caster[tn.w] && ((flip != flip_n) == same_dir);
      if (cancel) {
        store_tri(out, out_stride, slot, none, none, none);
        store_tri(out, out_stride, slot + 1, none, none, none);
        continue;
      }
    }
    int a = flip ? (k + 1) % 3 : k, b = flip ? k : (k + 1) % 3; /* oriented edge a -> b */
    /* Outward-facing quad (a, b, b_far, a_far): triangles (a, b_far, b), (a, a_far, b_far). */
    store_tri(out, out_stride, slot, near_v[a], far_v[b], near_v[b]);
    store_tri(out, out_stride, slot + 1, near_v[a], far_v[a], far_v[b]);
  }
}
