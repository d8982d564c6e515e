#include "io/hxs/hxs_summary.hpp"

#include <nlohmann/json.hpp>

namespace helix::io {

namespace {

nlohmann::json optional_count(const std::optional<std::uint64_t>& n) {
  return n ? nlohmann::json(*n) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json to_json(const RecoveryReport& rep) {
  nlohmann::json damaged = nlohmann::json::array();
  for (const DamagedRegion& d : rep.damaged)
    damaged.push_back({{"offset", d.offset},
                       {"bytes", d.bytes},
                       {"reason", d.reason},
                       {"samples_lost", optional_count(d.samples_lost)}});
  nlohmann::json trailing = nullptr;
  if (rep.trailing_bytes > 0)
    trailing = {{"offset", rep.trailing_offset},
                {"bytes", rep.trailing_bytes},
                {"cut_chunk_samples", optional_count(rep.cut_chunk_samples)},
                {"reason", rep.trailing_reason}};
  return {{"file_bytes", rep.file_bytes},
          {"header_bytes", rep.header_bytes},
          {"complete_chunks", rep.complete_chunks},
          {"good_end_offset", rep.good_end_offset},
          {"clean_close", rep.clean_close},
          {"end_totals_match", rep.end_totals_match},
          {"intact", rep.intact()},
          {"trailing", trailing},
          {"damaged", damaged},
          {"missing_samples", rep.missing_samples}};
}

nlohmann::json recording_summary(const RecordingContents& r, const std::string& path) {
  const RecordingHeader& h = r.header;
  nlohmann::json j = {{"file", path},
                      {"format", "hxs"},
                      {"bytes", r.recovery.file_bytes},
                      {"format_version", h.format_version},
                      {"software", h.software},
                      {"start_time_utc", h.start_time_utc},
                      {"device", {{"name", h.device.name}, {"properties", h.device.properties}}},
                      {"rig_profile", to_json(h.rig)},
                      {"acquisition", to_json(h.acquisition)},
                      {"chunks",
                       {{"total", r.recovery.complete_chunks},
                        {"samples", r.sample_chunks},
                        {"gaps", r.gap_chunks},
                        {"end", r.end ? 1 : 0}}},
                      {"samples", r.samples.size()},
                      {"gaps", r.gaps.size()},
                      {"lost_samples", r.lost_samples()},
                      {"clean_close", r.recovery.clean_close},
                      {"recovery", to_json(r.recovery)}};
  // Above 1 MHz the whole-µs interval is 0 and no actual rate exists (2.4.6).
  if (sample_interval_us(h.acquisition.sample_rate_hz) > 0)
    j["actual_sample_rate_hz"] = actual_sample_rate_hz(h.acquisition.sample_rate_hz);
  else
    j["actual_sample_rate_hz"] = nullptr;
  nlohmann::json first = nullptr, last = nullptr, duration = nullptr, rate = nullptr;
  nlohmann::json first_index = nullptr, end_index = nullptr;
  if (!r.samples.empty()) {
    const std::int64_t t0 = r.samples.front().time_ns, t1 = r.samples.back().time_ns;
    first = t0;
    last = t1;
    duration = static_cast<double>(t1 - t0) * 1e-9;
    if (r.samples.size() > 1 && t1 > t0)
      rate = static_cast<double>(r.samples.size() - 1) / (static_cast<double>(t1 - t0) * 1e-9);
    first_index = r.runs.front().first_index;
    end_index = r.runs.back().first_index + r.runs.back().count;
  }
  j["first_sample_time_ns"] = first;
  j["last_sample_time_ns"] = last;
  j["duration_s"] = duration;
  j["measured_sample_rate_hz"] = rate;
  j["first_sample_index"] = first_index;
  j["end_sample_index"] = end_index;
  return j;
}

}  // namespace helix::io
