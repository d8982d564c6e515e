// A PCD cloud as an organized Grid (rows = HEIGHT, cols = WIDTH).
#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "io/cloud/pcd_reader.hpp"
#include "io/sensors/sensor_frames.hpp"

namespace helix::io {

const ParamTable<PcdGridOptions>& PcdGridOptions::params() {
  static const ParamTable<PcdGridOptions> table = [] {
    ParamTable<PcdGridOptions> t("pcd reader");
    t.choice("frame", "pcd-frame", &PcdGridOptions::frame, {"auto", "camera", "helix"},
             "frame of the PCD's points: camera (x right, y down, z forward), helix (already "
             "helixscan's), auto (camera when organized)");
    return t;
  }();
  return table;
}

namespace {

float clamp_amplitude(double v) {
  if (!(v > 0.0)) return 0.0f;  // also NaN
  return static_cast<float>(std::min(v, 255.0));
}

// PCL packs colour as 0xAARRGGBB in the 32 bits of the field (stored as F or U).
float luma(std::uint32_t rgba) {
  const double r = (rgba >> 16) & 0xff, g = (rgba >> 8) & 0xff, b = rgba & 0xff;
  return static_cast<float>(0.299 * r + 0.587 * g + 0.114 * b);  // Rec. 601
}

const PcdField& xyz_field(const PcdCloud& c, const char* axis, const std::string& name) {
  const PcdField* f = c.header.find(axis);
  if (!f)
    throw Error::input(
        name, std::string("the PCD has no field '") + axis + "' (an organized scan needs x y z)");
  return *f;
}

}  // namespace

Grid grid_from_pcd(const PcdCloud& c, const std::string& name, const PcdGridOptions& options) {
  PcdGridOptions::params().validate(options);
  const PcdHeader& h = c.header;
  const PcdField& fx = xyz_field(c, "x", name);
  const PcdField& fy = xyz_field(c, "y", name);
  const PcdField& fz = xyz_field(c, "z", name);
  const bool camera = options.frame == "camera" || (options.frame == "auto" && h.height > 1);

  Grid g(h.height, h.width, /*helix=*/false);
  auto range = g.add<double>(channel::kRangeM, 0.0);
  auto x = g.add<double>(channel::kXM, 0.0);
  auto y = g.add<double>(channel::kYM, 0.0);
  auto z = g.add<double>(channel::kZM, 0.0);
  auto valid = g.add<std::uint8_t>(channel::kValid, 0);
  for (std::size_t i = 0; i < h.points; ++i) {
    const double px = c.value(i, fx), py = c.value(i, fy), pz = c.value(i, fz);
    if (!std::isfinite(px) || !std::isfinite(py) || !std::isfinite(pz)) continue;  // NaN: no point
    const frames::Vec3 p = camera ? frames::from_camera(px, py, pz) : frames::Vec3{px, py, pz};
    x[i] = p[0];
    y[i] = p[1];
    z[i] = p[2];
    range[i] = std::sqrt(px * px + py * py + pz * pz);
    valid[i] = 1;
  }

  const PcdField* colour = h.find("rgba");
  if (!colour) colour = h.find("rgb");
  if (colour && colour->size != 4) colour = nullptr;
  const PcdField* level = h.find("intensity");
  if (!level) level = h.find("amplitude");
  if (colour || level) {
    auto amplitude = g.add<float>(channel::kAmplitude, 0.0f);
    for (std::size_t i = 0; i < h.points; ++i) {
      if (!valid[i]) continue;
      amplitude[i] = colour ? luma(c.bits32(i, *colour)) : clamp_amplitude(c.value(i, *level));
    }
  }
  // helixscan's own PCD (write_pcd) carries these; keep them so a round trip loses nothing.
  if (const PcdField* f = h.find("noisy")) {
    auto noisy = g.add<std::uint8_t>(channel::kNoisy, 0);
    for (std::size_t i = 0; i < h.points; ++i) noisy[i] = c.value(i, *f) != 0.0 ? 1 : 0;
  }
  if (const PcdField* f = h.find("segment")) {
    auto segment = g.add<std::int32_t>(channel::kSegment, -1);
    for (std::size_t i = 0; i < h.points; ++i) {
      const double v = c.value(i, *f);
      segment[i] = (v >= -2147483648.0 && v <= 2147483647.0) ? static_cast<std::int32_t>(v) : -1;
    }
  }
  return g;
}

}  // namespace helix::io
