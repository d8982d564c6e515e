#include "io/raw_scan.hpp"

#include "core/error.hpp"
#include "io/hxs/hxs_reader.hpp"
#include "io/sensors/organized_scan.hpp"
#include "io/thesis/thesis_text.hpp"

namespace helix::io {

std::string raw_format_name(FileFormat format) {
  switch (format) {
    case FileFormat::hxs: return "hxs";
    case FileFormat::thesis_text: return "thesis-text";
    default: return to_string(format);
  }
}

RawScan load_raw_scan(const std::string& path, const std::optional<RigProfile>& rig_override) {
  RawScan scan;
  scan.path = path;
  scan.format = detect_format(path);
  switch (scan.format) {
    case FileFormat::hxs: {
      RecordingContents rec = read_recording(path);
      scan.rig = rig_override ? *rig_override : rec.header.rig;
      scan.acquisition = rec.header.acquisition;
      scan.samples = std::move(rec.samples);
      scan.has_temperature = true;  // the recorder stores every HSIF field
      scan.gaps = rec.gaps.size();
      scan.lost_samples = rec.lost_samples();
      scan.unrecovered_samples = rec.recovery.missing_samples;
      return scan;
    }
    case FileFormat::thesis_text: {
      scan.rig = rig_override ? *rig_override : default_rig_profile();
      ThesisText text = read_thesis_text(path, scan.rig);
      scan.samples = std::move(text.samples);
      scan.has_temperature = text.has_temperature;
      return scan;
    }
    case FileFormat::ply:
      throw Error::input(path, "is a PLY point cloud, not a raw scan: expected a .hxs recording "
                               "or the thesis' acquisition text");
    case FileFormat::organized:
      throw Error::input(path, std::string("is a real-sensor organized scan (") +
                                   describe(detect_organized_format(path)) +
                                   ") of Cartesian points, not a raw helix scan: expected a .hxs "
                                   "recording or the thesis' acquisition text");
    case FileFormat::unknown: break;
  }
  throw Error::input(path, "unrecognised format: expected a .hxs recording or the thesis' "
                           "acquisition text (range_mm RawE1 E2_deg amplitude [temperature_c])");
}

}  // namespace helix::io
