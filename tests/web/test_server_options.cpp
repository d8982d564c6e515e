// ServerOptions' parameter table: the flags of `helixscan serve`, their defaults and ranges.

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "web/server.hpp"

namespace helix::web {
namespace {

TEST(ServerOptions, TableHoldsTheServeFlagsWithTheirDefaults) {
  const auto& t = ServerOptions::params();
  ASSERT_EQ(t.entries().size(), 4u);
  EXPECT_EQ(t.entries()[0].spec.flag, "port");
  EXPECT_EQ(t.entries()[1].spec.flag, "bind");
  EXPECT_EQ(t.entries()[2].spec.flag, "token");
  EXPECT_EQ(t.entries()[3].spec.flag, "data");
  const ServerOptions o;
  EXPECT_EQ(o.port, 8080);
  EXPECT_EQ(o.bind, "127.0.0.1");
  EXPECT_EQ(o.data_dir, "helixscan-data");
  EXPECT_NO_THROW(validate(o));
}

TEST(ServerOptions, PortOutsideItsRangeNamesTheFlag) {
  for (int port : {-1, 65536}) {
    ServerOptions o;
    o.port = port;
    try {
      validate(o);
      ADD_FAILURE() << "port " << port << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.exit_code(), 2);
      EXPECT_NE(std::string(e.what()).find("(--port) is " + std::to_string(port) +
                                           ", expected an integer in [0, 65535]"),
                std::string::npos)
          << e.what();
    }
  }
  ServerOptions any;
  any.port = 0;  // any free port (tests)
  EXPECT_NO_THROW(validate(any));
}

}  // namespace
}  // namespace helix::web
