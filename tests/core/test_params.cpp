#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/params.hpp"
#include "core/params_json.hpp"

namespace helix {
namespace {

struct Opts {
  double threshold_m = 0.05;
  int stepsize = 1;
  bool enabled = true;
  std::string method = "mixed";
  static const ParamTable<Opts>& params() {
    static const ParamTable<Opts> table = [] {
      ParamTable<Opts> t("noise");
      t.real("threshold_m", "threshold", "m", &Opts::threshold_m, 0, 1, "threshold");
      t.integer("stepsize", "stepsize", "cells", &Opts::stepsize, 1, 1000, "step");
      t.boolean("enabled", "enabled", &Opts::enabled, "on");
      t.choice("method", "noise", &Opts::method, {"thesis", "mixed", "off"}, "method");
      return t;
    }();
    return table;
  }
};

TEST(Params, AppliesJsonAndRoundTrips) {
  Opts o;
  Opts::params().apply_json(o, nlohmann::json::parse(R"({"threshold_m":0.2,"stepsize":50,
      "enabled":false,"method":"thesis"})"), "config.json");
  EXPECT_DOUBLE_EQ(o.threshold_m, 0.2);
  EXPECT_EQ(o.stepsize, 50);
  EXPECT_FALSE(o.enabled);
  EXPECT_EQ(o.method, "thesis");
  Opts back;
  Opts::params().apply_json(back, Opts::params().to_json(o), "round trip");
  EXPECT_EQ(back.stepsize, 50);
  EXPECT_EQ(back.method, "thesis");
}

TEST(Params, UnknownKeyNamesTheKey) {
  Opts o;
  try {
    Opts::params().apply_json(o, nlohmann::json::parse(R"({"treshold_m":0.2})"), "cfg.json");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::usage);
    EXPECT_NE(std::string(e.what()).find("treshold_m"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cfg.json"), std::string::npos);
  }
}

TEST(Params, OutOfRangeAndWrongTypeAreErrors) {
  Opts o;
  EXPECT_THROW(Opts::params().apply_json(o, nlohmann::json::parse(R"({"threshold_m":2})"), "c"),
               Error);
  EXPECT_THROW(Opts::params().apply_json(o, nlohmann::json::parse(R"({"stepsize":1.5})"), "c"),
               Error);
  EXPECT_THROW(Opts::params().apply_json(o, nlohmann::json::parse(R"({"stepsize":"3"})"), "c"),
               Error);
  EXPECT_THROW(Opts::params().apply_json(o, nlohmann::json::parse(R"({"method":"fast"})"), "c"),
               Error);
  EXPECT_THROW(Opts::params().apply_json(o, nlohmann::json::parse(R"([1,2])"), "c"), Error);
  Opts nan_opts;
  nan_opts.threshold_m = std::nan("");
  EXPECT_THROW(Opts::params().validate(nan_opts), Error);
}

TEST(Params, IntegerGivenAsWholeFloatIsAccepted) {
  Opts o;
  Opts::params().apply_json(o, nlohmann::json::parse(R"({"stepsize":100.0})"), "c");
  EXPECT_EQ(o.stepsize, 100);
}

// Issue 17: 1e12 is a whole number but no int; it was cast to -2147483648 and reported as that.
TEST(Params, WholeFloatsBeyondTheIntegerTypeAreRefusedNotWrapped) {
  for (const char* text : {R"({"stepsize":1e12})", R"({"stepsize":-1e12})", R"({"stepsize":3e9})",
                           R"({"stepsize":1e300})"}) {
    Opts o;
    try {
      Opts::params().apply_json(o, nlohmann::json::parse(text), "c.json", ErrorKind::input);
      ADD_FAILURE() << text << " accepted as " << o.stepsize;
    } catch (const Error& e) {
      EXPECT_EQ(e.exit_code(), 3);
      EXPECT_NE(std::string(e.what()).find("'stepsize'"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find("-2147483648"), std::string::npos) << e.what();
    }
  }
}

TEST(Params, DescribeListsDefaultsAndRanges) {
  const auto d = Opts::params().describe();
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0]["key"], "threshold_m");
  EXPECT_EQ(d[0]["unit"], "m");
  EXPECT_DOUBLE_EQ(d[0]["default"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(d[0]["max"].get<double>(), 1.0);
  EXPECT_EQ(d[3]["choices"].size(), 3u);
}

TEST(Params, ErrorMessageGivesValidRange) {
  Opts o;
  o.stepsize = 0;
  try {
    Opts::params().validate(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("[1, 1000]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--stepsize"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace helix

#include "core/acquisition_params.hpp"
#include "core/rig_profile.hpp"

namespace helix {
namespace {

TEST(Params, RealTablesDescribeEveryParameterWithItsDefault) {
  // Acquisition and rig tables drive CLI help and the web form: every entry has a unit-carrying
  // key, a flag, help text and the struct's default.
  const auto acq = AcquisitionParams::params().describe();
  EXPECT_EQ(acq.size(), AcquisitionParams::params().entries().size());
  for (const auto& p : acq) {
    EXPECT_FALSE(p["flag"].get<std::string>().empty());
    EXPECT_FALSE(p["help"].get<std::string>().empty());
    EXPECT_TRUE(p.contains("default"));
  }
  EXPECT_EQ(acq[0]["key"], "sample_rate_hz");
  EXPECT_DOUBLE_EQ(acq[0]["default"].get<double>(), 10000.0);
  const auto rig = RigProfile::params().describe();
  EXPECT_EQ(rig[0]["default"], "ar4000-helical");
}

}  // namespace
}  // namespace helix
