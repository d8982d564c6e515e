#pragma once
/// A CoLa-B conversation with a SICK scanner over TCP (POSIX sockets): requests answered by the
/// answer of the same command (sRN → sRA, sWN → sWA, sMN → sAN, sEN → sEA), sFA for a refusal,
/// and the sSN telegrams the scanner sends on its own once an event is enabled.

#include <chrono>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/sensors/sick_cola_frame.hpp"

namespace helix::sick {

/// One command as sent: "sRN DeviceIdent", "sEN LMDscandata" with binary arguments after it.
struct Command {
  std::string method;  ///< sRN, sWN, sMN or sEN
  std::string name;    ///< DeviceIdent, SetAccessMode, ...
  std::vector<std::uint8_t> arguments;

  std::vector<std::uint8_t> payload() const;
  /// The method of its answer: sRA, sWA, sAN, sEA.
  std::string answer_method() const;
};

struct Answer {
  enum class Kind {
    ok,          ///< the answer of this command; `arguments` holds what follows its name
    refused,     ///< sFA: the scanner refused or does not know the command
    unexpected,  ///< an answer, but not to this command (or no CoLa-B answer at all)
    timeout,     ///< nothing within the timeout
    closed,      ///< the connection ended
  };
  Kind kind = Kind::timeout;
  std::uint16_t error_code = 0;        ///< sFA's error number
  std::vector<std::uint8_t> arguments;
  std::string received;                ///< the start of what came instead, for messages
};

enum class ReadResult { frame, timeout, closed, bad_checksum, bad_start, too_long, failed };

class ColaClient {
 public:
  ColaClient() = default;
  ~ColaClient();
  ColaClient(const ColaClient&) = delete;
  ColaClient& operator=(const ColaClient&) = delete;

  /// Connects within `timeout`. Throws Error::device naming host:port on failure.
  void connect(const std::string& host, int port, std::chrono::milliseconds timeout);
  bool connected() const { return fd_ >= 0; }
  void close();

  /// Sends the command and waits up to `timeout` for its answer; sSN telegrams in between are
  /// skipped. Never throws: every outcome is an Answer kind.
  Answer request(const Command& command, std::chrono::milliseconds timeout);
  /// Sends without waiting. False when the connection is gone.
  bool send(const Command& command);

  /// The next whole frame (payload() until the next call), waiting up to `timeout` for bytes.
  ReadResult read_frame(std::chrono::milliseconds timeout);
  std::span<const std::uint8_t> payload() const { return decoder_.payload(); }
  /// Bytes of an unfinished frame (a frame cut short when the connection ended).
  std::size_t pending_bytes() const { return decoder_.pending_bytes(); }
  /// errno text of the last failed read or send.
  const std::string& last_error() const { return last_error_; }

 private:
  int fd_ = -1;
  FrameDecoder decoder_;
  std::vector<std::uint8_t> read_buffer_ = std::vector<std::uint8_t>(1u << 16);
  std::string last_error_;
};

/// The printable start of a payload, for messages ("sFA\x00\x05" → "sFA 00 05").
std::string describe_payload(std::span<const std::uint8_t> payload, std::size_t max_bytes = 40);

}  // namespace helix::sick
