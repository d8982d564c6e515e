// SegmentResult → the report's "segmentation" and "objects" sections (SPEC §4.1, mm).
#include <cmath>
#include <nlohmann/json.hpp>

#include "process/segment.hpp"

namespace helix::process {

namespace {

double mm(double m) {
  return std::round(m * 1e6) / 1e3;
}  // µm precision, in mm

nlohmann::ordered_json mm3(const std::array<double, 3>& v) {
  return nlohmann::ordered_json::array({mm(v[0]), mm(v[1]), mm(v[2])});
}

}  // namespace

nlohmann::ordered_json segment_report(const SegmentResult& r) {
  nlohmann::ordered_json j;
  j["segmentation"] = {{"method", r.method}, {"segments", r.segments}};
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (const ObjectInfo& o : r.objects) {
    nlohmann::ordered_json plane;
    plane["normal"] = {o.plane.normal.x(), o.plane.normal.y(), o.plane.normal.z()};
    plane["offset_mm"] = mm(o.plane.offset_m);
    plane["rms_mm"] = std::isfinite(o.plane.rms_m) ? nlohmann::ordered_json(mm(o.plane.rms_m))
                                                   : nlohmann::ordered_json(nullptr);
    objects.push_back({{"id", o.id},
                       {"environment", o.environment},
                       {"points", o.points},
                       {"bbox_min_mm", mm3(o.bbox_min_m)},
                       {"bbox_max_mm", mm3(o.bbox_max_m)},
                       {"plane", std::move(plane)},
                       {"shape", o.shape}});
  }
  j["objects"] = std::move(objects);
  return j;
}

}  // namespace helix::process
