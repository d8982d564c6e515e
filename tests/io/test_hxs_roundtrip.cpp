#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "io/hxs_fixture.hpp"
#include "io/hxs/hxs_reader.hpp"
#include "io/hxs/hxs_writer.hpp"

namespace helix::io {
namespace {

using test::make_header;
using test::make_samples;
using test::temp_path;

TEST(HxsRoundTrip, SamplesGapsHeaderAndCountersComeBack) {
  const std::string path = temp_path("roundtrip.hxs");
  const std::vector<Sample> s = make_samples(2500, 1);
  RecordingWriter w;
  w.open(path, make_header());
  w.append(0, 0, std::span(s).first(1000));
  w.append(1000, 0, std::span(s).subspan(1000, 1000));
  w.append(2030, 30, std::span(s).subspan(2000, 400));  // 30 lost inside the device
  w.append_gap(2430, 70);
  w.append(2600, 100, std::span(s).subspan(2400));  // 70 + 100 lost: two gap chunks
  const WriterCounters c = w.counters();
  w.close();

  EXPECT_EQ(c.samples, 2500u);
  EXPECT_EQ(c.sample_chunks, 4u);
  EXPECT_EQ(c.gaps, 3u);
  EXPECT_EQ(c.lost_samples, 200u);
  EXPECT_EQ(w.next_index(), 2700u);
  EXPECT_EQ(std::filesystem::file_size(path), w.counters().bytes);
  EXPECT_EQ(w.counters().bytes, w.counters().bytes_flushed);

  const RecordingContents r = read_recording(path);
  EXPECT_EQ(r.samples, s);
  EXPECT_EQ(r.gaps, (std::vector<Gap>{{2000, 30}, {2430, 70}, {2500, 100}}));
  EXPECT_EQ(r.runs, (std::vector<SampleRun>{{0, 0, 2000}, {2030, 2000, 400}, {2600, 2400, 100}}));
  EXPECT_EQ(r.sample_chunks, 4u);
  EXPECT_EQ(r.gap_chunks, 3u);
  EXPECT_EQ(r.lost_samples(), 200u);
  ASSERT_TRUE(r.end.has_value());
  EXPECT_EQ(*r.end, (hxs::EndTotals{2500, 4, 3, 200, 2700}));
  EXPECT_TRUE(r.recovery.intact());
  EXPECT_EQ(r.recovery.complete_chunks, 8u);
  EXPECT_EQ(r.recovery.good_end_offset, r.recovery.file_bytes);
  EXPECT_EQ(r.recovery.missing_samples, 0u);

  const RecordingHeader h = make_header();
  EXPECT_EQ(r.header.format_version, 1u);
  EXPECT_EQ(r.header.start_time_utc, h.start_time_utc);
  EXPECT_EQ(r.header.device, h.device);
  EXPECT_EQ(to_json(r.header.rig), to_json(h.rig));
  EXPECT_EQ(to_json(r.header.acquisition), to_json(h.acquisition));
}

TEST(HxsRoundTrip, LargeBlocksSplitAtTheChunkCap) {
  const std::string path = temp_path("split.hxs");
  const std::vector<Sample> s = make_samples(150000, 2);
  RecordingWriter w;
  w.open(path, make_header());
  w.append(0, 0, s);
  EXPECT_EQ(w.counters().sample_chunks, 3u);  // 65536 + 65536 + 18928
  w.close();
  const RecordingContents r = read_recording(path);
  EXPECT_EQ(r.samples, s);
  EXPECT_EQ(r.sample_chunks, 3u);
  EXPECT_EQ(r.runs, (std::vector<SampleRun>{{0, 0, 150000}}));
  EXPECT_TRUE(r.recovery.intact());
}

TEST(HxsRoundTrip, StreamMayStartWithALossOrLate) {
  const std::string path = temp_path("late.hxs");
  const std::vector<Sample> s = make_samples(10, 3);
  RecordingWriter w;
  w.open(path, make_header());
  w.append(500, 20, s);  // the stream starts at 480; 20 lost before the first sample
  w.append(510, 0, {});  // an empty block changes nothing
  w.close();
  const RecordingContents r = read_recording(path);
  EXPECT_EQ(r.gaps, (std::vector<Gap>{{480, 20}}));
  EXPECT_EQ(r.runs, (std::vector<SampleRun>{{500, 0, 10}}));
  EXPECT_EQ(r.end->next_index, 510u);
  EXPECT_TRUE(r.recovery.intact());
}

TEST(HxsRoundTrip, EmptyRecordingIsReadable) {
  const std::string path = temp_path("empty.hxs");
  RecordingWriter w;
  w.open(path, make_header());
  w.close();
  const RecordingContents r = read_recording(path);
  EXPECT_TRUE(r.samples.empty());
  EXPECT_TRUE(r.recovery.intact());
  EXPECT_EQ(r.recovery.complete_chunks, 1u);
}

TEST(HxsRoundTrip, IndicesThatDoNotFollowOnAreUsageErrors) {
  const std::string path = temp_path("order.hxs");
  const std::vector<Sample> s = make_samples(10, 4);
  RecordingWriter w;
  w.open(path, make_header());
  EXPECT_THROW(w.append(5, 6, s), Error);  // more lost than the index allows
  w.append(0, 0, s);
  auto kind_of = [&](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      return e.kind();
    }
    return ErrorKind::device;
  };
  EXPECT_EQ(kind_of([&] { w.append(5, 0, s); }), ErrorKind::usage);    // overlap
  EXPECT_EQ(kind_of([&] { w.append(15, 0, s); }), ErrorKind::usage);   // jump without a gap
  EXPECT_EQ(kind_of([&] { w.append(15, 3, s); }), ErrorKind::usage);   // gap of the wrong size
  EXPECT_EQ(kind_of([&] { w.append_gap(11, 3); }), ErrorKind::usage);  // not where the stream is
  w.append(15, 5, s);                                                  // right: 5 lost
  w.close();
  EXPECT_EQ(read_recording(path).samples.size(), 20u);
}

TEST(HxsRoundTrip, FlushMakesTheFileReadableUpToThere) {
  const std::string path = temp_path("flush.hxs");
  const std::vector<Sample> s = make_samples(3000, 5);
  RecordingWriter w(WriterOptions{.buffer_bytes = 1u << 20, .sync_on_flush = true});
  w.open(path, make_header());
  w.append(0, 0, std::span(s).first(1000));
  EXPECT_TRUE(read_recording(path).samples.empty());  // still in the writer's buffer
  w.flush();
  RecordingContents r = read_recording(path);
  EXPECT_EQ(r.samples.size(), 1000u);
  EXPECT_FALSE(r.recovery.clean_close);
  EXPECT_EQ(r.recovery.trailing_bytes, 0u);
  EXPECT_TRUE(r.recovery.damaged.empty());
  w.append(1000, 0, std::span(s).subspan(1000));
  w.close();
  EXPECT_TRUE(read_recording(path).recovery.intact());
}

TEST(HxsRoundTrip, WriteThroughAndAnUnclosedWriterLeaveAReadableFile) {
  const std::string path = temp_path("unclosed.hxs");
  const std::vector<Sample> s = make_samples(100, 6);
  {
    RecordingWriter w(WriterOptions{.buffer_bytes = 0});
    w.open(path, make_header());
    w.append(0, 0, std::span(s).first(40));
    EXPECT_EQ(read_recording(path).samples.size(), 40u);  // on disk without a flush
    RecordingWriter moved = std::move(w);
    EXPECT_FALSE(w.is_open());
    moved.append(40, 0, std::span(s).subspan(40));
  }  // destroyed without close(): written out, but no end chunk
  const RecordingContents r = read_recording(path);
  EXPECT_EQ(r.samples, s);
  EXPECT_FALSE(r.recovery.clean_close);
  EXPECT_FALSE(r.end.has_value());
}

TEST(HxsRoundTrip, UncreatableFileIsADeviceErrorNamingIt) {
  const std::string path = temp_path("no-such-dir/x.hxs");
  RecordingWriter w;
  try {
    w.open(path, make_header());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::device);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(w.is_open());
  EXPECT_THROW(w.append(0, 0, make_samples(1, 1)), Error);
}

TEST(HxsRoundTrip, DiskFullIsADeviceErrorNeverSilent) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  RecordingWriter w;
  try {
    w.open("/dev/full", make_header());
    FAIL() << "writing to /dev/full succeeded";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::device);
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("write failed"), std::string::npos) << e.what();
  }
  // Once a write failed, every later call says so instead of dropping data.
  EXPECT_THROW(w.append(0, 0, make_samples(1, 1)), Error);
  EXPECT_THROW(w.flush(), Error);
  EXPECT_THROW(w.close(), Error);
  EXPECT_FALSE(w.is_open());
}

}  // namespace
}  // namespace helix::io
