// What a render reports besides its image: device time per stage, program
// builds (apart from render time), the frame's counters, and the devices
// there are. Plain structs over the standard library, filled by the renderer
// and read by the CLI (--stats), the bench and the tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace clr {

// Device time of one named stage of the last frame (summed over its launches).
struct StageTime {
  std::string stage;
  double ms = 0;
  int launches = 0;
  // For a scoped stage (a shadow map, a transparency pass): its launches by
  // their own stage name (vertex, setup, bin, raster...), in first-launch order.
  std::vector<StageTime> parts;
};

struct CompileStats {
  double compile_ms = 0; // clBuildProgram from source or binary, plus binary I/O
  int built_from_source = 0;
  int loaded_from_disk = 0;
  int loaded_from_shared = 0; // from the read-only cache `clraster warm` fills (ProgramCache::default_shared_dir)
  int reused_in_memory = 0;
  std::vector<std::string> programs; // "raster.cl [-DCLR_DEPTH_ONLY] disk-hit 12.3 ms" (built, disk-hit, shared-hit)
  std::vector<std::string> warnings; // one line each, e.g. a cache directory that cannot be used
};

struct FrameCounters {
  std::uint64_t triangles_in = 0, culled = 0, outside = 0, clipped = 0;
  std::uint64_t raster_triangles = 0, bin_entries = 0, fragments = 0;
  std::uint64_t oit_stored = 0, oit_dropped = 0; // transparent fragments kept / lost to the memory cap
  std::uint64_t oit_max_list = 0;                // longest transparent list at one sample
  std::uint64_t image_samples = 0;               // width x height x samples per pixel
  std::uint64_t oit_pool_bytes = 0;
};

struct RenderStats {
  std::string device;
  std::uint32_t lanes = 0;       // the kernels' vector lanes (RenderOptions::lanes, resolved)
  std::string plan;              // the feature plan's description (clraster plan)
  CompileStats compile;          // program builds, apart from render time
  double prepare_ms = 0;         // scene upload and pass creation (host wall time)
  std::vector<StageTime> stages; // device time per stage of the last frame
  double frame_device_ms = 0;    // sum of the stages
  double frame_wall_ms = 0;      // enqueue to read-back of the last frame
  int retries = 0;               // frames re-rendered after a buffer grew
  FrameCounters counters;
  std::string describe() const; // the --stats text
  // The same as JSON, schema "clraster-stats/1" (docs/stats.md): what
  // --stats-json writes and Python's Renderer.stats returns.
  std::string to_json() const;
};

// The schema name to_json() writes; a change of a key's name or meaning gets a new number.
inline constexpr const char* kStatsSchema = "clraster-stats/1";

// An OpenCL device as list_devices() finds it.
struct DeviceInfo {
  int platform_index = 0, device_index = 0;
  std::string platform_name, device_name, device_version, driver_version;
  bool is_cpu = false;
  bool has_int64_atomics = false; // cl_khr_int64_extended_atomics (64-bit depth|id keys)
  bool has_fp64 = false;
  std::size_t max_alloc_bytes = 0, global_mem_bytes = 0;
  std::string describe() const; // "0:0 Portable Computing Language / pthread-..."
};

// Every device of every OpenCL platform; a DeviceError when there is none,
// saying whether no OpenCL platform is installed or an installed runtime could
// not start (and why).
std::vector<DeviceInfo> list_devices();

} // namespace clr
