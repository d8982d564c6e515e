#pragma once
// Reads a LAS file with an independent reader, loaders.gl's LASLoader under node
// (tests/las_read.mjs; web/node_modules from `npm ci`), for tests that check what helixscan wrote.
// Needs HELIX_NODE and HELIX_SOURCE_DIR defined.

#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace helix::test {

/// What loaders.gl read, as tests/las_read.mjs prints it; a failing run fails the test.
inline nlohmann::json read_las_independently(const std::string& las_path) {
  const std::string src = HELIX_SOURCE_DIR;
  const std::string cmd = std::string(HELIX_NODE) + " " + src + "/tests/las_read.mjs " + src +
                          "/web '" + las_path + "'";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[1 << 16];
    std::size_t n = 0;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    const int rc = pclose(p);
    EXPECT_EQ(rc, 0) << cmd;
  } else {
    ADD_FAILURE() << "cannot run " << cmd;
  }
  const auto j = nlohmann::json::parse(out, nullptr, /*allow_exceptions=*/false);
  EXPECT_FALSE(j.is_discarded()) << cmd << " printed: " << out.substr(0, 500);
  return j.is_discarded() ? nlohmann::json::object() : j;
}

}  // namespace helix::test
