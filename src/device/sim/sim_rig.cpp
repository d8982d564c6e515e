#include "device/sim/sim_rig.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <thread>

namespace helix::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

std::int64_t floor_count(double angle_deg, double counts_per_deg) {
  return static_cast<std::int64_t>(std::floor(angle_deg * counts_per_deg));
}
std::int64_t wrap(std::int64_t count, std::int64_t n) {
  const std::int64_t m = count % n;
  return m < 0 ? m + n : m;
}

// The motors' seeded phases come from their own stream, so the sensor's draws never shift them.
struct Phases {
  double head_start_deg, drift_rad, mirror_ripple_rad;
};
Phases draw_phases(std::int64_t seed) {
  std::seed_seq seq{static_cast<std::uint64_t>(seed), std::uint64_t{0x6d6f746f72}};  // "motor"
  std::mt19937_64 g(seq);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double a = u(g), b = u(g), c = u(g);
  return {360.0 * a, 2.0 * kPi * b, 2.0 * kPi * c};
}

// sin and cos of angles that advance almost linearly (a chunk's beam azimuths or elevations):
// from an anchor's exact sincos by the angle-sum formulas, with sin δ and cos δ of the small
// step δ from the anchor as Taylor polynomials (|δ| ≤ kMaxStep: the first omitted terms are
// below 1e-20, so this agrees with std::sin/cos to a few ulp). A step beyond kMaxStep takes
// that angle as the new anchor. The anchor is the chunk's first sample, so the values are a
// pure function of the chunk, whatever the thread count.
class SinCosFrom {
 public:
  static constexpr double kMaxStep = 0.1;
  explicit SinCosFrom(double anchor) { reset(anchor); }
  void at(double angle, double& s, double& c) {
    const double d = angle - anchor_;
    if (!(std::abs(d) <= kMaxStep)) {
      reset(angle);
      s = s0_;
      c = c0_;
      return;
    }
    const double z = d * d;
    const double cd =
        1.0 - z * (1.0 / 2 - z * (1.0 / 24 - z * (1.0 / 720 - z * (1.0 / 40320 - z / 3628800))));
    const double sd =
        d * (1.0 - z * (1.0 / 6 -
                        z * (1.0 / 120 - z * (1.0 / 5040 - z * (1.0 / 362880 - z / 39916800)))));
    s = s0_ * cd + c0_ * sd;
    c = c0_ * cd - s0_ * sd;
  }

 private:
  void reset(double anchor) {
    anchor_ = anchor;
    s0_ = std::sin(anchor);
    c0_ = std::cos(anchor);
  }
  double anchor_ = 0, s0_ = 0, c0_ = 1;
};
}  // namespace

struct SimRig::Workers {
  explicit Workers(int threads) : arena(threads) {}
  tbb::task_arena arena;
};

