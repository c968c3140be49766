#include "core/capture/udp.hpp"

#include <algorithm>

#include "core/capture/bytes.hpp"

namespace wl::capture {
namespace {

constexpr std::uint16_t kEtherIpv4 = 0x0800;
constexpr std::uint32_t kMaxIpPayload = 65535 - 20;

bool isVlanTag(std::uint16_t type) { return type == 0x8100 || type == 0x88A8 || type == 0x9100; }

}  // namespace

bool UdpExtractor::extract(const CaptureRecord& f, UdpDatagram& out) {
  expire(f.time_ns);
  const char* p = f.data;
  std::size_t n = f.size;
  std::uint16_t ether = 0;
  switch (f.link_type) {
    case kLinkEthernet: {
      if (n < 14) return ++counts_.malformed, false;
      ether = be16(p + 12);
      std::size_t at = 14;
      while (isVlanTag(ether)) {  // 802.1Q / QinQ: TCI then the inner EtherType
        if (n < at + 4) return ++counts_.malformed, false;
        ether = be16(p + at + 2);
        at += 4;
      }
      p += at;
      n -= at;
      break;
    }
    case kLinkLinuxSll:  // 16 bytes, protocol (EtherType) at 14
      if (n < 16) return ++counts_.malformed, false;
      ether = be16(p + 14);
      p += 16;
      n -= 16;
      break;
    case kLinkLinuxSll2:  // 20 bytes, protocol (EtherType) at 0
      if (n < 20) return ++counts_.malformed, false;
      ether = be16(p);
      p += 20;
      n -= 20;
      break;
    case kLinkRaw:
      ether = n > 0 && (u8(p) >> 4) == 4 ? kEtherIpv4 : 0;
      break;
    default:
      return ++counts_.not_ip, false;
  }
  if (ether != kEtherIpv4) return ++counts_.not_ip, false;
  return ipv4(f, p, n, out);
}

bool UdpExtractor::ipv4(const CaptureRecord& f, const char* ip, std::size_t n, UdpDatagram& out) {
  const bool snapped = f.size < f.original_length;
  if (n < 20) return ++(snapped ? counts_.snapped : counts_.malformed), false;
  const unsigned ihl = (u8(ip) & 0x0F) * 4u;
  if ((u8(ip) >> 4) != 4 || ihl < 20) return ++counts_.malformed, false;
  const std::uint16_t total = be16(ip + 2);
  if (total < ihl) return ++counts_.malformed, false;
  if (ihl > n) return ++(snapped ? counts_.snapped : counts_.malformed), false;
  if (u8(ip + 9) != 17) return ++counts_.not_udp, false;
  std::size_t ip_bytes = total;
  if (total > n) {
    if (snapped) return ++counts_.snapped, false;
    // The whole frame was captured yet the IP header claims more: early VLP-16 firmware
    // sends its position packets with the data packets' IP length (1234 for 554 bytes).
    // An unfragmented datagram is then taken by its UDP length when that fits.
    const bool fragmented = (be16(ip + 6) & 0x3FFF) != 0;
    if (fragmented || n < ihl + 8 || be16(ip + ihl + 4) > n - ihl)
      return ++counts_.malformed, false;
    ip_bytes = n;
    ++counts_.ip_length_repaired;
  }
  const std::uint32_t src = be32(ip + 12), dst = be32(ip + 16);
  const std::uint16_t frag = be16(ip + 6);
  const bool more = (frag & 0x2000) != 0;
  const std::uint32_t offset = (frag & 0x1FFFu) * 8u;
  const char* payload = ip + ihl;
  const std::size_t size = ip_bytes - ihl;  // Ethernet padding past `total` is ignored
  if (more || offset > 0)
    return fragment(f, src, dst, be16(ip + 4), offset, more, payload, size, out);
  return udp(f, src, dst, payload, size, out);
}

bool UdpExtractor::udp(const CaptureRecord& f, std::uint32_t src, std::uint32_t dst, const char* p,
                       std::size_t n, UdpDatagram& out) {
  if (n < 8) return ++counts_.malformed, false;
  const std::uint16_t len = be16(p + 4);
  if (len < 8 || len > n) return ++counts_.malformed, false;
  out.packet = f.index;
  out.time_ns = f.time_ns;
  out.src_ip = src;
  out.dst_ip = dst;
  out.src_port = be16(p);
  out.dst_port = be16(p + 2);
  out.data = p + 8;
  out.size = len - 8u;
  ++counts_.datagrams;
  return true;
}

bool UdpExtractor::fragment(const CaptureRecord& f, std::uint32_t src, std::uint32_t dst,
                            std::uint16_t id, std::uint32_t offset, bool more, const char* p,
                            std::size_t n, UdpDatagram& out) {
  ++counts_.fragments;
  // A fragment other than the last carries a multiple of 8 bytes (RFC 791).
  if ((more && n % 8 != 0) || offset + n > kMaxIpPayload) return ++counts_.malformed, false;
  auto it = std::find_if(pending_.begin(), pending_.end(), [&](const Pending& q) {
    return q.src == src && q.dst == dst && q.id == id;
  });
  if (it == pending_.end()) {
    if (pending_.size() == kMaxPending) {  // the oldest one makes room
      pending_.pop_front();
      ++counts_.fragment_drops;
    }
    pending_.push_back(Pending{src, dst, id, f.time_ns, {}, {}, -1});
    it = pending_.end() - 1;
  }
  Pending& q = *it;
  const std::size_t end = offset + n;
  if (q.bytes.size() < end) q.bytes.resize(end);
  std::copy(p, p + n, q.bytes.begin() + offset);
  const std::size_t units = (end + 7) / 8;
  if (q.have.size() < units) q.have.resize(units, 0);
  std::fill(q.have.begin() + offset / 8, q.have.begin() + units, 1);
  if (!more) {
    if (q.total >= 0 && static_cast<std::size_t>(q.total) != end) {  // two different ends
      pending_.erase(it);
      return ++counts_.fragment_drops, false;
    }
    q.total = static_cast<std::int64_t>(end);
  }
  if (q.total < 0) return false;
  if (q.bytes.size() > static_cast<std::size_t>(q.total)) {  // data past the last fragment
    pending_.erase(it);
    return ++counts_.fragment_drops, false;
  }
  if (std::find(q.have.begin(), q.have.end(), 0) != q.have.end()) return false;
  done_ = std::move(q.bytes);
  pending_.erase(it);
  ++counts_.reassembled;
  return udp(f, src, dst, done_.data(), done_.size(), out);
}

void UdpExtractor::expire(std::int64_t now_ns) {
  while (!pending_.empty() && now_ns - pending_.front().first_ns > kFragmentTimeoutNs) {
    pending_.pop_front();
    ++counts_.fragment_drops;
  }
}

void UdpExtractor::finish() {
  counts_.fragment_drops += pending_.size();
  pending_.clear();
}

}  // namespace wl::capture
