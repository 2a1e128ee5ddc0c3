/* clr_kernel_args.h - the arguments of every kernel, declared once for both sides.
 *
 * Each kernel K has one list CLR_ARGS_K(BUF, VAL, GROUP): an entry per
 * argument, in order.
 *   BUF(type, name)    a buffer: `__global type* name` in the kernel (type may
 *                      carry const or volatile); a cl::Buffer on the host
 *   VAL(type, name)    a value: `type name` on both sides (a clr_* scalar or a
 *                      record of clr_shared.h)
 *   GROUP(list, name)  every argument of list CLR_ARGS_list, in place (the
 *                      shading inputs of the shading kernels; one level deep)
 * The kernel takes its parameters from its list, under the list's names:
 *   __kernel void setup_triangles(CLR_PARAMS(setup_triangles)) { ... tris[i] ... }
 * and host/cl/kernel_args.hpp turns the same list into a struct with a member
 * of the same name per argument, which StageKernel binds in the list's order:
 *   setup_.bind({.tris = scene.tris, .xforms = view.view_xforms, ..., .counters = view.view_counters})
 * So an argument is added, removed or moved in one place; host code that
 * names a member the list lacks does not compile; an argument the host leaves
 * unset is refused by name when bound; a kernel whose argument count is not
 * its list's is refused when created (tests/kernels/test_kernel_args.cpp).
 */
#ifndef CLR_KERNEL_ARGS_H
#define CLR_KERNEL_ARGS_H

/* ---- vertex.cl ---------------------------------------------------------- */
#define CLR_ARGS_vertex_transform(BUF, VAL, GROUP)                                                                     \
  BUF(const float, mesh_pos) /* 3 arrays of mesh_stride, object space */                                               \
  BUF(const float, mesh_nrm)                                                                                           \
  VAL(clr_u32, mesh_stride)                                                                                            \
  BUF(const uint, block_object) /* object of each CLR_VERTEX_BLOCK vertices */                                         \
  BUF(const clr_ObjectXform, xforms)                                                                                   \
  VAL(clr_ViewParams, view)                                                                                            \
  BUF(float, vtx) /* CLR_VTX_* records of vtx_stride */                                                                \
  VAL(clr_u32, vtx_stride)                                                                                             \
  VAL(clr_u32, block_count)

/* What per-vertex and per-face lighting read of the camera view. */
#define CLR_ARGS_view_lighting(BUF, VAL, GROUP)                                                                        \
  BUF(const float, vtx)                                                                                                \
  VAL(clr_u32, stride)                                                                                                 \
  BUF(const clr_ObjectXform, xforms)                                                                                   \
  BUF(const clr_Material, mats)                                                                                        \
  BUF(const clr_Light, lights)                                                                                         \
  VAL(clr_ShadeParams, sp)                                                                                             \
  VAL(clr_u32, orthographic)

#define CLR_ARGS_vertex_light(BUF, VAL, GROUP)                                                                         \
  GROUP(view_lighting, lighting)                                                                                       \
  BUF(const uint, block_object)                                                                                        \
  BUF(const uint, vertex_material)                                                                                     \
  BUF(float, vtx_colors)                                                                                               \
  VAL(clr_u32, block_count)

#define CLR_ARGS_face_light(BUF, VAL, GROUP)                                                                           \
  GROUP(view_lighting, lighting)                                                                                       \
  BUF(const uint4, tris)                                                                                               \
  BUF(const float4, tri_normal)                                                                                        \
  BUF(const uint, tri_material)                                                                                        \
  BUF(float, tri_colors)                                                                                               \
  VAL(clr_u32, tri_stride)                                                                                             \
  VAL(clr_u32, tri_count)

/* ---- setup.cl, bin.cl, raster.cl --------------------------------------- */
#define CLR_ARGS_setup_triangles(BUF, VAL, GROUP)                                                                      \
  BUF(const uint4, tris) /* v0, v1, v2, object */                                                                      \
  BUF(const clr_ObjectXform, xforms)                                                                                   \
  BUF(const float, vtx) /* clip records (CLR_VTX_X..D) of `stride` */                                                  \
  VAL(clr_u32, stride)                                                                                                 \
  VAL(clr_ViewParams, view)                                                                                            \
  BUF(clr_RasterTri, setup_tris)                                                                                       \
  BUF(volatile clr_Counters, counters)

