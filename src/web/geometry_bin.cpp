#include "web/geometry_bin.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "core/error.hpp"

namespace helix::web {

static_assert(std::endian::native == std::endian::little,
              "the geometry formats are little-endian and written from memory as is");

namespace {

std::size_t align4(std::size_t n) {
  return (n + 3) & ~std::size_t{3};
}

std::uint32_t u32(std::size_t v, const char* what) {
  if (v > 0xffffffffu) throw Error::usage("geometry", std::string(what) + " exceeds 2^32");
  return static_cast<std::uint32_t>(v);
}

/// Writes little-endian header words and array bytes into one preallocated buffer.
class Writer {
 public:
  explicit Writer(std::size_t bytes) : buf_(bytes, '\0') {}
  void word(std::size_t at, std::uint32_t v) { std::memcpy(buf_.data() + at, &v, 4); }
  void magic(const char m[4]) { std::memcpy(buf_.data(), m, 4); }
  char* at(std::size_t offset) { return buf_.data() + offset; }
  /// Element `i` of the array at `offset` (memcpy: no alignment or aliasing assumptions).
  template <class T>
  void put(std::size_t offset, std::size_t i, T v) {
    std::memcpy(buf_.data() + offset + i * sizeof(T), &v, sizeof(T));
  }
  std::string take() { return std::move(buf_); }

 private:
  std::string buf_;
};

std::uint8_t amplitude_byte(float a) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(a), 0L, 255L));
}

}  // namespace

std::string encode_points(const Grid& grid) {
  const auto valid = grid.get<std::uint8_t>(channel::kValid);
  const auto x = grid.get<double>(channel::kXM);
  const auto y = grid.get<double>(channel::kYM);
  const auto z = grid.get<double>(channel::kZM);
  const auto amp = grid.find<float>(channel::kAmplitude);
  const auto noisy = grid.find<std::uint8_t>(channel::kNoisy);
  const auto seg = grid.find<std::int32_t>(channel::kSegment);

  const std::size_t n = static_cast<std::size_t>(std::count(valid.begin(), valid.end(), 1));
  const std::size_t xyz_off = kPointsHeaderBytes;
  const std::size_t amp_off = xyz_off + 12 * n;
  const std::size_t noisy_off = amp_off + n;
  const std::size_t seg_off = align4(noisy_off + n);
  const std::size_t cell_off = seg_off + 4 * n;
  Writer w(cell_off + 4 * n);
  w.magic("HXPT");
  w.word(4, kGeometryVersion);
  w.word(8, u32(n, "point count"));
  w.word(12, u32(grid.rows(), "rows"));
  w.word(16, u32(grid.cols(), "cols"));
  w.word(20, grid.is_helix() ? 1u : 0u);
  w.word(24, u32(xyz_off, "offset"));
  w.word(28, u32(amp_off, "offset"));
  w.word(32, u32(noisy_off, "offset"));
  w.word(36, u32(seg_off, "offset"));
  w.word(40, u32(cell_off, "offset"));

  std::size_t i = 0;
  for (std::size_t k = 0; k < valid.size(); ++k) {
    if (valid[k] != 1) continue;
    w.put(xyz_off, 3 * i, static_cast<float>(x[k]));
    w.put(xyz_off, 3 * i + 1, static_cast<float>(y[k]));
    w.put(xyz_off, 3 * i + 2, static_cast<float>(z[k]));
    w.put(amp_off, i, amp.empty() ? std::uint8_t{0} : amplitude_byte(amp[k]));
    w.put(noisy_off, i, noisy.empty() ? std::uint8_t{0} : noisy[k]);
    w.put(seg_off, i, seg.empty() ? std::int32_t{-1} : seg[k]);
    w.put(cell_off, i, static_cast<std::uint32_t>(k));
    ++i;
  }
  return w.take();
}

std::string encode_mesh(const Mesh& mesh, const Grid& grid, int stepsize) {
  const auto amp = grid.find<float>(channel::kAmplitude);
  const auto seg = grid.find<std::int32_t>(channel::kSegment);
  const std::size_t nv = mesh.vertex_count();
  const std::size_t nt = mesh.triangle_count();
  const std::size_t xyz_off = kMeshHeaderBytes;
  const std::size_t amp_off = xyz_off + 12 * nv;
  const std::size_t seg_off = align4(amp_off + nv);
  const std::size_t idx_off = seg_off + 4 * nv;
  Writer w(idx_off + 12 * nt);
  w.magic("HXMS");
  w.word(4, kGeometryVersion);
  w.word(8, u32(nv, "vertex count"));
  w.word(12, u32(nt, "triangle count"));
  w.word(16, u32(static_cast<std::size_t>(std::max(stepsize, 0)), "stepsize"));
  w.word(20, u32(xyz_off, "offset"));
  w.word(24, u32(amp_off, "offset"));
  w.word(28, u32(seg_off, "offset"));
  w.word(32, u32(idx_off, "offset"));

  if (nv > 0) std::memcpy(w.at(xyz_off), mesh.vertices_m.data(), 12 * nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const std::uint32_t cell = v < mesh.vertex_cell.size() ? mesh.vertex_cell[v] : Mesh::kNoCell;
    const bool in_grid = cell != Mesh::kNoCell && cell < grid.size();
    w.put(amp_off, v, in_grid && !amp.empty() ? amplitude_byte(amp[cell]) : std::uint8_t{0});
    w.put(seg_off, v, in_grid && !seg.empty() ? seg[cell] : std::int32_t{-1});
  }
  if (nt > 0) std::memcpy(w.at(idx_off), mesh.triangles.data(), 12 * nt);
  return w.take();
}

std::string encode_tour(int tour, std::span<const float> xyz_m,
                        std::span<const std::uint8_t> amplitude) {
  const std::size_t n = amplitude.size();
  if (xyz_m.size() != 3 * n)
    throw Error::usage("tour preview", "xyz holds " + std::to_string(xyz_m.size()) +
                                           " floats for " + std::to_string(n) + " points");
  const std::size_t xyz_off = kTourHeaderBytes;
  const std::size_t amp_off = xyz_off + 12 * n;
  Writer w(amp_off + n);
  w.magic("HXTR");
  w.word(4, kGeometryVersion);
  w.word(8, static_cast<std::uint32_t>(std::max(tour, 0)));
  w.word(12, u32(n, "point count"));
  w.word(16, u32(xyz_off, "offset"));
  w.word(20, u32(amp_off, "offset"));
  if (n > 0) {
    std::memcpy(w.at(xyz_off), xyz_m.data(), 4 * xyz_m.size());
    std::memcpy(w.at(amp_off), amplitude.data(), n);
  }
  return w.take();
}

}  // namespace helix::web
