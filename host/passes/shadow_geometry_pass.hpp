// ShadowGeometryPass: what the planar shadows and the shadow volumes have in
// common. Each scene triangle becomes a fixed number of generated triangles
// (a fixed index list, made once per scene) over clip records that a
// technique's kernel writes every frame (outputs()); those are then set up
// (depth-only), binned and rasterised in the camera's view like any geometry,
// into the technique's target (planar_mask bits, the volume stencil).
#pragma once

#include "passes/bin_pass.hpp"
#include "passes/clear_pass.hpp"
#include "passes/pass.hpp"
#include "passes/raster_pass.hpp"
#include "passes/setup_pass.hpp"
#include "render/buffer_sizes.hpp"

#include <string>
#include <vector>

namespace clr {

class ShadowGeometryPass {
public:
  // `name` prefixes the buffers' names ("planar": planar_tris, planar_vtx);
  // `per_tri` generated triangles per scene triangle.
  ShadowGeometryPass(ProgramCache& cache, const FeaturePlan& plan, RasterMode mode, const std::string& name,
                     std::uint32_t per_tri);
  void prepare(cl::Context& ctx, cl::CommandQueue& q, std::uint32_t tri_count);
  // Once the technique's kernel has written outputs(): the generated triangles
  // set up, binned and rasterised into `target` (`scene_vis`: RasterPass's).
  void draw(Launcher& l, ClearPass& clear, BinPass& bin, ViewBuffers& view, clr_ViewParams params,
            const cl::Buffer& target, std::uint32_t pitch, const cl::Buffer* scene_vis = nullptr);
  void report_buffers(std::vector<AllocatedBuffer>& out) const;

  // The technique kernel's outputs in the view `params`: the clip records.
  kargs::generated_geometry outputs(const clr_ViewParams& params) {
    return {.view = params, .out = vtx_, .out_stride = stride_, .tri_count = tri_count_};
  }
  // What the technique's kernel reads: the scene's triangles, the casters
  // (per object), the camera view's vertex records and the light there.
  static kargs::caster_geometry casters(const SceneBuffers& scene, const ViewBuffers& view, const cl::Buffer& caster,
                                        const glm::dvec4& light_view);
  std::uint32_t scene_tris() const { return tri_count_; }

private:
  SetupPass setup_;
  RasterPass raster_;
  std::uint32_t per_tri_;
  DeviceBuffer<cl_uint4> tris_; // fixed: per_tri_ per scene triangle
  DeviceBuffer<float> vtx_;     // their clip records
  std::uint32_t tri_count_ = 0, stride_ = 0;
};

} // namespace clr
