#include "io/sensors/pcap_reader.hpp"

#include <algorithm>
#include <deque>
#include <vector>

#include "core/error.hpp"
#include "io/byte_order.hpp"

namespace helix::io {

namespace {

constexpr std::uint32_t kMagicMicro = 0xa1b2c3d4;
constexpr std::uint32_t kMagicNano = 0xa1b23c4d;
constexpr std::size_t kGlobalHeader = 24;
constexpr std::size_t kRecordHeader = 16;
constexpr std::size_t kMaxRecord = 256 * 1024;
constexpr std::size_t kMaxPendingDatagrams = 64;  // fragments of more are dropped, oldest first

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
  return m == kMagicMicro || m == kMagicNano || swap32(m) == kMagicMicro || swap32(m) == kMagicNano;
}

PcapStats read_pcap_udp(std::span<const unsigned char> file, const std::string& name,
                        const std::function<bool(const UdpDatagram&)>& on_datagram) {
  auto where = [&](std::size_t offset) { return name + ": byte " + std::to_string(offset); };
  if (file.size() < kGlobalHeader)
    throw Error::input(where(0), "a libpcap file starts with a 24-byte header; the file has " +
                                     std::to_string(file.size()) + " bytes");
  const std::uint32_t raw_magic = le::get_u32(file.data());
  const bool swapped = swap32(raw_magic) == kMagicMicro || swap32(raw_magic) == kMagicNano;
  const std::uint32_t magic = swapped ? swap32(raw_magic) : raw_magic;
  if (magic != kMagicMicro && magic != kMagicNano)
    throw Error::input(where(0),
                       "not a libpcap capture (magic a1b2c3d4 or a1b23c4d expected; "
                       "pcapng files must be converted with editcap -F pcap)");
  auto u32 = [&](std::size_t at) {
    const std::uint32_t v = le::get_u32(&file[at]);
    return swapped ? swap32(v) : v;
  };
  const std::uint32_t snaplen = u32(16);
  const std::uint32_t link = u32(20) & 0x0fffffff;  // the upper bits carry FCS flags
  if (link != kLinkNull && link != kLinkEthernet && link != kLinkRaw && link != kLinkSll &&
      link != kLinkIpv4)
    throw Error::input(where(20), "link type " + std::to_string(link) +
                                      " is not supported (Ethernet, Linux cooked, raw IP, "
                                      "loopback are)");
  const std::size_t max_record = std::min<std::size_t>(
      kMaxRecord, snaplen == 0 ? kMaxRecord : std::max<std::size_t>(snaplen, 65535));

  PcapStats stats;
  std::deque<Reassembly> pending;
  std::size_t at = kGlobalHeader;
  while (at < file.size()) {
    if (file.size() - at < kRecordHeader) {
      stats.truncated_bytes = file.size() - at;
      break;
    }
    const std::uint64_t sec = u32(at), frac = u32(at + 4);
    const std::size_t incl = u32(at + 8);
    if (incl > max_record)
      throw Error::input(where(at + 8), "record " + std::to_string(stats.records) + " claims " +
                                            std::to_string(incl) + " bytes, more than the " +
                                            std::to_string(max_record) + " a record may hold");
    if (file.size() - at - kRecordHeader < incl) {
      stats.truncated_bytes = file.size() - at;
      break;
    }
    const std::size_t body = at + kRecordHeader;
    const std::size_t record = stats.records++;
    at = body + incl;
    const std::uint64_t time_ns =
        sec * 1'000'000'000ull + (magic == kMagicNano ? frac : frac * 1000);

    const std::span<const unsigned char> ip = ipv4_of(link, file.subspan(body, incl), swapped);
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
    const std::size_t data_offset = static_cast<std::size_t>(data.data() - file.data());
    const std::uint16_t flags_frag = be16(&ip[6]);
    const bool more = (flags_frag & 0x2000) != 0;
    const std::size_t frag_offset = std::size_t{flags_frag & 0x1fffu} * 8;

    std::span<const unsigned char> udp = data;
    std::size_t udp_offset = data_offset;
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
      if (frag_offset == 0) it->first_offset = data_offset;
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
    const std::size_t len = udp.size() >= 8 ? be16(&udp[4]) : 0;
    if (len < 8 || len > udp.size()) {
      ++stats.skipped;
      continue;
    }
    ++stats.datagrams;
    if (!on_datagram({record, udp_offset + 8, time_ns, be16(&udp[0]), be16(&udp[2]),
                      udp.subspan(8, len - 8)}))
      return stats;
  }
  for (const Reassembly& r : pending) stats.fragments_left += r.fragments;
  return stats;
}

}  // namespace helix::io
