#include "web/scan_processing.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/cloud/cloud_writer.hpp"
#include "io/file_util.hpp"
#include "io/cloud/obj_writer.hpp"
#include "io/cloud/cloud_view.hpp"
#include "io/thesis/preprocessed_text.hpp"
#include "io/raw_scan.hpp"
#include "io/thesis/thesis_text.hpp"
#include "process/report.hpp"
#include "process/scan_outputs.hpp"
#include "process/scan_run.hpp"
#include "web/geometry_bin.hpp"
#include "web/http_error.hpp"
#include "web/pipeline_json.hpp"

namespace helix::web {

namespace fs = std::filesystem;

/// A processed scan: the preprocessed grid (the stages add their channels to it), what they
/// found, and the report. Its mutex serialises re-meshing with readers of the grid.
struct ScanProcessing::Kept {
  std::mutex mutex;
  process::ProcessedScan scan;
  nlohmann::ordered_json report;
};

namespace {

/// Busy marker of one scan, released however the processing ends.
class BusyGuard {
 public:
  BusyGuard(std::mutex& m, std::set<std::string>& busy, std::string id)
      : m_(m), busy_(busy), id_(std::move(id)) {
    std::lock_guard lock(m_);
    if (!busy_.insert(id_).second)
      throw HttpError::conflict("scan", "scan '" + id_ + "' is being processed already");
  }
  ~BusyGuard() {
    std::lock_guard lock(m_);
    busy_.erase(id_);
  }
  BusyGuard(const BusyGuard&) = delete;
  BusyGuard& operator=(const BusyGuard&) = delete;

