// libFuzzer: any bytes give a 3DTK scan (and pose) or an Error::input — no crash, no unbounded
// allocation — and every valid cell is a point at its range below the no-return code.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.hpp"
#include "io/sensors/uos3d_reader.hpp"
#include "organized_grid_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    (void)helix::io::read_uos3d_pose_bytes(bytes, "fuzz.pose");
  } catch (const helix::Error& e) {
    if (e.kind() != helix::ErrorKind::input) __builtin_trap();
  }
  helix::Grid grid;
  try {
    grid = helix::io::read_uos3d_bytes(bytes, "fuzz.3d");
  } catch (const helix::Error& e) {
    if (e.kind() != helix::ErrorKind::input) __builtin_trap();
    return 0;
  }
  if (grid.rows() == 0 || grid.cols() == 0) __builtin_trap();
  helix::fuzz::trap_unless_sane_organized_grid(grid);
  const helix::io::Uos3dOptions defaults;
  const auto x = grid.get<double>(helix::channel::kXM), y = grid.get<double>(helix::channel::kYM),
             z = grid.get<double>(helix::channel::kZM),
             r = grid.get<double>(helix::channel::kRangeM);
  const auto valid = grid.get<std::uint8_t>(helix::channel::kValid);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!valid[k]) continue;
    if (!(r[k] > 0.0) || !(r[k] < defaults.no_return_cm * 0.01)) __builtin_trap();
    const double norm = std::sqrt(x[k] * x[k] + y[k] * y[k] + z[k] * z[k]);
    if (!(std::abs(norm - r[k]) <= 1e-9 * r[k] + 1e-12)) __builtin_trap();
  }
  return 0;
}
