/* layout_fields.h - every record of clr_shared.h and its fields, for the
 * layout check on both compilers (layout_probe.cl on the device,
 * tests/kernels/test_layout.cpp on the host): S(record) for its size, then
 * F(record, field) for each field's offset, in declaration order. A record
 * or field added to clr_shared.h belongs here too. */
#ifndef CLR_LAYOUT_FIELDS_H
#define CLR_LAYOUT_FIELDS_H

#define CLR_LAYOUT_FIELDS(S, F)                                                                                        \
  S(clr_ObjectXform)                                                                                                   \
  F(clr_ObjectXform, mv)                                                                                               \
  F(clr_ObjectXform, normal)                                                                                           \
  F(clr_ObjectXform, first_vertex)                                                                                     \
  F(clr_ObjectXform, vertex_count)                                                                                     \
  F(clr_ObjectXform, shading)                                                                                          \
  F(clr_ObjectXform, two_sided)                                                                                        \
  F(clr_ObjectXform, cull_back)                                                                                        \
  F(clr_ObjectXform, skip)                                                                                             \
  F(clr_ObjectXform, pad_)                                                                                             \
  S(clr_ViewParams)                                                                                                    \
  F(clr_ViewParams, proj_x)                                                                                            \
  F(clr_ViewParams, proj_y)                                                                                            \
  F(clr_ViewParams, near)                                                                                              \
  F(clr_ViewParams, far)                                                                                               \
  F(clr_ViewParams, width)                                                                                             \
  F(clr_ViewParams, height)                                                                                            \
  F(clr_ViewParams, tiles_x)                                                                                           \
  F(clr_ViewParams, tiles_y)                                                                                           \
  F(clr_ViewParams, orthographic)                                                                                      \
  F(clr_ViewParams, samples_log2)                                                                                      \
  F(clr_ViewParams, tri_count)                                                                                         \
  F(clr_ViewParams, raster_capacity)                                                                                   \
  F(clr_ViewParams, bin_capacity)                                                                                      \
  F(clr_ViewParams, mask_bit)                                                                                          \
  F(clr_ViewParams, pad_)                                                                                              \
  S(clr_RasterTri)                                                                                                     \
  F(clr_RasterTri, a)                                                                                                  \
  F(clr_RasterTri, b)                                                                                                  \
  F(clr_RasterTri, c_lo)                                                                                               \
  F(clr_RasterTri, c_hi)                                                                                               \
  F(clr_RasterTri, z)                                                                                                  \
  F(clr_RasterTri, inv_area)                                                                                           \
  F(clr_RasterTri, min_x)                                                                                              \
  F(clr_RasterTri, min_y)                                                                                              \
  F(clr_RasterTri, max_x)                                                                                              \
  F(clr_RasterTri, max_y)                                                                                              \
  F(clr_RasterTri, tri_id)                                                                                             \
  F(clr_RasterTri, bias)                                                                                               \
  F(clr_RasterTri, sort_key)                                                                                           \
  F(clr_RasterTri, pad_)                                                                                               \
  S(clr_Material)                                                                                                      \
  F(clr_Material, ka)                                                                                                  \
  F(clr_Material, kd)                                                                                                  \
  F(clr_Material, ks)                                                                                                  \
  F(clr_Material, ke)                                                                                                  \
  F(clr_Material, ns)                                                                                                  \
  F(clr_Material, alpha)                                                                                               \
  F(clr_Material, pad_)                                                                                                \
  S(clr_Light)                                                                                                         \
  F(clr_Light, position)                                                                                               \
  F(clr_Light, direction)                                                                                              \
  F(clr_Light, intensity)                                                                                              \
  F(clr_Light, attenuation)                                                                                            \
  F(clr_Light, cos_cutoff)                                                                                             \
  F(clr_Light, exponent)                                                                                               \
  F(clr_Light, type)                                                                                                   \
  F(clr_Light, shadow_slot)                                                                                            \
  S(clr_ShadeParams)                                                                                                   \
  F(clr_ShadeParams, ambient)                                                                                          \
  F(clr_ShadeParams, background)                                                                                       \
  F(clr_ShadeParams, point_count)                                                                                      \
  F(clr_ShadeParams, spot_count)                                                                                       \
  F(clr_ShadeParams, directional_count)                                                                                \
  F(clr_ShadeParams, shadowed_count)                                                                                   \
  F(clr_ShadeParams, aov_shadow_first)                                                                                 \
  F(clr_ShadeParams, aov_shadow_count)                                                                                 \
  F(clr_ShadeParams, pad_)                                                                                             \
  S(clr_ShadowView)                                                                                                    \
  F(clr_ShadowView, m)                                                                                                 \
  F(clr_ShadowView, proj_x)                                                                                            \
  F(clr_ShadowView, proj_y)                                                                                            \
  F(clr_ShadowView, orthographic)                                                                                      \
  F(clr_ShadowView, map_offset)                                                                                        \
  S(clr_ShadowLight)                                                                                                   \
  F(clr_ShadowLight, to_world)                                                                                         \
  F(clr_ShadowLight, light_pos)                                                                                        \
  F(clr_ShadowLight, method)                                                                                           \
  F(clr_ShadowLight, first_view)                                                                                       \
  F(clr_ShadowLight, view_count)                                                                                       \
  F(clr_ShadowLight, resolution)                                                                                       \
  F(clr_ShadowLight, pcf)                                                                                              \
  F(clr_ShadowLight, bias)                                                                                             \
  F(clr_ShadowLight, method_index)                                                                                     \
  F(clr_ShadowLight, pad_)                                                                                             \
  S(clr_OitNode)                                                                                                       \
  F(clr_OitNode, rgb)                                                                                                  \
  F(clr_OitNode, alpha)                                                                                                \
  F(clr_OitNode, depth_key)                                                                                            \
  F(clr_OitNode, tri_id)                                                                                               \
  F(clr_OitNode, next)                                                                                                 \
  F(clr_OitNode, pad_)                                                                                                 \
  S(clr_Counters)                                                                                                      \
  F(clr_Counters, raster_tris)                                                                                         \
  F(clr_Counters, culled)                                                                                              \
  F(clr_Counters, clipped)                                                                                             \
  F(clr_Counters, outside)                                                                                             \
  F(clr_Counters, bin_entries)                                                                                         \
  F(clr_Counters, fragments)                                                                                           \
  F(clr_Counters, oit_nodes)                                                                                           \
  F(clr_Counters, oit_max_list)                                                                                        \
  S(clr_TexLevel)                                                                                                      \
  F(clr_TexLevel, offset)                                                                                              \
  F(clr_TexLevel, tiles_x)                                                                                             \
  S(clr_Texture)                                                                                                       \
  F(clr_Texture, level_count)                                                                                          \
  F(clr_Texture, width)                                                                                                \
  F(clr_Texture, height)                                                                                               \
  S(clr_MaterialMaps)                                                                                                  \
  F(clr_MaterialMaps, tex)                                                                                             \
  F(clr_MaterialMaps, wrap)                                                                                            \
  F(clr_MaterialMaps, filter)                                                                                          \
  F(clr_MaterialMaps, anisotropy)

#endif
