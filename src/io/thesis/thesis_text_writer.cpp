#include <cmath>

#include "core/error.hpp"
#include "io/chunked_out.hpp"
#include "io/file_util.hpp"
#include "io/text_scan.hpp"
#include "io/thesis/thesis_text.hpp"

namespace helix::io {

namespace {

void check_sample(const Sample& s, std::size_t i, bool with_temperature, const std::string& name) {
  auto fail = [&](const std::string& what) {
    throw Error::usage(name, "sample " + std::to_string(i) + ": " + what);
  };
  if (!std::isfinite(s.range_m * 1000.0) || s.range_m < 0)
    fail("range " + std::to_string(s.range_m) + " m cannot be written (must be finite and >= 0)");
  if (s.raw_e1 == 0)
    fail(
        "RawE1 0 cannot be written (the format needs 1..counts per rev; drop samples taken "
        "before the first index pulse)");
  if (!(s.e2_deg >= 0.0 && s.e2_deg < 360.0))
    fail("E2 angle " + std::to_string(s.e2_deg) + " deg outside [0, 360)");
  if (with_temperature && !std::isfinite(s.temperature_c)) fail("temperature is not finite");
}

}  // namespace

void write_thesis_text(std::ostream& out, std::span<const Sample> samples, bool with_temperature,
                       bool header, const std::string& name) {
  // Check everything before writing anything, so a bad sample leaves no half-written file.
  for (std::size_t i = 0; i < samples.size(); ++i)
    check_sample(samples[i], i, with_temperature, name);
  ChunkedOut sink(out, name);
  std::string& buf = sink.buf();
  if (header) {
    // A header line naming the columns: the reader recognises it and the thesis' own tables
    // start the same way (Tables 2.1–2.5).
    buf += "range_mm\tRawE1\tE2_deg\tamplitude";
    if (with_temperature) buf += "\ttemperature_c";
    buf += '\n';
  }
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    text::append_fixed(buf, s.range_m * 1000.0, 3);  // mm with 3 decimals, as in Table 3.3
    buf += '\t';
    text::append_integer(buf, s.raw_e1);
    buf += '\t';
    const std::size_t e2_at = buf.size();
    text::append_general(buf, s.e2_deg, 9);  // 9 significant digits, as in Table 3.3
    // An angle a hair below 360° rounds to "360", which the reader rejects; it is 0° (mod 360).
    if (buf.compare(e2_at, std::string::npos, "360") == 0) {
      buf.resize(e2_at);
      buf += '0';
    }
    buf += '\t';
    text::append_integer(buf, s.amplitude);
    if (with_temperature) {
      buf += '\t';
      text::append_shortest(buf, s.temperature_c);
    }
    buf += '\n';
    sink.maybe_flush();
  }
  sink.finish();
}

void write_thesis_text(const std::string& path, std::span<const Sample> samples,
                       bool with_temperature, bool header) {
  write_file_atomically(path, [&](std::ostream& out) {
    write_thesis_text(out, samples, with_temperature, header, path);
  });
}

}  // namespace helix::io
