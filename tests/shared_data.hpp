#pragma once
// Where files are for any test: the source folder (HELIX_SOURCE_DIR), the real-sensor scans of the
// shared folder (HELIX_SHARED_DATA_DIR, absent from a clean clone elsewhere: the test is skipped)
// and their copies under tests/data/real/.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace helix::io::testing {

/// A file of the source folder (HELIX_SOURCE_DIR), e.g. "data/demo/wall-and-board.txt".
inline std::string source_path(const std::filesystem::path& relative) {
  // A path, not `std::string(DIR) + "..." + relative`: GCC 12 raises a false -Warray-bounds on
  // that chain for some lengths of the source folder's path (a clone in /tmp/hx-final), and CI
  // builds with -Werror.
  return (std::filesystem::path(HELIX_SOURCE_DIR) / relative).string();
}

/// A file of /work/shared/data/real (HELIX_SHARED_DATA_DIR), or "" when the folder is absent.
inline std::string shared_data(const std::string& relative) {
  const std::filesystem::path p = std::filesystem::path(HELIX_SHARED_DATA_DIR) / relative;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

/// A file copied into the repository under tests/data/real/.
inline std::string repo_data(const std::string& relative) {
  return source_path(std::filesystem::path("tests/data/real") / relative);
}

}  // namespace helix::io::testing

#define HELIX_REQUIRE_SHARED(var, relative)                                                      \
  const std::string var = ::helix::io::testing::shared_data(relative);                           \
  if (var.empty())                                                                               \
  GTEST_SKIP() << "real-sensor data " << (relative) << " not found under " HELIX_SHARED_DATA_DIR \
               << " (the shared data folder is absent)"
