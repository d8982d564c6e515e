#pragma once
/// The shared TiM781S conversation and its decoded scans (tim781s_scans.csv), for the SICK tests.

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "device/sick_emulator.hpp"
#include "shared_data.hpp"

namespace helix::sick::testing {

inline constexpr const char* kConversation = "sick-tim781s/20210125-tim781s-scandata.pcapng.json";
inline constexpr const char* kScansCsv = "sick-tim781s/tim781s_scans.csv";
inline constexpr std::size_t kTelegrams = 140;
inline constexpr std::size_t kBeams = 811;

/// One line of tim781s_scans.csv.
struct CsvScan {
  unsigned scan_counter = 0;
  unsigned long long device_time_us = 0;
  double start_deg = 0, step_deg = 0;
  std::vector<unsigned> ranges_mm, intensities;
};

inline std::vector<CsvScan> read_scans_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<CsvScan> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream s(line);
    std::string f;
    std::vector<std::string> fields;
    while (std::getline(s, f, ';')) fields.push_back(f);
    CsvScan c;
    c.scan_counter = static_cast<unsigned>(std::stoul(fields.at(0)));
    c.device_time_us = std::stoull(fields.at(1));
    c.start_deg = std::stod(fields.at(2));
    c.step_deg = std::stod(fields.at(3));
    const std::size_t n = std::stoul(fields.at(4));
    for (std::size_t i = 0; i < n; ++i) {
      c.ranges_mm.push_back(static_cast<unsigned>(std::stoul(fields.at(5 + i))));
      c.intensities.push_back(static_cast<unsigned>(std::stoul(fields.at(5 + n + i))));
    }
    out.push_back(std::move(c));
  }
  return out;
}

/// The sampling time that takes every beam of every recorded telegram and nothing after: the span
/// of the telegrams' start times plus one scan period (15 Hz), less 0.1 ms.
inline double sampling_time_for_all_s(const std::vector<CsvScan>& scans) {
  return static_cast<double>(scans.back().device_time_us - scans.front().device_time_us) * 1e-6 +
         1.0 / 15.0 - 1e-4;
}

}  // namespace helix::sick::testing
