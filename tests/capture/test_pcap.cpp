// The pcap / pcapng reader and the UDP layer (core/capture/pcap.hpp, udp.hpp;
// docs/formats.md "Packet captures") on captures built by hand from the format
// descriptions: both byte orders, micro- and nanosecond time stamps, pcapng with two
// interfaces of different link types and resolutions, simple packet blocks, Linux
// cooked SLL / SLL2, stacked VLAN tags, fragmented datagrams in any order, lost
// fragments, a record cut by the end of the file, a snap length shorter than the
// packet, time going backwards, and damaged headers (file, byte offset, packet index).
#include <QtTest>

#include "core/capture/pcap.hpp"
#include "core/capture/udp.hpp"
#include "core/io/mapped_file.hpp"
#include "tests/capture/capture_test_util.hpp"

namespace fs = std::filesystem;
using namespace wl;
using namespace wl::capture;
namespace cap = wl::test::cap;

namespace {

struct Got {
  std::vector<CaptureRecord> records;
  std::vector<std::string> payloads;  // UDP payloads, in order
  std::vector<std::uint16_t> ports;
  UdpCounts counts;
  std::uint64_t truncated = 0, backwards = 0;
};

Got readAll(const std::string& bytes, const std::string& name = "mem.pcap") {
  PcapReader r(std::make_unique<MappedFile>(name, bytes.data(), bytes.size()));
  UdpExtractor u;
  Got g;
  CaptureRecord rec;
  UdpDatagram d;
  while (r.next(rec)) {
    g.records.push_back(rec);
    if (u.extract(rec, d)) {
      g.payloads.emplace_back(d.data, d.size);
      g.ports.push_back(d.dst_port);
    }
  }
  u.finish();
  g.counts = u.counts();
  g.truncated = r.truncatedAtEnd();
  g.backwards = r.timeWentBackwards();
  return g;
}

std::vector<cap::Rec> threeDatagrams() {
  return {{1700000000123456789, cap::udpFrame(2368, "first")},
          {1700000000223456789, cap::udpFrame(8308, "second!")},
          {1700000001000000001, cap::udpFrame(7502, std::string(300, 'x'))}};
}

void expectThree(const Got& g, bool nano) {
  QCOMPARE(g.records.size(), std::size_t(3));
  QCOMPARE(g.payloads.size(), std::size_t(3));
  QCOMPARE(g.payloads[0], std::string("first"));
  QCOMPARE(g.payloads[1], std::string("second!"));
  QCOMPARE(g.payloads[2], std::string(300, 'x'));
  QCOMPARE(g.ports[1], std::uint16_t(8308));
  // Microsecond files lose the last three digits.
  QCOMPARE(g.records[0].time_ns, nano ? 1700000000123456789 : 1700000000123456000);
  QCOMPARE(g.records[2].time_ns, nano ? 1700000001000000001 : 1700000001000000000);
  QCOMPARE(g.records[2].index, std::uint64_t(2));
  QCOMPARE(g.counts.datagrams, std::uint64_t(3));
}

std::string expectError(const std::string& bytes, const std::string& part,
                        std::optional<std::uint64_t> offset = std::nullopt) {
  return wl::test::expectInputError([&] { readAll(bytes, "bad.pcap"); }, "bad.pcap", offset, part);
}

}  // namespace

class TestPcap : public QObject {
  Q_OBJECT

 private slots:
  void classicBothOrdersBothResolutions() {
    for (bool big : {false, true})
      for (bool nano : {false, true}) {
        const std::string b = cap::classicPcap(threeDatagrams(), big, nano);
        PcapReader r(std::make_unique<MappedFile>("m.pcap", b.data(), b.size()));
        QCOMPARE(r.bigEndian(), big);
        QCOMPARE(r.nanosecond(), nano);
        QCOMPARE(r.snapLength(), std::uint32_t(65535));
        expectThree(readAll(b), nano);
      }
  }

  void pcapngBothOrders() {
    for (bool big : {false, true}) {
      const Got g = readAll(cap::pcapng(threeDatagrams(), big, {1}, 9));
      expectThree(g, true);
      const Got micro = readAll(cap::pcapng(threeDatagrams(), big, {1}, 6));
      expectThree(micro, false);
    }
  }

