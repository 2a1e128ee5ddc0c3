// Compile-time check that the host sees clr_shared.h with the layout the
// kernels use: sizes and the offsets that follow padding. A mismatch here is a
// build error, not a silent garbage read on the device.
#include "clr_shared.h"

#include <cstddef>

// Setup and raster sum their counts per group in arrays of CLR_COUNT_GROUP_MAX,
// also under the determinism tests' quadrupled group sizes.
static_assert(4 * CLR_SETUP_GROUP <= CLR_COUNT_GROUP_MAX && 4 * CLR_RASTER_GROUP <= CLR_COUNT_GROUP_MAX);
static_assert(sizeof(clr_ObjectXform) == 128);
static_assert(offsetof(clr_ObjectXform, normal) == 48);
static_assert(offsetof(clr_ObjectXform, first_vertex) == 96);
static_assert(offsetof(clr_ObjectXform, cull_back) == 112);
static_assert(sizeof(clr_ViewParams) == 64);
static_assert(offsetof(clr_ViewParams, width) == 16);
static_assert(offsetof(clr_ViewParams, orthographic) == 32);
static_assert(offsetof(clr_ViewParams, bin_capacity) == 48);
static_assert(offsetof(clr_ViewParams, tile_h_log2) == 56);
static_assert(sizeof(clr_RasterTri) == 96);
static_assert(offsetof(clr_RasterTri, c_lo) == 24);
static_assert(offsetof(clr_RasterTri, z) == 48);
static_assert(offsetof(clr_RasterTri, inv_area) == 60);
static_assert(offsetof(clr_RasterTri, min_x) == 64);
static_assert(offsetof(clr_RasterTri, tri_id) == 80);
static_assert(offsetof(clr_RasterTri, bias) == 84);
static_assert(sizeof(clr_Material) == 80);
static_assert(sizeof(clr_TexLevel) == 16);
static_assert(sizeof(clr_Texture) == 16);
static_assert(offsetof(clr_Texture, width) == 8);
static_assert(sizeof(clr_MaterialMaps) == 32);
static_assert(offsetof(clr_MaterialMaps, wrap) == 16);
static_assert(offsetof(clr_MaterialMaps, anisotropy) == 24);
static_assert(CLR_TEX_TILE * CLR_TEX_TILE == CLR_BLOCK, "a texel tile is one block");
static_assert(offsetof(clr_Material, ns) == 64);
static_assert(offsetof(clr_Material, alpha_cutoff) == 72);
static_assert(sizeof(clr_Light) == 80);
static_assert(offsetof(clr_Light, cos_cutoff) == 64);
static_assert(offsetof(clr_Light, shadow_slot) == 76);
static_assert(sizeof(clr_ShadeParams) == 64);
static_assert(offsetof(clr_ShadeParams, aov_shadow_first) == 48);
static_assert(offsetof(clr_ObjectXform, skip) == 116);
static_assert(sizeof(clr_ShadowView) == 64);
static_assert(offsetof(clr_ShadowView, map_offset) == 60);
static_assert(sizeof(clr_ShadowLight) == 96);
static_assert(offsetof(clr_ShadowLight, method) == 64);
static_assert(offsetof(clr_ShadowLight, method_index) == 88);
static_assert(offsetof(clr_ShadeParams, point_count) == 32);
static_assert(sizeof(clr_Counters) == 64);
static_assert(offsetof(clr_Counters, bin_wide) == 32);
static_assert(offsetof(clr_Counters, oit_nodes) == 24);
static_assert(offsetof(clr_Counters, oit_max_list) == 28);
static_assert(sizeof(clr_OitNode) == 32);
static_assert(offsetof(clr_OitNode, depth_key) == 16);
static_assert(offsetof(clr_OitNode, next) == 24);
