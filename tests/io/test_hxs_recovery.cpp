#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/byte_order.hpp"
#include "io/hxs_fixture.hpp"
#include "io/hxs/hxs_reader.hpp"

namespace helix::io {
namespace {

using test::ChunkSpan;

RecordingContents read_bytes(const std::vector<char>& bytes, std::size_t size) {
  return read_recording_bytes(std::as_bytes(std::span(bytes).first(size)), "cut.hxs");
}

TEST(HxsRecovery, CutAtEveryByteReadsEveryCompleteChunkAndSaysWhatWasLost) {
  std::vector<ChunkSpan> chunks;
  std::size_t header_end = 0;
  const std::vector<char> file =
      test::write_small(test::temp_path("small.hxs"), &chunks, &header_end);
  const std::vector<Sample> all = test::make_samples(8, 7);
  ASSERT_EQ(chunks.back().end, file.size());

  for (std::size_t size = 0; size <= file.size(); ++size) {
    SCOPED_TRACE("cut at byte " + std::to_string(size));
    if (size < header_end) {
      try {
        read_bytes(file, size);
        ADD_FAILURE() << "a cut header was accepted";
      } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::input);
        EXPECT_NE(std::string(e.what()).find("cut.hxs:byte "), std::string::npos) << e.what();
      }
      continue;
    }
    const RecordingContents r = read_bytes(file, size);
    const RecoveryReport& rep = r.recovery;
    std::size_t whole = 0, samples = 0, good_end = header_end;
    const ChunkSpan* cut = nullptr;
    for (const ChunkSpan& c : chunks) {
      if (c.end <= size) {
        ++whole;
        samples += c.samples;
        good_end = c.end;
      } else if (c.begin < size) {
        cut = &c;
      }
    }
    EXPECT_EQ(rep.file_bytes, size);
    EXPECT_EQ(rep.header_bytes, header_end);
    EXPECT_EQ(rep.complete_chunks, whole);
    EXPECT_EQ(rep.good_end_offset, good_end);
    EXPECT_EQ(rep.clean_close, size == file.size());
    EXPECT_TRUE(rep.damaged.empty());
    EXPECT_EQ(rep.missing_samples, 0u);
    EXPECT_EQ(r.samples,
              std::vector<Sample>(all.begin(), all.begin() + static_cast<long>(samples)));
    EXPECT_EQ(r.gaps.size(), whole >= 2 ? 1u : 0u);
    if (cut) {
      EXPECT_EQ(rep.trailing_offset, cut->begin);
      EXPECT_EQ(rep.trailing_bytes, size - cut->begin);
      EXPECT_FALSE(rep.trailing_reason.empty());
      if (size - cut->begin >= hxs::kChunkHeaderBytes) {
        ASSERT_TRUE(rep.cut_chunk_samples.has_value());
        EXPECT_EQ(*rep.cut_chunk_samples, cut->samples);
      } else {
        EXPECT_FALSE(rep.cut_chunk_samples.has_value());
      }
    } else {
      EXPECT_EQ(rep.trailing_bytes, 0u);
      EXPECT_FALSE(rep.cut_chunk_samples.has_value());
    }
  }
}

