#pragma once
// Hand-built packet captures for the core/capture tests, written from the format
// descriptions (tcpdump.org pcap and pcapng, RFC 791 / 768, the Velodyne manuals), not
// from the readers under test: Ethernet / VLAN / SLL / SLL2 frames around IPv4 UDP
// (fragmented or not), classic pcap in either byte order and resolution, pcapng, and
// Velodyne data packets.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/io/io_test_util.hpp"

namespace wl::test::cap {

inline void put(std::string& b, std::uint64_t v, int bytes, bool big) {
  for (int i = 0; i < bytes; ++i) {
    const int shift = big ? 8 * (bytes - 1 - i) : 8 * i;
    b.push_back(static_cast<char>((v >> shift) & 0xFF));
  }
}
inline void le(std::string& b, std::uint64_t v, int bytes) { put(b, v, bytes, false); }
inline void be(std::string& b, std::uint64_t v, int bytes) { put(b, v, bytes, true); }

// An IPv4 header (no options) carrying `payload_bytes` of protocol 17, fragment fields given.
inline std::string ipv4Header(std::size_t payload_bytes, std::uint16_t id = 1,
                              std::uint32_t frag_offset = 0, bool more = false) {
  std::string h;
  be(h, 0x45, 1);
  be(h, 0, 1);
  be(h, 20 + payload_bytes, 2);
  be(h, id, 2);
  be(h, (more ? 0x2000 : 0) | (frag_offset / 8), 2);
  be(h, 64, 1);
  be(h, 17, 1);
  be(h, 0, 2);           // checksum: not verified by readers of captures
  be(h, 0xC0A801C8, 4);  // 192.168.1.200
  be(h, 0xFFFFFFFF, 4);
  return h;
}

inline std::string udp(std::uint16_t dport, const std::string& payload) {
  std::string u;
  be(u, 2368, 2);
  be(u, dport, 2);
  be(u, 8 + payload.size(), 2);
  be(u, 0, 2);
  return u + payload;
}

// Ethernet II with `vlan_tags` 802.1Q tags, EtherType 0x0800 (or `ether`).
inline std::string ethernet(const std::string& l3, int vlan_tags = 0,
                            std::uint16_t ether = 0x0800) {
  std::string f(12, '\x11');
  for (int t = 0; t < vlan_tags; ++t) {
    be(f, t == 0 && vlan_tags > 1 ? 0x88A8 : 0x8100, 2);
    be(f, 100 + t, 2);
  }
  be(f, ether, 2);
  return f + l3;
}

inline std::string sll(const std::string& l3) {
  std::string f;
  be(f, 0, 2);  // packet type: to us
  be(f, 1, 2);  // ARPHRD_ETHER
  be(f, 6, 2);  // address length
  f += std::string(8, '\x22');
  be(f, 0x0800, 2);
  return f + l3;
}

inline std::string sll2(const std::string& l3) {
  std::string f;
  be(f, 0x0800, 2);
  be(f, 0, 2);
  be(f, 3, 4);  // interface index
  be(f, 1, 2);
  f.push_back(0);
  f.push_back(6);
  f += std::string(8, '\x22');
  return f + l3;
}

inline std::string udpFrame(std::uint16_t dport, const std::string& payload, int vlan_tags = 0) {
  const std::string u = udp(dport, payload);
  return ethernet(ipv4Header(u.size()) + u, vlan_tags);
}

// The Ethernet frames of one datagram split into IP fragments of `chunk` bytes (a
// multiple of 8), in the given order of fragment indices.
inline std::vector<std::string> fragments(std::uint16_t dport, const std::string& payload,
                                          std::size_t chunk, std::uint16_t id) {
  const std::string u = udp(dport, payload);
  std::vector<std::string> out;
  for (std::size_t at = 0; at < u.size(); at += chunk) {
    const std::string piece = u.substr(at, chunk);
    const bool more = at + chunk < u.size();
    out.push_back(
        ethernet(ipv4Header(piece.size(), id, static_cast<std::uint32_t>(at), more) + piece));
  }
  return out;
}

struct Rec {
  std::int64_t time_ns = 0;
  std::string frame;
  std::int64_t original = -1;  // -1: the frame's size
};

inline std::string classicPcap(const std::vector<Rec>& recs, bool big, bool nano,
                               std::uint32_t link = 1, std::uint32_t snaplen = 65535) {
  std::string b;
  put(b, nano ? 0xa1b23c4d : 0xa1b2c3d4, 4, big);
  put(b, 2, 2, big);
  put(b, 4, 2, big);
  put(b, 0, 4, big);
  put(b, 0, 4, big);
  put(b, snaplen, 4, big);
  put(b, link, 4, big);
  for (const Rec& r : recs) {
    const std::size_t cap = std::min<std::size_t>(r.frame.size(), snaplen);
    put(b, static_cast<std::uint64_t>(r.time_ns / 1000000000), 4, big);
    const std::int64_t frac = r.time_ns % 1000000000;
    put(b, static_cast<std::uint64_t>(nano ? frac : frac / 1000), 4, big);
    put(b, cap, 4, big);
    put(b, r.original >= 0 ? static_cast<std::uint64_t>(r.original) : r.frame.size(), 4, big);
    b += r.frame.substr(0, cap);
  }
  return b;
}

// pcapng: a section header, one interface description block per entry of `links`
// (if_tsresol = tsresol for each), then an enhanced packet block per record on
// interface `iface[k]` (0 when not given); `simple` writes simple packet blocks instead.
inline std::string pcapng(const std::vector<Rec>& recs, bool big, std::vector<std::uint32_t> links,
                          std::uint8_t tsresol, std::vector<std::uint32_t> iface = {},
                          bool simple = false) {
  std::string b;
  auto block = [&](std::uint32_t type, const std::string& body) {
    const std::size_t padded = (body.size() + 3) / 4 * 4;
    put(b, type, 4, big);
    put(b, 12 + padded, 4, big);
    b += body + std::string(padded - body.size(), '\0');
    put(b, 12 + padded, 4, big);
  };
  std::string shb;
  put(shb, 0x1A2B3C4D, 4, big);
  put(shb, 1, 2, big);
  put(shb, 0, 2, big);
  put(shb, 0xFFFFFFFFFFFFFFFFull, 8, big);
  block(0x0A0D0D0A, shb);
  for (std::uint32_t link : links) {
    std::string idb;
    put(idb, link, 2, big);
    put(idb, 0, 2, big);
    put(idb, 65535, 4, big);
    put(idb, 9, 2, big);  // if_tsresol
    put(idb, 1, 2, big);
    idb += std::string(1, static_cast<char>(tsresol)) + std::string(3, '\0');
    put(idb, 0, 4, big);  // opt_endofopt
    block(1, idb);
  }
  std::uint64_t units = 1;
  for (int i = 0; i < (tsresol & 0x7F); ++i) units *= (tsresol & 0x80) ? 2 : 10;
  for (std::size_t k = 0; k < recs.size(); ++k) {
    const Rec& r = recs[k];
    std::string body;
    if (simple) {
      put(body, r.frame.size(), 4, big);
      body += r.frame;
      block(3, body);
      continue;
    }
    const auto stamp = static_cast<std::uint64_t>(static_cast<long double>(r.time_ns) *
                                                  static_cast<long double>(units) / 1e9L);
    put(body, k < iface.size() ? iface[k] : 0, 4, big);
    put(body, stamp >> 32, 4, big);
    put(body, stamp & 0xFFFFFFFF, 4, big);
    put(body, r.frame.size(), 4, big);
    put(body, r.original >= 0 ? static_cast<std::uint64_t>(r.original) : r.frame.size(), 4, big);
    body += r.frame;
    block(6, body);
  }
  return b;
}

// A Velodyne data payload (1206 bytes): 12 blocks with the given ids and azimuths
// (0.01 degree), range(block, channel) in 2 mm units and intensity (block + channel),
// the device time stamp in microseconds and the two factory bytes.
template <class RangeFn>
std::string velodynePayload(const std::vector<std::uint16_t>& ids,
                            const std::vector<std::uint16_t>& azimuths, RangeFn range,
                            std::uint32_t device_us, std::uint8_t return_byte,
                            std::uint8_t product_byte) {
  std::string p;
  for (int b = 0; b < 12; ++b) {
    le(p, ids[static_cast<std::size_t>(b)], 2);
    le(p, azimuths[static_cast<std::size_t>(b)], 2);
    for (int j = 0; j < 32; ++j) {
      le(p, range(b, j), 2);
      le(p, static_cast<std::uint64_t>((b * 7 + j) % 256), 1);
    }
  }
  le(p, device_us, 4);
  p.push_back(static_cast<char>(return_byte));
  p.push_back(static_cast<char>(product_byte));
  return p;
}

inline std::filesystem::path writeCapture(const std::string& test, const std::string& name,
                                          const std::string& bytes) {
  const std::filesystem::path f = scratchDir(test) / name;
  spit(f, bytes);
  return f;
}

}  // namespace wl::test::cap