#define CLR_ARGS_bin_count(BUF, VAL, GROUP)                                                                            \
  BUF(const clr_RasterTri, setup_tris)                                                                                 \
  VAL(clr_ViewParams, view)                                                                                            \
  BUF(volatile uint, tile_counts)                                                                                      \
  BUF(uint, bin_wide_ids) /* CLR_BIN_WIDE_MAX */                                                                       \
  BUF(volatile clr_Counters, counters)

#define CLR_ARGS_bin_count_wide(BUF, VAL, GROUP)                                                                       \
  BUF(const clr_RasterTri, setup_tris)                                                                                 \
  VAL(clr_ViewParams, view)                                                                                            \
  BUF(volatile uint, tile_counts)                                                                                      \
  BUF(const uint, bin_wide_ids)                                                                                        \
  BUF(volatile clr_Counters, counters)

#define CLR_ARGS_bin_offsets(BUF, VAL, GROUP)                                                                          \
  VAL(clr_ViewParams, view)                                                                                            \
  BUF(const uint, tile_counts)                                                                                         \
  BUF(uint, tile_offsets)                                                                                              \
  BUF(volatile clr_Counters, counters)

#define CLR_ARGS_bin_scatter(BUF, VAL, GROUP)                                                                          \
  BUF(const clr_RasterTri, setup_tris)                                                                                 \
  VAL(clr_ViewParams, view)                                                                                            \
  BUF(volatile uint, tile_fill) /* bin_count's counts, left at 0 */                                                    \
  BUF(const uint, tile_offsets)                                                                                        \
  BUF(uint, bin_tri_ids)                                                                                               \
  BUF(const uint, bin_wide_ids)                                                                                        \
  BUF(volatile clr_Counters, counters)

#define CLR_ARGS_bin_scatter_wide(BUF, VAL, GROUP) CLR_ARGS_bin_scatter(BUF, VAL, GROUP)

/* target: clr_raster_target, the element type of the variant (raster.cl). */
#define CLR_ARGS_raster_tiles(BUF, VAL, GROUP)                                                                         \
  BUF(const clr_RasterTri, setup_tris)                                                                                 \
  VAL(clr_ViewParams, view)                                                                                            \
  BUF(const uint, tile_offsets)                                                                                        \
  BUF(const uint, bin_tri_ids)                                                                                         \
  BUF(volatile clr_raster_target, target)                                                                              \
  VAL(clr_u32, pitch)                                                                                                  \
  BUF(volatile clr_Counters, counters)                                                                                 \
  BUF(const ulong, scene_vis) /* stencil: the camera's keys */                                                         \
  BUF(uint, tile_state)       /* depth-only, visibility: a word per tile */                                            \
  GROUP(alpha_mask_inputs, mask)

/* What the alpha test of masked materials reads (-DCLR_ALPHA_MASK, lib/alpha_mask.clh). */
#define CLR_ARGS_alpha_mask_inputs(BUF, VAL, GROUP)                                                                    \
  BUF(const uint4, mask_tris)                                                                                          \
  BUF(const float, mask_vtx)                                                                                           \
  VAL(clr_u32, mask_vtx_stride)                                                                                        \
  BUF(const uint, mask_tri_material)                                                                                   \
  BUF(const clr_Material, mask_mats)                                                                                   \
  BUF(const float, mask_uvs)                                                                                           \
  BUF(const clr_MaterialMaps, mask_mat_maps)                                                                           \
  BUF(const clr_Texture, mask_textures)                                                                                \
  BUF(const clr_TexLevel, mask_tex_levels)                                                                             \
  BUF(const uint, mask_tex_texels)

/* ---- shading ------------------------------------------------------------ */
/* Everything the shading of a sample reads (lib/shade_sample.clh). */
#define CLR_ARGS_shade_inputs(BUF, VAL, GROUP)                                                                         \
  VAL(clr_ShadeParams, sp)                                                                                             \
  BUF(const clr_ShadowLight, shadow_lights)                                                                            \
  BUF(const clr_ShadowView, shadow_views)                                                                              \
  BUF(const uint, shadow_maps)                                                                                         \
  BUF(const uint4, tris)                                                                                               \
  BUF(const clr_ObjectXform, xforms) /* the camera view's */                                                           \
  BUF(const float, vtx)                                                                                                \
  VAL(clr_u32, vtx_stride)                                                                                             \
  BUF(const float4, tri_normal)                                                                                        \
  BUF(const uint, tri_material)                                                                                        \
  BUF(const clr_Material, mats)                                                                                        \
  BUF(const clr_Light, lights)                                                                                         \
  BUF(const float, vtx_colors)                                                                                         \
  BUF(const float, tri_colors)                                                                                         \
  VAL(clr_u32, tri_stride)                                                                                             \
  BUF(const uint, planar_mask)                                                                                         \
  BUF(const uint, object_receivers)                                                                                    \
  BUF(const int, volume_stencil)                                                                                       \
  VAL(clr_u32, plane_stride) /* samples of the padded grid: planes of color, stencil */                                \
  BUF(const float, vtx_uvs)  /* u, v: 2 arrays of vtx_stride (textured scenes) */                                      \
  BUF(const clr_MaterialMaps, mat_maps)                                                                                \
  BUF(const clr_Texture, textures)                                                                                     \
  BUF(const clr_TexLevel, tex_levels)                                                                                  \
  BUF(const uint, tex_texels)

