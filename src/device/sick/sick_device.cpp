#include "device/sick/sick_device.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace helix::sick {

namespace {

using std::chrono::milliseconds;

std::uint32_t be32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) |
         (std::uint32_t{b[at + 2]} << 8) | std::uint32_t{b[at + 3]};
}

/// CoLa-B strings: u16 length, then the characters. Reads those that fit.
std::string cola_strings(const std::vector<std::uint8_t>& b) {
  std::string out;
  std::size_t at = 0;
  while (at + 2 <= b.size()) {
    const std::size_t n = (std::size_t{b[at]} << 8) | b[at + 1];
    at += 2;
    if (n == 0 || at + n > b.size()) break;
    if (!out.empty()) out += ' ';
    out.append(reinterpret_cast<const char*>(b.data() + at), n);
    at += n;
  }
  return out;
}

std::string why_not(const Answer& a, milliseconds timeout) {
  switch (a.kind) {
    case Answer::Kind::refused: return "refused (sFA, error " + std::to_string(a.error_code) + ")";
    case Answer::Kind::unexpected: return "answered with something else: " + a.received;
    case Answer::Kind::timeout: return "no answer within " + std::to_string(timeout.count()) + " ms";
    case Answer::Kind::closed: return "the connection ended";
    case Answer::Kind::ok: break;
  }
  return "answered";
}

// SICK states steps in 1/10000°: 1/3° comes as 0.3333°.
constexpr double kStepToleranceDeg = 1e-3;

Command command(std::string method, std::string name, std::vector<std::uint8_t> args = {}) {
  return Command{std::move(method), std::move(name), std::move(args)};
}

}  // namespace

SickDevice::SickDevice(SickSpec spec) : spec_(std::move(spec)) {
  validate(spec_.rig, name());
}

SickDevice::~SickDevice() {
  close();
}

std::string SickDevice::name() const {
  return "sick:" + spec_.host + ":" + std::to_string(spec_.port);
}

void SickDevice::open() {
  if (open_) return;
  client_.connect(spec_.host, spec_.port, spec_.timeout);
  info_ = ScannerInfo();
  const auto optional = [&](const Command& c) {
    Answer a = client_.request(c, spec_.timeout);
    if (a.kind == Answer::Kind::closed)
      throw Error::device(name(), "the connection ended during " + c.method + " " + c.name);
    if (a.kind != Answer::Kind::ok) info_.refused.push_back(c.name + ": " + why_not(a, spec_.timeout));
    return a;
  };
  // Login first: some scanners answer the queries below only to an authorised client.
  const std::uint32_t pw = spec_.password_hash;
  const Answer login = optional(command(
      "sMN", "SetAccessMode",
      {static_cast<std::uint8_t>(spec_.access_level), static_cast<std::uint8_t>(pw >> 24),
       static_cast<std::uint8_t>(pw >> 16), static_cast<std::uint8_t>(pw >> 8),
       static_cast<std::uint8_t>(pw)}));
  info_.logged_in = login.kind == Answer::Kind::ok && !login.arguments.empty() && login.arguments[0] == 1;
  if (const Answer a = optional(command("sRN", "DeviceIdent")); a.kind == Answer::Kind::ok)
    info_.device_ident = cola_strings(a.arguments);
  if (const Answer a = optional(command("sRN", "FirmwareVersion")); a.kind == Answer::Kind::ok)
    info_.firmware_version = cola_strings(a.arguments);
  // u16 number of ranges, then per range: u32 step, i32 start, i32 stop (1/10000°).
  if (const Answer a = optional(command("sRN", "LMPoutputRange"));
      a.kind == Answer::Kind::ok && a.arguments.size() >= 14) {
    info_.has_output_range = true;
    info_.output_step_deg = be32(a.arguments, 2) / 1e4;
    info_.output_start_deg = static_cast<std::int32_t>(be32(a.arguments, 6)) / 1e4;
    info_.output_stop_deg = static_cast<std::int32_t>(be32(a.arguments, 10)) / 1e4;
    const double rig_step_deg = spec_.rig.azimuth_span_deg / spec_.rig.azimuth_counts_per_rev;
    if (std::abs(info_.output_step_deg - rig_step_deg) > kStepToleranceDeg)
      throw Error::device(name(), "the scanner's angular step is " +
                                      std::to_string(info_.output_step_deg) + "°, the rig profile '" +
                                      spec_.rig.name + "' has " + std::to_string(rig_step_deg) +
                                      "° (azimuth_span_deg / azimuth_counts_per_rev)");
  }
  open_ = true;
}

