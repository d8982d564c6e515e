#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/error.hpp"
#include "io/format_detect.hpp"
#include "io/hxs_fixture.hpp"

namespace helix::io {
namespace {

FileFormat detect(const std::string& text) {
  return detect_format_bytes(std::as_bytes(std::span(text.data(), text.size())));
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = test::temp_path(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(FormatDetect, RecordingByItsMagicWhateverTheExtension) {
  const std::string path = test::temp_path("detect_recording.txt");
  test::write_small(path);
  EXPECT_EQ(detect_format(path), FileFormat::hxs);
  // A recording whose CR LF a text-mode copy mangled still goes to the .hxs reader.
  EXPECT_EQ(detect(std::string("\x89HXS\n\x1a\n", 7)), FileFormat::hxs);
}

TEST(FormatDetect, PlyByItsFirstLine) {
  EXPECT_EQ(detect("ply\nformat binary_little_endian 1.0\n"), FileFormat::ply);
  EXPECT_EQ(detect("ply\r\nformat ascii 1.0\r\n"), FileFormat::ply);
  EXPECT_EQ(detect("plyx\nformat ascii 1.0\n"), FileFormat::unknown);
  EXPECT_EQ(detect("ply"), FileFormat::unknown);
}

TEST(FormatDetect, RealSensorScansBeforeTheThesisText) {
  // An ASCII PCD of four fields and a 3DTK scan with reflectances are header lines followed by
  // rows of four numbers, as the thesis text is: their own signatures are looked at first.
  EXPECT_EQ(detect("VERSION .7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nWIDTH 1\n"
                   "HEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3 40\n"),
            FileFormat::organized);
  EXPECT_EQ(detect("2 x 1\n1.5 2.5 3.5 0.7\n4.5 5.5 6.5 0.8\n"), FileFormat::organized);
  EXPECT_EQ(detect("# header\n7;8;-45;1;1;1000;500\n"), FileFormat::organized);  // SICK CSV
  EXPECT_EQ(detect(std::string("\xd4\xc3\xb2\xa1\x02\x00\x04\x00", 8)), FileFormat::organized);
  EXPECT_STREQ(to_string(FileFormat::organized), "organized");
  // The thesis text itself is not affected.
  EXPECT_EQ(detect("range RawE1 E2 amplitude\n262.107 1 0.000511848 24\n"),
            FileFormat::thesis_text);
}

TEST(FormatDetect, ThesisTextWithHeaderLinesBlankLinesAndCrlf) {
  EXPECT_EQ(detect("1981\t2677\t9.7763\t84\n1988\t2678\t9.7765\t82\n"), FileFormat::thesis_text);
  EXPECT_EQ(detect("range RawE1 E2 amplitude\r\n\r\n  262.107 1 0.000511848 24 33.5  \r\n"),
            FileFormat::thesis_text);
  EXPECT_EQ(detect("\xEF\xBB\xBF# scan of 2003-05-01\n\n272.4 1 3.7e-4 23\n"),
            FileFormat::thesis_text);
  EXPECT_EQ(detect("+262.107 1 -0.5 24"), FileFormat::thesis_text);  // no final newline
  const std::string path = write_temp("detect_thesis.hxs", "262.107 1 0.000511848 24\n");
  EXPECT_EQ(detect_format(path), FileFormat::thesis_text);  // content wins over extension
}

TEST(FormatDetect, OtherContentIsUnknown) {
  EXPECT_EQ(detect(""), FileFormat::unknown);
  EXPECT_EQ(detect("\n\n  \n"), FileFormat::unknown);
  EXPECT_EQ(detect("just some words\nand more\n"), FileFormat::unknown);
  EXPECT_EQ(detect("1 2 3\n4 5 6\n"), FileFormat::unknown);                     // three columns
  EXPECT_EQ(detect("1 2 3 4 5 6\n"), FileFormat::unknown);                      // six columns
  EXPECT_EQ(detect("1,2,3,4\n"), FileFormat::unknown);                          // commas
  EXPECT_EQ(detect(std::string("hdr\0\n1 2 3 4\n", 13)), FileFormat::unknown);  // binary
  EXPECT_EQ(detect("PK\x03\x04 zip"), FileFormat::unknown);
  // A numeric line cut by the 64 KiB look-ahead does not decide.
  EXPECT_EQ(detect(std::string(kDetectBytes - 3, 'x') + "\n12"), FileFormat::unknown);
}

TEST(FormatDetect, MissingFileIsAnInputError) {
  const std::string path = test::temp_path("detect_missing.bin");
  try {
    detect_format(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::input);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST(FormatDetect, Names) {
  EXPECT_STREQ(to_string(FileFormat::hxs), "hxs");
  EXPECT_STREQ(to_string(FileFormat::thesis_text), "thesis_text");
  EXPECT_STREQ(to_string(FileFormat::ply), "ply");
  EXPECT_STREQ(to_string(FileFormat::unknown), "unknown");
}

}  // namespace
}  // namespace helix::io
