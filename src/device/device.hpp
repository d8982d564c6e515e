#pragma once
/// One source interface for the virtual rig, replays and real hardware (SPEC §2.4). The engine
/// drains a Device on its own thread; nothing above this header may assume which driver it is.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "core/acquisition_params.hpp"
#include "core/rig_profile.hpp"
#include "core/sample.hpp"

namespace helix {

/// Consecutive samples as the library layer hands them over (one callback block, or the
/// remainder after stop), possibly preceded by samples the device or library lost.
struct SampleBlock {
  std::uint64_t first_index = 0;  ///< stream index of samples[0]; counts lost samples too
  std::uint64_t lost_before = 0;  ///< samples lost immediately before samples[0] (a gap)
  std::vector<Sample> samples;
};

struct DeviceStatus {
  bool open = false;
  bool running = false;
  bool finished = false;                ///< no further samples will come (time elapsed, end of file)
  double temperature_c = 0.0;
  std::uint64_t delivered_samples = 0;  ///< handed to the application so far
  std::uint64_t lost_samples = 0;       ///< lost inside the device or library (overflow)
  /// Of lost_samples, those a replayed file had lost to damage or a cut (no device lost them).
  std::uint64_t source_damaged_samples = 0;
  std::uint64_t buffered_samples = 0;   ///< waiting in the library buffer
};

class Device {
 public:
  virtual ~Device() = default;

  /// "sim:flat-board", "replay:scan.hxs", ...
  virtual std::string name() const = 0;
  virtual const RigProfile& rig() const = 0;

  /// Opens the connection (2.4.1). Throws Error::device.
  virtual void open() = 0;
  /// Applies the parameters in the order of 2.4.11. Throws Error::usage on invalid ones.
  virtual void configure(const AcquisitionParams& params) = 0;
  /// Starts continuous reading; sampling ends by itself after the sampling time, or at stop().
  virtual void start() = 0;
  /// Stops reading; what remains in the library buffer is still returned by read().
  virtual void stop() = 0;
  /// Waits up to `timeout` for the next block. False when none came; status().finished then tells
  /// whether more can come.
  virtual bool read(SampleBlock& out, std::chrono::milliseconds timeout) = 0;
  virtual DeviceStatus status() const = 0;
  /// Current sensor temperature (2.4.2).
  virtual double read_temperature_c() = 0;
  virtual void close() = 0;
};

}  // namespace helix
