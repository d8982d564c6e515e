#pragma once
/// `helixscan serve`: the HTTP server of the one application (SPEC §6) — the JSON API of
/// docs/api.md under /api/ and the built front end beside it.

#include <cstddef>
#include <memory>
#include <string>

#include "core/params.hpp"

namespace helix::web {

struct ServerOptions {
  std::string bind = "127.0.0.1";
  int port = 8080;
  std::string token;
  std::string data_dir = "helixscan-data";
  // Not user options (no flag): set by tests and embedders.
  std::string web_dir;  ///< built front end; empty = the one configured at build time
  std::size_t max_body_bytes = 1 << 20;
  int threads = 48;  ///< connections served at once (each event stream holds one)
  int max_event_streams = 32;

  /// bind, port, token, data_dir: the flags of `helixscan serve`, help written there.
  static const ParamTable<ServerOptions>& params();
};

/// Throws Error::usage naming --bind/--token/--port when the options break the security rules
/// (a non-loopback bind without a token, a token with whitespace, a port outside 0..65535).
void validate(const ServerOptions& options);

class Server {
 public:
  /// Validates the options and prepares the data directory; does not listen yet.
  explicit Server(ServerOptions options);
  ~Server();  ///< stop()
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Binds and starts serving on a background thread; returns the port (the chosen one for
  /// port 0). Throws Error::device when the address cannot be bound.
  int start();
  /// Blocks until POST /api/exit or stop().
  void wait();
  /// Stops any acquisition cleanly (the recording is finalised), ends the event streams, stops
  /// listening and closes the device. Idempotent.
  void stop();

  int port() const;
  const std::string& data_root() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace helix::web