TEST(HxsRecovery, EveryBitFlipInAChunkIsDetectedAtItsOffsetAndTheOthersAreKept) {
  std::vector<ChunkSpan> chunks;
  std::size_t header_end = 0;
  const std::vector<char> file =
      test::write_small(test::temp_path("flip.hxs"), &chunks, &header_end);
  const std::vector<Sample> all = test::make_samples(8, 7);
  const std::uint64_t chunk_lost[] = {3, 4, 5, 0};  // samples, or the gap's samples

  for (std::size_t at = header_end; at < file.size(); ++at) {
    SCOPED_TRACE("bit " + std::to_string(at % 8) + " of byte " + std::to_string(at));
    std::vector<char> bad = file;
    bad[at] = static_cast<char>(bad[at] ^ (1 << (at % 8)));
    const RecordingContents r = read_bytes(bad, bad.size());
    std::size_t k = 0;
    while (chunks[k].end <= at) ++k;
    const ChunkSpan& hit = chunks[k];
    const bool in_header = at - hit.begin < hxs::kChunkHeaderBytes;
    ASSERT_EQ(r.recovery.damaged.size(), 1u);
    const DamagedRegion& d = r.recovery.damaged[0];
    EXPECT_EQ(d.offset, hit.begin);
    EXPECT_EQ(d.bytes, hit.end - hit.begin);
    EXPECT_NE(d.reason.find(in_header ? "chunk" : "CRC-32 mismatch"), std::string::npos)
        << d.reason;
    EXPECT_EQ(r.recovery.complete_chunks, chunks.size() - 1);
    EXPECT_EQ(r.recovery.clean_close, k != 3);
    EXPECT_EQ(r.recovery.trailing_bytes, 0u);

    std::vector<Sample> want;
    for (std::size_t c = 0, next = 0; c < chunks.size(); next += chunks[c].samples, ++c)
      if (c != k)
        want.insert(want.end(), all.begin() + static_cast<long>(next),
                    all.begin() + static_cast<long>(next + chunks[c].samples));
    EXPECT_EQ(r.samples, want);
    EXPECT_EQ(r.gaps.size(), k == 1 ? 0u : 1u);

    // What was lost: a samples chunk whose header checked announces its count; a region whose
    // header did not is measured by the jump in stream index to the next chunk, which needs a
    // chunk before it to start from and one after it to end at.
    std::optional<std::uint64_t> want_lost;
    if (in_header ? (k == 1 || k == 2) : (k == 0 || k == 2)) want_lost = chunk_lost[k];
    EXPECT_EQ(d.samples_lost, want_lost);
    EXPECT_EQ(r.recovery.missing_samples, k == 0 ? 0u : chunk_lost[k]);
    if (k != 3) {
      EXPECT_FALSE(r.recovery.end_totals_match);
    }
  }
}

TEST(HxsRecovery, DamageInTheMiddleSkipsToTheNextChunk) {
  const std::string path = test::temp_path("middle.hxs");
  const std::vector<Sample> s = test::make_samples(10000, 8);
  std::vector<std::size_t> begins;
  {
    RecordingWriter w;
    w.open(path, test::make_header());
    for (std::size_t i = 0; i < 10; ++i) {
      begins.push_back(w.counters().bytes);
      w.append(i * 1000, 0, std::span(s).subspan(i * 1000, 1000));
    }
    w.close();
  }
  std::vector<char> bytes = read_file_bytes(path);
  bytes[begins[2] + 1] = 'Z';            // sync word of chunk 2
  bytes[begins[5] + 32 + 4000] ^= 0x40;  // payload of chunk 5
  const RecordingContents r = read_bytes(bytes, bytes.size());
  ASSERT_EQ(r.recovery.damaged.size(), 2u);
  EXPECT_EQ(r.recovery.damaged[0].offset, begins[2]);
  EXPECT_EQ(r.recovery.damaged[0].bytes, begins[3] - begins[2]);
  EXPECT_NE(r.recovery.damaged[0].reason.find("sync"), std::string::npos);
  EXPECT_EQ(r.recovery.damaged[0].samples_lost, std::optional<std::uint64_t>(1000));
  EXPECT_EQ(r.recovery.damaged[1].offset, begins[5]);
  EXPECT_EQ(r.recovery.damaged[1].samples_lost, std::optional<std::uint64_t>(1000));
  EXPECT_EQ(r.samples.size(), 8000u);
  EXPECT_EQ(r.recovery.missing_samples, 2000u);
  EXPECT_EQ(r.runs, (std::vector<SampleRun>{{0, 0, 2000}, {3000, 2000, 2000}, {6000, 4000, 4000}}));
  EXPECT_TRUE(r.recovery.clean_close);
  EXPECT_FALSE(r.recovery.end_totals_match);
  EXPECT_FALSE(r.recovery.intact());
}

