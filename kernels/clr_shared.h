/* clr_shared.h - THE data that crosses the host <-> kernel boundary.
 *
 * This header compiles as OpenCL C (kernels) and as C++ (host). Every struct
 * here uses only 4-byte scalars with padding written out, so both compilers
 * agree on the layout; host/cl/shared_layout.cpp static_asserts the sizes and
 * the offsets that follow padding, and tests/kernels/test_layout.cpp checks
 * that the device compiler agrees on every size and field offset
 * (probe/layout_fields.h). Records are written field by field, never as words.
 * No float3 (16 bytes in OpenCL C), no bool, no size_t, no pointers: buffers
 * are kernel arguments, structs hold sizes and parameters only.
 *
 * Kernel arguments are declared here too, once per kernel, by name
 * (clr_kernel_args.h, included at the end): the kernels take their parameter
 * lists from them and the host binds structs generated from them.
 *
 * Pipeline, one triangle from scene to pixel (one file per stage in kernels/):
 *   vertex.cl  object -> view -> homogeneous pixel space  (clr_ObjectXform, clr_ViewParams)
 *   setup.cl   cull, clip (clip.clh), snap, edge setup    -> clr_RasterTri
 *   bin.cl     raster triangles into screen tiles         -> bin_counts/bin_offsets/bin_tri_ids
 *   raster.cl  coverage + depth per tile                  -> visibility buffer (depth|id keys)
 *   shade.cl   shading equation per sample (attributes    -> linear float colour
 *              recomputed from the triangle id)
 *   output.cl  supersample box filter + pixel format      -> the image
 */
#ifndef CLR_SHARED_H
#define CLR_SHARED_H

#ifdef __OPENCL_VERSION__
typedef uint clr_u32;
typedef int clr_i32;
typedef ulong clr_u64;
typedef float clr_f32;
typedef float4 clr_f32x4;
/* Kernel helpers are forced inline: PoCL's inliner leaves the larger ones
 * (raster_row, the light loop, the shading helpers) as calls, and a call
 * passes every float16 and long16 argument through the stack. */
#define CLR_INLINE inline __attribute__((always_inline))
/* Lanes of the vector types every per-sample, per-vertex and per-triangle
 * kernel works in (floatL, intL, longL ...): samples of a row, vertices or
 * triangles of a work-item. 16 or 8: a render option (RenderOptions::lanes,
 * -DCLR_LANES_LOG2=3 for 8), measured per kind of CPU (16 won on AVX2 too,
 * docs/performance.md). A block is CLR_BLOCK / CLR_LANES work-items; the
 * image does not depend on the width (ci.tile_size_lanes). Kernel-side only:
 * the host sizes launches by ProgramCache::lanes(). */
