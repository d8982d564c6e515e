#include "web/security.hpp"

#include "web/http_util.hpp"
#include "web/server.hpp"

namespace helix::web {

namespace {

constexpr const char* kCookie = "helixscan_token";

/// The value of cookie `name` in a Cookie header, or "" when absent.
std::string cookie_value(const std::string& header, const std::string& name) {
  std::size_t pos = 0;
  while (pos < header.size()) {
    std::size_t end = header.find(';', pos);
    if (end == std::string::npos) end = header.size();
    std::string part = header.substr(pos, end - pos);
    const auto first = part.find_first_not_of(' ');
    part = first == std::string::npos ? "" : part.substr(first);
    if (part.starts_with(name + "=")) return part.substr(name.size() + 1);
    pos = end + 1;
  }
  return {};
}

}  // namespace

std::string host_without_port(const std::string& host) {
  if (host.starts_with("[")) {
    const auto close = host.find(']');
    return close == std::string::npos ? host : host.substr(1, close - 1);
  }
  const auto colon = host.find(':');
  return colon == std::string::npos ? host : host.substr(0, colon);
}

bool same_secret(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < a.size(); ++i)
    diff |= static_cast<unsigned char>(a[i] ^ (i < b.size() ? b[i] : 0));
  return diff == 0;
}

bool admit(const httplib::Request& req, httplib::Response& res, const std::string& token) {
  if (token.empty()) {
    // Loopback only: a page elsewhere must not reach this server through a rebound DNS name.
    const std::string host = host_without_port(req.get_header_value("Host"));
    if (!is_loopback_address(host)) {
      send_error(res, 403, "forbidden", "Host",
                 "requests must name a loopback host (127.0.0.1, localhost, [::1]); got '" +
                     req.get_header_value("Host") + "'");
      return false;
    }
    return true;
  }
  std::string given;
  bool from_query = false;
  const std::string auth = req.get_header_value("Authorization");
  if (auth.starts_with("Bearer ")) {
    given = auth.substr(7);
  } else if (req.has_param("token")) {
    given = req.get_param_value("token");
    from_query = true;
  } else {
    given = cookie_value(req.get_header_value("Cookie"), kCookie);
  }
  if (given.empty()) {
    res.set_header("WWW-Authenticate", "Bearer realm=\"helixscan\"");
    send_error(res, 401, "auth", "token",
               "this server needs a token: header 'Authorization: Bearer TOKEN' or ?token=TOKEN");
    return false;
  }
  if (!same_secret(given, token)) {
    send_error(res, 403, "auth", "token", "wrong token");
    return false;
  }
  // The page's scripts, styles and images cannot send a header; the cookie carries the token.
  if (from_query)
    res.set_header("Set-Cookie",
                   std::string(kCookie) + "=" + token + "; Path=/; HttpOnly; SameSite=Strict");
  return true;
}

}  // namespace helix::web
