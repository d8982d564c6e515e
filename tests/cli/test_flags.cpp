/// Every numeric flag of every verb, walked from the CLI11 app main builds: empty, non-numeric,
/// non-finite, overflowing, fractional (integers) and out-of-range values are each refused with
/// exit-2 usage (a CLI::ValidationError) naming the flag and its range (issue 17).

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli/verbs.hpp"

namespace {

struct NumericFlag {
  std::string verb;
  std::string flag;
  std::string type;
};

/// The app as main builds it, with the verbs' bodies replaced: a value that is wrongly accepted
/// must not start a device, a server or a scan.
std::unique_ptr<CLI::App> make_app(helix::cli::VerbResult& result) {
  auto app = std::make_unique<CLI::App>("helixscan", "helixscan");
  app->require_subcommand(1);
  helix::cli::add_verbs(*app, result);
  for (CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; })) sub->callback([] {});
  return app;
}

bool is_text(const std::string& type) {
  return type.rfind("TEXT", 0) == 0;
}

std::vector<NumericFlag> numeric_flags() {
  helix::cli::VerbResult result;
  auto app = make_app(result);
  std::vector<NumericFlag> out;
  for (CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; })) {
    for (const CLI::Option* opt : sub->get_options([](const CLI::Option*) { return true; })) {
      // Flags (no value) and positionals.
      if (opt->get_expected_min() == 0 || opt->get_type_name().empty() || opt->get_lnames().empty())
        continue;
      if (opt == sub->get_help_ptr() || opt == sub->get_help_all_ptr()) continue;
      const std::string type = opt->get_type_name();
      if (is_text(type)) continue;
      out.push_back({sub->get_name(), "--" + opt->get_lnames().front(), type});
    }
  }
  return out;
}

/// The ParseError `VERB FLAG VALUE` raises, or "" when it raises none of a ValidationError.
std::string validation_error(const NumericFlag& f, const std::string& value) {
  helix::cli::VerbResult result;
  auto app = make_app(result);
  std::vector<std::string> args = {"helixscan", f.verb, f.flag, value};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  try {
    app->parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ValidationError& e) {
    return e.what();
  } catch (const CLI::ParseError&) {  // e.g. a required flag of the verb missing
  }
  return "";
}

TEST(Flags, EveryVerbHasNumericFlagsAndNoneUsesCli11sOwnConversion) {
  const auto flags = numeric_flags();
  ASSERT_GT(flags.size(), 40u);
  for (const auto& f : flags) {
    // CLI11's own types read "" as 0 and name no range: every number goes through
    // add_number_flag, whose type is a unit, NUMBER or INTEGER.
    EXPECT_NE(f.type, "FLOAT") << f.verb << " " << f.flag;
    EXPECT_NE(f.type, "INT") << f.verb << " " << f.flag;
    EXPECT_NE(f.type, "UINT") << f.verb << " " << f.flag;
  }
}

TEST(Flags, EveryNumericFlagRefusesBadValuesNamingItselfAndItsRange) {
  const std::regex range_re(R"(expected (an integer in )?([\[(])([^,]+), ([^\]]+)\])");
  for (const auto& f : numeric_flags()) {
    SCOPED_TRACE(f.verb + " " + f.flag);
    const std::string first = validation_error(f, "abc");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(first, m, range_re)) << first;
    const bool integer = m[1].matched;
    const bool exclusive = m[2] == "(";
    const double lo = m[3] == "-inf" ? -INFINITY : std::stod(m[3]);
    const double hi = m[4] == "inf" ? INFINITY : std::stod(m[4]);
    auto text = [&](double v) {
      if (integer) return std::to_string(static_cast<long long>(v));
      std::ostringstream out;
      out.precision(17);
      out << v;
      return out.str();
    };
    std::vector<std::string> bad = {"", " ", "abc", "nan", "inf", "-inf", "1e400", "5x", "0x10"};
    if (integer) bad.insert(bad.end(), {"1.5", "1e3", "99999999999999999999"});
    if (std::isfinite(lo)) bad.push_back(exclusive ? m[3].str() : text(lo - 1));
    if (std::isfinite(hi)) bad.push_back(hi < 1e15 ? text(hi + 1 + std::fabs(hi)) : "1e308");
    for (const auto& value : bad) {
      const std::string e = validation_error(f, value);
      EXPECT_NE(e.find(f.flag), std::string::npos) << "'" << value << "': " << e;
      EXPECT_TRUE(std::regex_search(e, range_re)) << "'" << value << "': " << e;
    }
    // The range the message states is the one that is accepted.
    const double inside = exclusive ? (std::isfinite(hi) ? hi : lo + 1)
                                    : (std::isfinite(lo) ? lo : (std::isfinite(hi) ? hi : 0.0));
    const std::string ok = text(inside);
    EXPECT_EQ(validation_error(f, ok), "") << ok;
  }
}

/// `helixscan ARGS` in-process with the verbs' bodies: the exit code, stderr captured.
std::pair<int, std::string> run_verb(std::vector<std::string> args) {
  helix::cli::VerbResult result;
  CLI::App app("helixscan", "helixscan");
  app.require_subcommand(1);
  helix::cli::add_verbs(app, result);
  args.insert(args.begin(), "helixscan");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  ::testing::internal::CaptureStderr();
  int code = -1;
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    code = result.exit_code;
  } catch (const CLI::ParseError& e) {
    code = 2;
    std::fputs(e.what(), stderr);
  }
  return {code, ::testing::internal::GetCapturedStderr()};
}

// Issue 17: a value wrong only with the others was blamed on another flag (`--vertical-range 0`
// as `--sampling-time`), and `measure temperature` checked none of its flags.
TEST(Flags, CrossFlagRulesBlameTheFlagThatDecides) {
  const std::string out = ::testing::TempDir() + "flags-blame.hxs";
  struct Case {
    std::vector<std::string> args;
    std::string blamed;
  };
  for (const Case& c : std::vector<Case>{
           {{"simulate", "--scene", "flat-board", "--vertical-range", "0", "-o", out},
            "--vertical-range"},
           {{"simulate", "--scene", "flat-board", "--mirror-speed", "0", "-o", out},
            "--mirror-speed"},
           {{"measure", "temperature", "--device", "sim:flat-board", "--min-range", "10",
             "--max-range", "5"},
            "--min-range"},
           {{"measure", "temperature", "--device", "sim:flat-board", "--window", "0"}, "--window"},
           {{"plan", "--scanner-speed", "460", "--mirror-speed", "90", "--vertical-range", "60",
             "--range", "-1"},  // 0 is "at --max-range" (the planner's default)
            "--range"},
       }) {
    const auto [code, err] = run_verb(c.args);
    EXPECT_EQ(code, 2) << c.args[0] << " " << c.blamed << ": " << err;
    EXPECT_NE(err.find(c.blamed), std::string::npos) << err;
  }
}

}  // namespace