 private:
  std::mutex& m_;
  std::set<std::string>& busy_;
  std::string id_;
};

// The exports written on first request: name → what they need.
enum class Needs { recording, processed };
struct ExportSpec {
  const char* name;
  Needs needs;
};
constexpr ExportSpec kExports[] = {
    {"recording.txt", Needs::recording}, {"points-ascii.ply", Needs::processed},
    {"points.obj", Needs::processed},    {"points.pcd", Needs::processed},
    {"points.xyz", Needs::processed},    {"points.csv", Needs::processed},
    {"mesh.obj", Needs::processed},      {"preprocessed.txt", Needs::processed},
};

void write_report(const fs::path& path, const nlohmann::ordered_json& report) {
  io::write_file_atomically(path.string(),
                            [&](std::ostream& out) { out << report.dump(2) << '\n'; });
}

}  // namespace

process::PipelineOptions pipeline_from_json(const nlohmann::json& body,
                                            process::PipelineOptions o) {
  auto part = [&](const char* key, const auto& table, auto& into) {
    if (auto it = body.find(key); it != body.end() && !it->is_null())
      table.apply_json(into, *it, key);
  };
  part("preprocess", process::PreprocessOptions::params(), o.preprocess);
  part("noise", process::NoiseOptions::params(), o.noise);
  part("segment", process::SegmentOptions::params(), o.segment);
  part("triangulate", process::TriangulateOptions::params(), o.triangulate);
  part("sharp_features", process::SharpFeatureOptions::params(), o.sharp_features);
  if (auto it = body.find("line_fit"); it != body.end() && !it->is_null()) {
    bool on = false;
    if (it->is_boolean()) {
      on = it->get<bool>();
    } else {
      process::LineFitOptions::params().apply_json(o.line_fit, *it, "line_fit");
      on = true;
    }
    o.stages = process::PipelineOptions::default_stages(on);
  }
  for (auto it = body.begin(); it != body.end(); ++it) {
    static const std::set<std::string> known = {"preprocess",  "noise",          "segment",
                                                "triangulate", "sharp_features", "line_fit"};
    if (!known.count(it.key()))
      throw Error::usage(it.key(), "unknown part '" + it.key() +
                                       "' (preprocess, noise, segment, triangulate, "
                                       "sharp_features, line_fit)");
  }
  process::validate(o, "process");
  return o;
}

std::shared_ptr<ScanProcessing::Kept> ScanProcessing::kept(const std::string& id) {
  scans_.folder(id);  // 400/404 for a bad or missing scan
  std::lock_guard lock(mutex_);
  auto it = kept_.find(id);
  if (it == kept_.end())
    throw HttpError::conflict("scan", "scan '" + id +
                                          "' has not been processed since the server started "
                                          "(POST /api/scans/" +
                                          id + "/process)");
  return it->second;
}

void ScanProcessing::write_outputs(const std::string& id, Kept& k) {
  k.report = process::processing_report(k.scan);
  const auto t = std::chrono::steady_clock::now();
  nlohmann::ordered_json outputs;
  outputs["report"] = kReportName;
  const auto in_folder = [&](const std::string& name) { return scans_.file(id, name).string(); };
  for (const process::WrittenFile& f : process::write_geometry_files(k.scan, in_folder))
    outputs[f.key] = f.name;
  std::error_code ec;
  fs::remove(scans_.file(id, "mesh.obj"), ec);  // a re-mesh makes the old export stale
  if (!k.scan.result.mesh_linefit) fs::remove(scans_.file(id, "mesh-linefit.ply"), ec);
  k.report["outputs"] = std::move(outputs);
  write_report(scans_.file(id, kReportName), k.report);
  process::add_timing(k.report, {{"write", process::ms_since(t)}});
  write_report(scans_.file(id, kReportName), k.report);
}

nlohmann::ordered_json ScanProcessing::process(const std::string& id, const nlohmann::json& body) {
  const fs::path recording = scans_.file(id, kRecordingName);
  if (!fs::is_regular_file(recording))
    throw HttpError::not_found("scan", "scan '" + id + "' has no recording");
  const process::PipelineOptions options = pipeline_from_json(body);
  BusyGuard busy(mutex_, busy_, id);

  auto k = std::make_shared<Kept>();
  k->scan =
      process::process_scan({recording.string(), /*rig=*/"", /*organized_ok=*/false}, options);
  k->scan.input.path = scans_.relative(id, kRecordingName);  // as the data folder names it
  write_outputs(id, *k);

  std::lock_guard lock(mutex_);
  kept_[id] = k;
  order_.erase(std::remove(order_.begin(), order_.end(), id), order_.end());
  order_.push_back(id);
  while (order_.size() > kMaxKept) {
    kept_.erase(order_.front());
    order_.erase(order_.begin());
  }
  return k->report;
}

nlohmann::json ScanProcessing::remesh(const std::string& id, const nlohmann::json& body) {
  std::shared_ptr<Kept> k = kept(id);
  BusyGuard busy(mutex_, busy_, id);
  std::lock_guard lock(k->mutex);
  nlohmann::json part = nlohmann::json::object();
  if (body.contains("triangulate")) part["triangulate"] = body.at("triangulate");
  for (auto it = body.begin(); it != body.end(); ++it)
    if (it.key() != "triangulate")
      throw Error::usage(it.key(), "a re-mesh takes only 'triangulate' options");
  // The stages after preprocessing again, on the kept grid: resolutions (and with them the
  // noise thresholds) follow the stepsize (Eq. 3.26), the triangles follow the constants.
  process::rerun_pipeline(k->scan, pipeline_from_json(part, k->scan.options));
  write_outputs(id, *k);
  nlohmann::json timing = nlohmann::json::object();
  for (const auto& [stage, ms] : k->scan.result.timing_ms) timing[stage] = ms;
  return {{"mesh", k->report.contains("mesh") ? nlohmann::json(k->report["mesh"]) : nullptr},
          {"timing_ms", timing}};
}

std::string ScanProcessing::points_bin(const std::string& id) {
  std::shared_ptr<Kept> k = kept(id);
  std::lock_guard lock(k->mutex);
  return encode_points(k->scan.grid());
}

std::string ScanProcessing::mesh_bin(const std::string& id, bool line_fit) {
  std::shared_ptr<Kept> k = kept(id);
  std::lock_guard lock(k->mutex);
  const std::optional<Mesh>& mesh = line_fit ? k->scan.result.mesh_linefit : k->scan.result.mesh;
  if (!mesh)
    throw HttpError::not_found("mesh", line_fit ? "the scan was processed without line_fit"
                                                : "the scan was processed without triangulation");
  return encode_mesh(*mesh, k->scan.grid(), k->scan.options.triangulate.stepsize);
}

std::vector<std::string> ScanProcessing::available_exports(const std::string& id) {
  std::vector<std::string> names;
  const bool recorded = fs::is_regular_file(scans_.file(id, kRecordingName));
  bool processed = false;
  {
    std::lock_guard lock(mutex_);
    processed = kept_.count(id) > 0;
  }
  for (const auto& e : kExports)
    if (e.needs == Needs::recording ? recorded : processed) names.emplace_back(e.name);
  return names;
}

bool ScanProcessing::ensure_export(const std::string& id, const std::string& name) {
  const ExportSpec* spec = nullptr;
  for (const auto& e : kExports)
    if (name == e.name) spec = &e;
  if (!spec) return false;
  const fs::path out = scans_.file(id, name);
  if (fs::is_regular_file(out)) return true;
  if (spec->needs == Needs::recording) {
    const fs::path recording = scans_.file(id, kRecordingName);
    if (!fs::is_regular_file(recording)) return false;
    const io::RawScan raw = io::load_raw_scan(recording.string());
    io::write_file_atomically(out.string(), [&](std::ostream& o) {
      io::write_thesis_text(o, raw.samples, /*with_temperature=*/true, /*header=*/true,
                            out.string());
    });
    return true;
  }
  std::shared_ptr<Kept> k;
  {
    std::lock_guard lock(mutex_);
    auto it = kept_.find(id);
    if (it == kept_.end()) return false;
    k = it->second;
  }
  std::lock_guard lock(k->mutex);
  const Grid& grid = k->scan.grid();
  const std::string path = out.string();
  if (name == "points-ascii.ply") {
    io::write_cloud(path, io::CloudFormat::ply, io::CloudView(grid), {/*ascii=*/true});
  } else if (name == "preprocessed.txt") {
    io::write_preprocessed_text(path, grid);
  } else if (name == "mesh.obj") {
    if (!k->scan.result.mesh) return false;
    io::write_obj(path, io::CloudView(grid, &*k->scan.result.mesh));
  } else {
    io::write_cloud(path, io::CloudView(grid));  // by extension: obj, pcd, xyz, csv
  }
  return true;
}

}  // namespace helix::web