void SickDevice::configure(const AcquisitionParams& params) {
  if (!open_) throw Error::device(name(), "configure before open");
  join_stream();
  validate(params, spec_.rig);
  params_ = params;
  buffer_.configure(static_cast<std::uint64_t>(params.buffer_size_samples),
                    static_cast<std::uint64_t>(params.callback_threshold_samples));
  filter_ = hsif::FilterConfig();
  filter_.range_enabled = params.filter_enabled;
  filter_.min_range_m = params.min_range_m;
  filter_.max_range_m = params.max_range_m;
  // The turntable is the slow axis: it turns at the "mirror" speed of the parameters.
  turntable_deg_per_s_ = params.mirror_speed_deg_min / 60.0;
  limit_s_ = params.sampling_time_s;
  configured_ = true;
}

void SickDevice::start() {
  if (!configured_) throw Error::device(name(), "start before configure");
  join_stream();
  buffer_.configure(buffer_.capacity(), buffer_.threshold());
  {
    std::lock_guard lock(mutex_);
    failure_.clear();
    counters_ = StreamCounters();
  }
  have_previous_ = false;
  device_time_us_ = 0;
  const Answer a = client_.request(command("sEN", "LMDscandata", {1}), spec_.timeout);
  if (a.kind != Answer::Kind::ok)
    throw Error::device(name(), "the scanner did not start its scan data (sEN LMDscandata 1): " +
                                    why_not(a, spec_.timeout));
  stop_requested_ = false;
  done_ = false;
  started_ = true;
  stream_ = std::thread([this] { run_stream(); });
}

void SickDevice::fail(const std::string& why) {
  std::lock_guard lock(mutex_);
  if (failure_.empty()) failure_ = why;
}

void SickDevice::run_stream() {
  bool more = true;
  std::string why;
  // Silence is the time since the last scan telegram: answers and other events do not count.
  auto last_telegram = std::chrono::steady_clock::now();
  while (more && !stop_requested_.load()) {
    // Short reads so a stop is seen promptly.
    ReadResult r = ReadResult::timeout;
    while (!stop_requested_.load()) {
      r = client_.read_frame(milliseconds(50));
      if (r != ReadResult::timeout) break;
      if (std::chrono::steady_clock::now() - last_telegram >= spec_.timeout) break;
    }
    if (stop_requested_.load()) break;
    switch (r) {
      case ReadResult::frame: {
        const auto p = client_.payload();
        if (!is_scan_telegram(p)) {
          std::lock_guard lock(mutex_);
          ++counters_.other_frames;
          break;
        }
        if (!decode_scan_telegram(p, telegram_, why)) {
          // Its beams are counted as lost when the next telegram's counter shows the skip.
          std::lock_guard lock(mutex_);
          ++counters_.malformed;
          break;
        }
        more = take_telegram(telegram_);
        last_telegram = std::chrono::steady_clock::now();
        break;
      }
      case ReadResult::bad_checksum: {
        std::lock_guard lock(mutex_);
        ++counters_.checksum_errors;
        break;
      }
      case ReadResult::bad_start: break;
      case ReadResult::timeout:
        fail("no scan telegram for " + std::to_string(spec_.timeout.count()) + " ms");
        more = false;
        break;
      case ReadResult::closed:
        fail(client_.pending_bytes() > 0
                 ? "the connection ended inside a frame (" +
                       std::to_string(client_.pending_bytes()) + " bytes of it received)"
                 : "the connection ended");
        more = false;
        break;
      case ReadResult::too_long:
        fail("a frame longer than any scan telegram: the stream is garbled");
        more = false;
        break;
      case ReadResult::failed:
        fail("reading failed: " + client_.last_error());
        more = false;
        break;
    }
    if (!failure_.empty()) break;
  }
  // Sampling is over (time, stop or failure): stop the scanner's stream, best effort.
  if (client_.connected()) client_.send(command("sEN", "LMDscandata", {0}));
  buffer_.finish();
  done_ = true;
}

