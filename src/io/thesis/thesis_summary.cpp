#include "io/thesis/thesis_summary.hpp"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/e2_unwrap.hpp"
#include "core/jump_counter.hpp"
#include "core/rig_profile.hpp"

namespace helix::io {

nlohmann::json thesis_text_summary(const io::ThesisText& t, const std::string& path) {
  nlohmann::json columns = nlohmann::json::array();
  for (auto c : t.columns) columns.push_back(std::string(column_name(c)));
  nlohmann::json j = {{"file", path},
                      {"bytes", std::filesystem::file_size(path)},
                      {"format", "thesis_text"},
                      {"samples", t.samples.size()},
                      {"columns", columns},
                      {"columns_from_header", t.columns_from_header},
                      {"has_temperature", t.has_temperature},
                      {"header_lines", t.header_lines},
                      {"comment_lines", t.comment_lines},
                      {"blank_lines", t.blank_lines},
                      {"first_data_line", t.first_data_line}};
  if (t.samples.empty()) return j;
  double r_min = t.samples[0].range_m, r_max = r_min;
  // E2 runs through 0° where the mirror passes its index: its extent is the arc swept, unwrapped
  // along the stream (345° .. 15°, 30° of mirror), not min..max of the values (0° .. 359.99°).
  E2Unwrapper unwrap_e2;
  double e2_min = unwrap_e2(t.samples[0].e2_deg), e2_max = e2_min;
  int a_min = 255, a_max = 0;
  for (const Sample& s : t.samples) {
    r_min = std::min(r_min, s.range_m);
    r_max = std::max(r_max, s.range_m);
    const double e2 = unwrap_e2(s.e2_deg);
    e2_min = std::min(e2_min, e2);
    e2_max = std::max(e2_max, e2);
    a_min = std::min<int>(a_min, s.amplitude);
    a_max = std::max<int>(a_max, s.amplitude);
  }
  JumpCounter counter(static_cast<std::uint32_t>(default_rig_profile().azimuth_counts_per_rev), 20);
  counter.add(t.samples);
  const JumpReport& jumps = counter.report();
  j["range_mm"] = {r_min * 1000.0, r_max * 1000.0};
  const double sweep_deg = e2_max - e2_min;
  j["e2_deg"] = sweep_deg >= 360.0
                    ? nlohmann::json::array({0.0, 360.0})
                    : nlohmann::json::array({reduce_e2_deg(e2_min), reduce_e2_deg(e2_max)});
  j["e2_sweep_deg"] = sweep_deg;
  j["amplitude"] = {a_min, a_max};
  j["tours"] = jumps.tours;
  j["jumps"] = jumps.jumps;
  j["max_jump_counts"] = jumps.max_jump_counts;
  j["jump_positions"] = jumps.positions;
  return j;
}

}  // namespace helix::io
