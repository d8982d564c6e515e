#pragma once
/// The live preview: a block listener that assembles tours (rows of the helix, SPEC §1) as they
/// complete and hands each over as points. The same cell rule and conversion as the preprocessing
/// (3.3.1): consecutive samples of one RawE1 average into one point; Eqs. 3.21–3.24 via the rig.

#include <cstdint>
#include <functional>
#include <vector>

#include "core/beam_geometry.hpp"
#include "core/e2_unwrap.hpp"
#include "core/rig_profile.hpp"
#include "device/device.hpp"

namespace helix::acquire {

/// One tour's points, in RawE1 order.
struct TourPreview {
  int tour = 0;                         ///< 0 = the first (partial) tour of the recording
  std::vector<float> xyz_m;             ///< x, y, z per point (y up)
  std::vector<std::uint8_t> amplitude;  ///< per point, the cell's mean amplitude
  std::uint64_t first_index = 0;        ///< stream index of the tour's first sample
  std::uint64_t samples = 0;            ///< samples that went into the tour (placed ones)
};

/// Not thread-safe: feed it from one thread (it is meant as an Acquisition listener).
class TourAssembler {
 public:
  TourAssembler(const RigProfile& rig, std::function<void(TourPreview&&)> on_tour);

  /// The next block in stream order. Tours completed by it are handed to on_tour at once.
  void add(const SampleBlock& block);
  /// End of the stream: hands over the tour in progress, if it has any sample.
  void finish();

  int tours_emitted() const { return emitted_; }

 private:
  void close_cell();
  void emit();

  BeamGeometry geometry_;
  std::uint32_t counts_;
  std::function<void(TourPreview&&)> on_tour_;
  E2Unwrapper unwrap_e2_;
  TourPreview current_;
  int emitted_ = 0;
  bool started_ = false;
  bool tour_open_ = false;
  std::uint32_t previous_ = 0;
  // The cell being averaged (the current RawE1).
  std::uint32_t cell_count_ = 0;
  std::uint32_t cell_ranged_ = 0;
  std::uint32_t cell_samples_ = 0;
  double cell_range_m_ = 0.0;
  double cell_e2_deg_ = 0.0;
  double cell_amplitude_ = 0.0;
};

}  // namespace helix::acquire
