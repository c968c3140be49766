// Velodyne decoding (core/capture/velodyne*.hpp, capture_reader.hpp, capture_summary.hpp;
// docs/formats.md "Velodyne packets") on the real VeloView captures of
// ../shared/data/velodyne_pcap_veloview (figures against the vendors' documented rates
// and PROVENANCE.txt) and on HDL-64E S2 / VLP-16 / HDL-32E packets built from the
// manuals, with a db.xml of non-trivial corrections checked against an independent
// double-precision evaluation of the corrections written here.
#include <QtTest>
#include <cmath>

#include "core/capture/capture_summary.hpp"
#include "core/capture/velodyne_calibration.hpp"
#include "core/io/mapped_file.hpp"
#include "tests/capture/capture_test_util.hpp"

namespace fs = std::filesystem;
using namespace wl;
using namespace wl::capture;
namespace cap = wl::test::cap;

namespace {

const char* kVlp16 = "velodyne_pcap_veloview/vlp-16-test-90deg-1-50-frames_VLP-16.pcap";
const char* kHdl32 = "velodyne_pcap_veloview/monterey-first-100-packets_HDL-32E.pcap";

fs::path data(const char* rel) { return wl::test::dataDir() / rel; }

// A capture of Velodyne payloads sent to `port`, one every period_us of capture time.
std::string captureOf(const std::vector<std::string>& payloads, double period_us,
                      std::uint16_t port = 2368) {
  std::vector<cap::Rec> recs;
  for (std::size_t k = 0; k < payloads.size(); ++k)
    recs.push_back({1000000000000 + static_cast<std::int64_t>(k * period_us * 1000),
                    cap::udpFrame(port, payloads[k])});
  return cap::classicPcap(recs, false, false);
}

std::vector<LidarFrame> decodeAll(const std::string& bytes, CaptureOptions o,
                                  CaptureReader** keep = nullptr) {
  static std::unique_ptr<CaptureReader> last;
  last = std::make_unique<CaptureReader>(
      std::make_unique<MappedFile>("synthetic.pcap", bytes.data(), bytes.size()), std::move(o));
  std::vector<LidarFrame> frames;
  LidarFrame f;
  while (last->next(f)) frames.push_back(std::move(f));
  if (keep) *keep = last.get();
  return frames;
}

// ---- HDL-64E S2 with a db.xml ----

struct Corr {
  double rot, vert, dist, dx, dy, voff, hoff, focal_d, focal_s;
  int min_i, max_i;
};

Corr corrOf(int i) {  // non-trivial, different for every laser (cm and degrees, as db.xml)
  return {-5.0 + 0.17 * i,
          2.0 - 0.42 * i,
          100.0 + 3.0 * std::sin(i),
          105.0 + 2.0 * std::cos(i),
          98.0 + 1.5 * std::sin(2.0 * i),
          19.0 + 0.1 * i,
          (i % 2 ? 2.6 : -2.6),
          i % 3 == 0 ? 0.0 : 1500.0 + 10 * i,
          i % 3 == 0 ? 0.0 : 0.9 + 0.01 * i,
          i % 5,
          250 - i % 7};
}

std::string dbXml(int lasers, const std::string& bad_value = "") {
  std::ostringstream x;
  x.precision(10);
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"yes\" ?>\n<!DOCTYPE "
       "boost_serialization>\n"
    << "<boost_serialization signature=\"serialization::archive\" version=\"4\">\n"
    << "<DB class_id=\"0\" tracking_level=\"0\" version=\"0\">\n\t<distLSB_>0.2</distLSB_>\n"
    << "\t<enabled_ class_id=\"5\" tracking_level=\"0\" version=\"0\">\n\t\t<count>" << lasers
    << "</count>\n";
  for (int i = 0; i < lasers; ++i) x << "\t\t<item>" << (i == 63 ? 0 : 1) << "</item>\n";
  x << "\t</enabled_>\n\t<minIntensity_>\n\t\t<count>" << lasers << "</count>\n";
  for (int i = 0; i < lasers; ++i) x << "\t\t<item>" << corrOf(i).min_i << "</item>\n";
  x << "\t</minIntensity_>\n\t<maxIntensity_>\n\t\t<count>" << lasers << "</count>\n";
  for (int i = 0; i < lasers; ++i) x << "\t\t<item>" << corrOf(i).max_i << "</item>\n";
  x << "\t</maxIntensity_>\n\t<points_ class_id=\"8\" tracking_level=\"0\" "
       "version=\"0\">\n\t\t<count>"
    << lasers << "</count>\n\t\t<item_version>1</item_version>\n";
  for (int i = 0; i < lasers; ++i) {
    const Corr c = corrOf(i);
    x << "\t\t<item class_id=\"9\" tracking_level=\"0\" version=\"1\">\n\t\t\t<px class_id=\"10\" "
         "tracking_level=\"0\" version=\"1\">\n"
      << "\t\t\t\t<id_>" << i << "</id_>\n"
      << "\t\t\t\t<rotCorrection_>" << c.rot << "</rotCorrection_>\n"
      << "\t\t\t\t<vertCorrection_>"
      << (i == 5 && !bad_value.empty() ? bad_value : std::to_string(c.vert))
      << "</vertCorrection_>\n"
      << "\t\t\t\t<distCorrection_>" << c.dist << "</distCorrection_>\n"
      << "\t\t\t\t<distCorrectionX_>" << c.dx << "</distCorrectionX_>\n"
      << "\t\t\t\t<distCorrectionY_>" << c.dy << "</distCorrectionY_>\n"
      << "\t\t\t\t<vertOffsetCorrection_>" << c.voff << "</vertOffsetCorrection_>\n"
      << "\t\t\t\t<horizOffsetCorrection_>" << c.hoff << "</horizOffsetCorrection_>\n"
      << "\t\t\t\t<focalDistance_>" << c.focal_d << "</focalDistance_>\n"
      << "\t\t\t\t<focalSlope_>" << c.focal_s << "</focalSlope_>\n"
      << "\t\t\t</px>\n\t\t</item>\n";
  }
  x << "\t</points_>\n</DB>\n</boost_serialization>\n";
  return x.str();
}

std::uint16_t hdl64Range(int packet, int block, int j) {
  return static_cast<std::uint16_t>(1500 + 37 * j + 11 * block + 5 * packet);  // 3 to 8 m
}

// 35 packets of 6 columns (upper + lower block at one azimuth), 6 degrees a column from
// 180 degrees: wraps after columns 30, 90 and 150.
std::string hdl64Capture() {
  std::vector<std::string> payloads;
  for (int k = 0; k < 35; ++k) {
    std::vector<std::uint16_t> ids, az;
    for (int b = 0; b < 12; ++b) {
      ids.push_back(b % 2 ? 0xDDFF : 0xEEFF);
      az.push_back(static_cast<std::uint16_t>((18000 + 600 * (k * 6 + b / 2)) % 36000));
    }
    payloads.push_back(cap::velodynePayload(
        ids, az, [&](int b, int j) { return hdl64Range(k, b, j); },
        static_cast<std::uint32_t>(288 * k), 0xA0,
        0x11));  // S2 status bytes, not return mode / product
  }
  return captureOf(payloads, 288);
}

// The HDL-64E S2 manual's correction of one measurement, in double precision: the
// azimuth less the rotational correction, the two-point distance correction along x and
// y, the vertical and horizontal offsets; Velodyne's frame (y forward, x right) turned
// to ours (x forward, y left).
Eigen::Vector3d expected64(int laser, double azimuth_deg, double raw) {
  const Corr c = corrOf(laser);
  const double a = (azimuth_deg - c.rot) * M_PI / 180, v = c.vert * M_PI / 180;
  const double d = raw * 0.002 + c.dist / 100, voff = c.voff / 100, hoff = c.hoff / 100;
  const double xy0 = d * std::cos(v) - voff * std::sin(v);
  const double xx = std::abs(xy0 * std::sin(a) - hoff * std::cos(a));
  const double yy = std::abs(xy0 * std::cos(a) + hoff * std::sin(a));
  const double dist = c.dist / 100, dx = c.dx / 100, dy = c.dy / 100;
  const double corr_x = (dist - dx) * (xx - 2.4) / (25.04 - 2.4) + dx - dist;
  const double corr_y = (dist - dy) * (yy - 1.93) / (25.04 - 1.93) + dy - dist;
  const double x =
      ((d + corr_x) * std::cos(v) - voff * std::sin(v)) * std::sin(a) - hoff * std::cos(a);
  const double y =
      ((d + corr_y) * std::cos(v) - voff * std::sin(v)) * std::cos(a) + hoff * std::sin(a);
  const double z = (d + corr_y) * std::sin(v) + voff * std::cos(v);
  return {y, -x, z};
}

// A VLP-16 / HDL-32E packet sequence: `packets` packets from azimuth az0, `step` 0.01
// degree a block, device times every period_us.
std::vector<std::string> spinning(int packets, int az0, int step, double period_us,
                                  std::uint8_t return_byte, std::uint8_t product,
                                  bool dual = false) {
  std::vector<std::string> out;
  for (int k = 0; k < packets; ++k) {
    std::vector<std::uint16_t> ids(12, 0xEEFF), az;
    for (int b = 0; b < 12; ++b) {
      const int column = dual ? k * 6 + b / 2 : k * 12 + b;
      az.push_back(static_cast<std::uint16_t>((az0 + step * column) % 36000));
    }
    out.push_back(cap::velodynePayload(
        ids, az,
        [&](int b, int j) {
          // Dual: the second block of a pair repeats the first for even channels.
          const int base = 2000 + 10 * (j % 16);
          return static_cast<std::uint16_t>(dual && b % 2 && j % 2 ? base + 500 : base);
        },
        static_cast<std::uint32_t>(std::llround(k * period_us)), return_byte, product));
  }
  return out;
}

}  // namespace

