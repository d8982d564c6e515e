#include "io/cloud/las_writer.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <ostream>
#include <string_view>

#include "core/error.hpp"
#include "io/byte_order.hpp"
#include "io/file_util.hpp"

namespace helix::io {

namespace {

// LAS 1.4 R15 sizes (Tables 3, 4, 7).
constexpr std::size_t kHeaderBytes = 375;
constexpr std::size_t kVlrHeaderBytes = 54;
constexpr std::size_t kPdrf6Bytes = 30;
constexpr std::uint8_t kPdrf6 = 6;
constexpr std::uint16_t kGlobalEncodingWkt = 1u << 4;  // required for PDRF 6-10
constexpr std::uint16_t kWktRecordId = 2112;           // OGC coordinate system WKT
// A local engineering CRS in metres: the scan's own frame, no geodetic datum (R15 §2.5).
constexpr std::string_view kLocalWkt =
    "LOCAL_CS[\"helixscan sensor frame\",LOCAL_DATUM[\"sensor origin\",0],UNIT[\"metre\",1],"
    "AXIS[\"X\",EAST],AXIS[\"Y\",NORTH],AXIS[\"Z\",UP]]";

void put_text(unsigned char* p, std::size_t field_bytes, std::string_view text) {
  std::memset(p, 0, field_bytes);
  std::memcpy(p, text.data(), std::min(field_bytes, text.size()));
}

struct Point {
  std::array<double, 3> las_m;  // x, y, z in LAS axes
  std::uint16_t intensity;
  std::uint8_t return_number, returns, classification;
  double time_s;
};

std::uint16_t intensity_of(float amplitude) {
  if (!(amplitude > 0.0f)) return 0;  // also NaN
  const float a = std::min(amplitude, 255.0f);
  return static_cast<std::uint16_t>(std::lround(a * 257.0f));
}

}  // namespace

std::uint8_t las_class_of(bool noisy, std::int32_t segment, const LasClasses& classes) {
  if (noisy) return las_class::kLowNoise;
  if (segment >= 0 && segment == classes.ground) return las_class::kGround;
  if (segment >= 0 && std::find(classes.environment.begin(), classes.environment.end(), segment) !=
                          classes.environment.end())
    return las_class::kBuilding;
  return las_class::kUnclassified;
}

void write_las(const std::string& path, const Grid& grid, const LasWriteOptions& options) {
  if (!(options.scale_m > 0.0) || !std::isfinite(options.scale_m))
    throw Error::usage("las scale_m", "must be a positive number of metres");
  const auto x = grid.get<double>(channel::kXM);
  const auto y = grid.get<double>(channel::kYM);
  const auto z = grid.get<double>(channel::kZM);
  const auto valid = grid.get<std::uint8_t>(channel::kValid);
  const auto amp = grid.find<float>(channel::kAmplitude);
  const auto noisy = grid.find<std::uint8_t>(channel::kNoisy);
  const auto segment = grid.find<std::int32_t>(channel::kSegment);
  const auto time = grid.find<double>(channel::kTimeS);
  const auto range2 = grid.find<double>(channel::kRange2M);
  const auto x2 = grid.find<double>(channel::kX2M);
  const auto y2 = grid.find<double>(channel::kY2M);
  const auto z2 = grid.find<double>(channel::kZ2M);
  const auto amp2 = grid.find<float>(channel::kAmplitude2);
  const bool dual = !range2.empty() && !x2.empty() && !y2.empty() && !z2.empty();

  std::vector<Point> points;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const bool first = valid[k] != 0;
    const bool second = dual && range2[k] > 0.0;
    const double t = time.empty() ? 0.0 : time[k];
    const auto n = static_cast<std::uint8_t>(int{first} + int{second});
    if (first)
      points.push_back({{x[k], -z[k], y[k]},
                        amp.empty() ? std::uint16_t{0} : intensity_of(amp[k]),
                        1,
                        n,
                        las_class_of(!noisy.empty() && noisy[k] != 0,
                                     segment.empty() ? -1 : segment[k], options.classes),
                        t});
    // The second return has no segment of its own (the stages see the first returns only).
    if (second)
      points.push_back({{x2[k], -z2[k], y2[k]},
                        amp2.empty() ? std::uint16_t{0} : intensity_of(amp2[k]),
                        n,
                        n,
                        las_class::kUnclassified,
                        t});
  }

  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0}, offset{0, 0, 0};
  if (!points.empty()) {
    lo = hi = points.front().las_m;
    for (const Point& p : points)
      for (std::size_t a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], p.las_m[a]);
        hi[a] = std::max(hi[a], p.las_m[a]);
      }
    for (std::size_t a = 0; a < 3; ++a) offset[a] = std::floor(lo[a]);
  }
  const double scale = options.scale_m;
  auto count_of = [&](double v, std::size_t a) {
    const double c = std::round((v - offset[a]) / scale);
    if (!(std::abs(c) <= static_cast<double>(std::numeric_limits<std::int32_t>::max())))
      throw Error::usage(path, "a coordinate does not fit an int32 at the LAS scale of " +
                                   std::to_string(scale) + " m");
    return static_cast<std::int32_t>(c);
  };

  std::string body(points.size() * kPdrf6Bytes, '\0');
  std::array<std::uint64_t, 15> by_return{};
  std::array<double, 3> qlo{0, 0, 0}, qhi{0, 0, 0};  // bounds of the stored (rounded) values
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    auto* r = reinterpret_cast<unsigned char*>(body.data() + i * kPdrf6Bytes);
    for (std::size_t a = 0; a < 3; ++a) {
      const std::int32_t c = count_of(p.las_m[a], a);
      le::put_u32(r + 4 * a, static_cast<std::uint32_t>(c));
      const double v = offset[a] + c * scale;
      qlo[a] = i == 0 ? v : std::min(qlo[a], v);
      qhi[a] = i == 0 ? v : std::max(qhi[a], v);
    }
    le::put_u16(r + 12, p.intensity);
    r[14] = static_cast<unsigned char>(p.return_number | (p.returns << 4));
    r[15] = 0;  // classification flags, scanner channel, scan direction, edge of flight line
    r[16] = p.classification;
    r[17] = 0;               // user data
    le::put_u16(r + 18, 0);  // scan angle: not recorded
    le::put_u16(r + 20, 0);  // point source id
    le::put_f64(r + 22, p.time_s);
    ++by_return[p.return_number - 1];
  }

  // OGC WKT CRS VLR: the WKT with its terminating NUL.
  const std::size_t wkt_bytes = kLocalWkt.size() + 1;
  std::string vlr(kVlrHeaderBytes + wkt_bytes, '\0');
  {
    auto* v = reinterpret_cast<unsigned char*>(vlr.data());
    put_text(v + 2, 16, "LASF_Projection");
    le::put_u16(v + 18, kWktRecordId);
    le::put_u16(v + 20, static_cast<std::uint16_t>(wkt_bytes));
    put_text(v + 22, 32, "OGC coordinate system WKT");
    std::memcpy(v + kVlrHeaderBytes, kLocalWkt.data(), kLocalWkt.size());
  }

  std::string header(kHeaderBytes, '\0');
  auto* h = reinterpret_cast<unsigned char*>(header.data());
  std::memcpy(h, "LASF", 4);
  le::put_u16(h + 4, 0);                   // file source id: no flight line
  le::put_u16(h + 6, kGlobalEncodingWkt);  // bit 0 clear: GPS week time (the sensor's clock)
  h[24] = 1;
  h[25] = 4;
  put_text(h + 26, 32, "OTHER");
  put_text(h + 58, 32, "helixscan");
  {
    const auto today = std::chrono::floor<std::chrono::days>(std::chrono::system_clock::now());
    const std::chrono::year_month_day ymd(today);
    const auto jan1 = std::chrono::sys_days(ymd.year() / std::chrono::January / 1);
    le::put_u16(h + 90, static_cast<std::uint16_t>((today - jan1).count() + 1));
    le::put_u16(h + 92, static_cast<std::uint16_t>(static_cast<int>(ymd.year())));
  }
  le::put_u16(h + 94, static_cast<std::uint16_t>(kHeaderBytes));
  le::put_u32(h + 96, static_cast<std::uint32_t>(kHeaderBytes + vlr.size()));
  le::put_u32(h + 100, 1);  // one VLR
  h[104] = kPdrf6;
  le::put_u16(h + 105, static_cast<std::uint16_t>(kPdrf6Bytes));
  // 107..130: the legacy point counts, 0 for PDRF 6-10.
  for (std::size_t a = 0; a < 3; ++a) {
    le::put_f64(h + 131 + 8 * a, scale);
    le::put_f64(h + 155 + 8 * a, offset[a]);
    le::put_f64(h + 179 + 16 * a, qhi[a]);
    le::put_f64(h + 187 + 16 * a, qlo[a]);
  }
  // 227: waveform data, 235: first EVLR, 243: EVLR count — none.
  le::put_u64(h + 247, points.size());
  for (std::size_t r = 0; r < by_return.size(); ++r) le::put_u64(h + 255 + 8 * r, by_return[r]);

  write_file_atomically(path, [&](std::ostream& out) {
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    out.write(vlr.data(), static_cast<std::streamsize>(vlr.size()));
    out.write(body.data(), static_cast<std::streamsize>(body.size()));
    if (!out) throw Error::device(path, "write failed");
  });
}

}  // namespace helix::io