TEST(HxsRecovery, BytesAfterTheEndChunkAreReported) {
  std::vector<char> file = test::write_small(test::temp_path("after.hxs"));
  const std::size_t end = file.size();
  file.insert(file.end(), {'j', 'u', 'n', 'k'});
  const RecordingContents r = read_bytes(file, file.size());
  EXPECT_TRUE(r.recovery.clean_close);
  ASSERT_EQ(r.recovery.damaged.size(), 1u);
  EXPECT_EQ(r.recovery.damaged[0].offset, end);
  EXPECT_EQ(r.recovery.damaged[0].bytes, 4u);
  EXPECT_EQ(r.samples.size(), 8u);
}

/// One chunk with matching CRCs, whatever its fields say.
void add_chunk(std::vector<char>& out, hxs::ChunkKind kind, std::uint32_t count,
               std::uint64_t first, const std::vector<unsigned char>& payload) {
  hxs::ChunkHeader h;
  h.kind = kind;
  h.sample_count = count;
  h.first_index = first;
  h.payload_bytes = static_cast<std::uint32_t>(payload.size());
  hxs::seal_chunk(h, payload.data());
  unsigned char head[hxs::kChunkHeaderBytes];
  hxs::encode_chunk_header(h, head);
  out.insert(out.end(), head, head + sizeof head);
  out.insert(out.end(), payload.begin(), payload.end());
}

void add_samples(std::vector<char>& out, std::uint64_t first, const std::vector<Sample>& s) {
  std::vector<unsigned char> payload(s.size() * hxs::kSampleRecordBytes);
  for (std::size_t i = 0; i < s.size(); ++i)
    hxs::encode_sample(s[i], payload.data() + i * hxs::kSampleRecordBytes);
  add_chunk(out, hxs::ChunkKind::samples, static_cast<std::uint32_t>(s.size()), first, payload);
}

std::vector<char> header_only() {
  const std::vector<unsigned char> h = hxs::encode_file_header(test::make_header());
  return {h.begin(), h.end()};
}

TEST(HxsRecovery, UnknownChunkKindIsSkippedByItsCheckedLength) {
  const std::vector<Sample> s = test::make_samples(5, 11);
  std::vector<char> file = header_only();
  add_samples(file, 0, {s.begin(), s.begin() + 3});
  const std::size_t odd = file.size();
  add_chunk(file, static_cast<hxs::ChunkKind>(9), 0, 3, std::vector<unsigned char>(24, 0x55));
  add_samples(file, 3, {s.begin() + 3, s.end()});
  const RecordingContents r = read_bytes(file, file.size());
  EXPECT_EQ(r.samples, s);
  ASSERT_EQ(r.recovery.damaged.size(), 1u);
  EXPECT_EQ(r.recovery.damaged[0].offset, odd);
  EXPECT_EQ(r.recovery.damaged[0].bytes, 32u + 24u);
  EXPECT_NE(r.recovery.damaged[0].reason.find("unknown chunk kind 9"), std::string::npos);
  EXPECT_FALSE(r.recovery.clean_close);
}

TEST(HxsRecovery, ChunkOutOfStreamOrderIsSkipped) {
  const std::vector<Sample> s = test::make_samples(6, 12);
  std::vector<char> file = header_only();
  add_samples(file, 0, {s.begin(), s.begin() + 3});
  const std::size_t back = file.size();
  add_samples(file, 1, {s.begin() + 3, s.begin() + 4});  // index 1 again
  add_samples(file, 3, {s.begin() + 3, s.end()});
  const RecordingContents r = read_bytes(file, file.size());
  EXPECT_EQ(r.samples, s);
  EXPECT_EQ(r.runs, (std::vector<SampleRun>{{0, 0, 6}}));
  ASSERT_EQ(r.recovery.damaged.size(), 1u);
  EXPECT_EQ(r.recovery.damaged[0].offset, back);
  EXPECT_NE(r.recovery.damaged[0].reason.find("out of stream order"), std::string::npos);
}

