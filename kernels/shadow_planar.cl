/* shadow_planar.cl - planar projected shadows (Blinn 1988).
 * planar_project: each caster triangle (camera view-space vertices from
 * vertex.cl) is clipped to the part that can shadow the receiver plane (on
 * the light's side of the plane and, for point and spot lights, nearer to the
 * plane than the light is: nothing behind the light), then projected onto the
 * plane from the light (the lecture's projection matrix, for any plane
 * a*x+b*y+c*z+d=0) and written as up to 3 triangles in homogeneous sample
 * space at fixed slots (3 per input triangle; unused slots are degenerate and
 * culled by setup). raster.cl (CLR_RASTER_MASK) then sets this light's bit
 * in planar_mask wherever a projected triangle covers a sample: each sample
 * is darkened once, however many casters overlap. shade.cl applies the bit
 * only on the light's receivers (objects lying in the plane).
 */
#include "clr_shared.h"

#define PLANAR_MAX_VERTS 5 /* a triangle clipped by two planes */

CLR_INLINE float3 view_pos(__global const float* vtx, uint stride, uint v) {
  return (float3)(vtx[CLR_VTX_AT(CLR_VTX_PX, v, stride)], vtx[CLR_VTX_AT(CLR_VTX_PY, v, stride)],
                  vtx[CLR_VTX_AT(CLR_VTX_PZ, v, stride)]);
}

/* Keeps the part of polygon poly[0..n) where f(p) = dot(q.xyz, p) + q.w >= 0. */
CLR_INLINE int clip_keep(float3* poly, int n, float4 q) {
  float3 out[PLANAR_MAX_VERTS + 1];
  int m = 0;
  for (int i = 0; i < n; ++i) {
    float3 a = poly[i], b = poly[(i + 1) % n];
    float fa = dot(q.xyz, a) + q.w, fb = dot(q.xyz, b) + q.w;
    if (fa >= 0.0f)
      out[m++] = a;
    if ((fa >= 0.0f) != (fb >= 0.0f)) {
      float t = fa / (fa - fb);
      out[m++] = a + t * (b - a);
    }
  }
  for (int i = 0; i < m; ++i)
    poly[i] = out[i];
  return m;
}

/* Camera view space -> homogeneous sample space (as vertex_transform). */
CLR_INLINE float4 to_sample_space(float3 p, const clr_ViewParams* view) {
  float d = -p.z, w = view->orthographic ? 1.0f : d;
  float X = (p.x * view->proj_x + w) * (0.5f * (float)view->width);
  float Y = (w - p.y * view->proj_y) * (0.5f * (float)view->height);
  return (float4)(X, Y, w, d);
}

CLR_INLINE void store_vertex(__global float* out, uint stride, uint v, float4 c) {
  out[CLR_VTX_AT(CLR_VTX_X, v, stride)] = c.x;
  out[CLR_VTX_AT(CLR_VTX_Y, v, stride)] = c.y;
  out[CLR_VTX_AT(CLR_VTX_W, v, stride)] = c.z;
  out[CLR_VTX_AT(CLR_VTX_D, v, stride)] = c.w;
}

/* plane: view-space receiver plane (unit normal, offset); light: view-space
 * position (w = 1) or direction the light travels (w = 0). */
__kernel void planar_project(CLR_PARAMS(planar_project)) {
  uint tri = get_global_id(0);
  if (tri >= tri_count)
    return;
  uint4 t = tris[tri];
  float3 poly[PLANAR_MAX_VERTS + 1];
  int n = 0;
  if (caster[t.w]) {
    poly[0] = view_pos(vtx, stride, t.x);
    poly[1] = view_pos(vtx, stride, t.y);
    poly[2] = view_pos(vtx, stride, t.z);
    n = 3;
    float s_light = dot(plane.xyz, light.xyz) + plane.w * light.w;
    if (light.w != 0.0f) {
      /* Keep 0 <= s(P)/s(L) <= 1: between the plane and the light's level. */
      float sign = s_light >= 0.0f ? 1.0f : -1.0f;
      n = clip_keep(poly, n, plane * sign);
      n = n >= 3 ? clip_keep(poly, n, (float4)(-plane.xyz * sign, fabs(s_light) - plane.w * sign)) : 0;
    } else {
      /* Directional: keep the side the light comes from (s(P) * (n.d) <= 0). */
      n = s_light < 0.0f ? clip_keep(poly, n, plane) : clip_keep(poly, n, -plane);
    }
  }
  for (int k = 0; k < CLR_PLANAR_TRIS; ++k) {
    uint base = 3 * (CLR_PLANAR_TRIS * tri + k);
    for (int j = 0; j < 3; ++j) {
      float4 c = (float4)(0.0f, 0.0f, 1.0f, 1.0f); /* degenerate: culled by setup */
      if (k + 2 < n) {
        float3 p = poly[j == 0 ? 0 : k + j];
        float s_p = dot(plane.xyz, p) + plane.w;
        float3 q;
        if (light.w != 0.0f) { /* from the light through p onto the plane */
          float s_l = dot(plane.xyz, light.xyz) + plane.w;
          q = light.xyz + (s_l / (s_l - s_p)) * (p - light.xyz);
        } else {
          q = p - (s_p / dot(plane.xyz, light.xyz)) * light.xyz;
        }
        c = to_sample_space(q, &view);
      }
      store_vertex(out, out_stride, base + j, c);
    }
  }
}
