// libFuzzer: any bytes give SICK scans or an Error::input — no crash, no unbounded allocation —
// and the grid holds one row per scan line with y = 0.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.hpp"
#include "io/sensors/sick_csv_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)helix::io::looks_like_sick_csv(bytes);
  helix::Grid grid;
  try {
    grid = helix::io::read_sick_csv_bytes(bytes, "fuzz.csv");
  } catch (const helix::Error& e) {
    if (e.kind() != helix::ErrorKind::input) __builtin_trap();
    return 0;
  }
  if (grid.rows() == 0 || grid.cols() == 0) __builtin_trap();
  const auto y = grid.get<double>(helix::channel::kYM),
             r = grid.get<double>(helix::channel::kRangeM);
  const auto valid = grid.get<std::uint8_t>(helix::channel::kValid);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (y[k] != 0.0) __builtin_trap();
    if (valid[k] != (r[k] > 0.0 ? 1 : 0)) __builtin_trap();
  }
  return 0;
}
