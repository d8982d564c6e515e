// The live preview: tours assembled while sampling equal the preprocessing's rows (3.3.1).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "device/drivers/catalog.hpp"
#include "acquire/engine.hpp"
#include "acquire/live_preview.hpp"
#include "core/grid.hpp"
#include "io/hxs/hxs_reader.hpp"
#include "process/preprocess/preprocess.hpp"
#include "test_engine_devices.hpp"

namespace helix::acquire {
namespace {

using drivers::DeviceRequest;
using drivers::make_device;

std::string out_path(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "helix-engine-preview";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

TEST(TourAssembler, ToursDuringAcquisitionEqualThePreprocessedRows) {
  DeviceRequest request;
  request.spec = "sim:two-objects";
  request.as_fast_as_possible = true;
  auto dev = make_device(request);
  AcquisitionParams p;
  p.sample_rate_hz = 12000;
  p.sampling_time_s = 3.0;
  AcquireOptions o;
  o.output = out_path("preview.hxs");
  o.wait_for_room = true;
  o.sync_on_close = false;
  Acquisition acq(*dev, p, o);
  std::vector<TourPreview> tours;
  std::vector<std::uint64_t> written_when_emitted;
  std::uint64_t written = 0;
  TourAssembler assembler(dev->rig(), [&](TourPreview&& t) {
    written_when_emitted.push_back(written);
    tours.push_back(std::move(t));
  });
  acq.add_listener([&](const SampleBlock& b) {
    written += b.samples.size();
    assembler.add(b);
  });
  acq.start();
  acq.wait();
  assembler.finish();

  const io::RecordingContents rec = io::read_recording(o.output);
  const process::PreprocessResult pre = process::preprocess(rec.samples, rec.header.rig);
  const Grid& g = pre.grid;
  ASSERT_EQ(tours.size(), g.rows());
  ASSERT_GT(tours.size(), 3u);  // 3 s at 460 °/s: about four tours
  // Tours arrive as they complete, not at the end.
  EXPECT_LT(written_when_emitted.front(), written / 2);
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM);
  const auto amp = g.get<float>(channel::kAmplitude);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  std::uint64_t points = 0;
  for (std::size_t row = 0; row < g.rows(); ++row) {
    const TourPreview& t = tours[row];
    EXPECT_EQ(t.tour, static_cast<int>(row));
    ASSERT_EQ(t.xyz_m.size(), 3 * t.amplitude.size());
    std::size_t k = 0;
    for (std::size_t col = 0; col < g.cols(); ++col) {
      const std::size_t cell = row * g.cols() + col;
      if (!valid[cell]) continue;
      ASSERT_LT(k, t.amplitude.size()) << "tour " << row;
      EXPECT_NEAR(t.xyz_m[3 * k], x[cell], 1e-4);
      EXPECT_NEAR(t.xyz_m[3 * k + 1], y[cell], 1e-4);
      EXPECT_NEAR(t.xyz_m[3 * k + 2], z[cell], 1e-4);
      EXPECT_NEAR(t.amplitude[k], amp[cell], 0.5);
      ++k;
    }
    EXPECT_EQ(k, t.amplitude.size()) << "tour " << row;
    points += k;
  }
  EXPECT_EQ(points, pre.points);
  EXPECT_GT(points, 1000u);
}

TEST(TourAssembler, RepeatsAverageIntoOneCellAndUnplacedSamplesAreSkipped) {
  // Table 3.3 → 3.4: three samples of RawE1 10 become one point at their mean range.
  const RigProfile rig = default_rig_profile();
  std::vector<TourPreview> tours;
  TourAssembler a(rig, [&](TourPreview&& t) { tours.push_back(std::move(t)); });
  SampleBlock b;
  auto add = [&](std::uint32_t e1, double r, std::uint16_t status = 0) {
    Sample s;
    s.raw_e1 = e1;
    s.range_m = r;
    s.e2_deg = 0.0;
    s.amplitude = 100;
    s.status = status;
    b.samples.push_back(s);
  };
  add(10, 1.0);
  add(10, 2.0);
  add(10, 3.0);
  add(11, 0.0, sample_status::kRangeFiltered);   // placed, no point
  add(12, 5.0, sample_status::kEncoderUnknown);  // not placed
  add(6152, 4.0);
  add(1, 4.0);  // the wrap: tour 0 is complete
  a.add(b);
  ASSERT_EQ(tours.size(), 1u);
  ASSERT_EQ(tours[0].amplitude.size(), 2u);
  const double q1 = 10 * 2 * std::numbers::pi / 6152;
  EXPECT_NEAR(tours[0].xyz_m[0], 2.0 * std::cos(q1), 1e-6);
  EXPECT_NEAR(tours[0].xyz_m[1], 0.0, 1e-6);
  EXPECT_NEAR(tours[0].xyz_m[2], 2.0 * std::sin(q1), 1e-6);
  EXPECT_EQ(tours[0].samples, 5u);
  a.finish();
  ASSERT_EQ(tours.size(), 2u);
  EXPECT_EQ(tours[1].tour, 1);
  EXPECT_EQ(tours[1].first_index, 6u);
  EXPECT_EQ(tours[1].amplitude.size(), 1u);
  a.finish();  // nothing more
  EXPECT_EQ(tours.size(), 2u);
}

}  // namespace
}  // namespace helix::acquire
