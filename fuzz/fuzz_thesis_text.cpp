// libFuzzer: the thesis text reader must turn any bytes into samples or an Error::input, and
// whatever it accepts must survive the writer and read back the same.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string_view>

#include "core/error.hpp"
#include "io/thesis/thesis_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const helix::RigProfile rig = helix::default_rig_profile();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  helix::io::ThesisText t;
  try {
    t = helix::io::read_thesis_text_bytes(text, "fuzz.txt", rig);
  } catch (const helix::Error& e) {
    if (e.kind() != helix::ErrorKind::input) __builtin_trap();
    return 0;
  }
  for (const auto& s : t.samples) {
    if (s.raw_e1 < 1 || s.raw_e1 > 6152 || !(s.range_m >= 0) ||
        !(s.e2_deg >= 0 && s.e2_deg < 360) || s.raw_e2 >= 4220000)
      __builtin_trap();
  }
  std::ostringstream out;
  helix::io::write_thesis_text(out, t.samples, t.has_temperature);
  const auto back = helix::io::read_thesis_text_bytes(out.str(), "fuzz-rt.txt", rig);
  if (back.samples.size() != t.samples.size()) __builtin_trap();
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    if (back.samples[i].raw_e1 != t.samples[i].raw_e1 ||
        back.samples[i].amplitude != t.samples[i].amplitude ||
        (t.has_temperature && back.samples[i].temperature_c != t.samples[i].temperature_c))
      __builtin_trap();
  }
  return 0;
}
