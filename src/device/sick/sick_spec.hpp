#pragma once
/// What `--device sick:HOST[:PORT][?OPTION=VALUE&...]` names: where the scanner is, how to log in,
/// how long to wait, and the rig profile the scanner sits in (default `sick-turntable`).

#include <chrono>
#include <cstdint>
#include <string>

#include "core/rig_profile.hpp"

namespace helix::sick {

struct SickSpec {
  std::string host;
  int port = 2112;  ///< CoLa-B's port on SICK's TiM and LMS scanners
  /// Longest wait for an answer, and for the next scan telegram while streaming.
  std::chrono::milliseconds timeout{2000};
  int access_level = 3;  ///< SetAccessMode user level: 3 = authorised client
  /// SetAccessMode password hash (the TiM7xx's authorised-client hash, as sick_scan_xd sends it).
  std::uint32_t password_hash = 0x6FD62C05;
  RigProfile rig;
};

/// Parses the argument after "sick:" (HOST[:PORT][?timeout_ms=N&level=N&password=HEX]) with the
/// rig profile already resolved. Throws Error::usage naming --device.
SickSpec parse_sick_spec(const std::string& argument, RigProfile rig);

}  // namespace helix::sick