class TestVelodyne : public QObject {
  Q_OBJECT

 private slots:
  void vlp16IsToldFromItsPacketsNotItsProductByte() {
    WL_REQUIRE_DATA(kVlp16);
    const CaptureSummary s = summarizeCapture(data(kVlp16), {});
    QVERIFY2(s.sensor.find("VLP-16") != std::string::npos, s.sensor.c_str());
    QVERIFY2(s.how.find("says HDL-32E (not trusted)") != std::string::npos, s.how.c_str());
    // The file is named "50 frames": 50 whole revolutions and a part at each end.
    QCOMPARE(s.complete_frames, std::uint64_t(50));
    QCOMPARE(s.partial_frames, std::uint64_t(2));
    QVERIFY2(std::abs(s.rotation_hz - 20.0) < 0.2, qPrintable(QString::number(s.rotation_hz)));
    // VLP-16 manual: 754 packets/s single return, 384 measurements (12 blocks x 2
    // firings x 16 lasers) a packet, so 754 x 384 / 20 Hz = 14,477 a revolution.
    QVERIFY2(std::abs(s.packet_rate_hz - 753.6) < 7, qPrintable(QString::number(s.packet_rate_hz)));
    QVERIFY2(std::abs(s.nominal_packet_rate_hz - 753.6) < 0.5, "nominal rate");
    const double per_rev = 384.0 * 753.6 / s.rotation_hz;
    QVERIFY2(std::abs(s.measurements_median - per_rev) < 0.01 * per_rev,
             qPrintable(QString::number(s.measurements_median)));
    QVERIFY(s.points_median > 0.9 * s.measurements_median);  // an indoor scene: most return
    QVERIFY(s.points_max <= static_cast<std::uint64_t>(s.measurements_median + 400));
    // Ranges within the VLP-16's 100 m; no return closer than its blind zone.
    QVERIFY2(s.range_max_m < 100 && s.range_min_m > 0.3,
             qPrintable(QString("%1 %2").arg(s.range_min_m).arg(s.range_max_m)));
    QCOMPARE(s.stats.position_packets, std::uint64_t(367));
    QCOMPARE(s.position_fixes, std::uint64_t(0));                  // PROVENANCE.txt: NMEA empty
    QCOMPARE(s.stats.udp.ip_length_repaired, std::uint64_t(367));  // the firmware's IP length
    QCOMPARE(s.stats.dropped, std::uint64_t(0));
    QCOMPARE(s.stats.data_packets, std::uint64_t(1902));
  }