#ifndef CLR_LANES_LOG2
#define CLR_LANES_LOG2 4
#endif
#define CLR_LANES (1 << CLR_LANES_LOG2)
#define CLR_BLOCK_PARTS (CLR_BLOCK / CLR_LANES) /* work-items (lane groups) per block */
#define CLR_CAT_(a, b) a##b
#define CLR_CAT(a, b) CLR_CAT_(a, b)
#if CLR_LANES_LOG2 == 4
#define CLR_LANES_SUFFIX 16
#elif CLR_LANES_LOG2 == 3
#define CLR_LANES_SUFFIX 8
#else
#error "CLR_LANES_LOG2 must be 3 (8 lanes) or 4 (16 lanes)"
#endif
#define CLR_VEC(T) CLR_CAT(T, CLR_LANES_SUFFIX)
typedef CLR_VEC(float) floatL;
typedef CLR_VEC(int) intL;
typedef CLR_VEC(uint) uintL;
typedef CLR_VEC(long) longL;
typedef CLR_VEC(ulong) ulongL;
typedef CLR_VEC(uchar) ucharL;
#define vloadL CLR_VEC(vload)
#define vstoreL CLR_VEC(vstore)
#define convert_floatL CLR_VEC(convert_float)
#define convert_intL CLR_VEC(convert_int)
#define convert_uintL CLR_VEC(convert_uint)
#define convert_longL CLR_VEC(convert_long)
#define convert_ulongL CLR_VEC(convert_ulong)
#define convert_intL_rte CLR_CAT(CLR_VEC(convert_int), _rte)
#define convert_longL_rte CLR_CAT(CLR_VEC(convert_long), _rte)
#define convert_uintL_sat_rte CLR_CAT(CLR_VEC(convert_uint), _sat_rte)
#define convert_ucharL_sat_rte CLR_CAT(CLR_VEC(convert_uchar), _sat_rte)
#define as_floatL CLR_VEC(as_float)
#define as_intL CLR_VEC(as_int)
#define as_uintL CLR_VEC(as_uint)
#define as_longL CLR_VEC(as_long)
#define as_ulongL CLR_VEC(as_ulong)
/* On a CPU without AVX-512 (PoCL's haswell/znver targets), clang warns at every
 * call that passes a 16-lane vector by value: "AVX vector argument of type
 * float16 without 'avx512f' enabled changes the ABI" (-Wpsabi; hundreds per
 * program, from our helpers and from PoCL's own vload16/vstore16). The warning
 * is about linking code built for different targets: every call here stays
 * inside one program built for one target (and most are inlined), so both
 * sides always agree. Silenced deliberately; tests/kernels/test_build_log.cpp
 * keeps every other warning an error on both kinds of CPU. */
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wpsabi"
#endif
/* any()/all() of a vector mask (the sign bit of each lane, as OpenCL's).
 * PoCL's library versions test lane after lane with a branch each (about 40
 * instructions for 16 lanes); clang's reductions compile to one mask test. */
#if defined(__clang__) && defined(__has_builtin) /* nested: other compilers may not parse __has_builtin */
#if __has_builtin(__builtin_reduce_or) && __has_builtin(__builtin_reduce_and)
#define CLR_MASK_REDUCTIONS 1
#endif
#endif
#ifdef CLR_MASK_REDUCTIONS
#define clr_any(m) (__builtin_reduce_or(m) < 0)
#define clr_all(m) (__builtin_reduce_and(m) < 0)
#else
#define clr_any(m) any(m)
#define clr_all(m) all(m)
#endif
#else
#include <cstdint>
typedef std::uint32_t clr_u32;
typedef std::int32_t clr_i32;
typedef std::uint64_t clr_u64;
typedef float clr_f32;
struct alignas(16) clr_f32x4 { /* float4 by value (a kernel argument) */
  clr_f32 s[4];
};
#endif

/* ---- constants: LOG2 plus derived values ------------------------------ */
#define CLR_SUBPIXEL_LOG2 8 /* fraction bits of snapped vertex coordinates (1/256 pixel) */
#define CLR_SUBPIXEL_SIZE (1 << CLR_SUBPIXEL_LOG2)
/* The data layout's block: sample-grid rows are padded to whole blocks,
 * vertices and triangles to whole blocks per object, a screen tile is one
 * block wide, a texel tile holds one block of texels. Fixed, so buffers,
 * tiles and images are the same whatever lane width the kernels run at. */
#define CLR_BLOCK_LOG2 4
#define CLR_BLOCK (1 << CLR_BLOCK_LOG2)
#define CLR_TILE_W_LOG2 CLR_BLOCK_LOG2 /* tile width in pixels */
#define CLR_TILE_W (1 << CLR_TILE_W_LOG2)
#define CLR_BIN_COUNT_TRIS 8  /* raster triangles per work-item of bin_count and bin_scatter */
#define CLR_BIN_WIDE_MAX 1024 /* wide triangles listed per view for bin_count_wide (bin.cl); more walk alone */
#define CLR_BIN_WIDE_SPLIT 16 /* work-items sharing one wide triangle's walk */
/* Tile height: rows of one raster work-item, work-items of one transparency
 * work-group. A render option (RenderOptions::tile_height, 16 or 8): the
 * renderer's ProgramCache passes -DCLR_TILE_H_LOG2=3 to every program for 8;
 * the image does not depend on it. */
