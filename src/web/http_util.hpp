#pragma once
/// The glue between cpp-httplib and the API: JSON handlers whose exceptions become the error
/// bodies of docs/api.md, and request-body parsing.

#include <httplib.h>

#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace helix::web {

/// A handler that returns the response's JSON (status 200 unless it sets res.status), or writes
/// the response itself and returns null.
using JsonHandler = std::function<nlohmann::json(const httplib::Request&, httplib::Response&)>;

/// Wraps `h`: HttpError, helix::Error, JSON errors and anything else become the JSON error body
/// with its status (400/403/404/409/422/500).
httplib::Server::Handler json_handler(JsonHandler h);

void send_json(httplib::Response& res, const nlohmann::json& body, int status = 200);
void send_error(httplib::Response& res, int status, const std::string& kind,
                const std::string& where, const std::string& message);

/// The body as JSON of any kind; an empty body is null. Throws HttpError 400 for malformed JSON.
nlohmann::json body_json(const httplib::Request& req);

/// The body as a JSON object; an empty body is `{}`. Throws HttpError 400 for malformed JSON or
/// a non-object.
nlohmann::json body_object(const httplib::Request& req);

/// The member `key` of `j` as an object (absent or null → `{}`); 400 for another type.
nlohmann::json member_object(const nlohmann::json& j, const std::string& key);

/// The path parameter `i` of the route's regex (1-based).
std::string path_match(const httplib::Request& req, std::size_t i);

/// `s` in ASCII lower case (header values and names compare case-insensitively).
inline std::string ascii_lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

}  // namespace helix::web
