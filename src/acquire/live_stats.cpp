#include <nlohmann/json.hpp>

#include "acquire/engine.hpp"

namespace helix::acquire {

nlohmann::json to_json(const LiveStats& s) {
  return {{"received", s.received},
          {"written", s.written},
          {"dropped", s.dropped},
          {"gaps", s.gaps},
          {"jumps", s.jumps},
          {"tours", s.tours},
          {"buffered", s.buffered},
          {"buffer_capacity", s.buffer_capacity},
          {"actual_rate_hz", s.actual_rate_hz},
          {"buffer_fill", s.buffer_fill},
          {"temperature_c", s.temperature_c},
          {"elapsed_s", s.elapsed_s},
          {"remaining_s", s.remaining_s},
          {"running", s.running},
          {"finished", s.finished},
          {"device_lost", s.device_lost},
          {"engine_dropped", s.engine_dropped},
          {"unwritten", s.unwritten},
          {"peak_buffered", s.peak_buffered}};
}

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::completed:
      return "completed";
    case StopReason::stop_requested:
      return "stop_requested";
    case StopReason::device_stalled:
      return "device_stalled";
    case StopReason::device_error:
      return "device_error";
    case StopReason::write_error:
      return "write_error";
    case StopReason::listener_error:
      return "listener_error";
  }
  return "unknown";
}

const ParamTable<AcquireOptions>& AcquireOptions::params() {
  static const ParamTable<AcquireOptions> table = [] {
    using O = AcquireOptions;
    ParamTable<O> t("acquisition engine");
    t.real("watchdog_s", "watchdog", "s", &O::watchdog_s, 0.05, 3600,
           "the device has stopped delivering when no block came for this long (plus one "
           "callback block's time at the sample rate)");
    t.real("flush_interval_s", "flush-interval", "s", &O::flush_interval_s, 0.01, 60,
           "hand the recording to the OS at least this often: a crash loses at most this much");
    return t;
  }();
  return table;
}

}  // namespace helix::acquire