  void pcapngInterfacesHaveTheirOwnLinkAndResolution() {
    // Interface 0 Ethernet at 10^-9 s, interface 1 Linux cooked at 2^-20 s.
    const std::string u = cap::udp(2368, "cooked");
    std::vector<cap::Rec> recs = threeDatagrams();
    recs.insert(recs.begin() + 1, cap::Rec{5000000000, cap::sll(cap::ipv4Header(u.size()) + u)});
    std::string b = cap::pcapng(recs, false, {1, 113}, 9, {0, 1, 0, 0});
    // Rewrite interface 1's if_tsresol byte to 0x94 (2^-20): the second IDB's option value.
    const std::size_t shb = 28, idb = 32;
    b[shb + idb + 20] = static_cast<char>(0x94);
    const Got g = readAll(b);
    QCOMPARE(g.payloads.size(), std::size_t(4));
    QCOMPARE(g.payloads[1], std::string("cooked"));
    QCOMPARE(g.records[1].link_type, kLinkLinuxSll);
    // Written as units of 10^-9 and read as 2^-20: the stamp means stamp / 2^20 seconds.
    const long double stamp = 5000000000.0L;
    const auto expected =
        static_cast<std::int64_t>(std::floor(stamp / 1048576.0L)) * 1000000000 +
        static_cast<std::int64_t>(std::fmod(stamp, 1048576.0L) * 1e9L / 1048576.0L);
    QVERIFY(std::llabs(g.records[1].time_ns - expected) < 2);
    QVERIFY(g.records[1].time_ns < g.records[0].time_ns);
    QCOMPARE(g.backwards, std::uint64_t(1));  // counted, not refused
  }

  void simplePacketBlocks() {
    const Got g = readAll(cap::pcapng(threeDatagrams(), false, {1}, 6, {}, true));
    QCOMPARE(g.payloads.size(), std::size_t(3));
    QCOMPARE(g.payloads[2], std::string(300, 'x'));
    QCOMPARE(g.records[0].time_ns, std::int64_t(0));  // a simple packet has no time
  }

  void linuxCookedAndVlan() {
    const std::string u = cap::udp(2368, "payload");
    const std::string ip = cap::ipv4Header(u.size()) + u;
    for (auto [link, frame] :
         {std::pair{kLinkLinuxSll, cap::sll(ip)}, std::pair{kLinkLinuxSll2, cap::sll2(ip)},
          std::pair{kLinkRaw, ip}, std::pair{kLinkEthernet, cap::ethernet(ip, 1)},
          std::pair{kLinkEthernet, cap::ethernet(ip, 2)}}) {
      const Got g = readAll(cap::classicPcap({{1, frame}}, false, false, link));
      QCOMPARE(g.payloads.size(), std::size_t(1));
      QCOMPARE(g.payloads[0], std::string("payload"));
    }
    // ARP and IPv6 are counted, not errors.
    const Got other = readAll(cap::classicPcap(
        {{1, cap::ethernet(std::string(28, '\0'), 0, 0x0806)}, {2, cap::ethernet(ip, 0, 0x86DD)}},
        false, false));
    QCOMPARE(other.counts.not_ip, std::uint64_t(2));
    QCOMPARE(other.payloads.size(), std::size_t(0));
  }

  void fragmentsReassembledInAnyOrder() {
    std::string payload(3000, '\0');
    for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<char>(i * 31 % 251);
    std::vector<std::string> f = cap::fragments(2368, payload, 1480, 77);
    QCOMPARE(f.size(), std::size_t(3));
    // Last fragment first, then a whole datagram of another id in between.
    const std::vector<cap::Rec> recs = {
        {10, f[2]}, {11, cap::udpFrame(2368, "between")}, {12, f[0]}, {13, f[1]}};
    const Got g = readAll(cap::classicPcap(recs, false, true));
    QCOMPARE(g.payloads.size(), std::size_t(2));
    QCOMPARE(g.payloads[0], std::string("between"));
    QCOMPARE(g.payloads[1], payload);
    QCOMPARE(g.counts.fragments, std::uint64_t(3));
    QCOMPARE(g.counts.reassembled, std::uint64_t(1));
    QCOMPARE(g.counts.fragment_drops, std::uint64_t(0));
  }

