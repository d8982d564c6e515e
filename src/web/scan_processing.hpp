#pragma once
/// PROCESS DATA, re-mesh and the processed geometry (docs/api.md "Scans, processing, geometry,
/// downloads"): the process layer's stages run on a scan's recording, the grid kept in memory so
/// a new stepsize or constant re-meshes without re-sampling or re-reading, and every output
/// written into the scan folder (the slower text exports only when first asked for).

#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "web/scan_store.hpp"

// No process headers here: they bring Eigen, which cannot follow httplib.h (glibc's <resolv.h>
// defines `_res`, an Eigen parameter name) into the route files.

namespace helix::web {

class ScanProcessing {
 public:
  explicit ScanProcessing(const ScanStore& scans) : scans_(scans) {}

  /// Runs the pipeline on scans/{id}/recording.hxs and writes report.json, points.ply, mesh.ply
  /// (and mesh-linefit.ply). Returns the report. 409 while the scan is processed already.
  nlohmann::ordered_json process(const std::string& id, const nlohmann::json& body);
  /// New triangulation options on the kept grid; rewrites the mesh outputs and the report.
  nlohmann::json remesh(const std::string& id, const nlohmann::json& body);

  /// HXPT / HXMS bytes of the kept grid. 409 when the scan was not processed since the start.
  std::string points_bin(const std::string& id);
  std::string mesh_bin(const std::string& id, bool line_fit);

  /// Writes the export `name` into the scan folder when it is one (docs/api.md downloads table)
  /// and is not there yet. False when `name` is no export, or it needs a processed scan that is
  /// not kept (the caller then answers 404 as for any missing file).
  bool ensure_export(const std::string& id, const std::string& name);

  /// The export names beside the files already written (for the scan's file list).
  std::vector<std::string> available_exports(const std::string& id);

  /// Drops scan `id` from memory before its folder goes (DELETE /api/scans/{id}). 409 while it
  /// is being processed.
  void forget(const std::string& id);

  /// Scans kept in memory at most (the most recently processed).
  static constexpr std::size_t kMaxKept = 2;

 private:
  struct Kept;
  std::shared_ptr<Kept> kept(const std::string& id);
  /// k's report, its geometry files and report.json (with the time of writing them).
  void write_outputs(const std::string& id, Kept& k);

  const ScanStore& scans_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Kept>> kept_;
  std::vector<std::string> order_;  ///< kept ids, oldest first
  std::set<std::string> busy_;
};

}  // namespace helix::web
