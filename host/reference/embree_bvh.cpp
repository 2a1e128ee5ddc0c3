// Consumes the world-space geometry; produces two Embree scenes (all objects,
// shadow casters) and answers "every triangle along this ray" (a filter that
// records and rejects each hit, so traversal never stops early) and
// "is this segment blocked" (any hit, skipping the triangle the ray starts on).
#include "reference/embree_bvh.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace clr::ref {
namespace {

// Embree passes our context back to the filter; the Embree context must be
// the first member so the pointer cast is valid.
struct CollectContext {
  RTCIntersectContext base;
  std::vector<TriangleRef>* hits;
};
struct ShadowContext {
  RTCIntersectContext base;
  TriangleRef skip;
  const EmbreeBvh::SeeThrough* see_through;
};

void collect_filter(const RTCFilterFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<CollectContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1)
      continue;
    ctx->hits->push_back({RTCHitN_geomID(args->hit, args->N, i), RTCHitN_primID(args->hit, args->N, i)});
    args->valid[i] = 0; // reject, so Embree goes on to the next surface
  }
}

void shadow_filter(const RTCFilterFunctionNArguments* args) {
  const auto* ctx = reinterpret_cast<const ShadowContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    const TriangleRef hit{RTCHitN_geomID(args->hit, args->N, i), RTCHitN_primID(args->hit, args->N, i)};
    if (hit == ctx->skip)
      args->valid[i] = 0;
    else if (ctx->see_through) {
      const double u = RTCHitN_u(args->hit, args->N, i), v = RTCHitN_v(args->hit, args->N, i);
      if ((*ctx->see_through)(hit, glm::dvec3(1.0 - u - v, u, v)))
        args->valid[i] = 0;
    }
  }
}

const char* error_name(RTCError error) {
  switch (error) {
  case RTC_ERROR_NONE:
    return "no error";
  case RTC_ERROR_INVALID_ARGUMENT:
    return "invalid argument";
  case RTC_ERROR_INVALID_OPERATION:
    return "invalid operation";
  case RTC_ERROR_OUT_OF_MEMORY:
    return "out of memory";
  case RTC_ERROR_UNSUPPORTED_CPU:
    return "unsupported CPU";
  case RTC_ERROR_CANCELLED:
    return "cancelled";
  default:
    return "unknown error";
  }
}

void check(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree: ") + what + ": " + error_name(error));
}

// One triangle geometry for `wo`, vertices relative to `centre`, with `filter`
// on intersect or occlusion queries.
void attach_object(RTCDevice device, RTCScene scene, const WorldObject& wo, unsigned id, const glm::dvec3& centre,
                   bool occlusion_filter) {
  const Mesh& mesh = *wo.mesh;
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), wo.positions.size()));
  auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                           3 * sizeof(unsigned), mesh.triangles.size()));
  check(device, "allocating geometry buffers");
  for (std::size_t i = 0; i < wo.positions.size(); ++i)
    for (int c = 0; c < 3; ++c)
      v[3 * i + c] = static_cast<float>(wo.positions[i][c] - centre[c]);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int c = 0; c < 3; ++c)
      t[3 * i + c] = mesh.triangles[i][c];
  if (occlusion_filter)
    rtcSetGeometryOccludedFilterFunction(geom, shadow_filter);
  else
    rtcSetGeometryIntersectFilterFunction(geom, collect_filter);
  rtcCommitGeometry(geom);
  rtcAttachGeometryByID(scene, geom, id);
  rtcReleaseGeometry(geom); // the scene holds its own reference
  check(device, "attaching geometry");
}

RTCRay make_ray(const glm::dvec3& origin, const glm::dvec3& dir, float t_far) {
  RTCRay ray{};
  ray.org_x = static_cast<float>(origin.x);
  ray.org_y = static_cast<float>(origin.y);
  ray.org_z = static_cast<float>(origin.z);
  ray.dir_x = static_cast<float>(dir.x);
  ray.dir_y = static_cast<float>(dir.y);
  ray.dir_z = static_cast<float>(dir.z);
  ray.tnear = 0.0f;
  ray.tfar = t_far;
  ray.mask = 0xFFFFFFFFu;
  ray.time = 0.0f;
  ray.flags = 0;
  return ray;
}

} // namespace

void EmbreeDeviceDeleter::operator()(RTCDeviceTy* device) const {
  rtcReleaseDevice(device);
}
void EmbreeSceneDeleter::operator()(RTCSceneTy* scene) const {
  rtcReleaseScene(scene);
}

EmbreeBvh::EmbreeBvh(const WorldGeometry& world) : centre_(world.centre) {
  device_.reset(rtcNewDevice(nullptr));
  if (!device_)
    throw std::runtime_error(std::string("Embree: cannot create a device: ") + error_name(rtcGetDeviceError(nullptr)));
  all_.reset(rtcNewScene(device_.get()));
  casters_.reset(rtcNewScene(device_.get()));
  check(device_.get(), "creating scenes");
  // Robust mode: watertight traversal, so a ray through a shared edge finds
  // at least one of the two triangles.
  rtcSetSceneFlags(all_.get(), RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneFlags(casters_.get(), RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(all_.get(), RTC_BUILD_QUALITY_HIGH);
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const WorldObject& wo = world.objects[i];
    if (!wo.mesh || wo.mesh->triangles.empty())
      continue;
    attach_object(device_.get(), all_.get(), wo, static_cast<unsigned>(i), centre_, false);
    if (wo.object->casts_shadows)
      attach_object(device_.get(), casters_.get(), wo, static_cast<unsigned>(i), centre_, true);
  }
  rtcCommitScene(all_.get());
  rtcCommitScene(casters_.get());
  check(device_.get(), "building the BVH");
}

void EmbreeBvh::all_hits(const glm::dvec3& origin, const glm::dvec3& dir, std::vector<TriangleRef>& out) const {
  const std::size_t first = out.size();
  CollectContext ctx{};
  rtcInitIntersectContext(&ctx.base);
  ctx.hits = &out;
  alignas(16) RTCRayHit rayhit{};
  rayhit.ray = make_ray(origin - centre_, dir, std::numeric_limits<float>::infinity());
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(all_.get(), &ctx.base, &rayhit);
  // Embree may report a triangle more than once (it can sit in several BVH leaves).
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  out.erase(std::unique(out.begin() + static_cast<std::ptrdiff_t>(first), out.end()), out.end());
}

bool EmbreeBvh::occluded(const glm::dvec3& origin, const glm::dvec3& dir, double t_max, TriangleRef skip,
                         const SeeThrough* see_through) const {
  ShadowContext ctx{};
  rtcInitIntersectContext(&ctx.base);
  ctx.skip = skip;
  ctx.see_through = see_through;
  const float t_far = std::isinf(t_max) ? std::numeric_limits<float>::infinity() : static_cast<float>(t_max);
  alignas(16) RTCRay ray = make_ray(origin - centre_, dir, t_far);
  rtcOccluded1(casters_.get(), &ctx.base, &ray);
  // Embree marks an occluded ray by setting tfar to -inf.
  return ray.tfar < 0.0f;
}

} // namespace clr::ref
