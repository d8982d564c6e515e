#pragma once
/// The API's error: an HTTP status with the JSON body of docs/api.md "Errors".

#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace helix::web {

/// Thrown by route handlers; the router turns it (and helix::Error) into the status and body.
class HttpError : public std::runtime_error {
 public:
  HttpError(int status, std::string kind, std::string where, const std::string& message)
      : std::runtime_error(message),
        status_(status),
        kind_(std::move(kind)),
        where_(std::move(where)) {}

  int status() const noexcept { return status_; }
  const std::string& kind() const noexcept { return kind_; }
  const std::string& where() const noexcept { return where_; }

  static HttpError bad_request(std::string where, const std::string& m) {
    return {400, "usage", std::move(where), m};
  }
  static HttpError forbidden(std::string where, const std::string& m) {
    return {403, "forbidden", std::move(where), m};
  }
  static HttpError not_found(std::string where, const std::string& m) {
    return {404, "not_found", std::move(where), m};
  }
  static HttpError conflict(std::string where, const std::string& m) {
    return {409, "conflict", std::move(where), m};
  }

 private:
  int status_;
  std::string kind_;
  std::string where_;
};

/// The status of a project error: usage 400, input 422, device 500.
int status_of(const Error& e);
/// "usage", "input", "device".
const char* kind_name(ErrorKind kind);

/// `{"error": {"status", "kind", "where", "message"}}`.
nlohmann::json error_body(int status, const std::string& kind, const std::string& where,
                          const std::string& message);

}  // namespace helix::web
