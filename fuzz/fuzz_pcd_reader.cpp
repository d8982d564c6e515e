// libFuzzer: any bytes give a PCD cloud or an Error::input — no crash, no allocation beyond what
// the input can fill (the runner's -rss_limit_mb catches one) — and the grid built from it is
// consistent with the cloud.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.hpp"
#include "io/cloud/pcd_reader.hpp"
#include "organized_grid_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  helix::io::PcdCloud cloud;
  try {
    cloud = helix::io::read_pcd_bytes(bytes, "fuzz.pcd");
  } catch (const helix::Error& e) {
    if (e.kind() != helix::ErrorKind::input) __builtin_trap();
    return 0;
  }
  const auto& h = cloud.header;
  if (cloud.records.size() != h.points * h.record_bytes) __builtin_trap();
  if (h.points != h.width * h.height) __builtin_trap();
  // Records may stand for far more bytes than a grid of doubles should take; keep the run small.
  if (h.points > (1u << 20)) return 0;
  helix::Grid grid;
  try {
    grid = helix::io::grid_from_pcd(cloud, "fuzz.pcd");
  } catch (const helix::Error& e) {
    if (e.kind() != helix::ErrorKind::input) __builtin_trap();  // no x, y or z
    return 0;
  }
  if (grid.size() != h.points) __builtin_trap();
  helix::fuzz::trap_unless_sane_organized_grid(grid);
  return 0;
}