#ifndef CLR_TILE_H_LOG2
#define CLR_TILE_H_LOG2 4
#endif
#define CLR_TILE_H (1 << CLR_TILE_H_LOG2)
#define CLR_SETUP_GROUP 8  /* work-items (CLR_LANES triangles each) per setup work-group */
#define CLR_RASTER_GROUP 8 /* tiles (work-items) per raster work-group (docs/performance.md, section 4) */
/* Most work-items a group of setup or raster may have: they sum their counts
 * in local memory (the determinism tests launch 1 and 4x the sizes above). */
#define CLR_COUNT_GROUP_MAX 64
/* Guard band: snapped coordinates stay within +-CLR_GUARD_PIXELS of the
 * viewport, so float pixel coordinates keep >= 9 fraction bits before the snap
 * and 64-bit edge functions cannot overflow (|x|,|y| < 2^23 subpixels gives
 * |A*x + B*y + C| < 2^50). Triangles reaching beyond it are clipped. */
#define CLR_GUARD_PIXELS 16384.0f
#define CLR_MAX_CLIP_VERTS 9 /* triangle clipped by 5 planes (near + 4 guard) */
#define CLR_MAX_CLIP_TRIS (CLR_MAX_CLIP_VERTS - 2)
/* Shadow geometry written per scene triangle (shadow_planar.cl, shadow_volume.cl),
 * 3 vertices each: the projection clipped to a pentagon is 3 triangles; a
 * volume is 2 caps and 3 side quads of 2. */
#define CLR_PLANAR_TRIS 3
#define CLR_VOLUME_TRIS 8

/* Visibility-buffer key: depth in the high 32 bits, triangle id in the low 32.
 * The smallest key wins, so nearer fragments win and equal depths are broken
 * by the lower triangle id, whatever order the atomics run in. */
#define CLR_KEY_CLEAR 0xFFFFFFFFFFFFFFFFUL
/* The low word is the triangle id with its top bit set for back faces (seen
 * from behind: lit with the flipped normal), so shading knows the facing the
 * rasterizer used. Scenes are limited to 2^31 - 1 triangles. */
#define CLR_KEY_BACK_BIT 0x80000000u
#define CLR_KEY_ID_MASK 0x7FFFFFFFu
#define CLR_DEPTH_CLEAR 0xFFFFFFFFu
#define CLR_NO_TRIANGLE 0xFFFFFFFFu

/* Vertex stage output: three 4-float records per vertex, each record array
 * `stride` vertices long: the clip record (X, Y, W, D) first, then the
 * view-space position (px, py, pz, -) and normal (nx, ny, nz, -). Component k
 * of vertex v is at vtx[CLR_VTX_AT(k, v, stride)]. Records, not one array per
 * component: setup gathers the vertices of random triangles, and one record
 * is one cache line access instead of four. */
#define CLR_VTX_X 0  /* homogeneous sample-space x: x_sample * w */
#define CLR_VTX_Y 1  /* homogeneous sample-space y: y_sample * w (row 0 at the top) */
#define CLR_VTX_W 2  /* clip w: d (perspective) or 1 (orthographic) */
#define CLR_VTX_D 3  /* view depth d = -z_view */
#define CLR_VTX_PX 4 /* view-space position */
#define CLR_VTX_PY 5
#define CLR_VTX_PZ 6
#define CLR_VTX_NX 7 /* view-space normal (unit, or 0 where the mesh has none) */
#define CLR_VTX_NY 8
#define CLR_VTX_NZ 9
#define CLR_VTX_COMPONENTS 10
#define CLR_VTX_FLOATS 12     /* per vertex: 3 records of 4 */
#define CLR_VTX_CLIP_FLOATS 4 /* per vertex in a depth-only view */
#define CLR_VTX_REC(k) ((k) < 4 ? 0 : (k) < 7 ? 1 : 2)
#define CLR_VTX_SUB(k) ((k) < 4 ? (k) : (k) < 7 ? (k)-4 : (k)-7)
#define CLR_VTX_AT(k, v, stride) ((size_t)CLR_VTX_REC(k) * 4 * (stride) + 4 * (size_t)(v) + CLR_VTX_SUB(k))
#define CLR_VERTEX_BLOCK CLR_BLOCK /* object ranges of vertices (and triangles) are padded to it */

