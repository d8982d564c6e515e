#pragma once
/// A SICK scanner for tests: a TCP server on 127.0.0.1 (an ephemeral port) built from a recorded
/// CoLa-B conversation (sick_scan_xd's .pcapng.json export, both directions). It answers each
/// request with the recorded answer of the same command (sFA where the recording has none),
/// and after `sEN LMDscandata 1` streams the recorded telegrams as fast as the client reads.
/// A script injects the faults the driver must survive: refusals, an unexpected answer, a wrong
/// checksum, a telegram left out, a frame cut short, a stall, a dropped connection.

#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace helix::sick::testing {

struct RecordedConversation {
  /// Answer payloads by "METHOD NAME" of the answer ("sRA FirmwareVersion"), first one recorded.
  std::map<std::string, std::vector<std::uint8_t>> answers;
  /// The request payloads in the order recorded.
  std::vector<std::vector<std::uint8_t>> requests;
  /// sSN LMDscandata payloads in the order recorded.
  std::vector<std::vector<std::uint8_t>> telegrams;
};

/// Reads the .pcapng.json export: every TCP segment's payload is cut into CoLa-B frames.
RecordedConversation load_conversation(const std::string& pcapng_json_path);

struct EmulatorScript {
  std::set<std::string> refuse;  ///< command names answered with sFA
  /// Command name → the payload sent instead of its answer (an answer the driver does not expect).
  std::map<std::string, std::vector<std::uint8_t>> replace_answer;
  int corrupt_checksum_at = -1;  ///< telegram index sent with a wrong checksum
  int leave_out_at = -1;         ///< telegram index not sent (its counter is missing)
  int truncate_at = -1;          ///< telegram index of which half is sent, then the connection closes
  int stall_after = -1;          ///< after this many telegrams nothing more is sent (connection kept)
  int close_after = -1;          ///< after this many telegrams the connection closes
};

class SickEmulator {
 public:
  SickEmulator(RecordedConversation conversation, EmulatorScript script = {});
  ~SickEmulator();
  SickEmulator(const SickEmulator&) = delete;
  SickEmulator& operator=(const SickEmulator&) = delete;

  int port() const { return port_; }
  /// "sick:127.0.0.1:PORT" plus any options ("?timeout_ms=300").
  std::string spec(const std::string& options = "") const;
  /// Telegrams written to the client so far (whole or cut short).
  int telegrams_sent() const { return sent_.load(); }
  /// "METHOD NAME" of every request received, in order.
  std::vector<std::string> requests() const;

 private:
  void serve();
  void converse(int fd);

  RecordedConversation conversation_;
  EmulatorScript script_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> quit_{false};
  std::atomic<int> sent_{0};
  mutable std::mutex mutex_;
  std::vector<std::string> requests_;
  std::thread thread_;
};

}  // namespace helix::sick::testing
