#include "io/sensors/pcap_reader.hpp"

#include <pcap/pcap.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <deque>
#include <memory>
#include <vector>

#include "core/error.hpp"
#include "io/byte_order.hpp"

namespace helix::io {

namespace {

constexpr std::uint32_t kMagicMicro = 0xa1b2c3d4;
constexpr std::uint32_t kMagicNano = 0xa1b23c4d;
constexpr std::uint32_t kPcapngSection = 0x0a0d0d0a;  // a pcapng file's first block type
constexpr std::size_t kMaxPendingDatagrams = 64;      // fragments of more are dropped, oldest first

// Link types (tcpdump.org/linktypes.html) whose network layer we can find.
constexpr std::uint32_t kLinkNull = 0, kLinkEthernet = 1, kLinkRaw = 101, kLinkSll = 113,
                        kLinkIpv4 = 228;

std::uint16_t be16(const unsigned char* p) {
  return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}

std::uint32_t swap32(std::uint32_t v) {
  return bin::byte_swap(v);
}

// One IPv4 datagram being reassembled from fragments (RFC 791): 8-byte blocks seen, total length
// known once the last fragment (MF = 0) arrives.
struct Reassembly {
  std::uint32_t src = 0, dst = 0;
  std::uint16_t id = 0;
  std::size_t first_offset = 0;  // file offset of the fragment at offset 0
  std::vector<unsigned char> bytes = std::vector<unsigned char>(65536);
  std::vector<bool> blocks = std::vector<bool>(8192, false);
  std::size_t total = 0;  // 0 = last fragment not yet seen
  std::size_t fragments = 0;