/* Gouraud and flat colours are carried as colour sets: set 0 holds
 * ke + ka*I_a + the lights without shadows, set 1+k the light with shadow
 * slot k (unshadowed), so every sample can apply its own visibility.
 * Per vertex (vertex_light) and per triangle (face_light): component c of
 * part p of set s for side f (0 front, 1 back) at
 * colors[CLR_COLOR_ROW(f, s, p, c) * stride + i].
 * With one part (CLR_COLOR_PARTS 1) a set is the sum. Where a Gouraud or flat
 * object has a colour map (CLR_COLOR_PARTS 2) part 0 is the diffuse sum
 * (with ka*I_a in set 0), part 1 the specular sum, and ke is left out: the
 * shading multiplies them by map_kd, map_ks and ke by map_ke per sample. */
#ifndef CLR_COLOR_SETS
#define CLR_COLOR_SETS 1
#endif
#ifndef CLR_COLOR_PARTS
#define CLR_COLOR_PARTS 1
#endif
#define CLR_COLOR_ROW(f, s, p, c) ((((f)*CLR_COLOR_SETS + (s)) * CLR_COLOR_PARTS + (p)) * 3 + (c))

#define CLR_RASTER_BACK 8u /* clr_RasterTri.bias: seen from behind */
/* clr_RasterTri.bias: at most CLR_SMALL_TRI_SAMPLES across, so its edge
 * functions over a tile fit in 32 bits */
#define CLR_RASTER_SMALL 16u
#define CLR_SMALL_TRI_SAMPLES 96

/* clr_ObjectXform.shading */
#define CLR_SHADING_FLAT 0u
#define CLR_SHADING_GOURAUD 1u
#define CLR_SHADING_PHONG 2u

/* -DCLR_AOV=n: what shade.cl writes instead of the colour (docs/aov.md). */
#define CLR_AOV_COLOR 0
#define CLR_AOV_NORMAL 1
#define CLR_AOV_DEPTH 2
#define CLR_AOV_ALBEDO 3
#define CLR_AOV_DIFFUSE 4
#define CLR_AOV_SPECULAR 5
#define CLR_AOV_AMBIENT 6
#define CLR_AOV_EMISSION 7
#define CLR_AOV_SHADOW 8
#define CLR_AOV_TRIANGLE_ID 9

/* clr_Light.type; lights are sorted by type on the host so each kernel loop
 * runs over one type (and is compiled only when that type is present). */
#define CLR_LIGHT_POINT 0u
#define CLR_LIGHT_DIRECTIONAL 1u
#define CLR_LIGHT_SPOT 2u

/* ---- per-object, per-view transform (vertex stage input) -------------- */
typedef struct clr_ObjectXform {
  clr_f32 mv[12];                     /* object -> view space, rows 0..2 of a 3x4 matrix, row-major */
  clr_f32 normal[12];                 /* inverse transpose of mv's 3x3 block, rows 0..2 padded to 4 */
  clr_u32 first_vertex, vertex_count; /* the object's range in the vertex arrays (CLR_VERTEX_BLOCK-aligned) */
  clr_u32 shading;                    /* CLR_SHADING_* of the object */
  clr_u32 two_sided;                  /* 1: cull none (back faces drawn and lit flipped) */
  clr_u32 cull_back;                  /* 1: back faces are culled in this view */
  clr_u32 skip;                       /* 1: not drawn in this view (a non-caster in a shadow view, a
                                         transparent object in the opaque pass, an opaque one in the transparent pass) */
  clr_u32 pad_[2];
} clr_ObjectXform; /* 128 bytes */

