#pragma once
/// The scans of the data directory: one folder scans/{id}/ per recording, holding the recording
/// and everything processing writes beside it (docs/api.md "Scans").

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "web/data_dir.hpp"

namespace helix::web {

class ScanStore {
 public:
  explicit ScanStore(const DataDir& data) : data_(data) {}

  /// A new, empty scan folder named by the UTC time and `label` (a scene name; sanitised).
  std::string create(const std::string& label);

  /// The folder of scan `id`. HttpError 400 for an invalid id, 404 when there is no such scan.
  std::filesystem::path folder(const std::string& id) const;

  /// The file `name` of scan `id` (need not exist). 403 for a name with a separator, "..", a
  /// leading dot or a NUL byte; 400/404 as folder().
  std::filesystem::path file(const std::string& id, const std::string& name) const;

  /// GET /api/scans: newest first.
  nlohmann::json list() const;
  /// The files of a scan: [{"name", "size_bytes", "url"}], sorted by name.
  nlohmann::json files(const std::string& id) const;

  /// The name a person gave scan `id` (scans/{id}/meta.json "name"), "" when none.
  std::string display_name(const std::string& id) const;
  /// Gives scan `id` the name `name` (1..80 printable characters; 400 otherwise). The id and
  /// folder stay: nothing that names the scan (processing, downloads) changes.
  void rename(const std::string& id, const std::string& name);
  /// Deletes the folder of scan `id` and everything in it.
  void remove(const std::string& id);

  /// scans/{id}/{name} relative to the data directory.
  std::string relative(const std::string& id, const std::string& name) const;

 private:
  const DataDir& data_;
};

inline constexpr const char* kRecordingName = "recording.hxs";
inline constexpr const char* kSummaryName = "acquisition.json";
inline constexpr const char* kReportName = "report.json";
inline constexpr const char* kMetaName = "meta.json";

}  // namespace helix::web
