#pragma once
// UDP datagrams out of captured frames (docs/formats.md "Packet captures"): the link
// layer (Ethernet with any number of 802.1Q / 802.1ad VLAN tags, Linux cooked SLL and
// SLL2, raw IP), IPv4 (header checked, options skipped) and UDP, with fragmented
// datagrams reassembled. Reassembly memory is bounded: at most kMaxPending datagrams
// in flight, each at most 64 KiB; a datagram whose fragments do not all arrive within
// kFragmentTimeoutNs of capture time, or that is evicted, is dropped and counted. Every
// frame that yields no datagram is counted under its reason, never silently lost.
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "core/capture/pcap.hpp"

namespace wl::capture {

inline constexpr std::size_t kMaxPending = 64;
inline constexpr std::int64_t kFragmentTimeoutNs = 1000000000;  // 1 s

struct UdpDatagram {
  std::uint64_t packet = 0;  // capture packet index of its last fragment
  std::int64_t time_ns = 0;  // capture time of that packet
  std::uint32_t src_ip = 0, dst_ip = 0;
  std::uint16_t src_port = 0, dst_port = 0;
  const char* data = nullptr;  // the payload: into the capture, or into the reassembler
  std::uint32_t size = 0;
};

// Why frames gave no datagram; `info` prints the non-zero ones.
struct UdpCounts {
  std::uint64_t datagrams = 0;
  std::uint64_t not_ip = 0;              // ARP, IPv6, other EtherTypes, unknown link types
  std::uint64_t not_udp = 0;             // TCP, ICMP, ...
  std::uint64_t snapped = 0;             // cut by the snap length before the end of the datagram
  std::uint64_t malformed = 0;           // IP or UDP header inconsistent with the frame
  std::uint64_t ip_length_repaired = 0;  // IP length past a whole frame: taken from UDP
  std::uint64_t fragments = 0;           // fragments seen
  std::uint64_t reassembled = 0;         // datagrams made of fragments
  std::uint64_t fragment_drops = 0;      // datagrams lost: timeout, eviction, overlap, size
};

class UdpExtractor {
 public:
  // The datagram the frame completes, if any (payload valid until the next call).
  bool extract(const CaptureRecord& frame, UdpDatagram& out);
  // Datagrams still waiting for fragments at the end of the capture: counted as drops.
  void finish();
  const UdpCounts& counts() const { return counts_; }

 private:
  struct Pending {
    std::uint32_t src = 0, dst = 0;
    std::uint16_t id = 0;
    std::int64_t first_ns = 0;
    std::vector<char> bytes;         // the IP payload (UDP header + data) so far
    std::vector<std::uint8_t> have;  // one flag per 8-byte unit received
    std::int64_t total = -1;         // payload length once the last fragment is seen
  };
  bool ipv4(const CaptureRecord& frame, const char* ip, std::size_t size, UdpDatagram& out);
  bool udp(const CaptureRecord& frame, std::uint32_t src, std::uint32_t dst, const char* p,
           std::size_t size, UdpDatagram& out);
  bool fragment(const CaptureRecord& frame, std::uint32_t src, std::uint32_t dst, std::uint16_t id,
                std::uint32_t offset, bool more, const char* p, std::size_t size, UdpDatagram& out);
  void expire(std::int64_t now_ns);

  UdpCounts counts_;
  std::deque<Pending> pending_;
  std::vector<char> done_;  // the last reassembled datagram
};

}  // namespace wl::capture
