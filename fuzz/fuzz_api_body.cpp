// libFuzzer: a request body of the web API from hostile bytes, read the way every JSON endpoint
// reads it (web/http_util body_object): a JSON object, or the HttpError/helix::Error that becomes
// HTTP 400 — never a crash or a deep recursion.
#include <httplib.h>

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "core/error.hpp"
#include "web/http_error.hpp"
#include "web/http_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  httplib::Request req;
  req.body.assign(reinterpret_cast<const char*>(data), size);
  try {
    const nlohmann::json j = helix::web::body_object(req);
    if (!j.is_object()) __builtin_trap();
    (void)helix::web::member_object(j, "params");
  } catch (const helix::web::HttpError& e) {
    if (e.status() != 400) __builtin_trap();
  } catch (const helix::Error& e) {
    if (e.kind() != helix::ErrorKind::usage) __builtin_trap();
  }
  return 0;
}