/* ---- one view: camera or light (uniform for every kernel of a pass) ---- */
typedef struct clr_ViewParams {
  clr_f32 proj_x, proj_y;   /* perspective: 1/(aspect*tan(fov/2)), 1/tan(fov/2); ortho: 2/w, 2/h */
  clr_f32 near, far;        /* view depth d = -z_view range */
  clr_u32 width, height;    /* target size in samples (pixels * supersampling) */
  clr_u32 tiles_x, tiles_y; /* ceil(width / CLR_TILE_W), ceil(height / CLR_TILE_H) */
  clr_u32 orthographic;     /* 1: w = 1, depth key = d; 0: w = d, depth key = ~bits(1/d) */
  clr_u32 samples_log2;     /* per-axis supersampling: 0, 1 (4 samples) or 2 (16 samples) */
  clr_u32 tri_count;        /* input triangles of this view */
  clr_u32 raster_capacity;  /* setup_tris holds raster_capacity clr_RasterTri */
  clr_u32 bin_capacity;     /* bin_tri_ids holds bin_capacity clr_u32 */
  clr_u32 mask_bit;         /* CLR_RASTER_MASK: the bit set in the target where covered */
  clr_u32 tile_h_log2;      /* CLR_TILE_H_LOG2 of the programs drawing this view (for the host's sizes) */
  clr_u32 pad_;
} clr_ViewParams; /* 64 bytes */

/* ---- a triangle after setup, as the rasterizer consumes it ------------ */
/* Edge i (opposite vertex i) has E_i(x,y) = a_i*x + b_i*y + c_i at subpixel
 * sample positions; a sample is covered when every E_i >= bias_i (0 for
 * top-left edges, 1 otherwise), which is the top-left rule in exact integers.
 * The depth at a covered sample is sum(E_i * z_i) / sum(E_i): every term is
 * non-negative, so the interpolation has no cancellation (stable at any
 * near/far ratio). */
typedef struct clr_RasterTri {
  clr_i32 a[3], b[3]; /* edge coefficients (subpixel units) */
  clr_u32 c_lo[3];    /* c_i as 64-bit: low and high words */
  clr_i32 c_hi[3];
  clr_f32 z[3];                       /* per-vertex depth value (1/d perspective, d ortho) */
  clr_f32 inv_area;                   /* 1 / sum(E_i), constant over the triangle */
  clr_i32 min_x, min_y, max_x, max_y; /* sample bounding box, clamped to the target */
  clr_u32 tri_id;                     /* input triangle index (key low bits, shading record) */
  clr_u32 bias;                       /* bit i set: edge i is not top-left (needs E_i >= 1);
                                         CLR_RASTER_BACK: a back face (shadow-volume counting) */
  clr_u32 sort_key;                   /* float bits of the original triangle's centroid view depth
                                         (transparency `sorted`: back-to-front order) */
  clr_u32 pad_;
} clr_RasterTri; /* 96 bytes */

/* ---- materials and lights (view space) --------------------------------- */
typedef struct clr_Material {
  clr_f32 ka[4], kd[4], ks[4], ke[4]; /* rgb + pad */
  clr_f32 ns, alpha;
  clr_f32 alpha_cutoff; /* > 0: alpha mask (lib/alpha_mask.clh), drawn opaque; 0: none */
  clr_u32 pad_;
} clr_Material; /* 80 bytes */

