#include "process/pipeline_report.hpp"

#include <nlohmann/json.hpp>

#include "process/report.hpp"

namespace helix::process {

namespace {

constexpr double kMm = 1000.0;

nlohmann::ordered_json mm3(const std::array<double, 3>& v_m) {
  return {v_m[0] * kMm, v_m[1] * kMm, v_m[2] * kMm};
}

nlohmann::ordered_json resolution_section(const std::vector<TourResolution>& res) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& t : res)
    list.push_back({{"tour", t.tour},
                    {"average_range_mm", t.average_range_m * kMm},
                    {"horizontal_mm", t.horizontal_m * kMm},
                    {"vertical_mm", t.vertical_m * kMm},
                    {"diagonal_mm", t.diagonal_m * kMm},
                    {"valid_points", t.valid_points}});
  return list;
}

nlohmann::ordered_json objects_section(const std::vector<ObjectInfo>& objects) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& o : objects) {
    const auto& p = o.plane;
    list.push_back({{"id", o.id},
                    {"environment", o.environment},
                    {"points", o.points},
                    {"bbox_min_mm", mm3(o.bbox_min_m)},
                    {"bbox_max_mm", mm3(o.bbox_max_m)},
                    {"plane",
                     {{"normal", {p.normal.x(), p.normal.y(), p.normal.z()}},
                      {"offset_mm", p.offset_m * kMm},
                      {"rms_mm", p.rms_m * kMm},
                      {"points", p.points}}},
                    {"shape", o.shape}});
  }
  return list;
}

nlohmann::ordered_json lines_section(const std::vector<TourLine>& lines) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& l : lines)
    list.push_back({{"object", l.object},
                    {"tour", l.tour},
                    {"a0_mm", l.a0 * kMm},  // z = a0 + a1·x (3.35), null where undefined
                    {"a1", l.a1},
                    {"point_mm", {l.point.x() * kMm, l.point.y() * kMm}},
                    {"direction", {l.direction.x(), l.direction.y()}},
                    {"rms_mm", l.rms_m * kMm},
                    {"points", l.points}});
  return list;
}

}  // namespace

void add_pipeline_sections(nlohmann::ordered_json& report, const PipelineOptions& options,
                           const PipelineResult& r) {
  // timing_ms stays last: take it out, add the sections in SPEC §4.1's order, put it back.
  nlohmann::ordered_json timing =
      report.contains("timing_ms") ? report["timing_ms"] : nlohmann::ordered_json::object();
  report.erase("timing_ms");
  if (options.runs(Stage::resolution)) report["resolution"] = resolution_section(r.resolution);
  if (r.noise)
    report["noise"] = {{"method", r.noise->method}, {"noisy_points", r.noise->noisy_points}};
  if (r.segmentation) {
    report["segmentation"] = {{"method", r.segmentation->method},
                              {"segments", r.segmentation->segments}};
    report["objects"] = objects_section(r.segmentation->objects);
  }
  if (r.mesh) {
    nlohmann::ordered_json mesh = {{"stepsize", options.triangulate.stepsize},
                                   {"thresholds", options.triangulate.thresholds},
                                   {"vertices", r.mesh->vertex_count()},
                                   {"triangles", r.mesh->triangle_count()}};
    if (options.runs(Stage::sharp_features)) {
      mesh["sharp_edges"] = r.mesh->sharp_edges.size();
      mesh["corners"] = r.mesh->corners.size();
    }
    report["mesh"] = std::move(mesh);
  }
  if (r.lines) {
    report["line_fit"] = {{"lines", lines_section(*r.lines)},
                          {"mesh",
                           {{"stepsize", options.triangulate.stepsize},
                            {"vertices", r.mesh_linefit ? r.mesh_linefit->vertex_count() : 0},
                            {"triangles", r.mesh_linefit ? r.mesh_linefit->triangle_count() : 0}}}};
  }
  report["timing_ms"] = std::move(timing);
  add_timing(report, r.timing_ms);
}

}  // namespace helix::process
