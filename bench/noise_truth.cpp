#include "noise_truth.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "core/sample.hpp"
#include "device/sim/scene/builtin_scenes.hpp"
#include "device/sim/scene/optics.hpp"
#include "device/sim/sim_device.hpp"

namespace helix::test {

AcquisitionParams chapter4_params() {
  AcquisitionParams p;
  p.mirror_speed_deg_min = 100.0;
  p.scanner_speed_deg_s = 450.0;
  p.sample_rate_hz = 15000.0;
  p.sampling_time_s = 10.0;
  p.vertical_range_deg = 100.0 / 60.0 * 2.0 * 10.0;  // the mirror turns the beam twice its angle
  return p;
}

std::vector<std::string> noise_truth_scenes() {
  return {"flat-board",
          "board-tilted-back-45",
          "board-tilted-front-45",
          "board-tilted-right-45",
          "boards-45",
          "boards-60",
          "boards-90",
          "two-objects",
          "cylinder"};
}

TruthScan simulate_truth_scan(const std::string& scene, const AcquisitionParams& params,
                              std::int64_t seed) {
  const RigProfile rig = default_rig_profile();
  const sim::OpticsOptions optics_options;
  auto optics = std::make_shared<sim::Optics>(sim::load_builtin_scene(scene), rig, optics_options);
  sim::SimOptions o;
  o.seed = seed;
  o.keep_truth = true;
  sim::SimDevice dev(optics, rig, o, sim::Pacing::as_fast_as_possible, scene);
  dev.open();
  dev.configure(params);
  dev.start();
  std::vector<Sample> samples;
  SampleBlock block;
  while (dev.read(block, std::chrono::milliseconds(0)))
    samples.insert(samples.end(), block.samples.begin(), block.samples.end());
  const std::vector<sim::SampleTruth>& truth = dev.truth();

  TruthScan scan;
  scan.pre = process::preprocess(samples, rig);
  const Grid& g = scan.pre.grid;
  const auto range = g.get<double>(channel::kRangeM);
  const double tolerance_m = optics_options.mixed_threshold_m;
  // Per cell: mixed in the truth, and the smallest distance of its averaged range from the true
  // range of one of its samples (a mixed cell whose point still lies on a true surface is
  // harmless).
  std::vector<std::uint8_t> mixed(g.size(), 0);
  std::vector<std::int32_t> surface(g.size(), -2);
  std::vector<double> first_true(g.size(), 0.0);
  std::vector<double> off_m(g.size(), std::numeric_limits<double>::infinity());
  // The cell of each sample as 3.3.1 places it (process/preprocess.cpp): a new tour where RawE1
  // decreases, column RawE1 − 1; only samples with a range go into the point.
  const auto counts = static_cast<std::uint32_t>(rig.azimuth_counts_per_rev);
  constexpr std::uint16_t kNoRange = sample_status::kRangeFiltered | sample_status::kWeakSignal;
  std::size_t row = 0;
  std::uint32_t previous = 0;
  bool started = false;
  for (std::size_t i = 0; i < samples.size() && i < truth.size(); ++i) {
    const Sample& s = samples[i];
    if (s.raw_e1 < 1 || s.raw_e1 > counts || (s.status & sample_status::kEncoderUnknown)) continue;
    if (started && s.raw_e1 < previous) ++row;
    started = true;
    previous = s.raw_e1;
    if (!(s.range_m > 0.0) || (s.status & kNoRange)) continue;
    const std::size_t k = row * g.cols() + (s.raw_e1 - 1);
    if (k >= g.size()) continue;
    const sim::SampleTruth& t = truth[i];
    if (t.mixed) mixed[k] = 1;
    if (surface[k] == -2) {
      surface[k] = t.surface_id;
      first_true[k] = t.true_range_m;
    } else if (t.surface_id != surface[k] &&
               std::abs(t.true_range_m - first_true[k]) > optics_options.mixed_threshold_m) {
      mixed[k] = 1;  // repeat averaging mixed two surfaces
    }
    if (t.surface_id >= 0) off_m[k] = std::min(off_m[k], std::abs(range[k] - t.true_range_m));
  }
  scan.truth.assign(g.size(), kClean);
  for (std::size_t k = 0; k < g.size(); ++k)
    if (mixed[k]) scan.truth[k] = off_m[k] > tolerance_m ? kMixed : kUnscored;
  return scan;
}

double PrecisionRecall::precision() const {
  const auto flagged = true_positive + false_positive;
  return flagged ? static_cast<double>(true_positive) / static_cast<double>(flagged) : 1.0;
}

double PrecisionRecall::recall() const {
  const auto positives = true_positive + false_negative;
  return positives ? static_cast<double>(true_positive) / static_cast<double>(positives) : 1.0;
}

PrecisionRecall& PrecisionRecall::operator+=(const PrecisionRecall& o) {
  true_positive += o.true_positive;
  false_positive += o.false_positive;
  false_negative += o.false_negative;
  return *this;
}

PrecisionRecall score_noise(const Grid& grid, const std::vector<std::uint8_t>& truth) {
  const auto valid = grid.get<std::uint8_t>(channel::kValid);
  const auto noisy = grid.get<std::uint8_t>(channel::kNoisy);
  PrecisionRecall pr;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!valid[k] || truth[k] == kUnscored) continue;
    if (noisy[k] && truth[k]) ++pr.true_positive;
    if (noisy[k] && !truth[k]) ++pr.false_positive;
    if (!noisy[k] && truth[k]) ++pr.false_negative;
  }
  return pr;
}

}  // namespace helix::test
