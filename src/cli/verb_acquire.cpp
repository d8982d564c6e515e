/// `helixscan acquire --device sim:SCENE|replay:FILE [acquisition options] [--as-fast-as-possible]
/// [--json] -o FILE.hxs`: one sampling session through the acquisition engine (SPEC §2.4, §8).
/// A progress bar on a terminal; with --json one LiveStats line per ~0.5 s on stdout and the
/// summary as the last line. Ctrl-C stops cleanly: everything received is on disk.

#include <fmt/core.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <memory>
#include <thread>

#include "acquire/engine.hpp"
#include "cli/common.hpp"
#include "cli/progress.hpp"
#include "cli/verbs.hpp"
#include "core/error.hpp"
#include "device/drivers/catalog.hpp"
#include "io/file_util.hpp"

namespace helix::cli {

namespace {

volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void on_interrupt(int sig) {
  if (g_interrupted) {  // the second Ctrl-C: the default action, at once
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
  g_interrupted = 1;
}

/// SIGINT/SIGTERM set a flag the main thread polls (request_stop is not async-signal-safe).
/// A second Ctrl-C ends the process at once (the file still reads
/// back up to its last complete chunk).
class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupted = 0;
    struct sigaction sa {};
    sa.sa_handler = on_interrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
    // A file-size limit (ulimit -f) makes write() fail with EFBIG instead of killing the process:
    // a write error like a full disk, stopped cleanly with exit code 4.
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGXFSZ, &ignore, &old_xfsz_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    sigaction(SIGXFSZ, &old_xfsz_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
  struct sigaction old_xfsz_ {};
};

struct AcquireRequest {
  drivers::DeviceRequest device;
  AcquisitionParams params;
  acquire::AcquireOptions options;
  bool sampling_time_given = false;
  bool json = false;
};

std::uint64_t expected_samples(const AcquisitionParams& p) {
  const auto us = static_cast<std::int64_t>(std::llround(p.sampling_time_s * 1e6));
  const std::int64_t interval = sample_interval_us(p.sample_rate_hz);
  return static_cast<std::uint64_t>((us + interval - 1) / interval);
}

std::string describe(const nlohmann::json& j) {
  return fmt::format(
      "{}: {} of {} samples written from {} ({} dropped: {} in the device, {} in the engine; {} "
      "gaps), {} tours, {} RawE1 jumps, {:.2f} s; {}",
      j.at("output").get<std::string>(), j.at("written").get<std::uint64_t>(),
      j.at("received").get<std::uint64_t>(), j.at("device").get<std::string>(),
      j.at("dropped").get<std::uint64_t>(), j.at("device_lost").get<std::uint64_t>(),
      j.at("engine_dropped").get<std::uint64_t>(), j.at("gaps").get<std::uint64_t>(),
      j.at("tours").get<std::uint64_t>(), j.at("jumps").get<std::uint64_t>(),
      j.at("elapsed_s").get<double>(), j.at("stop_reason").get<std::string>());
}

int run_acquire(AcquireRequest& r) {
  if (io::lower_extension(r.options.output) != "hxs")
    throw Error::usage("-o", "output '" + r.options.output + "' must end in .hxs");
  std::unique_ptr<Device> device = drivers::make_device(r.device);
  AcquisitionParams& p = r.params;
  apply_sampling_time_rule(p, r.sampling_time_given, device->rig(), "--sampling-time");
  // As fast as possible there is no clock to keep up with: the engine waits for its consumer.
  r.options.wait_for_room = r.device.as_fast_as_possible;

  acquire::Acquisition acq(*device, p, r.options);
  InterruptGuard guard;
  acq.start();
  ProgressBar bar("acquire", expected_samples(p));
  auto last_line = std::chrono::steady_clock::now();
  bool stop_sent = false;
  while (true) {
    const acquire::LiveStats s = acq.stats();
    if (s.finished) break;
    if (g_interrupted && !stop_sent) {
      acq.request_stop();
      stop_sent = true;
      bar.finish();
      fmt::print(stderr, "helixscan acquire: stopping, writing what was received\n");
    }
    const auto now = std::chrono::steady_clock::now();
    if (r.json && now - last_line >= std::chrono::milliseconds(500)) {
      fmt::print("{}\n", to_json(s).dump());
      std::fflush(stdout);
      last_line = now;
    }
    if (!r.json && !stop_sent) bar.update(s.received);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  bar.finish();
  const nlohmann::json summary = acq.wait();
  if (r.json) {
    fmt::print("{}\n", to_json(acq.stats()).dump());
    fmt::print("{}\n", summary.dump());
  } else {
    fmt::print("{}\n", describe(summary));
  }
  std::fflush(stdout);
  if (const auto dropped = summary.at("dropped").get<std::uint64_t>(); dropped > 0) {
    // A replayed file's damage is no device's loss: named apart.
    const auto damaged = summary.at("source_damaged").get<std::uint64_t>();
    const auto device_lost = summary.at("device_lost").get<std::uint64_t>() - damaged;
    fmt::print(stderr,
               "helixscan acquire: warning: {} samples were lost ({} in the device's buffer, {} "
               "to damage in the replayed file, {} in the engine's); {} gap records in the "
               "recording mark where\n",
               dropped, device_lost, damaged, summary.at("engine_dropped").get<std::uint64_t>(),
               summary.at("gaps").get<std::uint64_t>());
  }
  if (!summary.at("ok").get<bool>())
    throw Error::device(summary.at("output").get<std::string>(),
                        summary.at("error").is_string() ? summary.at("error").get<std::string>()
                                                        : "the recording was not closed cleanly");
  return 0;
}

}  // namespace

void add_acquire_verb(CLI::App& app, VerbResult& result) {
  auto r = result.keep(std::make_shared<AcquireRequest>());
  CLI::App* cmd = app.add_subcommand(
      "acquire",
      "Record one sampling session from a device into a .hxs recording, losing nothing (every "
      "sample is written or counted as dropped, with a gap record where); Ctrl-C stops cleanly");
  std::string known_drivers;
  for (const auto& d : drivers::driver_help()) known_drivers += "; " + d;
  cmd->add_option("--device", r->device.spec, "the device: DRIVER:ARGUMENT" + known_drivers)->required();
  cmd->add_option("-o,--output", r->options.output, "the recording to write: FILE.hxs")->required();
  cmd->add_option("--rig", r->device.rig,
                  "rig profile: ar4000-helical or sick-turntable (built in) or a JSON file "
                  "(default: the driver's: sick-turntable for sick:)");
  cmd->add_flag("--as-fast-as-possible", r->device.as_fast_as_possible,
                "sim/replay: no pacing; the engine then waits for the disk instead of dropping");
  cmd->add_flag("--json", r->json,
                "JSON lines on stdout: live statistics every 0.5 s, the summary last");
  add_param_flags(*cmd, r->params, AcquisitionParams::params(), "Acquisition");
  add_param_flags(*cmd, r->options, acquire::AcquireOptions::params(), "Engine");
  add_param_flags(*cmd, r->device.sim, sim::SimOptions::params(), "Virtual rig (sim:)");
  add_param_flags(*cmd, r->device.optics, sim::OpticsOptions::params(), "Sensor optics (sim:)");
  cmd->callback([&result, r, cmd] {
    r->sampling_time_given = cmd->count("--sampling-time") > 0;
    result.exit_code = run_verb("acquire", [&] { return run_acquire(*r); });
  });
}

}  // namespace helix::cli