#define CLR_ARGS_shade_samples(BUF, VAL, GROUP)                                                                        \
  BUF(const ulong, vis)                                                                                                \
  VAL(clr_u32, pitch)                                                                                                  \
  VAL(clr_ViewParams, view)                                                                                            \
  GROUP(shade_inputs, inputs)                                                                                          \
  BUF(float, color)

/* ---- transparency --------------------------------------------------------- */
/* The tile lists of the transparent view and the opaque surface they are
 * tested against (lib/transparent_tile.clh). */
#define CLR_ARGS_transparent_tiles(BUF, VAL, GROUP)                                                                    \
  BUF(const clr_RasterTri, setup_tris)                                                                                 \
  VAL(clr_ViewParams, view)                                                                                            \
  BUF(const uint, tile_offsets)                                                                                        \
  BUF(const uint, bin_tri_ids)                                                                                         \
  BUF(const ulong, vis)                                                                                                \
  VAL(clr_u32, pitch)

#define CLR_ARGS_oit_insert(BUF, VAL, GROUP)                                                                           \
  GROUP(transparent_tiles, tiles)                                                                                      \
  GROUP(shade_inputs, inputs)                                                                                          \
  BUF(volatile uint, heads)                                                                                            \
  BUF(clr_OitNode, nodes)                                                                                              \
  VAL(clr_u32, node_capacity)                                                                                          \
  BUF(volatile clr_Counters, counters)

#define CLR_ARGS_resolve_sort_blend(BUF, VAL, GROUP)                                                                   \
  BUF(const uint, heads)                                                                                               \
  BUF(const clr_OitNode, nodes)                                                                                        \
  VAL(clr_u32, node_capacity)                                                                                          \
  VAL(clr_u32, pitch)                                                                                                  \
  VAL(clr_u32, rows)                                                                                                   \
  BUF(float, color)                                                                                                    \
  VAL(clr_u32, plane_stride)                                                                                           \
  BUF(volatile clr_Counters, counters)

#define CLR_ARGS_tile_sort(BUF, VAL, GROUP)                                                                            \
  BUF(const clr_RasterTri, setup_tris)                                                                                 \
  VAL(clr_ViewParams, view)                                                                                            \
  BUF(const uint, tile_offsets)                                                                                        \
  BUF(uint, bin_tri_ids)

#define CLR_ARGS_sorted_blend(BUF, VAL, GROUP)                                                                         \
  GROUP(transparent_tiles, tiles)                                                                                      \
  GROUP(shade_inputs, inputs)                                                                                          \
  BUF(float, color)

#define CLR_ARGS_weighted_accumulate(BUF, VAL, GROUP)                                                                  \
  GROUP(transparent_tiles, tiles)                                                                                      \
  GROUP(shade_inputs, inputs)                                                                                          \
  BUF(long, accum)

#define CLR_ARGS_weighted_composite(BUF, VAL, GROUP)                                                                   \
  BUF(const long, accum)                                                                                               \
  VAL(clr_u32, plane_stride)                                                                                           \
  VAL(clr_u32, pitch)                                                                                                  \
  VAL(clr_u32, rows)                                                                                                   \
  BUF(float, color)

/* ---- output.cl, clear.cl -------------------------------------------------- */
/* The colour planes of the padded sample grid, and the image they become. */
#define CLR_ARGS_output_image(BUF, VAL, GROUP)                                                                         \
  BUF(const float, color)                                                                                              \
  VAL(clr_u32, plane_stride)                                                                                           \
  VAL(clr_u32, pitch)                                                                                                  \
  VAL(clr_u32, width)                                                                                                  \
  VAL(clr_u32, height)

