// The thesis' acquisition text: the printed tables parse to the right samples, every malformed
// line is an Error::input naming file:line, tolerated variations are tolerated, write→read.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "io/thesis/thesis_text.hpp"
#include "io_test_util.hpp"

namespace helix::io {
namespace {

using testing::expect_error;
using testing::fixture_path;

struct Row {
  double range_mm;
  std::uint32_t raw_e1;
  double e2_deg;
  int amplitude;
};

// The rows exactly as printed in the thesis.
const std::vector<Row> kTable21 = {{853, 1, 0.0001, 31}, {842, 1, 0.0003, 34}, {834, 2, 0.0005, 32},
                                   {843, 3, 0.0006, 32}, {847, 4, 0.0008, 32}, {831, 4, 0.0011, 33},
                                   {837, 5, 0.0012, 32}, {832, 6, 0.0014, 30}, {845, 7, 0.0016, 34},
                                   {845, 7, 0.0017, 34}};
const std::vector<Row> kTable22 = {
    {268, 8, 0.0017, 98},  {270, 16, 0.0035, 99}, {271, 25, 0.0052, 99}, {271, 33, 0.0071, 98},
    {270, 41, 0.0087, 99}, {269, 50, 0.0105, 98}, {268, 58, 0.0122, 99}, {271, 67, 0.0141, 99},
    {269, 75, 0.0157, 98}, {268, 83, 0.0175, 99}};
const std::vector<Row> kTable23 = {
    {278, 2, 0.0004, 102},  {277, 3, 0.0007, 103},  {277, 5, 0.0011, 102},  {278, 7, 0.0014, 102},
    {274, 8, 0.0018, 102},  {276, 10, 0.0022, 102}, {276, 12, 0.0025, 102}, {278, 13, 0.0029, 102},
    {278, 15, 0.0032, 102}, {278, 17, 0.0036, 102}};
const std::vector<Row> kTable24 = {
    {279, 1, 0.00025, 23}, {275, 1, 0.00034, 24}, {262, 1, 0.00051, 24}, {268, 2, 0.00059, 24},
    {255, 2, 0.00068, 24}, {266, 3, 0.00076, 23}, {268, 3, 0.00085, 24}, {266, 3, 0.00093, 23},
    {268, 4, 0.00102, 24}, {273, 4, 0.00111, 23}, {268, 4, 0.00119, 24}, {262, 5, 0.00127, 24},
    {266, 5, 0.00136, 23}, {275, 6, 0.00145, 24}, {275, 6, 0.00153, 24}, {262, 6, 0.00162, 24}};
const std::vector<Row> kTable25 = {
    {286, 1, 0.00034, 106}, {286, 1, 0.00042, 106}, {286, 1, 0.00051, 106}, {286, 1, 0.00059, 106},
    {286, 2, 0.00059, 106}, {286, 2, 0.00068, 106}, {299, 2, 0.00076, 106}, {286, 3, 0.00076, 106},
    {286, 3, 0.00085, 106}, {286, 3, 0.00093, 106}, {286, 3, 0.00093, 106}, {286, 4, 0.00102, 106},
    {286, 4, 0.00111, 106}, {286, 4, 0.00119, 106}, {287, 4, 0.00121, 106}};
// Table 2.8: the overflow jump (RawE1 1714 → 2677) between the fifth and sixth rows.
const std::vector<Row> kTable28 = {{4622, 1712, 9.5463, 54}, {4607, 1712, 9.5464, 56},
                                   {4615, 1713, 9.5465, 55}, {4607, 1713, 9.5466, 54},
                                   {4629, 1714, 9.5468, 54}, {1981, 2677, 9.7763, 84},
                                   {1981, 2677, 9.7763, 84}, {1988, 2678, 9.7765, 82},
                                   {1980, 2678, 9.7766, 82}, {1995, 2679, 9.7768, 84}};
// Table 3.3 is printed RawE1 first; its header line says so.
const std::vector<Row> kTable33 = {{279.853, 1, 0.000255924, 23}, {275.338, 1, 0.000341232, 24},
                                   {262.107, 1, 0.000511848, 24}, {268.722, 2, 0.000597156, 24},
                                   {255.491, 2, 0.000682464, 24}, {266.603, 3, 0.000767772, 23},
                                   {268.722, 3, 0.000853081, 24}, {266.603, 3, 0.000938389, 23}};

void expect_rows(const ThesisText& t, const std::vector<Row>& rows) {
  ASSERT_EQ(t.samples.size(), rows.size());
  EXPECT_EQ(t.data_lines, rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Sample& s = t.samples[i];
    SCOPED_TRACE("row " + std::to_string(i));
    EXPECT_DOUBLE_EQ(s.range_m, rows[i].range_mm / 1000.0);
    EXPECT_EQ(s.raw_e1, rows[i].raw_e1);
    EXPECT_DOUBLE_EQ(s.e2_deg, rows[i].e2_deg);
    EXPECT_EQ(s.amplitude, rows[i].amplitude);
    EXPECT_EQ(s.raw_e2,
              static_cast<std::uint32_t>(std::llround(rows[i].e2_deg * 4220000.0 / 360.0)));
    EXPECT_EQ(s.time_ns, 0);
    EXPECT_EQ(s.status, 0);
    EXPECT_EQ(s.ambient, 0);
    EXPECT_EQ(s.temperature_c, 0.0f);
  }
}

const RigProfile kRig = default_rig_profile();

struct TableCase {
  const char* file;
  const std::vector<Row>* rows;
  std::size_t header_lines;
};

TEST(ThesisText, PrintedTablesParseToTheirRows) {
  for (const TableCase& c : {TableCase{"thesis_table_2_1.txt", &kTable21, 2},
                             TableCase{"thesis_table_2_2.txt", &kTable22, 2},
                             TableCase{"thesis_table_2_3.txt", &kTable23, 2},
                             TableCase{"thesis_table_2_4.txt", &kTable24, 2},
                             TableCase{"thesis_table_2_5.txt", &kTable25, 2},
                             TableCase{"thesis_table_2_8.txt", &kTable28, 2},
                             TableCase{"thesis_table_3_3.txt", &kTable33, 1}}) {
    SCOPED_TRACE(c.file);
    const ThesisText t = read_thesis_text(fixture_path(c.file), kRig);
    expect_rows(t, *c.rows);
    EXPECT_EQ(t.header_lines, c.header_lines);
    EXPECT_EQ(t.first_data_line, c.header_lines + 1);
    EXPECT_FALSE(t.has_temperature);
    EXPECT_TRUE(t.columns_from_header);  // "Range RawE1 E2 angle Amplitude" names the columns
  }
}

TEST(ThesisText, Table33HeaderPutsRawE1First) {
  const ThesisText t = read_thesis_text(fixture_path("thesis_table_3_3.txt"), kRig);
  const std::vector<ThesisColumn> order = {ThesisColumn::raw_e1, ThesisColumn::range_mm,
                                           ThesisColumn::e2_deg, ThesisColumn::amplitude};
  EXPECT_EQ(t.columns, order);
  // Hand-worked: Table 3.3's angles are whole elevation counts, 360/4220000° each.
  const std::uint32_t counts[] = {3, 4, 6, 7, 8, 9, 10, 11};
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(t.samples[i].raw_e2, counts[i]) << i;
}

TEST(ThesisText, WithoutHeaderTheDefaultOrderApplies) {
  const ThesisText t = read_thesis_text_bytes("279.853 1 0.000255924 23\n", "t.txt", kRig);
  ASSERT_EQ(t.samples.size(), 1u);
  EXPECT_DOUBLE_EQ(t.samples[0].range_m, 0.279853);
  EXPECT_EQ(t.samples[0].raw_e1, 1u);
  EXPECT_FALSE(t.columns_from_header);
  EXPECT_EQ(t.header_lines, 0u);
}

TEST(ThesisText, TemperatureColumn) {
  const ThesisText t =
      read_thesis_text_bytes("853 1 0.0001 31 33.5\n842 1 0.0003 34 33.25\n", "t.txt", kRig);
  ASSERT_EQ(t.samples.size(), 2u);
  EXPECT_TRUE(t.has_temperature);
  EXPECT_EQ(t.columns.size(), 5u);
  EXPECT_EQ(t.samples[0].temperature_c, 33.5f);
  EXPECT_EQ(t.samples[1].temperature_c, 33.25f);
  // A header may place the temperature anywhere.
  const ThesisText h = read_thesis_text_bytes(
      "temperature_c range_mm RawE1 E2_deg amplitude\n33.5 853 1 0.0001 31\n", "t.txt", kRig);
  EXPECT_EQ(h.samples[0].temperature_c, 33.5f);
  EXPECT_DOUBLE_EQ(h.samples[0].range_m, 0.853);
  EXPECT_EQ(h.samples[0].amplitude, 31);
}

TEST(ThesisText, ToleratesCrlfTabsBlanksCommentsAndHeaders) {
  const std::string text =
      "# scan of the corridor\r\n"
      "\r\n"
      "  Range\tRawE1\tE2 angle\tAmplitude  \r\n"
      "(mm)\t(1-6152)\t(0-360\xc2\xb0)\t(0-255)\r\n"
      "\t\r\n"
      "853\t1\t0.0001\t31\r\n"
      "   842    1 \t 0.0003   34\t \r\n"
      "\r\n"
      "# a comment between data lines\n"
      "+834 2 .0005 32\n"
      "843 3 6e-4 32";  // no newline at the end
  const ThesisText t = read_thesis_text_bytes(text, "t.txt", kRig);
  ASSERT_EQ(t.samples.size(), 4u);
  EXPECT_EQ(t.header_lines, 2u);
  EXPECT_EQ(t.comment_lines, 2u);
  EXPECT_EQ(t.blank_lines, 3u);
  EXPECT_EQ(t.first_data_line, 6u);
  EXPECT_DOUBLE_EQ(t.samples[1].range_m, 0.842);
  EXPECT_DOUBLE_EQ(t.samples[2].range_m, 0.834);
  EXPECT_DOUBLE_EQ(t.samples[2].e2_deg, 0.0005);
  EXPECT_DOUBLE_EQ(t.samples[3].e2_deg, 0.0006);
  EXPECT_EQ(t.samples[3].amplitude, 32);
}

TEST(ThesisText, RawE1RangeFollowsTheRig) {
  RigProfile rig = kRig;
  rig.azimuth_counts_per_rev = 6141;  // the earlier work's wrong value (2.4)
  expect_error([&] { read_thesis_text_bytes("853 6152 0.1 31\n", "t.txt", rig); }, ErrorKind::input,
               {"t.txt:1:", "RawE1 6152 outside 1..6141"});
  EXPECT_NO_THROW(read_thesis_text_bytes("853 6152 0.1 31\n", "t.txt", kRig));
}

struct Bad {
  const char* text;
  const char* where;
  const char* what;
};

TEST(ThesisText, MalformedLinesNameFileLineAndWhatWasExpected) {
  const Bad cases[] = {
      {"853 1 0.0001\n", "t.txt:1:",
       "expected 4 or 5 columns: range_mm RawE1 E2_deg amplitude [temperature_c], got 3"},
      {"853\n", "t.txt:1:", "got 1"},
      {"853 1 0.1 31 33 7\n", "t.txt:1:",
       "expected 4 or 5 columns: range_mm RawE1 E2_deg amplitude [temperature_c], got 6"},
      {"853 7000 0.1 31\n", "t.txt:1:", "RawE1 7000 outside 1..6152"},
      {"853 0 0.1 31\n", "t.txt:1:", "RawE1 0 outside 1..6152"},
      {"853 -3 0.1 31\n", "t.txt:1:", "RawE1 -3 outside 1..6152"},
      {"853 99999999999999999999 0.1 31\n", "t.txt:1:", "RawE1 99999999999999999999 outside"},
      {"853 1.5 0.1 31\n", "t.txt:1:", "column 2 (RawE1) must be an integer, got '1.5'"},
      {"853 1e3 0.1 31\n", "t.txt:1:", "column 2 (RawE1) must be an integer, got '1e3'"},
      {"853 1 0.1 300\n", "t.txt:1:", "amplitude 300 outside 0..255"},
      {"853 1 0.1 -1\n", "t.txt:1:", "amplitude -1 outside 0..255"},
      {"853 1 0.1 31.5\n", "t.txt:1:", "column 4 (amplitude) must be an integer, got '31.5'"},
      {"-5 1 0.1 31\n", "t.txt:1:", "range_mm -5 is negative"},
      {"1e999 1 0.1 31\n", "t.txt:1:", "range_mm 1e999 is not finite"},
      {"853abc 1 0.1 31\n", "t.txt:1:", "column 1 (range_mm) must be a number, got '853abc'"},
      {"+-5 1 0.1 31\n", "t.txt:1:", "column 1 (range_mm) must be a number, got '+-5'"},
      {"- 1 0.1 31\n", "t.txt:1:", "column 1 (range_mm) must be a number, got '-'"},
      {"853 1 360 31\n", "t.txt:1:", "E2_deg 360 outside [0, 360)"},
      {"853 1 -0.5 31\n", "t.txt:1:", "E2_deg -0.5 outside [0, 360)"},
      {"853 1 nan 31\n", "t.txt:1:", "E2_deg nan outside [0, 360)"},
      {"853 1 inf 31\n", "t.txt:1:", "E2_deg inf outside [0, 360)"},
      {"853 1 0,5 31\n", "t.txt:1:", "column 3 (E2_deg) must be a number, got '0,5'"},
      {"853 1 0.1 31 500\n", "t.txt:1:", "temperature_c 500 outside -50..150"},
      {"853 1 0.1 31 x\n", "t.txt:1:", "column 5 (temperature_c) must be a number, got 'x'"},
      {"853 1 0.1 31 # note\n", "t.txt:1:", "column 5 (temperature_c) must be a number, got '#'"},
      {"853 1 0.1 3\x01"
       "1\n",
       "t.txt:1:", "got '3\\x011'"},
      {"853 1 0.1 31\n842 1 0.2 31 33\n", "t.txt:2:", "expected 4 columns as on line 1"},
      {"853 1 0.1 31 33\n842 1 0.2 31\n", "t.txt:2:", "expected 5 columns as on line 1"},
      {"853 1 0.1 31\nRange RawE1 E2 Amplitude\n", "t.txt:2:",
       "expected a data line (range_mm RawE1 E2_deg amplitude [temperature_c]), got 'Range'"},
      {"853 1 0.1 31\nnan 1 0.1 31\n", "t.txt:2:", "expected a data line"},
      {"Range\n\r\n# c\r\n853 1 0.1 31\r\n\r\n842 1 0.1\r\n", "t.txt:6:", "got 3"},
      {"range_mm RawE1 E2_deg amplitude temperature_c\n853 1 0.1 31\n",
       "t.txt:2:", "the header names 5 columns"},
  };
  for (const Bad& c : cases) {
    SCOPED_TRACE(c.text);
    expect_error([&] { read_thesis_text_bytes(c.text, "t.txt", kRig); }, ErrorKind::input,
                 {c.where, c.what});
  }
}

TEST(ThesisText, EmbeddedNulIsAnErrorNotATruncation) {
  const std::string text("853 1 0.1 31\n842 1 0.\0 31\n", 26);
  expect_error([&] { read_thesis_text_bytes(text, "t.txt", kRig); }, ErrorKind::input,
               {"t.txt:2:", "column 3 (E2_deg) must be a number, got '0.\\x00'"});
}

TEST(ThesisText, NoDataIsAnError) {
  for (const char* text : {"", "\n\n", "Range RawE1 E2 Amplitude\n(mm)\n", "# only a comment\n"}) {
    expect_error([&] { read_thesis_text_bytes(text, "t.txt", kRig); }, ErrorKind::input,
                 {"t.txt", "no data lines"});
  }
}

TEST(ThesisText, MissingFileIsAnInputError) {
  expect_error([] { read_thesis_text("/nonexistent/scan.txt", kRig); }, ErrorKind::input,
               {"/nonexistent/scan.txt"});
}

std::vector<Sample> random_samples(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> range(0.0, 15.0);
  std::uniform_int_distribution<std::uint32_t> e1(1, 6152), e2(0, 4219999), amp(0, 255);
  std::uniform_int_distribution<int> temp(150, 400);
  std::vector<Sample> out(n);
  for (auto& s : out) {
    s.range_m = std::round(range(rng) * 1e6) / 1e6;  // whole micrometres, as the format keeps
    s.raw_e1 = e1(rng);
    s.raw_e2 = e2(rng);
    s.e2_deg = s.raw_e2 * 360.0 / 4220000.0;
    s.amplitude = static_cast<std::uint8_t>(amp(rng));
    s.temperature_c = static_cast<float>(temp(rng)) / 10.0f;
  }
  out[0].raw_e2 = 0;  // the extremes of both encoders
  out[0].e2_deg = 0.0;
  out[1].raw_e2 = 4219999;
  out[1].e2_deg = 4219999 * 360.0 / 4220000.0;
  out[1].raw_e1 = 6152;
  out[2].range_m = 0.0;
  return out;
}

TEST(ThesisText, WriteReadRoundTrip) {
  for (const bool with_temperature : {false, true}) {
    SCOPED_TRACE(with_temperature ? "with temperature" : "without temperature");
    const std::vector<Sample> samples = random_samples(2000, 7);
    std::ostringstream out;
    write_thesis_text(out, samples, with_temperature);
    const std::string text = out.str();
    const ThesisText t = read_thesis_text_bytes(text, "rt.txt", kRig);
    EXPECT_EQ(t.has_temperature, with_temperature);
    EXPECT_EQ(t.header_lines, 1u);
    EXPECT_TRUE(t.columns_from_header);
    ASSERT_EQ(t.samples.size(), samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Sample& a = samples[i];
      const Sample& b = t.samples[i];
      ASSERT_NEAR(b.range_m, a.range_m, 1e-12) << i;  // 3 decimals of mm = 1 µm exactly
      ASSERT_EQ(b.raw_e1, a.raw_e1) << i;
      ASSERT_NEAR(b.e2_deg, a.e2_deg, std::max(1e-12, a.e2_deg * 1e-8)) << i;  // 9 digits
      ASSERT_EQ(b.raw_e2, a.raw_e2) << i;  // the encoder count survives the angle text
      ASSERT_EQ(b.amplitude, a.amplitude) << i;
      if (with_temperature) {
        ASSERT_EQ(b.temperature_c, a.temperature_c) << i;
      }
    }
    // Writing what was read gives the same text: nothing drifts on a second round.
    std::ostringstream again;
    write_thesis_text(again, t.samples, with_temperature);
    EXPECT_EQ(again.str(), text);
  }
}

TEST(ThesisText, WriterFormatIsTheThesisOne) {
  Sample s;
  s.range_m = 0.279853;
  s.raw_e1 = 1;
  s.e2_deg = 0.000255924;
  s.amplitude = 23;
  s.temperature_c = 33.5f;
  std::ostringstream out;
  write_thesis_text(out, std::vector<Sample>{s}, true);
  EXPECT_EQ(
      out.str(),
      "range_mm\tRawE1\tE2_deg\tamplitude\ttemperature_c\n279.853\t1\t0.000255924\t23\t33.5\n");
  std::ostringstream bare;
  write_thesis_text(bare, std::vector<Sample>{s}, false, false);
  EXPECT_EQ(bare.str(), "279.853\t1\t0.000255924\t23\n");
  // An angle that rounds to 360° at 9 digits is written as 0° (the same direction).
  s.e2_deg = 359.9999999999;
  std::ostringstream wrap;
  write_thesis_text(wrap, std::vector<Sample>{s}, false, false);
  EXPECT_EQ(wrap.str(), "279.853\t1\t0\t23\n");
}

TEST(ThesisText, FileRoundTripAndWriterRefusals) {
  testing::TempDir dir;
  const std::vector<Sample> samples = random_samples(50, 3);
  const std::string path = dir.file("scan.txt");
  write_thesis_text(path, samples, true);
  EXPECT_EQ(read_thesis_text(path, kRig).samples.size(), 50u);

  std::vector<Sample> bad = samples;
  bad[7].raw_e1 = 0;
  expect_error([&] { write_thesis_text(dir.file("bad.txt"), bad, false); }, ErrorKind::usage,
               {"bad.txt", "sample 7", "RawE1 0"});
  bad = samples;
  bad[3].range_m = -0.5;
  expect_error([&] { write_thesis_text(dir.file("bad.txt"), bad, false); }, ErrorKind::usage,
               {"sample 3", "range"});
  bad = samples;
  bad[4].e2_deg = 360.0;
  expect_error([&] { write_thesis_text(dir.file("bad.txt"), bad, false); }, ErrorKind::usage,
               {"sample 4", "E2 angle"});
  // A refused write leaves neither the file nor its temporary behind.
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.txt")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.txt.tmp")));
}

}  // namespace
}  // namespace helix::io