SimRig::SimRig(const BeamSensor& sensor, const RigProfile& rig, const AcquisitionParams& params,
               const SimOptions& options, hsif::Library& library)
    : sensor_(sensor),
      rig_(rig),
      options_(options),
      library_(library),
      card_(rig),
      warmup_{options.room_temperature_c, rig.temperature_set_point_c},
      azimuth_(RippleMotor::azimuth(rig, params.scanner_speed_deg_s,
                                    draw_phases(options.seed).head_start_deg,
                                    draw_phases(options.seed).drift_rad)),
      // The mirror starts where the beam points at −vertical_range/2 (Q2 = factor·E2 + offset),
      // so the helix sweeps from below the horizon upward through it.
      mirror_(RippleMotor::mirror(rig, params.mirror_speed_deg_min,
                                  (-0.5 * params.vertical_range_deg - rig.elevation_offset_deg) /
                                      rig.elevation_per_mirror_deg,
                                  draw_phases(options.seed).mirror_ripple_rad)),
      rng_(static_cast<std::uint64_t>(options.seed)),
      interval_s_(static_cast<double>(library.sample_interval_us()) * 1e-6),
      start_elevation_deg_(-0.5 * params.vertical_range_deg),
      azimuth_counts_per_deg_(rig.azimuth_counts_per_rev / 360.0),
      elevation_counts_per_deg_(rig.elevation_counts_per_rev / 360.0) {
  const auto sampling_us = static_cast<std::int64_t>(std::llround(params.sampling_time_s * 1e6));
  const std::int64_t interval_us = library.sample_interval_us();
  total_ = static_cast<std::uint64_t>((sampling_us + interval_us - 1) / interval_us);
  library_.reset_interface();
  library_.clear_buffer();
  card_.reset();
  if (options_.track_encoders) {
    // The library's thread has read the HSIF since the port was opened (C.2.2) while the motors
    // turned, so it has seen both index pulses: it knows where each encoder is at the first sample.
    const std::int64_t c1 = floor_count(azimuth_.angle_deg(0.0), azimuth_counts_per_deg_);
    const std::int64_t c2 = floor_count(mirror_.angle_deg(0.0), elevation_counts_per_deg_);
    const auto mask = (std::uint64_t{1} << rig.encoder_counter_bits) - 1u;
    library_.assume_positions(wrap(c1, rig.azimuth_counts_per_rev),
                              static_cast<std::uint32_t>(static_cast<std::uint64_t>(c1) & mask),
                              wrap(c1, rig.azimuth_counts_per_rev) == 0,
                              wrap(c2, rig.elevation_counts_per_rev),
                              static_cast<std::uint32_t>(static_cast<std::uint64_t>(c2) & mask),
                              wrap(c2, rig.elevation_counts_per_rev) == 0);
  }
  if (options_.keep_truth)
    truth_.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(total_, 1u << 24)));
  chunk_.reserve(card_.half_samples());
  const int threads = options_.threads > 0
                          ? options_.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (threads > 1) workers_ = std::make_unique<Workers>(threads);
  if (total_ == 0) finish();
}

SimRig::~SimRig() = default;

void SimRig::compute_ahead() {
  ahead_first_ = produced_;
  const auto n =
      static_cast<std::size_t>(std::min<std::uint64_t>(kBlockSamples, total_ - produced_));
  beams_.resize(n);
  returns_.resize(n);
  ahead_.resize(n);
  if (options_.keep_truth) ahead_truth_.resize(n);
  // The noise keys in stream order: the one sequential draw per sample.
  for (Beam& b : beams_) b.noise_key = rng_();
  const std::size_t chunks = (n + kChunkBeams - 1) / kChunkBeams;
  auto run = [this, n](std::size_t c) {
    const std::size_t first = c * kChunkBeams;
    compute_chunk(first, std::min(kChunkBeams, n - first));
  };
  if (!workers_ || chunks < 2) {
    for (std::size_t c = 0; c < chunks; ++c) run(c);
    return;
  }
  workers_->arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t c = r.begin(); c != r.end(); ++c) run(c);
                      });
  });
}

