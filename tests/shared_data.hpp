#pragma once
// Where the real-sensor scans are for any test: the shared folder (HELIX_SHARED_DATA_DIR, absent
// from a clean clone elsewhere: the test is skipped) and the copies under tests/data/real/.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace helix::io::testing {

/// A file of /work/shared/data/real (HELIX_SHARED_DATA_DIR), or "" when the folder is absent.
inline std::string shared_data(const std::string& relative) {
  const std::filesystem::path p = std::filesystem::path(HELIX_SHARED_DATA_DIR) / relative;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

/// A file copied into the repository under tests/data/real/.
inline std::string repo_data(const std::string& relative) {
  // A path, not `std::string(DIR) + "..." + relative`: GCC 12 raises a false -Warray-bounds on
  // that chain for some lengths of the source folder's path (a clone in /tmp/hx-final), and CI
  // builds with -Werror.
  return (std::filesystem::path(HELIX_SOURCE_DIR) / "tests/data/real" / relative).string();
}

}  // namespace helix::io::testing

#define HELIX_REQUIRE_SHARED(var, relative)                                                      \
  const std::string var = ::helix::io::testing::shared_data(relative);                           \
  if (var.empty())                                                                               \
  GTEST_SKIP() << "real-sensor data " << (relative) << " not found under " HELIX_SHARED_DATA_DIR \
               << " (the shared data folder is absent)"