typedef struct clr_Light {
  clr_f32 position[4];          /* view space (point, spot) */
  clr_f32 direction[4];         /* view space unit vector the light travels in (directional, spot) */
  clr_f32 intensity[4];         /* rgb = color * intensity */
  clr_f32 attenuation[4];       /* kc, kl, kq, pad */
  clr_f32 cos_cutoff, exponent; /* spot */
  clr_u32 type;                 /* CLR_LIGHT_* */
  clr_i32 shadow_slot;          /* index into shadow records, -1: none */
} clr_Light;                    /* 80 bytes */

/* ---- per-frame shading parameters ------------------------------------- */
typedef struct clr_ShadeParams {
  clr_f32 ambient[4]; /* I_a: sum of ambient lights */
  clr_f32 background[4];
  clr_u32 point_count;                        /* lights[0 .. point_count) are point lights, */
  clr_u32 spot_count;                         /* then spot_count spot lights, */
  clr_u32 directional_count;                  /* then directional lights */
  clr_u32 shadowed_count;                     /* lights with a shadow slot */
  clr_u32 aov_shadow_first, aov_shadow_count; /* `shadow` AOV: slots of the first shadowed light */
  clr_u32 pad_[2];
} clr_ShadeParams; /* 64 bytes */

/* ---- shadows ------------------------------------------------------------ */
/* Every shadowed light (or area-light sample) has a shadow slot k; its
 * visibility multiplies the light's contribution (colour set 1+k for Gouraud
 * and flat). clr_ShadowLight.method says how the visibility is found. */
#define CLR_SHADOW_MAP 1u
#define CLR_SHADOW_VOLUME 2u
#define CLR_SHADOW_PLANAR 3u

typedef struct clr_ShadowView { /* one face of a shadow map, rendered like a camera view */
  clr_f32 m[12];                /* camera view space -> light view space, 3x4 row-major */
  clr_f32 proj_x, proj_y;       /* as clr_ViewParams */
  clr_u32 orthographic;
  clr_u32 map_offset; /* first texel of this face in shadow_maps (pitch = resolution) */
} clr_ShadowView;     /* 64 bytes */

typedef struct clr_ShadowLight {
  clr_f32 to_world[12];           /* camera view -> world rotation, rows padded to 4 (cube face choice) */
  clr_f32 light_pos[4];           /* view space */
  clr_u32 method;                 /* CLR_SHADOW_* */
  clr_u32 first_view, view_count; /* its clr_ShadowView faces: 1, or 6 for a cube */
  clr_u32 resolution;             /* texels per side of each face (a multiple of 16) */
  clr_i32 pcf;                    /* PCF kernel width in texels (odd) */
  clr_f32 bias;                   /* world units along the ray to the light; < 0: renderer default */
  clr_u32 method_index;           /* planar: bit in planar_mask; volume: plane of volume_stencil */
  clr_u32 pad_;
} clr_ShadowLight; /* 96 bytes */

/* ---- transparency ------------------------------------------------------- */
/* A stored transparent fragment of the per-pixel linked lists (oit_insert.cl),
 * linked through `next` from oit_heads[sample]; CLR_OIT_END ends a list. */
#define CLR_OIT_END 0xFFFFFFFFu
/* Transparency `weighted` accumulates per sample, in 64-bit fixed point:
 * r, g, b (sum c a w), sum a w, sum log2 (1 - a) (oit_weighted.cl). */
#define CLR_WEIGHTED_CHANNELS 5
typedef struct clr_OitNode {
  clr_f32 rgb[3]; /* shaded colour (linear) */
  clr_f32 alpha;
  clr_u32 depth_key; /* depth_key_hi of the fragment: smaller = nearer */
  clr_u32 tri_id;    /* tie-break of equal depths */
  clr_u32 next;      /* next node of the sample's list */
  clr_u32 pad_;
} clr_OitNode; /* 32 bytes */