  void vlp16ModelGivenByTheUserIsKeptAndQuestioned() {
    WL_REQUIRE_DATA(kVlp16);
    CaptureOptions o;
    o.model = "HDL-32E";
    CaptureReader r(data(kVlp16), o);
    QVERIFY(r.sensor().find("HDL-32E") != std::string::npos);
    QVERIFY2(r.how().find("given by the user; the packets look like a VLP-16") != std::string::npos,
             r.how().c_str());
  }

  void hdl32RealCapture() {
    WL_REQUIRE_DATA(kHdl32);
    const CaptureSummary s = summarizeCapture(data(kHdl32), {});
    QVERIFY2(s.sensor.find("HDL-32E (strongest") != std::string::npos, s.sensor.c_str());
    QVERIFY2(s.how.find("(agrees)") != std::string::npos, s.how.c_str());
    // PROVENANCE.txt: ~11.8 Hz, ~17.6 revolutions in 1.494 s.
    QCOMPARE(s.complete_frames, std::uint64_t(17));
    QCOMPARE(s.partial_frames, std::uint64_t(2));
    QVERIFY2(s.rotation_hz > 10 && s.rotation_hz < 12.5,
             qPrintable(QString::number(s.rotation_hz)));
    // HDL-32E manual: 1808 packets/s, 384 measurements (12 firings x 32 lasers) a packet.
    QVERIFY2(std::abs(s.packet_rate_hz - 1808.4) < 18,
             qPrintable(QString::number(s.packet_rate_hz)));
    const double per_rev = 384.0 * 1808.4 / s.rotation_hz;
    QVERIFY2(std::abs(s.measurements_median - per_rev) < 0.01 * per_rev,
             qPrintable(QString::number(s.measurements_median)));
    // Ranges: the 16-bit field in 2 mm reaches 131 m; the median is street scale.
    QVERIFY2(s.range_max_m < 131.1 && s.range_min_m > 0.5, "ranges");
    QVERIFY2(s.range_median_m > 2 && s.range_median_m < 70,
             qPrintable(QString::number(s.range_median_m)));
    QCOMPARE(s.stats.position_packets, std::uint64_t(299));
    QCOMPARE(s.position_fixes, std::uint64_t(299));
    QVERIFY(s.first_position.rfind("$GPRMC,220632,A,3707.8324,N,12139.2864,W,000.0", 0) == 0);
    QCOMPARE(s.stats.data_packets, std::uint64_t(2702));
  }

