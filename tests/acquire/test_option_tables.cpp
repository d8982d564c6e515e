// The parameter tables of the measurements, the warm-up, the max-range measurement and the
// planner: defaults valid, every range enforced naming the flag, JSON read through the table.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "acquire/measure.hpp"
#include "acquire/planner.hpp"
#include "core/error.hpp"
#include "core/params_json.hpp"

namespace helix::acquire {
namespace {

template <class Options>
std::string message_of(const ParamTable<Options>& table, const Options& o) {
  try {
    table.validate(o);
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    return e.what();
  }
  return "";
}

template <class Options>
void expect_flags(const ParamTable<Options>& table, std::initializer_list<const char*> flags) {
  ASSERT_EQ(table.entries().size(), flags.size());
  std::size_t i = 0;
  for (const char* flag : flags) {
    EXPECT_EQ(table.entries()[i].spec.flag, flag);
    EXPECT_FALSE(table.entries()[i].spec.help.empty()) << flag;
    ++i;
  }
}

TEST(OptionTables, FlagsKeepTheirNames) {
  expect_flags(MeasureOptions::table(), {"window"});
  expect_flags(WarmupOptions::table(), {"tolerance", "timeout"});
  expect_flags(MaxRangeOptions::params(),
               {"neighbours", "agree-within", "agree-fraction", "min-amplitude", "filter-margin"});
  expect_flags(PlanRequest::table(), {"range", "rate-step"});
}

TEST(OptionTables, DefaultsAreValid) {
  EXPECT_EQ(message_of(MeasureOptions::table(), MeasureOptions{}), "");
  EXPECT_EQ(message_of(WarmupOptions::table(), WarmupOptions{}), "");
  EXPECT_EQ(message_of(MaxRangeOptions::params(), MaxRangeOptions{}), "");
  EXPECT_EQ(message_of(PlanRequest::table(), PlanRequest{}), "");
  // The defaults the CLI has always had.
  EXPECT_DOUBLE_EQ(MeasureOptions{}.window_s, 2.0);
  EXPECT_DOUBLE_EQ(WarmupOptions{}.timeout_s, 1800.0);
  EXPECT_EQ(MaxRangeOptions{}.neighbours, 2);
}

TEST(OptionTables, OutOfRangeValuesNameTheFlagAndTheRange) {
  MeasureOptions m;
  m.window_s = -1;
  EXPECT_NE(message_of(MeasureOptions::table(), m).find("(--window) is -1, expected (0, 3600] s"),
            std::string::npos)
      << message_of(MeasureOptions::table(), m);
  m.window_s = 3601;
  EXPECT_NE(message_of(MeasureOptions::table(), m).find("--window"), std::string::npos);

  WarmupOptions w;
  w.timeout_s = -1;
  EXPECT_NE(message_of(WarmupOptions::table(), w).find("--timeout"), std::string::npos);
  w = {};
  w.tolerance_c = 11;
  EXPECT_NE(message_of(WarmupOptions::table(), w).find("--tolerance"), std::string::npos);

  MaxRangeOptions r;
  r.neighbours = 0;
  EXPECT_NE(message_of(MaxRangeOptions::params(), r).find("(--neighbours) is 0, expected an integer in [1, 100]"),
            std::string::npos)
      << message_of(MaxRangeOptions::params(), r);
  r = {};
  r.tolerance_fraction = 1.5;
  EXPECT_NE(message_of(MaxRangeOptions::params(), r).find("--agree-fraction"), std::string::npos);

  PlanRequest p;
  p.rate_step_hz = 0;
  EXPECT_NE(message_of(PlanRequest::table(), p).find("--rate-step"), std::string::npos);
}

TEST(OptionTables, TheMeasurementsValidateThroughTheirTables) {
  // Before any device is touched: a device that is never opened is enough.
  class Unused final : public Device {
   public:
    std::string name() const override { return "unused"; }
    const RigProfile& rig() const override { return rig_; }
    void open() override { ADD_FAILURE() << "opened"; }
    void configure(const AcquisitionParams&) override {}
    void start() override {}
    void stop() override {}
    bool read(SampleBlock&, std::chrono::milliseconds) override { return false; }
    DeviceStatus status() const override { return {}; }
    double read_temperature_c() override { return 0; }
    void close() override {}

   private:
    RigProfile rig_;
  } dev;
  MeasureOptions m;
  m.window_s = -2;
  EXPECT_THROW(measure_mirror_speed(dev, m), Error);
  m.window_s = 0;  // in the table's range, but no window at all
  EXPECT_THROW(measure_mirror_speed(dev, m), Error);
  m.window_s = -2;
  EXPECT_THROW(measure_scanner_speed(dev, m), Error);
  EXPECT_THROW(measure_max_range(dev, m), Error);
  MaxRangeOptions r;
  r.neighbours = 101;
  EXPECT_THROW(measure_max_range(dev, MeasureOptions{}, r), Error);
  WarmupOptions w;
  w.timeout_s = 0;
  EXPECT_THROW(wait_until_warm(dev, w), Error);
}

TEST(OptionTables, JsonGoesThroughTheTable) {
  MaxRangeOptions r;
  MaxRangeOptions::params().apply_json(r, nlohmann::json{{"neighbours", 4}, {"tolerance_m", 0.1}},
                                       "max_range");
  EXPECT_EQ(r.neighbours, 4);
  EXPECT_DOUBLE_EQ(r.tolerance_m, 0.1);
  EXPECT_THROW(MaxRangeOptions::params().apply_json(r, nlohmann::json{{"neighbours", 0}}, "x"),
               Error);
  EXPECT_THROW(MaxRangeOptions::params().apply_json(r, nlohmann::json{{"nope", 1}}, "x"), Error);
  const nlohmann::json d = PlanRequest::table().describe();
  EXPECT_FALSE(d.empty());
}

}  // namespace
}  // namespace helix::acquire
