// `helixscan acquire` as a user runs it: JSON lines and the summary, Ctrl-C, kill -9, disk full,
// exit codes (SPEC §2.4, §8).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "io/hxs/hxs_reader.hpp"

namespace {

using namespace helix;
namespace fs = std::filesystem;

fs::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) / "helix-acquire-cli" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `helixscan ARGS...` as a child process with stdout/stderr into files; returns its pid.
pid_t spawn(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(o, STDOUT_FILENO);
    dup2(e, STDERR_FILENO);
    std::vector<char*> argv;
    std::string bin = HELIXSCAN_BIN;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid, int* signal_out = nullptr) {
  int status = 0;
  waitpid(pid, &status, 0);
  if (signal_out) *signal_out = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Result {
  int exit_code;
  std::string out, err;
};

Result run(const std::vector<std::string>& args, const fs::path& dir) {
  const pid_t pid = spawn(args, dir / "out.txt", dir / "err.txt");
  const int code = wait_exit(pid);
  return {code, slurp(dir / "out.txt"), slurp(dir / "err.txt")};
}

std::vector<nlohmann::json> json_lines(const std::string& text) {
  std::vector<nlohmann::json> v;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) v.push_back(nlohmann::json::parse(line));
  return v;
}

/// Waits until `path` has at least `bytes` (the child is recording), up to 20 s.
bool wait_for_bytes(const fs::path& path, std::uintmax_t bytes) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    if (fs::file_size(path, ec) >= bytes && !ec) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

const std::vector<std::string> kRealTime50k = {"acquire",
                                               "--device",
                                               "sim:flat-board",
                                               "--sample-rate",
                                               "50000",
                                               "--buffer-size",
                                               "5000",
                                               "--callback-threshold",
                                               "1000",
                                               "--sampling-time",
                                               "60"};

TEST(AcquireCli, JsonLinesOfLiveStatsEndWithTheSummary) {
  const fs::path dir = test_dir();
  const std::string out = (dir / "scan.hxs").string();
  const Result r = run({"acquire", "--device", "sim:flat-board", "--sample-rate", "50000",
                        "--buffer-size", "5000", "--sampling-time", "1.5", "--json", "-o", out},
                       dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = json_lines(r.out);
  ASSERT_GE(lines.size(), 3u);  // live lines every 0.5 s over 1.5 s of real time, then the end
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    EXPECT_TRUE(lines[i].contains("buffer_fill"));
    EXPECT_TRUE(lines[i].contains("remaining_s"));
  }
  EXPECT_TRUE(lines[lines.size() - 2]["finished"].get<bool>());
  const nlohmann::json& s = lines.back();
  for (const char* key : {"received", "written", "dropped", "gaps", "jumps", "tours",
                          "actual_sample_rate_hz", "output"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["received"], 75000u);
  EXPECT_EQ(s["written"], 75000u);
  EXPECT_EQ(s["dropped"], 0u);
  EXPECT_EQ(s["output"], out);
  EXPECT_DOUBLE_EQ(s["actual_sample_rate_hz"].get<double>(), 50000.0);
  EXPECT_EQ(io::read_recording(out).samples.size(), 75000u);
}

TEST(AcquireCli, CtrlCStopsCleanlyWithEverythingReceivedOnDisk) {
  const fs::path dir = test_dir();
  const fs::path out = dir / "scan.hxs";
  std::vector<std::string> args = kRealTime50k;
  args.insert(args.end(), {"--json", "-o", out.string()});
  const pid_t pid = spawn(args, dir / "out.txt", dir / "err.txt");
  ASSERT_TRUE(wait_for_bytes(out, 400000));
  kill(pid, SIGINT);
  const int code = wait_exit(pid);
  const std::string err = slurp(dir / "err.txt");
  ASSERT_EQ(code, 0) << err;
  EXPECT_NE(err.find("stopping"), std::string::npos);
  const auto lines = json_lines(slurp(dir / "out.txt"));
  ASSERT_FALSE(lines.empty());
  const nlohmann::json& s = lines.back();
  EXPECT_EQ(s["stop_reason"], "stop_requested");
  EXPECT_TRUE(s["ok"].get<bool>());
  EXPECT_EQ(s["dropped"], 0u);
  EXPECT_EQ(s["written"], s["received"]);
  EXPECT_LT(s["received"].get<std::uint64_t>(), 3000000u);  // stopped long before 60 s
  const io::RecordingContents r = io::read_recording(out.string());
  EXPECT_TRUE(r.recovery.intact());
  EXPECT_EQ(r.samples.size(), s["written"].get<std::uint64_t>());
}

TEST(AcquireCli, KillDashNineLeavesEveryCompleteChunkReadable) {
  const fs::path dir = test_dir();
  const fs::path out = dir / "scan.hxs";
  std::vector<std::string> args = kRealTime50k;
  args.insert(args.end(), {"-o", out.string()});
  const pid_t pid = spawn(args, dir / "out.txt", dir / "err.txt");
  ASSERT_TRUE(wait_for_bytes(out, 400000));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGKILL);
  int sig = 0;
  wait_exit(pid, &sig);
  EXPECT_EQ(sig, SIGKILL);
  const io::RecordingContents r = io::read_recording(out.string());
  EXPECT_FALSE(r.recovery.clean_close);
  EXPECT_TRUE(r.recovery.damaged.empty());
  EXPECT_GE(r.samples.size(), 10000u);
  // Complete chunks from the start, no holes: a prefix of the stream.
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_EQ(r.runs[0].first_index, 0u);
  EXPECT_TRUE(r.gaps.empty());
  // `helixscan inspect` reads it and says it was cut short.
  const Result ins = run({"inspect", out.string()}, dir);
  EXPECT_EQ(ins.exit_code, 0) << ins.err;
  EXPECT_NE(ins.out.find("NOT cleanly"), std::string::npos) << ins.out;
  const Result js = run({"inspect", "--json", out.string()}, dir);
  ASSERT_EQ(js.exit_code, 0) << js.err;
  EXPECT_EQ(nlohmann::json::parse(js.out)["samples"].get<std::size_t>(), r.samples.size());
}

