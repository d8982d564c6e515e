#pragma once
/// An organized scan: rows × cols cells stored contiguously, with named channels whose names carry
/// their units. Rows are tours of a helix (SPEC §3.5) or scan lines of any organized scanner.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/error.hpp"
#include "core/huge_pages.hpp"

namespace helix {

/// Standard channel names (units in the name; values without one are unitless).
namespace channel {
inline constexpr std::string_view kRangeM = "range_m";       ///< double, metres; 0 where invalid
inline constexpr std::string_view kAmplitude = "amplitude";  ///< float, 0..255 (averaged)
inline constexpr std::string_view kE2Deg = "e2_deg";         ///< double, elevation encoder angle
inline constexpr std::string_view kQ1Rad = "q1_rad";         ///< double, azimuth of the beam
inline constexpr std::string_view kQ2Rad = "q2_rad";         ///< double, elevation of the beam
inline constexpr std::string_view kXM = "x_m";               ///< double
inline constexpr std::string_view kYM = "y_m";               ///< double, up
inline constexpr std::string_view kZM = "z_m";               ///< double
inline constexpr std::string_view kValid = "valid";          ///< uint8, 1 = a measured point
inline constexpr std::string_view kSamples = "samples";      ///< int32, raw samples averaged in
inline constexpr std::string_view kNoisy = "noisy";          ///< uint8, 1 = noise (drawn violet)
inline constexpr std::string_view kSegment = "segment";      ///< int32, object id, -1 = none
}  // namespace channel

class Grid {
 public:
  using Data = std::variant<LargeVector<double>, LargeVector<float>, LargeVector<std::uint8_t>,
                            LargeVector<std::int32_t>>;
  struct Channel {
    std::string name;
    Data data;
  };

  Grid() = default;
  /// `helix`: the last cell of row i is the horizontal neighbour of the first cell of row i+1.
  Grid(std::size_t rows, std::size_t cols, bool helix);

  std::size_t rows() const { return rows_; }
  std::size_t cols() const { return cols_; }
  std::size_t size() const { return rows_ * cols_; }
  bool is_helix() const { return helix_; }
  std::size_t index(std::size_t row, std::size_t col) const { return row * cols_ + col; }

  /// Angle between horizontal neighbours (2π / 6152 for the helix), used by resolution and
  /// segmentation; 0 when unknown.
  double col_step_rad() const { return col_step_rad_; }
  void set_col_step_rad(double step) { col_step_rad_ = step; }

  /// Adds a channel filled with `fill`; an existing channel of that name is replaced.
  template <class T>
  std::span<T> add(std::string_view name, T fill = T{});

  /// The channel's values; throws Error::usage when it is missing or of another type.
  template <class T>
  std::span<T> get(std::string_view name);
  template <class T>
  std::span<const T> get(std::string_view name) const;

  /// The channel's values, or an empty span when it is absent.
  template <class T>
  std::span<const T> find(std::string_view name) const;

  bool has(std::string_view name) const { return find_channel(name) != nullptr; }
  void remove(std::string_view name);
  std::vector<std::string> channel_names() const;
  /// The channel's element type: "f64", "f32", "u8" or "i32"; throws Error::usage when missing.
  const char* channel_type(std::string_view name) const;

  // Neighbours of cell k, or npos where there is none. On a helix the horizontal neighbours run
  // across the tour seam (k±1); otherwise they stay within the row.
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  // Inline: every stage asks for neighbours cell by cell.
  std::size_t right(std::size_t k, std::size_t step = 1) const {
    if (helix_) return k + step < size() ? k + step : npos;
    return k % cols_ + step < cols_ ? k + step : npos;
  }
  std::size_t left(std::size_t k, std::size_t step = 1) const {
    if (helix_) return k >= step ? k - step : npos;
    return k % cols_ >= step ? k - step : npos;
  }
  std::size_t down(std::size_t k) const {
    return k + cols_ < size() ? k + cols_ : npos;
  }                                                                              ///< next row
  std::size_t up(std::size_t k) const { return k >= cols_ ? k - cols_ : npos; }  ///< previous row

 private:
  const Channel* find_channel(std::string_view name) const;
  Channel* find_channel(std::string_view name);

  std::size_t rows_ = 0;
  std::size_t cols_ = 0;
  bool helix_ = false;
  double col_step_rad_ = 0.0;
  std::vector<Channel> channels_;
};

// ---- templates -----------------------------------------------------------------------------

/// Every element of `values` set to `value`, in parallel blocks (first touch of a fresh buffer:
/// its page faults and zeroing by the kernel are spread over the cores too).
template <class T>
void fill_parallel(std::span<T> values, T value);

template <class T>
std::span<T> Grid::add(std::string_view name, T fill) {
  LargeVector<T> values(size());  // default-initialised (LargeAllocator), filled below
  fill_parallel<T>(values, fill);
  if (Channel* c = find_channel(name)) {
    c->data = std::move(values);
    return std::get<LargeVector<T>>(c->data);
  }
  channels_.push_back({std::string(name), std::move(values)});
  return std::get<LargeVector<T>>(channels_.back().data);
}

template <class T>
std::span<T> Grid::get(std::string_view name) {
  Channel* c = find_channel(name);
  if (!c) throw Error::usage("grid", "no channel '" + std::string(name) + "'");
  auto* v = std::get_if<LargeVector<T>>(&c->data);
  if (!v) throw Error::usage("grid", "channel '" + std::string(name) + "' has another type");
  return *v;
}

template <class T>
std::span<const T> Grid::get(std::string_view name) const {
  return const_cast<Grid*>(this)->get<T>(name);
}

template <class T>
std::span<const T> Grid::find(std::string_view name) const {
  const Channel* c = find_channel(name);
  if (!c) return {};
  const auto* v = std::get_if<LargeVector<T>>(&c->data);
  return v ? std::span<const T>(*v) : std::span<const T>();
}

}  // namespace helix