/* ---- textures (docs/scene-format-extensions.md, "Textures") ------------ */
/* Texels are linear RGBA in square tiles of CLR_BLOCK texels (4 x 4), row-major inside a tile and tiles row-major in a
 * level, so the footprint of a block of neighbouring samples touches few cache lines. Levels are padded to whole tiles.
 * A texel is 16-bit unsigned normalised per channel (r, g, b, a in the low to high halves of two 32-bit words: value =
 * code / 65535, within 7.7e-6 of the loaded float), or, in scenes with a texel outside [0, 1] (CLR_TEX_FLOAT), 4 floats
 * (4 words). */
#define CLR_TEX_TILE_LOG2 (CLR_BLOCK_LOG2 / 2)
#define CLR_TEX_TILE (1 << CLR_TEX_TILE_LOG2)
#define CLR_TEX_MAX_LEVELS 14 /* 8192 texels per side at most */
#define CLR_TEX_MAX_PROBES 16 /* anisotropic filtering */
#define CLR_NO_TEXTURE 0xFFFFFFFFu
#define CLR_MAP_KD 0 /* clr_MaterialMaps.tex[] */
#define CLR_MAP_KS 1
#define CLR_MAP_KE 2
#define CLR_MAP_D 3
#define CLR_FILTER_NEAREST 0u     /* level 0, nearest texel */
#define CLR_FILTER_BILINEAR 1u    /* level 0, 2 x 2 texels */
#define CLR_FILTER_TRILINEAR 2u   /* two levels around the footprint's, bilinear in each */
#define CLR_FILTER_ANISOTROPIC 3u /* up to `anisotropy` trilinear probes along the major axis */
#define CLR_WRAP_REPEAT 0u
#define CLR_WRAP_CLAMP 1u
#define CLR_WRAP_MIRROR 2u

typedef struct clr_TexLevel {
  clr_u32 offset;        /* first texel in tex_texels (2 or 4 32-bit words each) */
  clr_u32 width, height; /* texels */
  clr_u32 tiles_x;       /* tiles per row */
} clr_TexLevel;          /* 16 bytes */

typedef struct clr_Texture {
  clr_u32 first_level; /* its levels: tex_levels[first_level .. + level_count) */
  clr_u32 level_count;
  clr_f32 width, height; /* of level 0 */
} clr_Texture;           /* 16 bytes */

typedef struct clr_MaterialMaps {
  clr_u32 tex[4];     /* kd, ks, ke, d (CLR_MAP_*): index into textures, or CLR_NO_TEXTURE */
  clr_u32 wrap;       /* CLR_WRAP_* */
  clr_u32 filter;     /* CLR_FILTER_* */
  clr_u32 anisotropy; /* most probes (2..16) */
  clr_u32 pad_;
} clr_MaterialMaps; /* 32 bytes, one per material */

/* ---- counters, cleared by clear_counters, read back once per frame ----- */
typedef struct clr_Counters {
  clr_u32 raster_tris;  /* 0: triangles emitted by setup (may exceed capacity) */
  clr_u32 culled;       /* 0: back-facing or zero-area triangles dropped */
  clr_u32 clipped;      /* 0: input triangles that needed clipping */
  clr_u32 outside;      /* 0: triangles entirely outside the view */
  clr_u32 bin_entries;  /* 0: (triangle, tile) pairs (may exceed capacity) */
  clr_u32 fragments;    /* 0: covered samples tested against depth */
  clr_u32 oit_nodes;    /* 0: transparent fragments to store (may exceed the pool) */
  clr_u32 oit_max_list; /* 0: longest per-sample transparent list the resolve walked */
  clr_u32 bin_wide;     /* 0: wide triangles bin_count listed (may exceed CLR_BIN_WIDE_MAX) */
  clr_u32 pad[7];       /* to 64 bytes: views' slots lie 128-byte aligned (sub-buffers) */
} clr_Counters;         /* 64 bytes */

#include "clr_kernel_args.h"

#endif /* CLR_SHARED_H */
