#pragma once
/// Small recordings for the .hxs tests: seeded samples, a header, a file written and read back.

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "io/file_util.hpp"
#include "io/hxs/hxs_writer.hpp"

namespace helix::io::test {

/// Seeded samples that look like a helical scan: RawE1 wraps at 6152, time at 100 µs (10 000
/// samples/s) from `t0_ns`, the temperature 33.5 °C rising by `temperature_step_c` a sample (a
/// replay's read_temperature_c then tells the latest sample from the first).
inline std::vector<Sample> make_samples(std::size_t n, std::uint32_t seed, std::int64_t t0_ns = 0,
                                        float temperature_step_c = 0.0f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> range(0.2, 15.0);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<Sample> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    Sample& s = out[i];
    s.range_m = range(rng);
    s.raw_e1 = static_cast<std::uint32_t>(1 + (i * 3) % 6152);
    s.raw_e2 = static_cast<std::uint32_t>(i * 7);
    s.e2_deg = s.raw_e2 * 360.0 / 4220000.0;
    s.time_ns = t0_ns + static_cast<std::int64_t>(i) * 100000;
    s.temperature_c = 33.5f + static_cast<float>(i) * temperature_step_c;
    s.amplitude = static_cast<std::uint8_t>(byte(rng));
    s.ambient = static_cast<std::uint8_t>(byte(rng));
    s.status = static_cast<std::uint16_t>(byte(rng) & 0x0f);
  }
  return out;
}

inline RecordingHeader make_header() {
  RecordingHeader h;
  h.start_time_utc = "2024-05-01T10:00:00Z";
  h.device.name = "sim:flat-board";
  h.device.properties = {{"seed", "42"}, {"scene", "flat-board"}};
  h.rig.name = "test-rig";
  h.rig.azimuth_counts_per_rev = 6141;
  h.acquisition.sample_rate_hz = 20000.0;
  h.acquisition.callback_threshold_samples = 500;
  h.acquisition.filter_enabled = false;
  return h;
}

inline std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + name;
}

/// Per-chunk layout of a small recording written by `write_small`, for exact loss checks.
struct ChunkSpan {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::uint64_t samples = 0;  ///< samples in a samples chunk, 0 otherwise
};

/// Header, samples 0..2 (3), gap of 4, samples 7..11 (5), end: four chunks, 8 samples.
inline std::vector<char> write_small(const std::string& path,
                                     std::vector<ChunkSpan>* chunks = nullptr,
                                     std::size_t* header_end = nullptr) {
  const std::vector<Sample> samples = make_samples(8, 7);
  RecordingWriter w;
  w.open(path, make_header());
  const std::size_t head = w.counters().bytes;
  w.append(0, 0, std::span(samples).first(3));
  const std::size_t a = w.counters().bytes;
  w.append(7, 4, std::span(samples).subspan(3));
  const std::size_t c = w.counters().bytes;
  w.close();
  const std::size_t d = w.counters().bytes;
  const std::size_t b = c - 32 - 5 * 40;
  if (chunks) *chunks = {{head, a, 3}, {a, b, 0}, {b, c, 5}, {c, d, 0}};
  if (header_end) *header_end = head;
  return read_file_bytes(path);
}

}  // namespace helix::io::test
