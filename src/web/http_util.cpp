#include "web/http_util.hpp"

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/json_read.hpp"
#include "web/http_error.hpp"

namespace helix::web {

void send_json(httplib::Response& res, const nlohmann::json& body, int status) {
  res.status = status;
  // Replacing invalid UTF-8 keeps a file name with odd bytes from turning a reply into a throw.
  res.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
                  "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& kind,
                const std::string& where, const std::string& message) {
  send_json(res, error_body(status, kind, where, message), status);
}

httplib::Server::Handler json_handler(JsonHandler h) {
  return [h = std::move(h)](const httplib::Request& req, httplib::Response& res) {
    try {
      nlohmann::json body = h(req, res);
      if (!body.is_null())
        send_json(res, body, res.status > 0 && res.status != -1 ? res.status : 200);
    } catch (const HttpError& e) {
      send_error(res, e.status(), e.kind(), e.where(), e.what());
    } catch (const Error& e) {
      send_error(res, status_of(e), kind_name(e.kind()), e.where(), e.what());
    } catch (const nlohmann::json::exception& e) {
      send_error(res, 400, "usage", "request", std::string("invalid JSON value: ") + e.what());
    } catch (const std::exception& e) {
      send_error(res, 500, "device", "server", e.what());
    }
  };
}

nlohmann::json body_object(const httplib::Request& req) {
  if (req.body.empty()) return nlohmann::json::object();
  const nlohmann::json j = parse_json(req.body, "body", "the request body is ", ErrorKind::usage);
  if (!j.is_object())
    throw HttpError::bad_request("body", "the request body must be a JSON object");
  return j;
}

nlohmann::json body_json(const httplib::Request& req) {
  if (req.body.empty()) return nullptr;
  nlohmann::json j = nlohmann::json::parse(req.body, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw HttpError::bad_request("body", "the request body is not valid JSON");
  return j;
}

nlohmann::json member_object(const nlohmann::json& j, const std::string& key) {
  auto it = j.find(key);
  if (it == j.end() || it->is_null()) return nlohmann::json::object();
  if (!it->is_object()) throw HttpError::bad_request(key, "'" + key + "' must be a JSON object");
  return *it;
}

std::string path_match(const httplib::Request& req, std::size_t i) {
  return i < req.matches.size() ? req.matches[i].str() : std::string();
}

}  // namespace helix::web
