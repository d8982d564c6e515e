#include "acquire/live_preview.hpp"

#include <cmath>
#include <utility>

namespace helix::acquire {

namespace {

// As the preprocessing: a range of 0, filtered or weak gives no point (3.3.1).
constexpr std::uint16_t kNoRangeStatus = sample_status::kRangeFiltered | sample_status::kWeakSignal;

}  // namespace

TourAssembler::TourAssembler(const RigProfile& rig, std::function<void(TourPreview&&)> on_tour)
    : geometry_(rig),
      counts_(static_cast<std::uint32_t>(rig.azimuth_counts_per_rev)),
      on_tour_(std::move(on_tour)) {}

void TourAssembler::close_cell() {
  if (cell_samples_ == 0) return;
  if (cell_ranged_ > 0) {
    const double n = static_cast<double>(cell_ranged_);
    const double q1 = geometry_.q1_rad(cell_count_);
    const double q2 = geometry_.q2_rad(reduce_e2_deg(cell_e2_deg_ / n));
    double x = 0, y = 0, z = 0;
    geometry_.point_m(cell_range_m_ / n, q1, q2, x, y, z);
    current_.xyz_m.push_back(static_cast<float>(x));
    current_.xyz_m.push_back(static_cast<float>(y));
    current_.xyz_m.push_back(static_cast<float>(z));
    current_.amplitude.push_back(static_cast<std::uint8_t>(std::lround(cell_amplitude_ / n)));
  }
  cell_samples_ = cell_ranged_ = 0;
  cell_range_m_ = cell_e2_deg_ = cell_amplitude_ = 0.0;
}

void TourAssembler::emit() {
  close_cell();
  if (!tour_open_) return;
  TourPreview done = std::exchange(current_, TourPreview{});
  current_.tour = done.tour + 1;
  tour_open_ = false;
  ++emitted_;
  if (on_tour_) on_tour_(std::move(done));
}

void TourAssembler::add(const SampleBlock& block) {
  std::uint64_t index = block.first_index;
  for (const Sample& s : block.samples) {
    const std::uint64_t at = index++;
    // Samples without a known position are not placed (the preprocessing's rule).
    if (s.raw_e1 < 1 || s.raw_e1 > counts_ || (s.status & sample_status::kEncoderUnknown) != 0)
      continue;
    if (started_ && s.raw_e1 < previous_) emit();  // a new tour starts where RawE1 wraps
    if (started_ && s.raw_e1 != cell_count_) close_cell();
    started_ = true;
    previous_ = s.raw_e1;
    if (!tour_open_) {
      tour_open_ = true;
      current_.first_index = at;
    }
    cell_count_ = s.raw_e1;
    ++cell_samples_;
    ++current_.samples;
    const double e2_deg = unwrap_e2_(s.e2_deg);  // across the 360° → 0° wrap
    if (s.range_m > 0.0 && (s.status & kNoRangeStatus) == 0) {
      ++cell_ranged_;
      cell_range_m_ += s.range_m;
      cell_e2_deg_ += e2_deg;
      cell_amplitude_ += s.amplitude;
    }
  }
}

void TourAssembler::finish() {
  emit();
}

}  // namespace helix::acquire
