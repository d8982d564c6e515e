#pragma once
/// The UDP datagrams of a classic libpcap capture file (not pcapng): global header, record
/// headers, Ethernet / Linux-cooked / raw-IP / loopback link layers, IPv4 (fragments reassembled)
/// and UDP. Hand-written rather than libpcap so that every error names its byte offset and the
/// fuzzer instruments the whole path; libpcap would still leave the IP/UDP parsing to us.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>

namespace helix::io {

/// One UDP datagram; `payload` is valid only during the callback.
struct UdpDatagram {
  std::size_t record = 0;          ///< 0-based pcap record (the last fragment's, if reassembled)
  std::size_t payload_offset = 0;  ///< file byte offset of the payload (of its first fragment)
  std::uint64_t time_ns = 0;       ///< capture time stamp
  std::uint16_t src_port = 0;
  std::uint16_t dst_port = 0;
  std::span<const unsigned char> payload;
};

/// What the capture held besides the datagrams delivered.
struct PcapStats {
  std::size_t records = 0;          ///< records read
  std::size_t datagrams = 0;        ///< UDP datagrams delivered (reassembled ones count once)
  std::size_t skipped = 0;          ///< records that are not IPv4/UDP, or malformed inside
  std::size_t fragments_left = 0;   ///< IPv4 fragments of datagrams never completed
  std::size_t truncated_bytes = 0;  ///< bytes of a last record cut short (capture killed)
};

/// Calls `on_datagram` for each UDP datagram in file order until it returns false. Throws
/// Error::input naming "name: byte N" for a bad global header, an unsupported link type or a
/// record longer than the snap length (or 256 KiB).
PcapStats read_pcap_udp(std::span<const unsigned char> file, const std::string& name,
                        const std::function<bool(const UdpDatagram&)>& on_datagram);

/// True when the bytes start with a libpcap magic number (either byte order, µs or ns).
bool looks_like_pcap(std::span<const unsigned char> head);

}  // namespace helix::io