void SimRig::compute_chunk(std::size_t first, std::size_t count) {
  std::array<double, kChunkBeams> head, mirror;
  azimuth_.angles_deg(ahead_first_ + first, interval_s_, count, head.data());
  mirror_.angles_deg(ahead_first_ + first, interval_s_, count, mirror.data());
  // Once at its set point the sensor stays there (2.4.2): no exponential per sample.
  const double warm_from_s = warmup_.time_to_set_point_s() + 1.0;
  const double warm_c = warmup_.temperature_c(warm_from_s);
  const auto q1_of = [this](double head_deg) {
    return (head_deg + rig_.azimuth_offset_deg) * kDegToRad;
  };
  const auto q2_of = [this](double mirror_deg) {
    return (rig_.elevation_per_mirror_deg * mirror_deg + rig_.elevation_offset_deg) * kDegToRad;
  };
  SinCosFrom sc1(q1_of(head[0])), sc2(q2_of(mirror[0]));
  for (std::size_t i = first; i < first + count; ++i) {
    const double t = static_cast<double>(ahead_first_ + i) * interval_s_;
    const double head_deg = head[i - first];
    const double mirror_deg = mirror[i - first];
    // True continuous beam angles; the encoders below report them quantised.
    const double q1 = q1_of(head_deg), q2 = q2_of(mirror_deg);
    double s1, c1, s2, c2;
    sc1.at(q1, s1, c1);
    sc2.at(q2, s2, c2);
    Beam& beam = beams_[i];
    beam.origin_m = Eigen::Vector3d::Zero();
    beam.direction = Eigen::Vector3d(c2 * c1, s2, c2 * s1);
    beam.temperature_c = options_.powered_s + t >= warm_from_s ? warm_c : temperature_c(t);
    HsifReading& r = ahead_[i];
    r.temperature_c = beam.temperature_c;
    r.encoder1_count = floor_count(head_deg, azimuth_counts_per_deg_);
    r.encoder2_count = floor_count(mirror_deg, elevation_counts_per_deg_);
    // Index pulses one count wide: the HSIF samples the level, so a fast encoder can skip it.
    r.index1 = wrap(r.encoder1_count, rig_.azimuth_counts_per_rev) == 0;
    r.index2 = wrap(r.encoder2_count, rig_.elevation_counts_per_rev) == 0;
    if (options_.keep_truth) ahead_truth_[i] = {-1, 0.0, false, q1, q2};
  }
  sensor_.measure_beams(std::span<const Beam>(beams_.data() + first, count),
                        std::span<BeamReturn>(returns_.data() + first, count));
  for (std::size_t i = first; i < first + count; ++i) {
    const BeamReturn& ret = returns_[i];
    HsifReading& r = ahead_[i];
    r.range_m = ret.range_m;
    r.amplitude = ret.amplitude;
    r.ambient = ret.ambient;
    r.weak = ret.weak || ret.range_m <= 0.0;
    if (options_.keep_truth) {
      SampleTruth& st = ahead_truth_[i];
      st.surface_id = ret.surface_id;
      st.true_range_m = ret.true_range_m;
      st.mixed = ret.mixed;
    }
  }
}

void SimRig::produce_one() {
  if (produced_ == ahead_first_ + ahead_.size()) compute_ahead();
  const auto i = static_cast<std::size_t>(produced_ - ahead_first_);
  if (options_.keep_truth) truth_.push_back(ahead_truth_[i]);
  ++produced_;
  if (card_.sample(ahead_[i])) {
    // Half-full interrupt: the library reads half the FIFO (C.3.4).
    chunk_.clear();
    card_.read_half(chunk_);
    library_.ingest(chunk_);
  }
}

double SimRig::next_chunk_time_s() const {
  const std::uint64_t need = card_.half_samples() - std::min(card_.fill(), card_.half_samples());
  const std::uint64_t last = std::min(total_, produced_ + std::max<std::uint64_t>(need, 1));
  return (static_cast<double>(last) - 1.0) * interval_s_;
}

std::uint64_t SimRig::produce_chunk() {
  if (done_) return 0;
  const std::uint64_t before = produced_;
  do {
    produce_one();
  } while (produced_ < total_ && card_.fill() != 0);
  if (produced_ == total_) finish();
  return produced_ - before;
}

void SimRig::produce_until(double t_s) {
  while (!done_ && produced_ < total_ && static_cast<double>(produced_) * interval_s_ <= t_s)
    produce_one();
  if (!done_ && produced_ == total_) finish();
}

void SimRig::finish() {
  if (done_) return;
  chunk_.clear();
  card_.read_all(chunk_);
  library_.ingest(chunk_);
  library_.finish();
  done_ = true;
}

}  // namespace helix::sim
