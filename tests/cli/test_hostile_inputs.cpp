/// Issue 17's property: every reader, fed generated hostile inputs — RawE1 counting down or at
/// random, non-finite and huge values, deep JSON nesting, huge counts in headers, files with no
/// usable sample — ends in bounded time and memory with exit 0 or 3 (2 for a pipeline file, a
/// usage file). Each run is a child `helixscan` under an address-space limit (RLIMIT_AS; not under
/// ASan, which reserves terabytes of shadow up front) and a wall-clock limit.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "cli_run.hpp"
#include "io/hxs/hxs_writer.hpp"

namespace helix {
namespace {

constexpr std::size_t kSamples = 30000;            // 1.2 MB of samples: the case
constexpr rlim_t kAddressSpace = rlim_t{1} << 30;  // 1 GiB: the cases took 1.9 and 8.8 GB
constexpr double kWallSeconds = 60.0;

struct Outcome {
  int exit_code = -1;  ///< -1 when it did not exit by itself
  bool timed_out = false;
  int signal = 0;
  std::string err;
};

/// `helixscan args...` in a child under the limits.
Outcome run_limited(const std::vector<std::string>& args, const std::string& err_path) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (!HELIX_TEST_SANITIZED) {
      const rlimit as{kAddressSpace, kAddressSpace};
      setrlimit(RLIMIT_AS, &as);
    }
    const int null = open("/dev/null", O_WRONLY);
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(null, 1);
    dup2(err, 2);
    std::vector<std::string> all = {HELIXSCAN_BIN};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(HELIXSCAN_BIN, argv.data());
    _exit(127);
  }
  Outcome o;
  const auto deadline =
      std::chrono::steady_clock::now() +
      std::chrono::duration<double>(kWallSeconds * (HELIX_TEST_SANITIZED ? 4 : 1));
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);  // the child this test started
      waitpid(pid, &status, 0);
      o.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  o.err = test::slurp(err_path);
  return o;
}

void expect_bounded(const std::string& what, const std::vector<std::string>& args,
                    const std::string& dir, std::vector<int> allowed = {0, 3}) {
  SCOPED_TRACE(what);
  const Outcome o = run_limited(args, dir + "/err.txt");
  EXPECT_FALSE(o.timed_out) << "did not end within " << kWallSeconds << " s";
  EXPECT_EQ(o.signal, 0) << "killed by signal " << o.signal << "\n" << o.err;
  EXPECT_NE(std::find(allowed.begin(), allowed.end(), o.exit_code), allowed.end())
      << "exit " << o.exit_code << ": " << o.err;
  if (o.exit_code != 0) {
    EXPECT_EQ(o.err.find("out of memory"), std::string::npos) << o.err;
  }
}

using SampleRule = std::function<void(Sample&, std::size_t, std::mt19937&)>;

/// A valid-looking helical stream with `rule` applied to every sample.
std::vector<Sample> stream(std::size_t n, const SampleRule& rule) {
  std::mt19937 rng(17);
  std::vector<Sample> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    Sample& s = out[i];
    s.range_m = 2.0 + static_cast<double>(i % 100) * 0.01;
    s.raw_e1 = static_cast<std::uint32_t>(1 + (i / 4) % 6152);
    s.e2_deg = std::fmod(static_cast<double>(i) * 0.0005, 360.0);
    s.time_ns = static_cast<std::int64_t>(i) * 100000;
    s.amplitude = 100;
    rule(s, i, rng);
  }
  return out;
}

std::string write_recording(const std::string& path, const std::vector<Sample>& samples) {
  io::RecordingHeader h;
  h.device.name = "sim:hostile";
  io::RecordingWriter w;
  w.open(path, h);
  for (std::size_t i = 0; i < samples.size(); i += 1000)
    w.append(i, 0, std::span(samples).subspan(i, std::min<std::size_t>(1000, samples.size() - i)));
  w.close();
  return path;
}