bool SickDevice::take_telegram(const ScanTelegram& t) {
  const ScanChannel* dist = t.channel("DIST1");
  if (dist == nullptr || dist->values.empty()) {
    std::lock_guard lock(mutex_);
    ++counters_.malformed;
    return true;
  }
  const RigProfile& rig = spec_.rig;
  const double counts_step_deg = rig.azimuth_span_deg / rig.azimuth_counts_per_rev;
  const std::size_t n = dist->values.size();
  // RawE1 of the first beam; the fan must fit the profile's counts 1..N as it is.
  const long first_count =
      std::lround((dist->start_angle_deg() - 90.0 - rig.azimuth_offset_deg) / counts_step_deg);
  if (std::abs(dist->step_deg() - counts_step_deg) > kStepToleranceDeg || first_count < 1 ||
      first_count + static_cast<long>(n) - 1 > rig.azimuth_counts_per_rev) {
    fail("a telegram's " + std::to_string(n) + " beams from " +
         std::to_string(dist->start_angle_deg()) + "° in steps of " +
         std::to_string(dist->step_deg()) + "° do not fit the rig profile '" + rig.name + "' (" +
         std::to_string(rig.azimuth_counts_per_rev) + " counts of " +
         std::to_string(counts_step_deg) + "° from " +
         std::to_string(rig.azimuth_offset_deg + 90.0 + counts_step_deg) + "° SICK)");
    return false;
  }
  // Telegram counter: every counter skipped is a telegram of beams lost (one gap record).
  if (have_previous_) {
    const auto step = static_cast<std::uint16_t>(t.telegram_counter - previous_counter_);
    if (step == 0) return true;  // the same telegram again
    if (step > 1) {
      buffer_.lose(std::uint64_t{step - 1u} * n);
      std::lock_guard lock(mutex_);
      counters_.lost_telegrams += step - 1u;
    }
    device_time_us_ += static_cast<std::uint32_t>(t.time_since_startup_us - previous_time_us_);
  }
  have_previous_ = true;
  previous_counter_ = t.telegram_counter;
  previous_time_us_ = t.time_since_startup_us;

  // The mirror turns 360° per scan: one beam step takes step / 360 of the scan period.
  const double scan_hz = t.scan_frequency_hz() > 0 ? t.scan_frequency_hz() : 15.0;
  const double beam_s = dist->step_deg() / 360.0 / scan_hz;
  const double t0_s = static_cast<double>(device_time_us_) * 1e-6;
  const ScanChannel* rssi = t.channel("RSSI1");
  if (rssi != nullptr && rssi->values.size() != n) rssi = nullptr;
  const auto elevation_counts = static_cast<double>(rig.elevation_counts_per_rev);
  samples_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const double time_s = t0_s + static_cast<double>(i) * beam_s;
    if (time_s >= limit_s_) break;
    Sample s;
    const double mm = dist->values[i] * static_cast<double>(dist->scale) + dist->offset;
    s.range_m = dist->values[i] == 0 ? 0.0 : mm * 1e-3;
    if (dist->values[i] == 0) s.status |= sample_status::kWeakSignal;  // 0 = no echo
    // RawE1: the beam's place in the profile's fan (SICK's 90° = straight ahead = Q1 0°).
    s.raw_e1 = static_cast<std::uint32_t>(first_count + static_cast<long>(i));
    // The turntable at the beam's time: constant speed from 0° at the first telegram.
    double table_deg = std::fmod(turntable_deg_per_s_ * time_s, 360.0);
    if (table_deg < 0) table_deg += 360.0;
    s.e2_deg = table_deg;
    s.raw_e2 = static_cast<std::uint32_t>(std::fmod(std::floor(table_deg / 360.0 * elevation_counts),
                                                    elevation_counts));
    s.time_ns = static_cast<std::int64_t>(std::llround(time_s * 1e9));
    s.temperature_c = std::numeric_limits<float>::quiet_NaN();
    if (rssi != nullptr) {
      // Amplitude 0..255: 8-bit channels as they are, 16-bit ones by their high byte.
      const double v = rssi->values[i] * static_cast<double>(rssi->scale) + rssi->offset;
      const double a = rssi->bits == 16 ? v / 256.0 : v;
      s.amplitude = static_cast<std::uint8_t>(std::clamp(std::lround(a), 0L, 255L));
    }
    hsif::apply_filters(filter_, s);
    samples_.push_back(s);
  }
  buffer_.push(samples_);
  {
    std::lock_guard lock(mutex_);
    ++counters_.telegrams;
  }
  // Over once the scan that would come next starts at or after the sampling time.
  return t0_s + 1.0 / scan_hz < limit_s_;
}

void SickDevice::join_stream() {
  if (stream_.joinable()) {
    stop_requested_ = true;
    stream_.join();
  }
}

void SickDevice::stop() {
  if (!started_) return;
  join_stream();
}

bool SickDevice::read(SampleBlock& out, std::chrono::milliseconds timeout) {
  if (!started_) return false;
  if (buffer_.wait_take(out, timeout)) return true;
  if (done_.load() && buffer_.stats().drained) {
    std::lock_guard lock(mutex_);
    if (!failure_.empty()) throw Error::device(name(), failure_);
  }
  return false;
}

DeviceStatus SickDevice::status() const {
  const hsif::BufferStats b = buffer_.stats();
  DeviceStatus s;
  s.open = open_;
  s.running = started_ && !done_.load();
  {
    std::lock_guard lock(mutex_);
    s.finished = started_ && b.drained && failure_.empty();
  }
  s.temperature_c = std::numeric_limits<double>::quiet_NaN();
  s.delivered_samples = b.delivered;
  s.lost_samples = b.lost;
  s.buffered_samples = b.buffered;
  return s;
}

double SickDevice::read_temperature_c() {
  return std::numeric_limits<double>::quiet_NaN();
}

std::unique_ptr<Device> open_sick_device(const SickSpec& spec) {
  return std::make_unique<SickDevice>(spec);
}

StreamCounters SickDevice::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

void SickDevice::close() {
  join_stream();
  client_.close();
  open_ = false;
}

}  // namespace helix::sick
