/// Samples/s of the as-fast-as-possible SimDevice (motors, warm-up, HSIF card, library layer,
/// buffer): with the full sensor model of a built-in scene (footprint sub-rays, mixed pixels,
/// glossy multipath, noise, warm-up, quantisation) on one core and on all cores, and with a
/// constant fake sensor (the rig alone) as the baseline in the same process. Compared with the
/// 50 000 samples/s the real sensor produces (x_real_sensor; issue 3 asks for ≥ 40 on one core).

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>
#include <string>

#include "device/sim/scene/builtin_scenes.hpp"
#include "device/sim/scene/optics.hpp"
#include "device/sim/sim_device.hpp"

namespace {

class ConstantSensor : public helix::sim::BeamSensor {
 public:
  helix::sim::BeamReturn measure_beam(const helix::sim::Beam& beam) const override {
    helix::sim::BeamReturn r;
    r.range_m = 3.0 + 1e-3 * beam.direction.y() + 1e-12 * static_cast<double>(beam.noise_key & 1);
    r.amplitude = 120;
    r.surface_id = 0;
    r.true_range_m = 3.0;
    return r;
  }
};

constexpr double kSensorRate = 50000.0;  // the AccuRange + HSIF maximum (2.3.2)

void set_rates(benchmark::State& state, std::uint64_t samples) {
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
  state.counters["x_real_sensor"] =
      benchmark::Counter(static_cast<double>(samples) / kSensorRate, benchmark::Counter::kIsRate);
}

std::uint64_t drain(const std::shared_ptr<const helix::sim::BeamSensor>& sensor,
                    const helix::AcquisitionParams& p, int threads) {
  helix::sim::SimOptions o;
  o.threads = threads;
  helix::sim::SimDevice dev(sensor, helix::default_rig_profile(), o);
  dev.open();
  dev.configure(p);
  dev.start();
  helix::SampleBlock blk;
  std::uint64_t samples = 0;
  while (dev.read(blk, std::chrono::milliseconds(0))) {
    samples += blk.samples.size();
    benchmark::DoNotOptimize(blk.samples.data());
  }
  return samples;
}

// Baseline: one 20 s scan at the sensor's maximum rate (1 M samples) with the fake sensor, so it
// measures the rig (motors, card, library, buffer) and not the scene optics.
void BM_SimDeviceFast(benchmark::State& state) {
  auto sensor = std::make_shared<ConstantSensor>();
  helix::AcquisitionParams p;
  p.sample_rate_hz = 50000;
  p.sampling_time_s = 20;
  p.callback_threshold_samples = state.range(0);
  std::uint64_t samples = 0;
  for (auto _ : state) samples += drain(sensor, p, 1);
  set_rates(state, samples);
}
BENCHMARK(BM_SimDeviceFast)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// The whole virtual rig with the full sensor model of a built-in scene: the default helix (60°
// vertical range, mirror at 90 °/min: 20 s) at 50 000 samples/s, 1 M samples over floor, walls
// and ceiling, as `helixscan simulate --scene NAME --sample-rate 50000` makes it (setting up a
// run, mostly the motors' tables, costs ≈ 4 ms of it). Argument: threads (0 = all cores).
void BM_SimFullModel(benchmark::State& state, const char* scene) {
  static std::map<std::string, std::shared_ptr<const helix::sim::Optics>> cache;
  auto& optics = cache[scene];
  if (!optics)
    optics = std::make_shared<helix::sim::Optics>(helix::sim::load_builtin_scene(scene),
                                                  helix::default_rig_profile());
  helix::AcquisitionParams p;
  p.sample_rate_hz = 50000;
  p.sampling_time_s = helix::sampling_time_for_vertical_range_s(
      p.vertical_range_deg, p.mirror_speed_deg_min, helix::default_rig_profile());
  std::uint64_t samples = 0;
  for (auto _ : state) samples += drain(optics, p, static_cast<int>(state.range(0)));
  set_rates(state, samples);
}
// One core: per CPU second, as the baseline. All cores: per wall second (UseRealTime; the CPU
// time of the main thread alone would overstate it), and one core the same way for the ratio.
BENCHMARK_CAPTURE(BM_SimFullModel, flat_board, "flat-board")->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimFullModel, two_objects, "two-objects")
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimFullModel, corridor, "corridor")->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimFullModel, flat_board, "flat-board")
    ->Arg(1)
    ->Arg(0)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimFullModel, corridor, "corridor")
    ->Arg(1)
    ->Arg(0)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The fake sensor alone, fired along the same number of beams.
void BM_FakeSensorOnly(benchmark::State& state) {
  ConstantSensor sensor;
  std::mt19937_64 rng(1);
  std::uint64_t samples = 0;
  for (auto _ : state) {
    double sum = 0;
    for (int k = 0; k < 1000000; ++k) {
      const Eigen::Vector3d d(1.0, 1e-6 * k, 0.0);
      sum += sensor.measure(Eigen::Vector3d::Zero(), d, 33.5, rng).range_m;
    }
    benchmark::DoNotOptimize(sum);
    samples += 1000000;
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FakeSensorOnly)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
