// PCD reader: PCL's stereo table scene (BSD-3, read from HELIX_SHARED_DATA_DIR), the three DATA
// kinds on small files, helixscan's own PCD read back, and hostile input.
#include <gtest/gtest.h>
#include <lzf.h>

#include <algorithm>
#include <cstring>

#include "io/cloud/pcd_reader.hpp"
#include "io/cloud/pcd_writer.hpp"
#include "real_scan_checks.hpp"

namespace helix::io {
namespace {

using testing::expect_error;

constexpr const char* kTable = "pcl-stereo-table/table_scene_mug_stereo_textured.pcd";

TEST(RealPcd, StereoTableHeaderAndCounts) {
  HELIX_REQUIRE_SHARED(path, kTable);
  const PcdCloud c = read_pcd(path);
  EXPECT_EQ(c.header.version, "0.7");
  ASSERT_EQ(c.header.fields.size(), 4u);
  EXPECT_EQ(c.header.fields[3].name, "rgba");
  EXPECT_EQ(c.header.fields[3].type, 'U');
  EXPECT_EQ(c.header.data, PcdDataKind::binary_compressed);
  EXPECT_EQ(c.header.width, 640u);
  EXPECT_EQ(c.header.height, 480u);
  const Grid g = grid_from_pcd(c, path);
  EXPECT_EQ(g.rows(), 480u);
  EXPECT_EQ(g.cols(), 640u);
  EXPECT_FALSE(g.is_helix());
  EXPECT_EQ(testing::valid_count(g), 209280u);  // PROVENANCE: 209280 finite points
  const auto x = g.get<double>(channel::kXM), r = g.get<double>(channel::kRangeM);
  const auto amplitude = g.get<float>(channel::kAmplitude);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  double x_min = 1e9, x_max = 0, r_min = 1e9, r_max = 0;
  float a_min = 255, a_max = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!valid[k]) {
      EXPECT_EQ(r[k], 0.0);
      continue;
    }
    x_min = std::min(x_min, x[k]), x_max = std::max(x_max, x[k]);
    r_min = std::min(r_min, r[k]), r_max = std::max(r_max, r[k]);
    a_min = std::min(a_min, amplitude[k]), a_max = std::max(a_max, amplitude[k]);
  }
  // The camera's z (depth 0.69..2.59 m, PROVENANCE) is our forward x.
  EXPECT_NEAR(x_min, 0.69, 0.01);
  EXPECT_NEAR(x_max, 2.59, 0.01);
  EXPECT_GE(r_min, x_min);
  EXPECT_LT(r_max, 2.7);
  EXPECT_GE(a_min, 0.0f);
  EXPECT_LE(a_max, 255.0f);
  EXPECT_GT(a_max - a_min, 100.0f);  // a textured scene, not a constant
}

TEST(RealPcd, ImageTopIsUpAndImageLeftIsLeft) {
  HELIX_REQUIRE_SHARED(path, kTable);
  const Grid g = grid_from_pcd(read_pcd(path), path);
  const auto y = g.get<double>(channel::kYM), z = g.get<double>(channel::kZM),
             x = g.get<double>(channel::kXM);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  // Camera y points down the image and x to its right: in our frame a cell's elevation angle
  // falls with the row and its azimuth (towards +z, right) grows with the column.
  std::size_t rows_ok = 0, rows_n = 0, cols_ok = 0, cols_n = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!valid[k]) continue;
    const std::size_t down = g.down(k), right = g.right(k);
    if (down != Grid::npos && valid[down]) {
      ++rows_n;
      rows_ok += y[down] / x[down] < y[k] / x[k];
    }
    if (right != Grid::npos && valid[right]) {
      ++cols_n;
      cols_ok += z[right] / x[right] > z[k] / x[k];
    }
  }
  EXPECT_GT(static_cast<double>(rows_ok) / static_cast<double>(rows_n), 0.99);
  EXPECT_GT(static_cast<double>(cols_ok) / static_cast<double>(cols_n), 0.99);
}

TEST(RealPcd, TableTopIsAPlaneFacingTheCamera) {
  HELIX_REQUIRE_SHARED(path, kTable);
  const Grid g = grid_from_pcd(read_pcd(path), path);
  const auto pts = testing::points_where(g, [](std::size_t) { return true; });
  const testing::Plane table = testing::fit_plane_ransac(pts, 0.01);
  EXPECT_GT(table.inliers, pts.size() / 2) << "the table fills most of the view";
  EXPECT_LT(table.rms_m, 0.006);
  // The camera looks down onto the table: its normal points up (our +y) and towards the
  // camera (our −x), and the camera (the origin) is above it.
  const Eigen::Vector3d n = table.normal.y() > 0 ? table.normal : Eigen::Vector3d(-table.normal);
  const double offset = table.normal.y() > 0 ? table.offset_m : -table.offset_m;
  EXPECT_GT(n.y(), 0.5) << n.transpose();
  EXPECT_LT(n.x(), 0.0) << n.transpose();
  EXPECT_LT(offset, 0.0) << "the camera is on the normal's side of the table";
}

