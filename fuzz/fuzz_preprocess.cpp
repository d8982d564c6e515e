// libFuzzer: preprocessing (3.3.1) of hostile samples — any RawE1 pattern (counting down, at
// random), non-finite or huge ranges and E2 — as a .hxs recording can carry them: it ends in a
// grid or an Error::input, in time and memory bounded by the input (no loop whose count a value
// decides; at most 16 cells a sample plus 64 tours, process/preprocess.cpp).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/error.hpp"
#include "core/rig_profile.hpp"
#include "core/sample.hpp"
#include "process/preprocess/preprocess.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // A small encoder, so that tours come often; each 24 bytes are one sample's fields.
  static const helix::RigProfile rig = [] {
    helix::RigProfile r = helix::default_rig_profile();
    r.azimuth_counts_per_rev = 64;
    return r;
  }();
  constexpr std::size_t kBytes = 8 + 8 + 4 + 2 + 1 + 1;
  std::vector<helix::Sample> samples(size / kBytes);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::uint8_t* p = data + i * kBytes;
    helix::Sample& s = samples[i];
    std::memcpy(&s.range_m, p, 8);
    std::memcpy(&s.e2_deg, p + 8, 8);
    std::memcpy(&s.raw_e1, p + 16, 4);
    s.raw_e1 %= 70;  // mostly inside 1..64, sometimes not
    std::memcpy(&s.status, p + 20, 2);
    s.amplitude = p[22];
    s.ambient = p[23];
    s.time_ns = static_cast<std::int64_t>(i);
  }
  try {
    const auto r = helix::process::preprocess(samples, rig);
    if (r.unplaced_samples + r.no_range_samples + r.averaged_from_samples != samples.size())
      __builtin_trap();
    if (r.grid.rows() > 64 + 16 * samples.size() / 64) __builtin_trap();
  } catch (const helix::Error& e) {
    if (e.kind() != helix::ErrorKind::input) __builtin_trap();
  }
  return 0;
}