#define CLR_ARGS_output_rgb8(BUF, VAL, GROUP)                                                                          \
  GROUP(output_image, image)                                                                                           \
  VAL(clr_u32, samples_log2)                                                                                           \
  VAL(clr_u32, srgb)                                                                                                   \
  BUF(uchar, out)

#define CLR_ARGS_output_float(BUF, VAL, GROUP)                                                                         \
  GROUP(output_image, image)                                                                                           \
  VAL(clr_u32, samples_log2)                                                                                           \
  BUF(float, out)

/* One sample per pixel (no filter). */
#define CLR_ARGS_output_rgb8_row(BUF, VAL, GROUP)                                                                      \
  GROUP(output_image, image)                                                                                           \
  VAL(clr_u32, srgb)                                                                                                   \
  BUF(uchar, out)

#define CLR_ARGS_output_float_row(BUF, VAL, GROUP)                                                                     \
  GROUP(output_image, image)                                                                                           \
  BUF(float, out)

#define CLR_ARGS_clear_u32(BUF, VAL, GROUP)                                                                            \
  BUF(uint, dst)                                                                                                       \
  VAL(clr_u32, value)                                                                                                  \
  VAL(clr_u32, items) /* work-items: CLR_LANES elements each */

#define CLR_ARGS_clear_u64(BUF, VAL, GROUP)                                                                            \
  BUF(ulong, dst)                                                                                                      \
  VAL(clr_u64, value)                                                                                                  \
  VAL(clr_u32, items)

/* ---- shadow geometry ------------------------------------------------------ */
/* Where a shadow technique writes the clip records of the triangles it
 * generates from the scene's tri_count (host/passes/shadow_geometry_pass.hpp). */
#define CLR_ARGS_generated_geometry(BUF, VAL, GROUP)                                                                   \
  VAL(clr_ViewParams, view)                                                                                            \
  BUF(float, out) /* clip records of the generated triangles, out_stride apart per component */                        \
  VAL(clr_u32, out_stride)                                                                                             \
  VAL(clr_u32, tri_count)

/* What both shadow-geometry kernels read: the scene's triangles, which
 * objects cast, the camera view's vertex records and the light. */
#define CLR_ARGS_caster_geometry(BUF, VAL, GROUP)                                                                      \
  BUF(const uint4, tris)                                                                                               \
  BUF(const uint, caster) /* per object: 1 = casts (for planar: onto this plane) */                                    \
  BUF(const float, vtx)   /* the camera view's records */                                                              \
  VAL(clr_u32, stride)                                                                                                 \
  VAL(clr_f32x4, light) /* view-space position (w = 1) or travel direction (w = 0) */

#define CLR_ARGS_planar_project(BUF, VAL, GROUP)                                                                       \
  GROUP(caster_geometry, casters)                                                                                      \
  VAL(clr_f32x4, plane) /* view-space receiver plane (unit normal, offset) */                                          \
  GROUP(generated_geometry, generated)

#define CLR_ARGS_volume_extrude(BUF, VAL, GROUP)                                                                       \
  GROUP(caster_geometry, casters)                                                                                      \
  BUF(const int4, adjacency)                                                                                           \
  BUF(const uint, closed)                                                                                              \
  VAL(clr_f32, reach)                                                                                                  \
  VAL(clr_f32x4, far_plane) /* view space (n, w): far points on n.x + w = 0; n = 0: at `reach` */                      \
  GROUP(generated_geometry, generated)

/* ---- the kernel side: CLR_PARAMS(K) is K's parameter list ----------------- */
#ifdef __OPENCL_VERSION__
#define CLR_PARAM_BUF_(T, N) , __global T* N
#define CLR_PARAM_VAL_(T, N) , T N
#define CLR_PARAM_GROUP_(L, N) CLR_ARGS_##L(CLR_PARAM_BUF_, CLR_PARAM_VAL_, CLR_PARAM_NESTED_GROUP_)
/* Every entry starts with a comma; the first is dropped. */
#define CLR_PARAMS(K) CLR_PARAMS_EXPANDED_(CLR_ARGS_##K(CLR_PARAM_BUF_, CLR_PARAM_VAL_, CLR_PARAM_GROUP_))
#define CLR_PARAMS_EXPANDED_(...) CLR_PARAMS_DROP_FIRST_(__VA_ARGS__)
#define CLR_PARAMS_DROP_FIRST_(empty, ...) __VA_ARGS__
#endif

#endif /* CLR_KERNEL_ARGS_H */