TEST(AcquireCli, FileSizeLimitIsAWriteErrorWithExitCode4AndAReadableRecording) {
  // ulimit -f (RLIMIT_FSIZE) as a full disk: the verb ignores SIGXFSZ and stops with exit 4.
  const fs::path dir = test_dir();
  const fs::path out = dir / "scan.hxs";
  const std::string cmd = "ulimit -f 2000; exec " + std::string(HELIXSCAN_BIN) +
                          " acquire --device sim:flat-board --as-fast-as-possible "
                          "--sample-rate 50000 --sampling-time 20 --json -o " +
                          out.string() + " >" + (dir / "out.txt").string() + " 2>" +
                          (dir / "err.txt").string();
  const int status = std::system(("/bin/sh -c '" + cmd + "'").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 4);
  const std::string err = slurp(dir / "err.txt");
  EXPECT_NE(err.find("File too large"), std::string::npos) << err;
  const auto lines = json_lines(slurp(dir / "out.txt"));
  ASSERT_FALSE(lines.empty());
  const nlohmann::json& s = lines.back();
  EXPECT_EQ(s["stop_reason"], "write_error");
  const io::RecordingContents r = io::read_recording(out.string());
  EXPECT_FALSE(r.recovery.clean_close);
  EXPECT_GT(r.samples.size(), 0u);
  EXPECT_EQ(r.samples.size(), s["written"].get<std::size_t>());
}

TEST(AcquireCli, BadUsageIsExitCode2) {
  const fs::path dir = test_dir();
  const std::string out = (dir / "x.hxs").string();
  Result r = run({"acquire", "--device", "serial:/dev/ttyS0", "-o", out}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--device"), std::string::npos);
  r = run({"acquire", "--device", "sim:flat-board", "-o", (dir / "x.ply").string()}, dir);
  EXPECT_EQ(r.exit_code, 2);
  r = run({"acquire", "--device", "sim:flat-board", "--buffer-size", "4000", "-o", out}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--buffer-size"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
  r = run({"acquire", "--help"}, dir);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--as-fast-as-possible"), std::string::npos);
  EXPECT_NE(r.out.find("--callback-threshold"), std::string::npos);
}

}  // namespace
