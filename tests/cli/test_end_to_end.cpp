/// The virtual rig end to end, as a user runs it: `helixscan simulate --truth` then the
/// preprocessing of the recording; every point whose samples all hit one flat surface must lie on
/// that surface's true plane within the noise model (the claim "ranges to a known plane agree with
/// geometry"), and `helixscan demo` must leave every output it names.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli/cli_run.hpp"
#include "core/grid.hpp"
#include "core/sample.hpp"
#include "device/sim/scene/truth.hpp"
#include "io/hxs/hxs_reader.hpp"
#include "process/preprocess.hpp"

namespace helix {
namespace {

using test::helixscan;
using test::test_dir;

struct CellTruth {
  std::int32_t surface = -2;  ///< -2 = no sample yet, -3 = samples disagree or a mixed pixel
};

/// Distances of the preprocessed points to the true plane of the surface all their samples hit.
struct PlaneResiduals {
  std::vector<double> board_mm, all_mm;
};

PlaneResiduals residuals_to_truth(const std::string& scene, const std::string& board_name,
                                  const std::string& dir) {
  const std::string hxs = dir + "/scan.hxs", truth_path = dir + "/scan.truth";
  const auto run =
      helixscan("simulate --scene " + scene + " --vertical-range 20 --sample-rate 20000 -o " + hxs +
                " --truth " + truth_path);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const io::RecordingContents rec = io::read_recording(hxs);
  const sim::TruthFile truth = sim::read_truth(truth_path);
  EXPECT_EQ(truth.samples.size(), rec.samples.size());

  const process::PreprocessResult pre = process::preprocess(rec.samples, rec.header.rig);
  const Grid& g = pre.grid;

  // The cell of each sample as 3.3.1 places it: a new tour at each RawE1 decrease, column RawE1−1.
  std::vector<CellTruth> cells(g.size());
  std::size_t row = 0;
  std::uint32_t last = 0;
  for (std::size_t i = 0; i < rec.samples.size(); ++i) {
    const Sample& s = rec.samples[i];
    if (s.status & sample_status::kEncoderUnknown) continue;
    if (last != 0 && s.raw_e1 < last) ++row;
    last = s.raw_e1;
    if (s.range_m <= 0) continue;  // no range: not in the point
    CellTruth& c = cells[row * g.cols() + (s.raw_e1 - 1)];
    const std::int32_t id = truth.samples.mixed[i] ? -3 : truth.samples.surface_id[i];
    c.surface = c.surface == -2 || c.surface == id ? id : -3;
  }

  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  PlaneResiduals r;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!valid[k] || cells[k].surface < 0) continue;
    const sim::SurfaceTruth& s = truth.surfaces.at(static_cast<std::size_t>(cells[k].surface));
    if (s.kind != "plane" || s.specular > 0) continue;
    const double d_mm = 1000.0 * (s.normal.dot(Eigen::Vector3d(x[k], y[k], z[k])) - s.offset_m);
    r.all_mm.push_back(d_mm);
    if (s.object == board_name) r.board_mm.push_back(d_mm);
  }
  return r;
}

double quantile_abs(std::vector<double> v, double q) {
  for (double& d : v) d = std::abs(d);
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double d : v) s += d;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

TEST(EndToEnd, FlatBoardPointsLieOnTheTruePlanes) {
  const PlaneResiduals r = residuals_to_truth("flat-board", "board", test_dir());
  // ±10° of elevation at 20 000 samples/s: the board (0.8 × 0.7 m at 1.5 m) is ~3000 points.
  ASSERT_GT(r.board_mm.size(), 2000u);
  ASSERT_GT(r.all_mm.size(), 50000u);
  // Cardboard at 1.5 m: range noise of 1–2 mm at its amplitude, 19-bit quantisation, and the
  // calibration residual of the range walk (3 % of 76 mm) as the only bias. Measured with seed 1:
  // mean −0.5 mm, median |d| 1.1 mm, max 6.2 mm.
  EXPECT_LT(std::abs(mean(r.board_mm)), 1.5);
  EXPECT_LT(quantile_abs(r.board_mm, 0.5), 2.0);
  EXPECT_LT(quantile_abs(r.board_mm, 1.0), 10.0);
  // The room's walls and floor at 1.5–4 m, at every incidence: noisier, never off the plane
  // (measured: median 1.5 mm, 99 % within 6.3 mm, max 12 mm).
  EXPECT_LT(quantile_abs(r.all_mm, 0.5), 3.0);
  EXPECT_LT(quantile_abs(r.all_mm, 0.99), 15.0);
  EXPECT_LT(quantile_abs(r.all_mm, 1.0), 40.0);
}

TEST(EndToEnd, DemoWritesEveryOutputItNames) {
  const std::string dir = test_dir();
  const auto run = helixscan("demo --scene cylinder --sampling-time 2 -o " + dir + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j.at("scene"), "cylinder");
  // The chapter-4 15 000 samples/s become 66 µs, 15 151.5 samples/s (2.4.6), for 2 s.
  const double actual_hz = j.at("simulate").at("actual_sample_rate_hz");
  EXPECT_NEAR(actual_hz, 1e6 / 66, 1e-6);
  const std::uint64_t received = j.at("simulate").at("received");
  EXPECT_NEAR(static_cast<double>(received), 2 * actual_hz, 1.5);
  EXPECT_EQ(j.at("simulate").at("dropped"), 0);
  EXPECT_EQ(j.at("process").at("schema"), "helixscan.report/1");
  EXPECT_EQ(j.at("process").at("input").at("samples"), received);
  EXPECT_GT(j.at("process").at("preprocess").at("points"), 10000);
  EXPECT_EQ(j.at("simulate").at("requested_sample_rate_hz"), 15000.0);
  EXPECT_EQ(j.at("simulate").at("sampling_time_s"), 2.0);
  for (const auto& [name, path] : j.at("process").at("outputs").items())
    EXPECT_GT(std::filesystem::file_size(path.get<std::string>()), 100u) << name;
  EXPECT_TRUE(std::filesystem::exists(dir + "/scan.hxs"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/scan.truth"));
}

TEST(EndToEnd, DemoNamesAnUnknownScene) {
  const auto run = helixscan("demo --scene no-such-scene -o " + test_dir());
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_NE(run.err.find("no-such-scene"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("flat-board"), std::string::npos) << run.err;  // lists what exists
}

}  // namespace
}  // namespace helix