  bool complete() const {
    if (total == 0) return false;
    const std::size_t n = (total + 7) / 8;
    return std::all_of(blocks.begin(), blocks.begin() + static_cast<std::ptrdiff_t>(n),
                       [](bool b) { return b; });
  }
};

// The IPv4 packet inside a link-layer frame, or an empty span.
std::span<const unsigned char> ipv4_of(std::uint32_t link, std::span<const unsigned char> frame,
                                       bool swapped) {
  std::size_t at = 0;
  std::uint16_t type = 0;
  switch (link) {
    case kLinkEthernet:
      if (frame.size() < 14) return {};
      at = 12;
      type = be16(&frame[at]);
      while ((type == 0x8100 || type == 0x88a8) && frame.size() >= at + 6) {  // VLAN tags
        at += 4;
        type = be16(&frame[at]);
      }
      at += 2;
      if (type != 0x0800) return {};
      break;
    case kLinkSll:
      if (frame.size() < 16 || be16(&frame[14]) != 0x0800) return {};
      at = 16;
      break;
    case kLinkNull: {
      if (frame.size() < 4) return {};
      std::uint32_t family = le::get_u32(frame.data());
      if (swapped) family = swap32(family);
      if (family != 2) return {};  // AF_INET, in the capturing host's byte order
      at = 4;
      break;
    }
    default:  // raw IP
      break;
  }
  if (frame.size() <= at || (frame[at] >> 4) != 4) return {};
  return frame.subspan(at);
}

}  // namespace

bool looks_like_pcap(std::span<const unsigned char> head) {
  if (head.size() < 4) return false;
  const std::uint32_t m = le::get_u32(head.data());
  return m == kMagicMicro || m == kMagicNano || swap32(m) == kMagicMicro ||
         swap32(m) == kMagicNano || m == kPcapngSection;
}

PcapStats read_pcap_udp(std::span<const unsigned char> file, const std::string& name,
                        const std::function<bool(const UdpDatagram&)>& on_datagram) {
  auto where = [&](std::size_t offset) { return name + ": byte " + std::to_string(offset); };
  if (file.empty()) throw Error::input(where(0), "empty file (expected a pcap or pcapng capture)");
  // libpcap reads a FILE*: the bytes in memory become one (no copy), so that ftell gives the byte
  // offsets the errors and payloads are named by.
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> stream(
      fmemopen(const_cast<unsigned char*>(file.data()), file.size(), "rb"), &std::fclose);
  if (!stream) throw Error::input(name, "cannot open the capture in memory");
  std::array<char, PCAP_ERRBUF_SIZE> err{};
  std::unique_ptr<pcap_t, void (*)(pcap_t*)> pcap(
      pcap_fopen_offline_with_tstamp_precision(stream.get(), PCAP_TSTAMP_PRECISION_NANO,
                                               err.data()),
      &pcap_close);
  if (!pcap)
    throw Error::input(where(0),
                       std::string("not a capture libpcap reads (pcap or pcapng): ") + err.data());
  std::FILE* f = stream.release();  // pcap_close closes it now
  const bool pcapng = le::get_u32(file.data()) == kPcapngSection;
  const bool swapped = pcap_is_swapped(pcap.get()) != 0;
  const auto link = static_cast<std::uint32_t>(pcap_datalink(pcap.get()));
  if (link != kLinkNull && link != kLinkEthernet && link != kLinkRaw && link != kLinkSll &&
      link != kLinkIpv4)
    throw Error::input(pcapng ? name : where(20), "link type " + std::to_string(link) +
                                                      " is not supported (Ethernet, Linux cooked, "
                                                      "raw IP, loopback are)");

  // Where the packet data of the record that ends at `end` starts: a pcap record is its 16-byte
  // header and the data; a pcapng block ends with its total length, and its data follows the
  // enhanced (28-byte) or simple (12-byte) packet block's header.
  auto data_offset = [&](std::size_t end, std::size_t caplen) -> std::size_t {
    if (!pcapng) return end - caplen;
    if (end < 4 || end > file.size()) return 0;
    std::uint32_t total = le::get_u32(&file[end - 4]);
    if (swapped) total = swap32(total);
    if (total > end || total < 12) return 0;
    const std::size_t start = end - total;
    std::uint32_t type = le::get_u32(&file[start]);
    if (swapped) type = swap32(type);
    return start + (type == 3 ? 12 : 28);
  };

  PcapStats stats;
  std::deque<Reassembly> pending;
  while (true) {
    const long before = std::ftell(f);
    const std::size_t at = before < 0 ? 0 : static_cast<std::size_t>(before);
    pcap_pkthdr* hdr = nullptr;
    const unsigned char* bytes = nullptr;
    const int rc = pcap_next_ex(pcap.get(), &hdr, &bytes);
    if (rc == PCAP_ERROR_BREAK) break;  // end of the file
    if (rc != 1) {
      const std::string why = pcap_geterr(pcap.get());
      // The capture was killed mid-record: what it holds up to there is read.
      if (why.find("truncated") != std::string::npos) {
        stats.truncated_bytes = file.size() - std::min(at, file.size());
        break;
      }
      throw Error::input(where(at), "record " + std::to_string(stats.records) +
                                        " is malformed (libpcap: " + why + ")");
    }
    const long after = std::ftell(f);
    const std::size_t record = stats.records++;
    const std::size_t incl = hdr->caplen;
    const std::size_t body = data_offset(after < 0 ? 0 : static_cast<std::size_t>(after), incl);
    const std::uint64_t time_ns = static_cast<std::uint64_t>(hdr->ts.tv_sec) * 1'000'000'000ull +
                                  static_cast<std::uint64_t>(hdr->ts.tv_usec);
    const std::span<const unsigned char> frame(bytes, incl);
    // Offsets into `frame` become file offsets: body + (p − bytes).
    auto file_offset = [&](const unsigned char* p) {
      return body + static_cast<std::size_t>(p - bytes);
    };

    const std::span<const unsigned char> ip = ipv4_of(link, frame, swapped);
    const std::size_t ihl = ip.empty() ? 0 : std::size_t{ip[0] & 0x0fu} * 4;
    if (ihl < 20 || ip.size() < ihl || ip[9] != 17) {  // 17 = UDP
      ++stats.skipped;
      continue;
    }
    const std::size_t total_len = be16(&ip[2]);
    if (total_len < ihl || total_len > ip.size()) {
      ++stats.skipped;
      continue;
    }
    const std::span<const unsigned char> data = ip.subspan(ihl, total_len - ihl);
    const std::size_t data_at = file_offset(data.data());
    const std::uint16_t flags_frag = be16(&ip[6]);
    const bool more = (flags_frag & 0x2000) != 0;
    const std::size_t frag_offset = std::size_t{flags_frag & 0x1fffu} * 8;

    if (more || frag_offset != 0) {
      // A fragment: collect it; the datagram is delivered when its last missing piece arrives.
      const std::uint32_t src = le::get_u32(&ip[12]), dst = le::get_u32(&ip[16]);
      const std::uint16_t id = be16(&ip[4]);
      auto it = std::find_if(pending.begin(), pending.end(), [&](const Reassembly& r) {
        return r.src == src && r.dst == dst && r.id == id;
      });
      if (it == pending.end()) {
        if (pending.size() == kMaxPendingDatagrams) {
          stats.fragments_left += pending.front().fragments;
          pending.pop_front();
        }
        pending.push_back({src, dst, id});
        it = std::prev(pending.end());
      }
      if (frag_offset + data.size() > 65535 || (more && data.size() % 8 != 0)) {
        ++stats.skipped;
        continue;
      }
      std::copy(data.begin(), data.end(),
                it->bytes.begin() + static_cast<std::ptrdiff_t>(frag_offset));
      for (std::size_t b = frag_offset / 8; b < (frag_offset + data.size() + 7) / 8; ++b)
        it->blocks[b] = true;
      ++it->fragments;
      if (frag_offset == 0) it->first_offset = data_at;
      if (!more) it->total = frag_offset + data.size();
      if (!it->complete()) continue;
      Reassembly done = std::move(*it);
      pending.erase(it);
      done.bytes.resize(done.total);
      const bool go = [&] {
        if (done.bytes.size() < 8) return true;
        const std::size_t len = be16(&done.bytes[4]);
        if (len < 8 || len > done.bytes.size()) return true;
        ++stats.datagrams;
        return on_datagram({record, done.first_offset + 8, time_ns, be16(&done.bytes[0]),
                            be16(&done.bytes[2]),
                            std::span<const unsigned char>(done.bytes).subspan(8, len - 8)});
      }();
      if (!go) return stats;
      continue;
    }
    const std::span<const unsigned char> udp = data;
    const std::size_t len = udp.size() >= 8 ? be16(&udp[4]) : 0;
    if (len < 8 || len > udp.size()) {
      ++stats.skipped;
      continue;
    }
    ++stats.datagrams;
    if (!on_datagram(
            {record, data_at + 8, time_ns, be16(&udp[0]), be16(&udp[2]), udp.subspan(8, len - 8)}))
      return stats;
  }
  for (const Reassembly& r : pending) stats.fragments_left += r.fragments;
  return stats;
}

}  // namespace helix::io
