// A packet capture as a ScanSequence (core/capture/capture_scans.hpp) on the real
// captures of ../shared/data, as pcap and rewritten as pcapng: one scan per complete
// frame, time-stamped with its first firing; partial frames skipped and counted; load(i)
// in any order gives exactly the points the streaming reader gives for that frame
// (the resume point, pcapng seeking, and Ouster datagrams split into IP fragments, so
// that a frame's first datagram begins records before the one that completes it); a
// capture shorter than one revolution is an InputError naming it.
#include <QtTest>

#include "core/capture/capture_scans.hpp"
#include "core/capture/pcap.hpp"
#include "core/capture/udp.hpp"
#include "core/common/error.hpp"
#include "tests/capture/capture_test_util.hpp"

namespace fs = std::filesystem;
using namespace wl;
using namespace wl::capture;
namespace cap = wl::test::cap;

namespace {

const char* kHdl32 = "velodyne_pcap_veloview/monterey-first-100-packets_HDL-32E.pcap";
const char* kVlp16 = "velodyne_pcap_veloview/vlp-16-test-90deg-1-50-frames_VLP-16.pcap";
const char* kOuster = "ouster_pcap_with_poses/OS-1-128_v2.3.0_1024x10_lb_n3.pcap";
const char* kOusterMeta = "ouster_pcap_with_poses/OS-1-128_v2.3.0_1024x10.json";

// The same packets as a pcapng file (nanosecond time stamps, one interface).
fs::path asPcapng(const fs::path& pcap, const std::string& name) {
  PcapReader r(pcap);
  std::vector<cap::Rec> recs;
  std::uint32_t link = kLinkEthernet;
  CaptureRecord c;
  while (r.next(c)) {
    recs.push_back({c.time_ns, std::string(c.data, c.size), c.original_length});
    link = c.link_type;
  }
  return cap::writeCapture("test_capture_scans", name, cap::pcapng(recs, false, {link}, 9));
}

// The same datagrams, each longer than an Ethernet MTU split into IP fragments of 1480
// bytes (nanosecond classic pcap).
fs::path fragmented(const fs::path& pcap, const std::string& name) {
  PcapReader r(pcap);
  UdpExtractor udp;
  std::vector<cap::Rec> recs;
  CaptureRecord c;
  UdpDatagram d;
  std::uint16_t id = 1;
  while (r.next(c)) {
    if (!udp.extract(c, d)) continue;
    const std::string payload(d.data, d.size);
    if (payload.size() + 8 <= 1480)
      recs.push_back({c.time_ns, cap::udpFrame(d.dst_port, payload)});
    else
      for (const std::string& f : cap::fragments(d.dst_port, payload, 1480, id++))
        recs.push_back({c.time_ns, f});
  }
  return cap::writeCapture("test_capture_scans", name, cap::classicPcap(recs, false, true));
}

// Checks the sequence against the frames CaptureReader streams.
void checkAgainstStream(const fs::path& file, const CaptureOptions& o, std::size_t complete,
                        std::size_t partial) {
  std::vector<LidarFrame> frames;
  QElapsedTimer clock;
  clock.start();
  {
    CaptureReader r(file, o);
    LidarFrame f;
    while (r.next(f))
      if (f.complete) frames.push_back(std::move(f));
  }
  const double stream_ms = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
  clock.restart();
  const ScanSequence seq = openCaptureSequence(file, o);
  const double open_ms = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
  QCOMPARE(seq.size(), complete);
  QCOMPARE(frames.size(), complete);
  QCOMPARE(seq.timeSource(), ScanSequence::TimeSource::Capture);
  const auto* scans = dynamic_cast<const CaptureScans*>(seq.source());
  QVERIFY(scans != nullptr);
  const CaptureIndex& x = scans->index();
  QCOMPARE(x.frames_read, complete + partial);
  QCOMPARE(x.skipped_first + x.skipped_last + x.skipped_between, partial);
  double load_ms = 0;
  for (std::size_t k = seq.size(); k-- > 0;) {  // backwards: random access, not a stream
    clock.restart();
    const PointCloud c = seq.load(k);
    load_ms += static_cast<double>(clock.nsecsElapsed()) * 1e-6;
    QCOMPARE(seq.timestamp(k), frames[k].start_s);
    QCOMPARE(c.timestamp_s, frames[k].start_s);
    QCOMPARE(c.size(), frames[k].size());
    QVERIFY2(c.points == frames[k].points, qPrintable(QString("scan %1 differs").arg(k)));
    QVERIFY(scans->frame(k).time_s == frames[k].time_s);
  }
  qInfo("%s: streamed in %.1f ms, opened (index) in %.1f ms, %.2f ms a scan loaded backwards",
        file.filename().c_str(), stream_ms, open_ms, load_ms / static_cast<double>(seq.size()));
}

}  // namespace

class TestCaptureScans : public QObject {
  Q_OBJECT

 private slots:
  void hdl32() {
    WL_REQUIRE_DATA(kHdl32);
    checkAgainstStream(wl::test::dataDir() / kHdl32, {}, 17, 2);
  }

  void vlp16PcapAndPcapng() {
    WL_REQUIRE_DATA(kVlp16);
    checkAgainstStream(wl::test::dataDir() / kVlp16, {}, 50, 2);
    checkAgainstStream(asPcapng(wl::test::dataDir() / kVlp16, "vlp16.pcapng"), {}, 50, 2);
  }

  void ousterPcapAndPcapng() {
    WL_REQUIRE_DATA(kOuster);
    CaptureOptions o;
    o.calibration = wl::test::dataDir() / kOusterMeta;  // the pcapng copy has none beside it
    checkAgainstStream(wl::test::dataDir() / kOuster, o, 3, 0);
    checkAgainstStream(asPcapng(wl::test::dataDir() / kOuster, "ouster.pcapng"), o, 3, 0);
    const fs::path split = fragmented(wl::test::dataDir() / kOuster, "ouster-fragments.pcap");
    checkAgainstStream(split, o, 3, 0);
    CaptureReader whole(split, o);
    LidarFrame f;
    while (whole.next(f)) {
    }
    QVERIFY(whole.stats().udp.reassembled > 100);
  }

  void lessThanARevolutionNamesTheFile() {
    WL_REQUIRE_DATA(kHdl32);
    const std::string bytes = wl::test::slurp(wl::test::dataDir() / kHdl32);
    const fs::path cut =
        cap::writeCapture("test_capture_scans", "cut.pcap", bytes.substr(0, 60000));
    try {
      (void)openCaptureSequence(cut, {});
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(e.file(), cut);
      QVERIFY2(std::string(e.what()).find("no complete frame") != std::string::npos, e.what());
    }
  }

  void detection() {
    WL_REQUIRE_DATA(kVlp16);
    QVERIFY(isCaptureInput(wl::test::dataDir() / kVlp16));
    QVERIFY(!isCaptureInput(wl::test::dataDir() / "velodyne_pcap_veloview"));
    const fs::path renamed = cap::writeCapture("test_capture_scans", "capture.bin",
                                               wl::test::slurp(wl::test::dataDir() / kVlp16));
    QVERIFY(isCaptureInput(renamed));  // by content
  }
};

QTEST_APPLESS_MAIN(TestCaptureScans)
#include "test_capture_scans.moc"