  void hdl32PointsFollowTheManualsGeometryAndTiming() {
    WL_REQUIRE_DATA(kHdl32);
    const std::string raw = wl::test::slurp(data(kHdl32));
    // The first record is a data packet (PROVENANCE.txt); its payload after 24 + 16 + 42 bytes.
    const char* p = raw.data() + 24 + 16 + 42;
    auto u16 = [](const char* q) {
      return static_cast<int>(static_cast<unsigned char>(q[0]) |
                              (static_cast<unsigned char>(q[1]) << 8));
    };
    CaptureReader r(data(kHdl32), {});
    LidarFrame f;
    QVERIFY(r.next(f));
    const double az0 = u16(p + 2) * 0.01, az1 = u16(p + 102) * 0.01;
    const double elevation[32] = {-30.67, -9.33, -29.33, -8.00, -28.00, -6.67, -26.67, -5.33,
                                  -25.33, -4.00, -24.00, -2.67, -22.67, -1.33, -21.33, 0.00,
                                  -20.00, 1.33,  -18.67, 2.67,  -17.33, 4.00,  -16.00, 5.33,
                                  -14.67, 6.67,  -13.33, 8.00,  -12.00, 9.33,  -10.67, 10.67};
    std::size_t k = 0;  // frame points in order: block 0's returns first
    int checked = 0;
    for (int j = 0; j < 32; ++j) {
      const int d = u16(p + 4 + 3 * j);
      if (d == 0) continue;
      const double rng = d * 0.002, e = elevation[j] * M_PI / 180;
      const double a = (az0 + (az1 - az0) * j * 1.152 / 46.08) * M_PI / 180;
      const Eigen::Vector3d want(rng * std::cos(e) * std::cos(a), -rng * std::cos(e) * std::sin(a),
                                 rng * std::sin(e));
      QCOMPARE(int(f.laser[k]), j);
      const double err = (f.points[k].cast<double>() - want).norm();
      QVERIFY2(err < 1e-3 + rng * 2e-4, qPrintable(QString("laser %1: %2 m").arg(j).arg(err)));
      QVERIFY(std::abs(f.time_s[k] - j * 1.152e-6) < 1e-7);
      QCOMPARE(f.intensity[k], float(static_cast<unsigned char>(p[4 + 3 * j + 2])));
      ++k;
      ++checked;
    }
    QVERIFY(checked > 10);
    // Every point of a complete frame lies within its revolution.
    while (r.next(f) && !f.complete) {
    }
    QVERIFY(f.complete);
    for (float t : f.time_s) QVERIFY(t >= 0 && t < 0.09);
    QVERIFY(f.azimuth_covered_deg > 359);
  }