TEST(RealPcd, GridNeighboursAreSpatialNeighbours) {
  HELIX_REQUIRE_SHARED(path, kTable);
  std::size_t pairs = 0;
  EXPECT_GT(
      testing::neighbour_close_fraction(grid_from_pcd(read_pcd(path), path), 0.02, 0.005, &pairs),
      0.97);
  EXPECT_GT(pairs, 400000u);
}

TEST(RealPcd, PlyRoundTrip) {
  HELIX_REQUIRE_SHARED(path, kTable);
  const testing::TempDir dir;
  testing::expect_ply_round_trip(grid_from_pcd(read_pcd(path), path), dir);
}

// ---- the three DATA kinds on one small cloud ------------------------------------------------

// Three points: x y z (F4), rgba (U4), normal (F4, COUNT 3), label (I2), padding "_" (U1).
const char* kHeader =
    "# .PCD v0.7 - Point Cloud Data file format\n"
    "VERSION 0.7\nFIELDS x y z rgba normal label _\nSIZE 4 4 4 4 4 2 1\nTYPE F F F U F I U\n"
    "COUNT 1 1 1 1 3 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\n";

const char* kAsciiBody =
    "1 2 3 4286611584 0 0 1 -7 9\n"
    "nan nan nan 0 0 1 0 12 0\r\n"
    "\n"
    "-0.5 0.25 4 16777215 1 0 0 -32768 255\n";

std::string binary_body() {
  std::string b;
  auto f32 = [&](float v) { b.append(reinterpret_cast<const char*>(&v), 4); };
  auto u32 = [&](std::uint32_t v) { b.append(reinterpret_cast<const char*>(&v), 4); };
  auto i16 = [&](std::int16_t v) { b.append(reinterpret_cast<const char*>(&v), 2); };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  f32(1), f32(2), f32(3), u32(4286611584u), f32(0), f32(0), f32(1), i16(-7), b += '\x09';
  f32(nan), f32(nan), f32(nan), u32(0), f32(0), f32(1), f32(0), i16(12), b += '\x00';
  f32(-0.5f), f32(0.25f), f32(4), u32(16777215u), f32(1), f32(0), f32(0), i16(-32768), b += '\xff';
  return b;
}

// PCL's binary_compressed: the records turned field by field (all x, all y, ...), then LZF.
std::string compressed_body(const std::string& records, const PcdHeader& h) {
  std::string soa;
  for (const auto& f : h.fields)
    for (std::size_t i = 0; i < h.points; ++i)
      soa.append(records, i * h.record_bytes + f.offset, f.size * f.count);
  std::string out(soa.size() * 2 + 16, '\0');
  const unsigned n = lzf_compress(soa.data(), static_cast<unsigned>(soa.size()), out.data() + 8,
                                  static_cast<unsigned>(out.size() - 8));
  EXPECT_GT(n, 0u);
  const auto packed = static_cast<std::uint32_t>(n),
             unpacked = static_cast<std::uint32_t>(soa.size());
  std::memcpy(out.data(), &packed, 4);
  std::memcpy(out.data() + 4, &unpacked, 4);
  out.resize(8 + n);
  return out;
}