/// The same samples as the thesis' text, written by hand (the writer refuses what is not a
/// sample): range mm, RawE1, E2 degrees, amplitude.
std::string write_text(const std::string& path, const std::vector<Sample>& samples) {
  std::ofstream out(path);
  out << "range_mm RawE1 E2_deg amplitude\n";
  out.precision(17);
  for (const Sample& s : samples)
    out << s.range_m * 1000.0 << ' ' << s.raw_e1 << ' ' << s.e2_deg << ' ' << int(s.amplitude)
        << '\n';
  return path;
}

std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

const std::vector<std::pair<std::string, SampleRule>>& hostile_rules() {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  static const std::vector<std::pair<std::string, SampleRule>> rules = {
      {"raw_e1_counts_down",
       [](Sample& s, std::size_t i, std::mt19937&) {
         s.raw_e1 = static_cast<std::uint32_t>(kSamples - i);
       }},
      {"raw_e1_counts_down_within_a_turn",
       [](Sample& s, std::size_t i, std::mt19937&) {
         s.raw_e1 = static_cast<std::uint32_t>(6152 - i % 6152);
       }},
      {"raw_e1_random",
       [](Sample& s, std::size_t, std::mt19937& r) {
         s.raw_e1 = 1 + static_cast<std::uint32_t>(r() % 6152);
       }},
      {"raw_e1_random_any",
       [](Sample& s, std::size_t, std::mt19937& r) { s.raw_e1 = static_cast<std::uint32_t>(r()); }},
      {"e2_inf_once",
       [inf](Sample& s, std::size_t i, std::mt19937&) {
         if (i == 5000) s.e2_deg = inf;
       }},
      {"e2_1e20_once",
       [](Sample& s, std::size_t i, std::mt19937&) {
         if (i == 5000) s.e2_deg = 1e20;
       }},
      {"e2_nan_everywhere", [nan](Sample& s, std::size_t, std::mt19937&) { s.e2_deg = nan; }},
      {"e2_huge_random",
       [](Sample& s, std::size_t, std::mt19937& r) {
         s.e2_deg = std::ldexp(1.0, static_cast<int>(r() % 2000) - 1000);
       }},
      {"range_non_finite",
       [inf, nan](Sample& s, std::size_t i, std::mt19937&) { s.range_m = i % 2 ? inf : nan; }},
      {"range_huge",
       [](Sample& s, std::size_t i, std::mt19937&) {
         s.range_m = i % 3 == 0 ? 1e300 : (i % 3 == 1 ? -1e300 : 1e9);
       }},
      {"all_without_range",
       [](Sample& s, std::size_t, std::mt19937&) {
         s.range_m = 0;
         s.status = sample_status::kWeakSignal;
       }},
      {"time_backwards",
       [](Sample& s, std::size_t i, std::mt19937&) {
         s.time_ns = -static_cast<std::int64_t>(i) * 1000000000000LL;
       }},
  };
  return rules;
}

TEST(HostileInputs, RecordingsEndInBoundedTimeAndMemory) {
  const std::string dir = test::test_dir();
  for (const auto& [name, rule] : hostile_rules()) {
    const std::string file = write_recording(dir + "/" + name + ".hxs", stream(kSamples, rule));
    expect_bounded("process " + name, {"process", file, "-o", dir + "/out-" + name}, dir);
    expect_bounded("convert " + name, {"convert", file, "-o", dir + "/" + name + ".ply"}, dir);
    expect_bounded("inspect " + name, {"inspect", file}, dir);
  }
}

TEST(HostileInputs, ThesisTextEndsInBoundedTimeAndMemory) {
  const std::string dir = test::test_dir();
  for (const auto& [name, rule] : hostile_rules()) {
    const std::string file = write_text(dir + "/" + name + ".txt", stream(kSamples, rule));
    expect_bounded("process " + name, {"process", file, "-o", dir + "/out-" + name}, dir);
    expect_bounded("inspect " + name, {"inspect", file}, dir);
  }
}