  void hdl64WithDbXmlCorrections() {
    const fs::path dir = wl::test::scratchDir("velodyne_hdl64");
    const fs::path xml = dir / "db.xml";
    wl::test::spit(xml, dbXml(64));
    const VelodyneCalibration cal = readVelodyneDbXml(xml);
    QCOMPARE(cal.lasers.size(), std::size_t(64));
    QCOMPARE(cal.model, VelodyneModel::Hdl64);
    QVERIFY(!cal.lasers[63].enabled);
    QVERIFY(std::abs(cal.lasers[10].dist_x_m - corrOf(10).dx / 100) < 1e-9);
    const std::string bytes = hdl64Capture();
    CaptureOptions o;
    o.calibration = xml;
    CaptureReader* r = nullptr;
    const std::vector<LidarFrame> frames = decodeAll(bytes, o, &r);
    QVERIFY2(r->sensor().find("HDL-64E") != std::string::npos, r->sensor().c_str());
    QVERIFY2(r->how().find("lower-block") != std::string::npos, r->how().c_str());
    QCOMPARE(frames.size(), std::size_t(4));
    QVERIFY(!frames[0].complete && frames[1].complete && frames[2].complete && !frames[3].complete);
    // Every point against the manual's corrections (laser 63 is disabled: absent).
    std::size_t n = 0;
    double worst = 0;
    for (const LidarFrame& f : frames)
      for (std::size_t i = 0; i < f.size(); ++i) {
        const int laser = f.laser[i];
        QVERIFY(laser != 63);
        // Recover the column from the time: 48 us a column, 6 a packet (288 us).
        const double t_us = (f.start_s + f.time_s[i] - frames[0].start_s) * 1e6;
        const int column = static_cast<int>(std::lround(t_us / 48.0));
        const int packet = column / 6, block = 2 * (column % 6) + (laser >= 32);
        const double az = ((18000 + 600 * column) % 36000) * 0.01;
        const Eigen::Vector3d want = expected64(laser, az, hdl64Range(packet, block, laser % 32));
        worst = std::max(worst, (f.points[i].cast<double>() - want).norm());
        ++n;
      }
    QCOMPARE(n, std::size_t(35 * 6 * 63));
    QVERIFY2(worst < 1e-3, qPrintable(QString("worst %1 m").arg(worst)));  // float vs double
    // The focal intensity correction, clamped to the laser's min / max (laser 4: slope 0.94).
    const LidarFrame& f = frames[1];
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (f.laser[i] != 4) continue;
      const Corr c = corrOf(4);
      const double t_us = (f.start_s + f.time_s[i] - frames[0].start_s) * 1e6;
      const int column = static_cast<int>(std::lround(t_us / 48.0));
      const int packet = column / 6, block = 2 * (column % 6);
      const double raw = hdl64Range(packet, block, 4);
      const double focal = 256 * std::pow(1 - c.focal_d / 13100, 2);
      double want =
          (block * 7 + 4) % 256 + c.focal_s * std::abs(focal - 256 * std::pow(1 - raw / 65535, 2));
      want = std::clamp(want, double(c.min_i), double(c.max_i));
      QVERIFY2(std::abs(f.intensity[i] - want) < 0.01, qPrintable(QString::number(f.intensity[i])));
      break;
    }
  }

  void hdl64NeedsItsCalibration() {
    const std::string bytes = hdl64Capture();
    wl::test::expectInputError([&] { decodeAll(bytes, {}); }, "synthetic.pcap", std::nullopt,
                               "needs the sensor's db.xml calibration", false);
    const fs::path dir = wl::test::scratchDir("velodyne_hdl64_bad");
    const fs::path short_xml = dir / "db63.xml", bad_xml = dir / "dbbad.xml";
    wl::test::spit(short_xml, dbXml(63));
    wl::test::spit(bad_xml, dbXml(64, "1.5deg"));
    wl::test::expectInputError([&] { readVelodyneDbXml(short_xml); }, short_xml, std::nullopt,
                               "63 laser entries");
    const std::string text = dbXml(64, "1.5deg");
    const std::size_t at = text.find("1.5deg");
    wl::test::expectInputError([&] { readVelodyneDbXml(bad_xml); }, bad_xml, at,
                               "not a finite number");
    // A db.xml of another model's laser count is refused, naming the db.xml.
    const fs::path xml32 = dir / "db32.xml";
    wl::test::spit(xml32, dbXml(32));
    CaptureOptions o;
    o.calibration = xml32;
    wl::test::expectInputError([&] { decodeAll(bytes, o); }, xml32, std::nullopt,
                               "a calibration of 32 lasers for a capture of a HDL-64E S2", false);
    wl::test::expectInputError([&] { readVelodyneDbXml(dir / "missing.xml"); }, dir / "missing.xml",
                               std::nullopt, "cannot open", false);
  }

  void dualReturnVlp16() {
    // VLP-16 dual: blocks in pairs at one azimuth, 6 firing pairs a packet (663.552 us).
    const std::vector<std::string> p = spinning(80, 0, 40, 663.552, 0x39, 0x22, true);
    CaptureReader* r = nullptr;
    const std::vector<LidarFrame> frames = decodeAll(captureOf(p, 663.552), {}, &r);
    QVERIFY2(r->sensor().find("VLP-16 (dual") != std::string::npos, r->sensor().c_str());
    std::size_t second = 0, first = 0;
    for (const LidarFrame& f : frames)
      for (std::size_t i = 0; i < f.size(); ++i) (f.return_index[i] ? second : first) += 1;
    // Each firing pair: 32 first returns; the 16 odd channels differ in the second block.
    QCOMPARE(first, std::size_t(80 * 6 * 32));
    QCOMPARE(second, std::size_t(80 * 6 * 16));
  }

  void lostAndLatePacketsAreCounted() {
    std::vector<std::string> p = spinning(40, 0, 20, 552.96, 0x37, 0x21);
    std::vector<std::string> sent;
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (k == 10) continue;  // lost
      if (k == 20) {          // 21 before 20
        sent.push_back(p[21]);
        sent.push_back(p[20]);
        ++k;
        continue;
      }
      sent.push_back(p[k]);
    }
    CaptureReader* r = nullptr;
    decodeAll(captureOf(sent, 552.96), {}, &r);
    QVERIFY2(r->sensor().find("HDL-32E") != std::string::npos, r->sensor().c_str());
    QCOMPARE(r->stats().dropped, std::uint64_t(1));
    QCOMPARE(r->stats().out_of_order, std::uint64_t(1));
    QCOMPARE(r->stats().data_packets, std::uint64_t(39));
  }

  void framesAreCutAtTheAzimuthWrap() {
    // VLP-16 single: 12 blocks of 0.4 degrees (two firings each) a packet, from 300
    // degrees: the azimuth wraps in packets 12 and 87 of 100.
    const std::vector<std::string> p = spinning(100, 30000, 40, 1327.104, 0x37, 0x22);
    const std::vector<LidarFrame> frames = decodeAll(captureOf(p, 1327.104), {});
    QCOMPARE(frames.size(), std::size_t(3));
    QVERIFY(!frames[0].complete && frames[1].complete && !frames[2].complete);
    QCOMPARE(frames[1].measurements, std::uint64_t(900 * 32));  // 900 blocks a revolution
    QVERIFY(std::abs(frames[1].azimuth_covered_deg - 359.6) < 0.01);
    // Per-point time: block b, sequence s, laser l at 110.592 b + 55.296 s + 2.304 l us.
    QVERIFY(std::abs(velodyneFiringOffsetUs(VelodyneModel::Vlp16, ReturnMode::Strongest, 3, 17) -
                     (3 * 110.592 + 55.296 + 2.304)) < 1e-9);
  }

  void aHeadThatDoesNotTurnGivesBoundedIncompleteFrames() {
    // 20,005 packets at one azimuth: cut after 20,000 packets (core/capture/velodyne.cpp).
    const std::vector<std::string> p = spinning(20005, 9000, 0, 552.96, 0x37, 0x21);
    const std::vector<LidarFrame> frames = decodeAll(captureOf(p, 552.96), {});
    QCOMPARE(frames.size(), std::size_t(2));
    QCOMPARE(frames[0].data_packets, std::uint64_t(20000));
    QVERIFY(!frames[0].complete && !frames[1].complete);
  }

  void otherPortsAreCountedAndNamed() {
    const std::vector<std::string> p = spinning(5, 0, 20, 552.96, 0x37, 0x21);
    const std::string bytes = captureOf(p, 552.96, 2370);
    wl::test::expectInputError([&] { decodeAll(bytes, {}); }, "synthetic.pcap", std::nullopt,
                               "most to port 2370: 5", false);
    CaptureOptions o;
    o.ports = {2370};
    CaptureReader* r = nullptr;
    decodeAll(bytes, o, &r);
    QCOMPARE(r->stats().data_packets, std::uint64_t(5));
  }
};

QTEST_APPLESS_MAIN(TestVelodyne)
#include "test_velodyne.moc"
