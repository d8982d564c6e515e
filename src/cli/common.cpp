#include "cli/common.hpp"

#include <fmt/core.h>

#include <cstdio>
#include <exception>

#include "core/error.hpp"

namespace helix::cli {

std::string help_number(double v) { return fmt::format("{:.6g}", v); }

int run_verb(const std::string& verb, const std::function<int()>& body) {
  try {
    return body();
  } catch (const Error& e) {
    fmt::print(stderr, "helixscan {}: {}\n", verb, e.what());
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "helixscan {}: out of memory\n", verb);
    return static_cast<int>(ErrorKind::device);
  } catch (const std::exception& e) {
    fmt::print(stderr, "helixscan {}: {}\n", verb, e.what());
    return static_cast<int>(ErrorKind::device);
  }
}

void print_json(const nlohmann::json& j) {
  fmt::print("{}\n", j.dump(2));
}

}  // namespace helix::cli
