// SegmentResult → the report's "segmentation" and "objects" sections (SPEC §4.1, mm): the one
// writer of them, what report.json holds.
#include <nlohmann/json.hpp>

#include "process/segment/segment.hpp"

namespace helix::process {

namespace {

nlohmann::ordered_json mm3(const std::array<double, 3>& v_m) {
  return {v_m[0] * kMmPerM, v_m[1] * kMmPerM, v_m[2] * kMmPerM};
}

}  // namespace

nlohmann::ordered_json segment_report(const SegmentResult& r) {
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (const ObjectInfo& o : r.objects) {
    const PlaneFit& p = o.plane;
    objects.push_back({{"id", o.id},
                       {"environment", o.environment},
                       {"points", o.points},
                       {"bbox_min_mm", mm3(o.bbox_min_m)},
                       {"bbox_max_mm", mm3(o.bbox_max_m)},
                       {"plane",
                        {{"normal", {p.normal.x(), p.normal.y(), p.normal.z()}},
                         {"offset_mm", p.offset_m * kMmPerM},
                         {"rms_mm", p.rms_m * kMmPerM},
                         {"points", p.points}}},
                       {"shape", o.shape}});
  }
  nlohmann::ordered_json j;
  j["segmentation"] = {{"method", r.method}, {"segments", r.segments}};
  j["objects"] = std::move(objects);
  return j;
}

}  // namespace helix::process
