#pragma once
/// A SICK 2D scanner (TiM, LMS) live over CoLa-B/TCP as a Device (`sick:HOST[:PORT]`): every beam
/// of every `sSN LMDscandata` telegram becomes a sample — the beam's angle as the fast-axis count
/// RawE1, the turntable's angle at the beam's time as the slow axis — through the library's
/// bounded buffer. A telegram counter that skips is a gap of that many telegrams' beams; a lost
/// connection or a silent scanner ends the stream with an error after what came is handed over.

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "device/device.hpp"
#include "device/hsif/sample_buffer.hpp"
#include "device/hsif/sample_filter.hpp"
#include "device/sick/cola_client.hpp"
#include "io/sensors/sick_scan_telegram.hpp"
#include "device/sick/sick_spec.hpp"

namespace helix::sick {

/// What the scanner said about itself in open(); empty where it refused or did not know.
struct ScannerInfo {
  bool logged_in = false;
  std::string device_ident;      ///< sRA DeviceIdent: name and version
  std::string firmware_version;  ///< sRA FirmwareVersion
  bool has_output_range = false;  ///< sRA LMPoutputRange answered
  double output_step_deg = 0.0;
  double output_start_deg = 0.0;  ///< SICK's convention: 90° straight ahead
  double output_stop_deg = 0.0;
  std::vector<std::string> refused;  ///< queries answered by sFA or not at all, with why
};

/// Counters of the stream, for tests and messages.
struct StreamCounters {
  std::uint64_t telegrams = 0;         ///< scan telegrams decoded and turned into samples
  std::uint64_t lost_telegrams = 0;    ///< skipped telegram counters
  std::uint64_t checksum_errors = 0;   ///< frames dropped for a wrong checksum
  std::uint64_t malformed = 0;         ///< scan telegrams that did not decode
  std::uint64_t other_frames = 0;      ///< answers and event telegrams passed over
};

class SickDevice final : public Device {
 public:
  explicit SickDevice(SickSpec spec);
  ~SickDevice() override;
  SickDevice(const SickDevice&) = delete;
  SickDevice& operator=(const SickDevice&) = delete;

  std::string name() const override;
  const RigProfile& rig() const override { return spec_.rig; }
  /// Connects, logs in and asks what the scanner is; only the connection is required. An output
  /// range whose angular step is not the rig's (azimuth_span_deg / counts) is Error::device.
  void open() override;
  /// validate(params, rig); the scanner sets its own sample rate (beams × scan frequency), the
  /// turntable turns at --mirror-speed; the stream ends after the sampling time.
  void configure(const AcquisitionParams& params) override;
  /// `sEN LMDscandata 1`; the scanner must accept it (Error::device otherwise).
  void start() override;
  void stop() override;
  /// After a failure, once everything received is handed over, throws Error::device saying why.
  bool read(SampleBlock& out, std::chrono::milliseconds timeout) override;
  DeviceStatus status() const override;
  /// NaN: the scanner reports no temperature over these commands.
  double read_temperature_c() override;
  void close() override;

  const ScannerInfo& info() const { return info_; }
  StreamCounters counters() const;

 private:
  void run_stream();
  void fail(const std::string& why);
  /// Turns one telegram into samples; false when the sampling time is over after it.
  bool take_telegram(const ScanTelegram& t);
  void join_stream();

  SickSpec spec_;
  ColaClient client_;
  ScannerInfo info_;
  AcquisitionParams params_;
  hsif::FilterConfig filter_;
  hsif::SampleBuffer buffer_;
  bool open_ = false;
  bool configured_ = false;
  bool started_ = false;
  double turntable_deg_per_s_ = 0.0;
  double limit_s_ = 0.0;

  // Stream state: touched only by the stream thread.
  ScanTelegram telegram_;
  std::vector<Sample> samples_;
  bool have_previous_ = false;
  std::uint16_t previous_counter_ = 0;
  std::uint32_t previous_time_us_ = 0;
  std::int64_t device_time_us_ = 0;  ///< unwrapped time since the first telegram

  std::thread stream_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> done_{false};
  mutable std::mutex mutex_;  // guards failure_ and counters_
  std::string failure_;
  StreamCounters counters_;
};

/// The driver's factory: constructs (does not open) the device the spec names.
std::unique_ptr<Device> open_sick_device(const SickSpec& spec);

}  // namespace helix::sick