  void lostAndStaleFragmentsAreCountedDrops() {
    const std::string payload(2000, 'p');
    std::vector<std::string> a = cap::fragments(2368, payload, 1480, 1);
    std::vector<std::string> b = cap::fragments(2368, payload, 1480, 2);
    // Datagram 1 loses its last fragment; datagram 2's second fragment arrives 2 s late.
    const std::vector<cap::Rec> recs = {{0, a[0]}, {1, b[0]}, {2000000001, b[1]}};
    const Got g = readAll(cap::classicPcap(recs, false, true));
    QCOMPARE(g.payloads.size(), std::size_t(0));
    // Both first fragments time out when the late one comes; the late one waits in vain.
    QCOMPARE(g.counts.fragment_drops, std::uint64_t(3));
  }

  void manyPendingDatagramsStayBounded() {
    std::vector<cap::Rec> recs;
    for (std::uint16_t id = 0; id < 500; ++id)
      recs.push_back({id, cap::fragments(2368, std::string(2000, 'q'), 1480, id)[0]});
    const Got g = readAll(cap::classicPcap(recs, false, true));
    QCOMPARE(g.counts.fragment_drops, std::uint64_t(500));  // 436 evicted, 64 at the end
  }

  void recordCutByTheEndOfTheFileIsCounted() {
    const std::string whole = cap::classicPcap(threeDatagrams(), false, false);
    const Got g = readAll(whole.substr(0, whole.size() - 100));
    QCOMPARE(g.payloads.size(), std::size_t(2));
    QCOMPARE(g.truncated, std::uint64_t(1));
    const Got header_cut = readAll(whole.substr(0, whole.size() - 300 - 42 - 10));
    QCOMPARE(header_cut.truncated, std::uint64_t(1));
  }

  void snapLengthShorterThanThePacket() {
    // Snap length 100: the 300-byte datagram is captured in part and counted as snapped.
    const Got g = readAll(cap::classicPcap(threeDatagrams(), false, false, 1, 100));
    QCOMPARE(g.records.size(), std::size_t(3));
    QCOMPARE(g.records[2].size, std::uint32_t(100));
    QCOMPARE(g.records[2].original_length, std::uint32_t(342));
    QCOMPARE(g.payloads.size(), std::size_t(2));
    QCOMPARE(g.counts.snapped, std::uint64_t(1));
  }

  void damagedHeadersNameFileOffsetAndPacket() {
    const std::string good = cap::classicPcap(threeDatagrams(), false, false);
    const std::size_t second = 24 + 16 + threeDatagrams()[0].frame.size();  // record 1
    {  // captured length above the original length
      std::string b = good;
      b[second + 12] = 1;
      b[second + 13] = b[second + 14] = b[second + 15] = 0;
      const std::string msg = expectError(b, "packet 1: captured length", second + 8);
      QVERIFY2(msg.find("record 1") != std::string::npos, msg.c_str());
    }
    {  // an absurd captured length
      std::string b = good;
      b[second + 8] = b[second + 9] = b[second + 10] = static_cast<char>(0xFF);
      b[second + 11] = 0x7F;
      expectError(b, "more than the snap length", second + 8);
    }
    {  // a microsecond fraction of a second or more
      std::string b = good;
      b[second + 4] = b[second + 5] = b[second + 6] = static_cast<char>(0xFF);
      expectError(b, "is not below one second", second + 4);
    }
    expectError(std::string("not a capture at all"), "not a packet capture", 0);
    expectError(good.substr(0, 10), "cut short", 0);
    std::string v3 = good;
    v3[4] = 3;
    expectError(v3, "pcap version 3", 4);
    // pcapng: a block length that is not a multiple of 4, an interface never described.
    std::string ng = cap::pcapng(threeDatagrams(), false, {1}, 9);
    std::string odd = ng;
    odd[28 + 32 + 4] = 0x41;
    expectError(odd, "not a multiple of 4", 28 + 32 + 4);
    std::string no_if = ng;
    no_if[28 + 32 + 8] = 5;
    expectError(no_if, "interface 5", 28 + 32 + 8);
  }

  void captureFilesAreRecognisedByTheirMagic() {
    const std::string b = cap::classicPcap(threeDatagrams(), true, true);
    QVERIFY(looksLikeCapture(b.data(), b.size()));
    const std::string ng = cap::pcapng(threeDatagrams(), true, {1}, 9);
    QVERIFY(looksLikeCapture(ng.data(), ng.size()));
    QVERIFY(!looksLikeCapture("VERSION 0.7", 11));
  }
};

QTEST_APPLESS_MAIN(TestPcap)
#include "test_pcap.moc"
