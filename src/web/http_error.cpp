#include "web/http_error.hpp"

#include <nlohmann/json.hpp>

namespace helix::web {

int status_of(const Error& e) {
  switch (e.kind()) {
    case ErrorKind::usage:
      return 400;
    case ErrorKind::input:
      return 422;  // the request was well formed; the file it names is not
    case ErrorKind::device:
      return 500;
  }
  return 500;
}

const char* kind_name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::usage:
      return "usage";
    case ErrorKind::input:
      return "input";
    case ErrorKind::device:
      return "device";
  }
  return "device";
}

nlohmann::json error_body(int status, const std::string& kind, const std::string& where,
                          const std::string& message) {
  return {{"error", {{"status", status}, {"kind", kind}, {"where", where}, {"message", message}}}};
}

}  // namespace helix::web