TEST(HxsRecovery, SampleCountAboveTheCapIsRejectedNotAllocated) {
  std::vector<char> file = header_only();
  const std::size_t at = file.size();
  // A checked header that announces 2^32-1 samples but carries 40 bytes.
  add_chunk(file, hxs::ChunkKind::samples, 0xFFFFFFFFu, 0, std::vector<unsigned char>(40, 1));
  const RecordingContents r = read_bytes(file, file.size());
  EXPECT_TRUE(r.samples.empty());
  ASSERT_EQ(r.recovery.damaged.size(), 1u);
  EXPECT_EQ(r.recovery.damaged[0].offset, at);
}

/// A file header around `json`, with a CRC that matches unless told otherwise.
std::vector<char> header_bytes(const std::string& json, std::uint32_t version = 1) {
  std::vector<unsigned char> b(16 + json.size() + 4);
  std::copy(hxs::kMagic.begin(), hxs::kMagic.end(), b.begin());
  le::put_u32(b.data() + 8, version);
  le::put_u32(b.data() + 12, static_cast<std::uint32_t>(json.size()));
  std::copy(json.begin(), json.end(), b.begin() + 16);
  le::put_u32(b.data() + 16 + json.size(), hxs::crc32(0, b.data(), 16 + json.size()));
  return {b.begin(), b.end()};
}

void expect_header_error(const std::vector<char>& bytes, const std::string& place,
                         const std::string& what) {
  try {
    read_bytes(bytes, bytes.size());
    ADD_FAILURE() << "accepted; expected an error at " << place;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::input);
    EXPECT_EQ(e.where(), place) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(HxsRecovery, MalformedHeadersAreInputErrorsNamingTheByte) {
  const std::vector<char> good = test::write_small(test::temp_path("hdr.hxs"));
  const std::string json = hxs::header_to_json(test::make_header()).dump();

  expect_header_error({}, "cut.hxs:byte 0", "cut short");
  expect_header_error({'P', 'K', 3, 4, 0, 0, 0, 0}, "cut.hxs:byte 0", "not a helixscan recording");
  // A text-mode copy turned CR LF into LF.
  std::vector<char> mangled = good;
  mangled.erase(mangled.begin() + 4);
  expect_header_error(mangled, "cut.hxs:byte 0", "text mode");
  expect_header_error(header_bytes(json, 2), "cut.hxs:byte 8",
                      "unsupported recording format version 2");
  std::vector<char> huge = header_bytes(json);
  le::put_u32(reinterpret_cast<unsigned char*>(huge.data()) + 12, 0xFFFFFFF0u);
  expect_header_error(huge, "cut.hxs:byte 12", "exceeds");
  std::vector<char> longer = header_bytes(json);
  le::put_u32(reinterpret_cast<unsigned char*>(longer.data()) + 12,
              static_cast<std::uint32_t>(json.size() + 100));
  expect_header_error(longer, "cut.hxs:byte " + std::to_string(longer.size()), "cut short");
  std::vector<char> flipped = good;
  flipped[40] ^= 0x01;
  const std::size_t crc_at = 16 + json.size();
  expect_header_error(flipped, "cut.hxs:byte " + std::to_string(crc_at), "CRC-32");
  const std::string broken = json.substr(0, json.size() / 2);
  try {
    const std::vector<char> b = header_bytes(broken);
    read_bytes(b, b.size());
    ADD_FAILURE() << "broken JSON accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::input);
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
    EXPECT_NE(e.where().find("cut.hxs:byte "), std::string::npos);
  }
  nlohmann::json j = nlohmann::json::parse(json);
  j.erase("acquisition");
  expect_header_error(header_bytes(j.dump()), "cut.hxs:byte 16", "acquisition");
  j = nlohmann::json::parse(json);
  j["rig_profile"]["fifo_bytes"] = "big";
  try {
    const std::vector<char> b = header_bytes(j.dump());
    read_bytes(b, b.size());
    ADD_FAILURE() << "mistyped rig accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::input);
    EXPECT_NE(std::string(e.what()).find("fifo_bytes"), std::string::npos) << e.what();
  }
}

TEST(HxsRecovery, MissingFileIsAnInputErrorNamingIt) {
  const std::string path = test::temp_path("does-not-exist.hxs");
  try {
    read_recording(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::input);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

}  // namespace
}  // namespace helix::io