TEST(HostileInputs, FilesWithoutAUsableSampleAreExit3NamingTheFile) {
  const std::string dir = test::test_dir();
  const std::vector<Sample> good = stream(3000, [](Sample&, std::size_t, std::mt19937&) {});
  std::vector<std::string> files;
  files.push_back(write_recording(dir + "/zero-chunks.hxs", {}));
  {
    // Cut inside its first chunk: the header (16 bytes, its JSON, a CRC-32) and 100 bytes more.
    write_recording(dir + "/whole.hxs", good);
    const std::string bytes = test::slurp(dir + "/whole.hxs");
    std::uint32_t json_bytes = 0;
    for (int i = 3; i >= 0; --i)
      json_bytes =
          json_bytes << 8 | static_cast<unsigned char>(bytes[12 + static_cast<std::size_t>(i)]);
    files.push_back(write(dir + "/cut.hxs", bytes.substr(0, 16 + json_bytes + 4 + 100)));
  }
  files.push_back(write_recording(dir + "/all-invalid.hxs",
                                  stream(3000, [](Sample& s, std::size_t, std::mt19937&) {
                                    s.range_m = 0;
                                    s.status = sample_status::kWeakSignal;
                                  })));
  files.push_back(write(dir + "/empty.pcd",
                        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                        "WIDTH 0\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n"));
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    const test::CliRun r = test::helixscan("process " + f + " -o " + dir + "/o");
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_NE(r.err.find(f), std::string::npos) << r.err;
  }
}

TEST(HostileInputs, HugeHeaderCountsEndInBoundedTimeAndMemory) {
  const std::string dir = test::test_dir();
  const std::vector<std::pair<std::string, std::string>> files = {
      {"huge.pcd",
       "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
       "WIDTH 4000000000\nHEIGHT 4000000000\nVIEWPOINT 0 0 0 1 0 0 0\n"
       "POINTS 16000000000000000000\nDATA binary\n\x01\x02"},
      {"huge-ascii.pcd",
       "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
       "WIDTH 100000\nHEIGHT 100000\nVIEWPOINT 0 0 0 1 0 0 0\n"
       "POINTS 10000000000\nDATA ascii\n1 2 3\n"},
      {"huge.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000000\n"
       "property float x\nproperty float y\nproperty float z\nend_header\n\x01"},
      {"huge.3d", "100000 x 100000\n1 2 3\n"},
  };
  for (const auto& [name, text] : files) {
    const std::string f = write(dir + "/" + name, text);
    expect_bounded("inspect " + name, {"inspect", f}, dir);
    expect_bounded("convert " + name, {"convert", f, "-o", dir + "/" + name + ".xyz"}, dir);
  }
}

TEST(HostileInputs, DeeplyNestedJsonEveryWhereIsRefusedNamingTheDepth) {
  const std::string dir = test::test_dir();
  const std::string deep = std::string(100000, '[');
  const std::string deep_objects = [] {
    std::string s;
    for (int i = 0; i < 50000; ++i) s += "{\"a\":";
    return s;
  }();
  const std::string recording =
      write_recording(dir + "/ok.hxs", stream(3000, [](Sample&, std::size_t, std::mt19937&) {}));
  for (const std::string& text : {deep, deep_objects}) {
    const std::string f = write(dir + "/deep.json", text);
    struct Case {
      std::vector<std::string> args;
      int exit_code;
    };
    for (const Case& c : std::vector<Case>{
             {{"simulate", "--scene", f, "-o", dir + "/s.hxs"}, 3},
             {{"scenes", f}, 3},
             {{"process", recording, "--rig", f, "-o", dir + "/o"}, 3},
             {{"process", recording, "--pipeline", f, "-o", dir + "/o"}, 2},
         }) {
      SCOPED_TRACE(c.args[0] + " " + c.args[1]);
      const Outcome o = run_limited(c.args, dir + "/err.txt");
      EXPECT_EQ(o.signal, 0);
      EXPECT_EQ(o.exit_code, c.exit_code) << o.err;
      EXPECT_NE(o.err.find("deep.json"), std::string::npos) << o.err;
      EXPECT_NE(o.err.find("nested deeper than 64"), std::string::npos) << o.err;
    }
  }
}