TEST(PcdReader, AsciiBinaryAndCompressedAgree) {
  const PcdCloud ascii = read_pcd_bytes(std::string(kHeader) + "DATA ascii\n" + kAsciiBody, "a");
  const PcdCloud binary =
      read_pcd_bytes(std::string(kHeader) + "DATA binary\n" + binary_body(), "b");
  const PcdCloud packed = read_pcd_bytes(std::string(kHeader) + "DATA binary_compressed\n" +
                                             compressed_body(binary_body(), binary.header),
                                         "c");
  EXPECT_EQ(binary.header.record_bytes, 31u);
  const std::string body = binary_body();
  EXPECT_TRUE(
      std::equal(binary.records.begin(), binary.records.end(), body.begin(), body.end(),
                 [](unsigned char a, char b) { return a == static_cast<unsigned char>(b); }));
  EXPECT_EQ(ascii.records, binary.records);
  EXPECT_EQ(packed.records, binary.records);
  const PcdField& normal = *binary.header.find("normal");
  EXPECT_EQ(binary.value(1, normal, 1), 1.0);
  EXPECT_EQ(binary.value(2, *binary.header.find("label")), -32768.0);
  EXPECT_EQ(binary.value(0, *binary.header.find("_")), 9.0);

  const Grid g = grid_from_pcd(binary, "b", {"camera"});
  ASSERT_EQ(g.rows(), 1u);
  ASSERT_EQ(g.cols(), 3u);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  EXPECT_EQ(std::vector<std::uint8_t>(valid.begin(), valid.end()),
            (std::vector<std::uint8_t>{1, 0, 1}));
  // Camera (x right, y down, z forward) → ours (z, −y, x).
  EXPECT_EQ(g.get<double>(channel::kXM)[0], 3.0);
  EXPECT_EQ(g.get<double>(channel::kYM)[0], -2.0);
  EXPECT_EQ(g.get<double>(channel::kZM)[0], 1.0);
  EXPECT_DOUBLE_EQ(g.get<double>(channel::kRangeM)[0], std::sqrt(14.0));
  // 4286611584 = 0xFF808080: grey 128 → luma 128; 0x00FFFFFF white → 255.
  EXPECT_NEAR(g.get<float>(channel::kAmplitude)[0], 128.0f, 1e-3f);
  EXPECT_NEAR(g.get<float>(channel::kAmplitude)[2], 255.0f, 1e-3f);
  EXPECT_EQ(g.get<float>(channel::kAmplitude)[1], 0.0f);
  const Grid same = grid_from_pcd(binary, "b", {"helix"});
  EXPECT_EQ(same.get<double>(channel::kXM)[0], 1.0);
}

TEST(PcdReader, HelixscansOwnPcdReadsBack) {
  PointCloud cloud;
  cloud.push_back({1.5f, -0.25f, 3.0f}, 200, 1, 7, 0, 1);
  cloud.push_back({-2.0f, 0.5f, 0.125f}, 3, 0, -1, 0, 2);
  cloud.push_back({0.0f, 9.0f, -1.0f}, 0, 0, 12, 0, 3);
  const testing::TempDir dir;
  for (const bool ascii : {false, true}) {
    const std::string path = dir.file(ascii ? "a.pcd" : "b.pcd");
    write_pcd(path, cloud, {ascii});
    const Grid g = grid_from_pcd(read_pcd(path), path);  // unorganized: already our frame
    EXPECT_TRUE(cloud_from_grid(g) == cloud) << (ascii ? "ascii" : "binary");
  }
}

TEST(PcdReader, MalformedHeadersNameTheLine) {
  using E = ErrorKind;
  auto read = [](const std::string& s) { return [s] { read_pcd_bytes(s, "t.pcd"); }; };
  expect_error(read("VERSION 0.7\nFIELDS x\n"), E::input, {"t.pcd:3", "DATA"});
  expect_error(read("FIELDS x y\nSIZE 4\nTYPE F F\nWIDTH 1\nDATA ascii\n"), E::input,
               {"t.pcd:2", "SIZE has 1 values for 2 FIELDS"});
  expect_error(read("FIELDS x\nSIZE 3\nTYPE F\nWIDTH 1\nDATA ascii\n"), E::input,
               {"t.pcd:2", "cannot have SIZE 3"});
  expect_error(read("FIELDS x\nSIZE 4\nTYPE Q\nWIDTH 1\nDATA ascii\n"), E::input,
               {"t.pcd:3", "I, U or F", "'Q'"});
  expect_error(read("FIELDS x\nSIZE 4\nTYPE F\nWIDTH -1\nDATA ascii\n"), E::input,
               {"t.pcd:4", "WIDTH"});
  expect_error(read("FIELDS x\nSIZE 4\nTYPE F\nWIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n"),
               E::input, {"t.pcd:7", "POINTS 3", "WIDTH × HEIGHT = 4"});
  expect_error(read("FIELDS x\nSIZE 4\nTYPE F\nWIDTH 1\nDATA gzip\n"), E::input,
               {"t.pcd:5", "'gzip'"});
  expect_error(read("FIELDS x\nSIZE 4\nTYPE F\nBOGUS 1\n"), E::input, {"t.pcd:4", "'BOGUS'"});
  expect_error(read("FIELDS x\nTYPE F\nWIDTH 1\nDATA ascii\n"), E::input, {"no SIZE line"});
  expect_error(read("FIELDS x\nSIZE 4\nTYPE F\nVIEWPOINT 0 0 0 1 0 0\nWIDTH 1\nDATA ascii\n"),
               E::input, {"t.pcd:4", "VIEWPOINT takes 7"});
  expect_error(
      [] {
        grid_from_pcd(
            read_pcd_bytes("FIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 0\nDATA ascii\n", "n.pcd"),
            "n.pcd");
      },
      E::input, {"n.pcd", "no field 'z'"});
}

