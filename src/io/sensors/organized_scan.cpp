#include "io/sensors/organized_scan.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <vector>

#include "core/error.hpp"
#include "io/file_util.hpp"
#include "io/sensors/ouster_reader.hpp"
#include "io/sensors/pcap_reader.hpp"
#include "io/cloud/pcd_reader.hpp"
#include "io/sensors/sick_csv_reader.hpp"
#include "io/text_scan.hpp"
#include "io/sensors/uos3d_reader.hpp"

namespace helix::io {

namespace {

// A SICK scan line of 811 beams is ~8 KB; 64 KiB holds the first one of any realistic scanner.
constexpr std::size_t kHeadBytes = 64 * 1024;

std::string read_head(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error::input(path, "cannot open");
  std::string head(kHeadBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

// The first line that is neither blank nor a '#' comment.
std::string_view first_content_line(std::string_view s) {
  const char* p = s.data();
  const char* end = p + s.size();
  while (p != end) {
    const char* e = text::line_end(p, end);
    const char* q = text::skip_blanks(p, e);
    if (q != e && *q != '#') return std::string_view(q, static_cast<std::size_t>(e - q));
    p = e == end ? e : e + 1;
  }
  return {};
}

bool looks_like_pcd(std::string_view head) {
  if (head.starts_with("# .PCD")) return true;
  const std::string_view line = first_content_line(head);
  return line.starts_with("VERSION ") || line.starts_with("FIELDS ");
}

// 3DTK's first line: "COLS x ROWS".
bool looks_like_uos3d(std::string_view head) {
  const char* p = head.data();
  const char* e = text::line_end(p, p + head.size());
  std::int64_t v = 0;
  const char* q = text::parse_integer(text::skip_blanks(p, e), e, v);
  if (!q) return false;
  q = text::skip_blanks(q, e);
  if (q == e || *q != 'x' || !text::at_separator(q + 1, e)) return false;
  q = text::parse_integer(text::skip_blanks(q + 1, e), e, v);
  return q && text::skip_blanks(q, e) == e;
}

}  // namespace

// Indexed by OrganizedFormat, in its order.
constexpr struct {
  const char* name;
  const char* description;
} kFormatNames[] = {{"uos3d", "3DTK scan (.3d)"},
                    {"ouster_pcap", "Ouster libpcap capture"},
                    {"pcd", "PCD point cloud"},
                    {"sick_csv", "SICK scan CSV"},
                    {"unknown", "unknown"}};
static_assert(std::size(kFormatNames) == static_cast<std::size_t>(OrganizedFormat::unknown) + 1);

const char* to_string(OrganizedFormat format) {
  return kFormatNames[static_cast<std::size_t>(format)].name;
}

const char* describe(OrganizedFormat format) {
  return kFormatNames[static_cast<std::size_t>(format)].description;
}

OrganizedFormat detect_organized_format(const std::string& path) {
  return detect_organized_format_bytes(read_head(path));
}

OrganizedFormat detect_organized_format_bytes(std::string_view head) {
  if (head.size() > kHeadBytes) head = head.substr(0, kHeadBytes);
  const auto* bytes = reinterpret_cast<const unsigned char*>(head.data());
  if (looks_like_pcap(std::span<const unsigned char>(bytes, head.size())))
    return OrganizedFormat::ouster_pcap;
  if (looks_like_pcd(head)) return OrganizedFormat::pcd;
  if (looks_like_uos3d(head)) return OrganizedFormat::uos3d;
  if (looks_like_sick_csv(head)) return OrganizedFormat::sick_csv;
  return OrganizedFormat::unknown;
}

std::string ouster_metadata_path(const std::string& pcap_path) {
  return std::filesystem::path(pcap_path).replace_extension(".json").string();
}

Grid read_organized_scan(const std::string& path) {
  switch (detect_organized_format(path)) {
    case OrganizedFormat::uos3d:
      // The scanner's own frame: every stage measures along beams from the origin (the .pose is
      // odometry for registration: read_uos3d_posed).
      return read_uos3d(path);
    case OrganizedFormat::ouster_pcap: {
      const std::string json = ouster_metadata_path(path);
      if (!std::filesystem::exists(json))
        throw Error::input(
            path, "an Ouster capture needs its sensor metadata beside it: " + json + " is missing");
      return read_ouster_pcap(path, read_ouster_metadata(json)).grid;
    }
    case OrganizedFormat::pcd: {
      const PcdCloud cloud = read_pcd(path);
      return grid_from_pcd(cloud, path);
    }
    case OrganizedFormat::sick_csv:
      return read_sick_csv(path);
    case OrganizedFormat::unknown:
      break;
  }
  throw Error::input(path,
                     "not an organized scan helixscan reads (expected a 3DTK .3d scan, an "
                     "Ouster libpcap capture with its .json, a PCD file or a SICK scan CSV)");
}

}  // namespace helix::io
