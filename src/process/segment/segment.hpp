#pragma once
/// Segmentation (3.2.2, 3.3.2.3, SPEC §4): breakpoints between grid neighbours by one of five
/// threshold conditions (Eqs. 3.1–3.5), 3D objects as connected components over the grid, the
/// environment (floor, walls, ceiling) apart from the objects, and a TLS plane per object.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "process/segment/objects.hpp"
#include "process/segment/segment_options.hpp"
#include "process/stage.hpp"

namespace helix::process {

struct SegmentResult {
  std::string method;
  std::size_t segments = 0;  ///< runs of consecutive points along the rows (before joining tours)
  std::vector<ObjectInfo> objects;  ///< environment planes first, then objects by size
};

/// Fills channel::kSegment (int32) with the object id: −1 for an invalid or noisy cell or one in
/// a component of fewer than min_object_points; ids are 0..objects.size()−1, objects[id].id == id.
/// Needs range_m, x_m, y_m, z_m, valid; uses noisy when present (noisy cells never join). Throws
/// Error::usage for invalid options or a grid without those channels.
SegmentResult segment(Grid& grid, const SegmentOptions& options);

/// The report's sections (SPEC §4.1) in mm: {"segmentation": {"method", "segments"},
/// "objects": [{"id", "environment", "points", "bbox_min_mm", "bbox_max_mm",
/// "plane": {"normal", "offset_mm", "rms_mm", "points"}, "shape"}...]} — the one writer of them
/// (the segment stage's report section). A plane without a fit (fewer than three points) has a
/// zero normal and rms_mm NaN, null in report.json.
nlohmann::ordered_json segment_report(const SegmentResult& result);

/// The pipeline's "segment" stage: the report's "segmentation" and "objects" sections.
const StageDef& segment_stage();

}  // namespace helix::process
