#pragma once
/// The request rules of SPEC §6 that apply before any route: the token (header, query or the
/// cookie set from it) and, without a token, a loopback Host header (no DNS rebinding).

#include <httplib.h>

#include <string>

namespace helix::web {

/// "127.0.0.1:8080" → "127.0.0.1", "[::1]:80" → "::1", "localhost" → "localhost".
std::string host_without_port(const std::string& host_header);

/// Constant-time comparison, so response timing says nothing about how much of a guess matched.
bool same_secret(const std::string& a, const std::string& b);

/// Checks one request; on refusal fills `res` (401 no token, 403 wrong token or a non-loopback
/// Host) and returns false. A valid `?token=` sets the cookie the page's own requests carry.
bool admit(const httplib::Request& req, httplib::Response& res, const std::string& token);

}  // namespace helix::web
