#include "web/security.hpp"

#include "web/http_util.hpp"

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


/// The media type of a Content-Type value: "application/json; charset=utf-8" → "application/json".
std::string media_type(const std::string& content_type) {
  std::string t = ascii_lower(content_type.substr(0, content_type.find(';')));
  const auto first = t.find_first_not_of(" \t");
  const auto last = t.find_last_not_of(" \t");
  return first == std::string::npos ? "" : t.substr(first, last - first + 1);
}

}  // namespace

bool is_loopback_address(const std::string& a) {
  if (a == "localhost" || a == "::1" || a == "[::1]") return true;
  if (!a.starts_with("127.")) return false;
  // 127.x.y.z with three numbers of at most three digits.
  int dots = 0;
  std::size_t digits = 0;
  for (std::size_t i = 4; i < a.size(); ++i) {
    if (a[i] == '.') {
      if (digits == 0) return false;
      ++dots;
      digits = 0;
    } else if (a[i] >= '0' && a[i] <= '9') {
      if (++digits > 3) return false;
    } else {
      return false;
    }
  }
  return dots == 2 && digits > 0;
}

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

bool admit_state_change(const httplib::Request& req, httplib::Response& res) {
  if (req.method == "GET" || req.method == "HEAD" || req.method == "OPTIONS") return true;
  auto refuse = [&](int status, const std::string& kind, const std::string& where,
                    const std::string& message) {
    res.set_header("Connection", "close");  // the body, if any, stays unread
    send_error(res, status, kind, where, message);
    return false;
  };
  const std::string host = ascii_lower(req.get_header_value("Host"));
  if (req.has_header("Origin")) {
    const std::string origin = ascii_lower(req.get_header_value("Origin"));
    if (origin != "http://" + host && origin != "https://" + host)
      return refuse(403, "forbidden", "Origin",
                    "a request from '" + req.get_header_value("Origin") +
                        "' may not change this server's state (only its own pages may)");
  }
  if (req.has_header("Sec-Fetch-Site")) {
    const std::string site = ascii_lower(req.get_header_value("Sec-Fetch-Site"));
    if (site != "same-origin" && site != "none")
      return refuse(403, "forbidden", "Sec-Fetch-Site",
                    "a " + site + " request may not change this server's state");
  }
  if (ascii_lower(req.get_header_value("Transfer-Encoding")).find("chunked") != std::string::npos)
    return refuse(411, "usage", "Transfer-Encoding",
                  "chunked request bodies are not accepted: send Content-Length (at most 1 MiB)");
  // JSON everywhere but the one request whose body is a file: the scans manager's import.
  const std::string expected =
      req.path == "/api/scans/import" ? "application/octet-stream" : "application/json";
  if ((req.method == "POST" || req.method == "PUT" || req.method == "PATCH") &&
      media_type(req.get_header_value("Content-Type")) != expected)
    return refuse(415, "usage", "Content-Type",
                  "expected Content-Type " + expected + ", got '" +
                      req.get_header_value("Content-Type") + "'");
  return true;
}

}  // namespace helix::web