TEST(HostileInputs, MissingInputOrADirectoryIsExit3NamingThePathAndTheOsError) {
  const std::string dir = test::test_dir();
  const std::string missing = dir + "/missing.hxs";
  for (const auto& [path, os_error] :
       {std::pair<std::string, std::string>{missing, "No such file"},
        std::pair<std::string, std::string>{dir, "Is a directory"}}) {
    for (const std::string& args :
         {"process " + path + " -o " + dir + "/o", "convert " + path + " -o " + dir + "/x.ply",
          "inspect " + path,
          "acquire --device replay:" + path + " -o " + dir + "/r.hxs --as-fast-as-possible"}) {
      SCOPED_TRACE(args);
      const test::CliRun r = test::helixscan(args);
      EXPECT_EQ(r.exit_code, 3) << r.err;
      EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(os_error), std::string::npos) << r.err;
    }
  }
}

TEST(HostileInputs, UnreadableFormatsSayEveryFormatThatIsRead) {
  const std::string dir = test::test_dir();
  const std::string junk = write(dir + "/junk.bin", std::string("\x01\x02 not a scan\n", 15));
  for (const std::string verb : {"process", "convert", "inspect"}) {
    const std::string out = verb == "inspect" ? "" : " -o " + dir + "/o.ply";
    const test::CliRun r = test::helixscan(verb + " " + junk + out);
    EXPECT_EQ(r.exit_code, 3) << verb << ": " << r.err;
    for (const char* format : {".hxs", "thesis", "PLY", "PCD", "Ouster", "SICK", "3DTK"})
      EXPECT_NE(r.err.find(format), std::string::npos) << verb << ": " << r.err;
  }
}

// Issue 17: three CRC-damaged chunks of ten (3 000 of 10 000 samples) were reported as
// lost_samples 0; the report now carries what the reader recovered, and a replay names the loss.
TEST(HostileInputs, DamageTheReaderRecoveredFromIsReportedAndNamedInAReplay) {
  const std::string dir = test::test_dir();
  const std::string path = dir + "/damaged.hxs";
  const std::vector<Sample> samples = stream(10000, [](Sample&, std::size_t, std::mt19937&) {});
  std::vector<std::size_t> begins;
  {
    io::RecordingWriter w;
    io::RecordingHeader h;
    h.device.name = "sim:hostile";
    w.open(path, h);
    for (std::size_t i = 0; i < 10; ++i) {
      begins.push_back(w.counters().bytes);
      w.append(i * 1000, 0, std::span(samples).subspan(i * 1000, 1000));
    }
    w.close();
  }
  std::string bytes = test::slurp(path);
  for (const std::size_t chunk : {std::size_t{2}, std::size_t{5}, std::size_t{7}}) bytes[begins[chunk] + 32 + 400] ^= 0x40;
  write(path, bytes);

  const test::CliRun run = test::helixscan("process " + path + " -o " + dir + "/out");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse(test::slurp(dir + "/out/report.json"));
  const nlohmann::json& rec = report.at("input").at("recovery");
  EXPECT_EQ(rec.at("intact"), false);
  EXPECT_EQ(rec.at("clean_close"), true);
  EXPECT_EQ(rec.at("damaged_regions"), 3);
  EXPECT_EQ(rec.at("samples_lost_to_damage"), 3000);
  EXPECT_EQ(report.at("input").at("lost_samples"), 0);  // the device lost none
  EXPECT_EQ(report.at("input").at("samples"), 7000);

  const test::CliRun replay = test::helixscan("acquire --device replay:" + path + " -o " + dir +
                                              "/again.hxs --as-fast-as-possible");
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_NE(replay.err.find("0 in the device's buffer, 3000 to damage in the replayed file"),
            std::string::npos)
      << replay.err;
}

}  // namespace
}  // namespace helix
