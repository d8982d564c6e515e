#pragma once
// Helpers shared by the io tests: fixtures, temporary files, error expectations.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "shared_data.hpp"

namespace helix::io::testing {

inline std::string fixture_path(const std::string& name) {
  return source_path(std::filesystem::path("tests/io/fixtures") / name);
}

/// A fresh directory for one test (removed at the end), unique per process and test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ =
        std::filesystem::temp_directory_path() / ("helix-io-" + std::to_string(::getpid()) + "-" +
                                                  info->test_suite_name() + "-" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void spit(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

/// Runs f, expects a helix::Error of `kind` whose message contains every one of `parts`;
/// returns the message (empty when nothing was thrown).
inline std::string expect_error(const std::function<void()>& f, ErrorKind kind,
                                std::initializer_list<std::string> parts) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), kind) << e.what();
    for (const auto& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
          << "message '" << e.what() << "' lacks '" << p << "'";
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a helix::Error: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error thrown; expected one containing '" << *parts.begin() << "'";
  return {};
}

}  // namespace helix::io::testing