TEST(PcdReader, MalformedDataNamesTheLineOrByte) {
  using E = ErrorKind;
  const std::string h = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\n";
  auto read = [](const std::string& s) { return [s] { read_pcd_bytes(s, "d.pcd"); }; };
  // Line 7 is the first data line.
  expect_error(read(h + "DATA ascii\n1 2 3\n40 50\n"), E::input,
               {"d.pcd:8", "field 'z'", "nothing"});
  expect_error(read(h + "DATA ascii\n1 2 3\n4 5 x\n"), E::input, {"d.pcd:8", "'x'"});
  expect_error(read(h + "DATA ascii\n1 2 3\n4 5 6 7\n"), E::input, {"d.pcd:8", "'7'"});
  expect_error(read(h + "DATA ascii\n1.000 2.000 3.000\n"), E::input,
               {"ends after 1 of the 2 points"});
  expect_error(read(h + "DATA ascii\n1 2 3\n"), E::input, {"d.pcd: byte 63", "cannot fit"});
  expect_error(read(h + "DATA ascii\n1 2 3\n4 5 6\n7 8 9\n"), E::input,
               {"d.pcd:9", "after the 2 points"});
  expect_error(read("FIELDS x y z\nSIZE 1 1 1\nTYPE U U I\nWIDTH 1\nDATA ascii\n1 256 0\n"),
               E::input, {"d.pcd:6", "field 'y'", "'256'"});
  const std::size_t body = h.size() + std::string("DATA binary\n").size();
  expect_error(read(h + "DATA binary\n" + std::string(23, '\0')), E::input,
               {"d.pcd: byte " + std::to_string(body), "needs more than the 23 bytes"});
  // binary_compressed: sizes beyond the file, sizes that disagree, damaged LZF.
  const std::string hc = h + "DATA binary_compressed\n";
  auto sizes = [](std::uint32_t packed, std::uint32_t unpacked) {
    std::string s(8, '\0');
    std::memcpy(s.data(), &packed, 4);
    std::memcpy(s.data() + 4, &unpacked, 4);
    return s;
  };
  expect_error(read(hc + "\x01\x02"), E::input,
               {"d.pcd: byte " + std::to_string(hc.size()), "two 4-byte sizes"});
  expect_error(read(hc + sizes(100, 24) + "abc"), E::input,
               {"compressed size 100", "3 bytes left"});
  expect_error(read(hc + sizes(3, 25) + "abc"), E::input,
               {"d.pcd: byte " + std::to_string(hc.size() + 4), "uncompressed size 25", "= 24"});
  expect_error(read(hc + sizes(4, 24) + "\xff\xff\xff\xff"), E::input,
               {"d.pcd: byte " + std::to_string(hc.size() + 8), "LZF data is damaged"});
}

TEST(PcdReader, HostileSizesAreRefusedBeforeAllocating) {
  using E = ErrorKind;
  // 10^12 points declared in a tiny file: every kind refuses without trying to allocate them.
  const std::string h = "FIELDS x\nSIZE 8\nTYPE F\nWIDTH 1000000\nHEIGHT 1000000\n";
  expect_error([&] { read_pcd_bytes(h + "DATA ascii\n1\n", "a.pcd"); }, E::input, {"cannot fit"});
  expect_error([&] { read_pcd_bytes(h + "DATA binary\n12345678", "b.pcd"); }, E::input,
               {"needs more than"});
  expect_error(
      [&] { read_pcd_bytes(h + "DATA binary_compressed\n" + std::string(8, '\xff'), "c.pcd"); },
      E::input, {"c.pcd: byte"});
  // A stream that claims 88× more than LZF can expand to.
  const std::string small = "FIELDS x\nSIZE 1\nTYPE U\nWIDTH 1000\nDATA binary_compressed\n";
  std::string body(8, '\0');
  const std::uint32_t packed = 10, unpacked = 1000;
  std::memcpy(body.data(), &packed, 4);
  std::memcpy(body.data() + 4, &unpacked, 4);
  expect_error([&] { read_pcd_bytes(small + body + std::string(10, '\0'), "e.pcd"); }, E::input,
               {"cannot inflate to 1000 bytes"});
}

}  // namespace
}  // namespace helix::io
