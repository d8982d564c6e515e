#pragma once
/// The request rules of SPEC §6 that apply before any route: the token (header, query or the
/// cookie set from it) and, without a token, a loopback Host header (no DNS rebinding); then for
/// requests that change state (any method but GET, HEAD, OPTIONS) no cross-site origin, a JSON
/// content type and no chunked body (docs/api.md "Requests").

#include <httplib.h>

#include <string>

namespace helix::web {

/// True for 127.x.y.z, ::1 and localhost.
bool is_loopback_address(const std::string& address);

/// "127.0.0.1:8080" → "127.0.0.1", "[::1]:80" → "::1", "localhost" → "localhost".
std::string host_without_port(const std::string& host_header);

/// Constant-time comparison, so response timing says nothing about how much of a guess matched.
bool same_secret(const std::string& a, const std::string& b);

/// Checks one request; on refusal fills `res` (401 no token, 403 wrong token or a non-loopback
/// Host) and returns false. A valid `?token=` sets the cookie the page's own requests carry.
bool admit(const httplib::Request& req, httplib::Response& res, const std::string& token);

/// The rules for a request that changes state, checked before its body is read: its Origin, when
/// sent, is this server's own ("http://" + Host), and Sec-Fetch-Site, when sent, is same-origin
/// or none (403 otherwise: a page elsewhere must not drive the device); POST, PUT and PATCH carry
/// Content-Type application/json (415 otherwise, which also refuses the simple text/plain and form
/// requests a page may send without a preflight); a chunked body is refused (411: the 1 MiB limit
/// is checked against Content-Length before anything is read). True when admitted.
bool admit_state_change(const httplib::Request& req, httplib::Response& res);

}  // namespace helix::web
