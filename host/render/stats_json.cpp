// RenderStats as JSON (schema clraster-stats/1, docs/stats.md): the one
// machine-readable form of --stats, shared by --stats-json, the Python
// module's Renderer.stats and the sequence manifest.
#include "clraster/stats.hpp"

#include <nlohmann/json.hpp>

namespace clr {
namespace {

using OrderedJson = nlohmann::ordered_json; // keys in the order written: schema first

OrderedJson stage_json(const StageTime& s) {
  OrderedJson out = {{"stage", s.stage}, {"ms", s.ms}, {"launches", s.launches}};
  if (!s.parts.empty()) {
    out["parts"] = OrderedJson::array();
    for (const StageTime& p : s.parts)
      out["parts"].push_back(stage_json(p));
  }
  return out;
}

OrderedJson counters_json(const FrameCounters& c) {
  return {{"triangles_in", c.triangles_in},
          {"culled", c.culled},
          {"outside", c.outside},
          {"clipped", c.clipped},
          {"raster_triangles", c.raster_triangles},
          {"bin_entries", c.bin_entries},
          {"fragments", c.fragments},
          {"oit_stored", c.oit_stored},
          {"oit_dropped", c.oit_dropped},
          {"oit_max_list", c.oit_max_list},
          {"image_samples", c.image_samples},
          {"oit_pool_bytes", c.oit_pool_bytes}};
}

} // namespace

std::string RenderStats::to_json() const {
  OrderedJson stage_list = OrderedJson::array();
  for (const StageTime& s : stages)
    stage_list.push_back(stage_json(s));
  OrderedJson out = {{"schema", kStatsSchema},
                     {"device", device},
                     {"lanes", lanes},
                     {"plan", plan},
                     {"compile",
                      {{"ms", compile.compile_ms},
                       {"built_from_source", compile.built_from_source},
                       {"loaded_from_disk", compile.loaded_from_disk},
                       {"loaded_from_shared", compile.loaded_from_shared},
                       {"reused_in_memory", compile.reused_in_memory},
                       {"programs", compile.programs},
                       {"warnings", compile.warnings}}},
                     {"prepare_ms", prepare_ms},
                     {"frame", {{"device_ms", frame_device_ms}, {"wall_ms", frame_wall_ms}, {"retries", retries}}},
                     {"stages", stage_list},
                     {"counters", counters_json(counters)}};
  // Invalid UTF-8 in a device or program name is replaced, never an exception.
  return out.dump(2, ' ', false, OrderedJson::error_handler_t::replace);
}

} // namespace clr
