// Ouster decoding (core/capture/ouster.hpp; docs/formats.md "Ouster packets") on the
// real OS-1-128 capture of ../shared/data/ouster_pcap_with_poses (3 frames of 1024
// columns x 128 beams, RNG15_RFL8_NIR8) with its metadata JSON, one pixel against the
// software manual's range-to-XYZ formula evaluated here from the file's own bytes, a
// LEGACY-profile capture built from the packet layout, and bad metadata.
#include <QtTest>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/capture/capture_summary.hpp"
#include "core/capture/ouster.hpp"
#include "core/io/mapped_file.hpp"
#include "tests/capture/capture_test_util.hpp"

namespace fs = std::filesystem;
using namespace wl;
using namespace wl::capture;
namespace cap = wl::test::cap;

namespace {

const char* kPcap = "ouster_pcap_with_poses/OS-1-128_v2.3.0_1024x10_lb_n3.pcap";
const char* kJson = "ouster_pcap_with_poses/OS-1-128_v2.3.0_1024x10.json";

fs::path data(const char* rel) { return wl::test::dataDir() / rel; }

// The manual's formula for column m, beam b at range r (metres), sensor frame.
Eigen::Vector3d manualXyz(const nlohmann::json& j, int m, int b, double r) {
  const double w = j["data_format"]["columns_per_frame"];
  const double enc = 2 * M_PI * (1 - m / w);
  const double az = -static_cast<double>(j["beam_azimuth_angles"][b]) * M_PI / 180;
  const double alt = static_cast<double>(j["beam_altitude_angles"][b]) * M_PI / 180;
  const double n = static_cast<double>(j["lidar_origin_to_beam_origin_mm"]) / 1000;
  const Eigen::Vector3d lidar((r - n) * std::cos(enc + az) * std::cos(alt) + n * std::cos(enc),
                              (r - n) * std::sin(enc + az) * std::cos(alt) + n * std::sin(enc),
                              (r - n) * std::sin(alt));
  Eigen::Matrix4d t;
  for (int i = 0; i < 16; ++i) t(i / 4, i % 4) = j["lidar_to_sensor_transform"][i];
  return t.topLeftCorner<3, 3>() * lidar + t.topRightCorner<3, 1>() / 1000;
}

std::string legacyMetadata() {
  nlohmann::json j;
  j["prod_line"] = "OS-0-16";
  j["lidar_mode"] = "512x20";
  j["data_format"] = {{"columns_per_frame", 512},
                      {"columns_per_packet", 16},
                      {"pixels_per_column", 16},
                      {"udp_profile_lidar", "LEGACY"}};
  std::vector<double> alt, az;
  for (int b = 0; b < 16; ++b) {
    alt.push_back(15 - 2.0 * b);
    az.push_back(b % 2 ? 1.5 : -1.5);
  }
  j["beam_altitude_angles"] = alt;
  j["beam_azimuth_angles"] = az;
  j["lidar_origin_to_beam_origin_mm"] = 12.0;
  j["lidar_to_sensor_transform"] = {-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 36.18, 0, 0, 0, 1};
  return j.dump();
}

// LEGACY packets: 16 columns of (timestamp u64, measurement id u16, frame id u16,
// encoder u32, 16 pixels x (range u32 mm, reflectivity u16, signal u16, nir u16, 2
// unused), status u32 0xffffffff).
std::string legacyPacket(int frame_id, int first_column, std::uint64_t t_ns) {
  std::string p;
  for (int c = first_column; c < first_column + 16; ++c) {
    cap::le(p, t_ns + static_cast<std::uint64_t>(c) * 97656, 8);
    cap::le(p, static_cast<std::uint64_t>(c), 2);
    cap::le(p, static_cast<std::uint64_t>(frame_id), 2);
    cap::le(p, static_cast<std::uint64_t>(c) * 176, 4);
    for (int b = 0; b < 16; ++b) {
      cap::le(p, b == 3 ? 0 : 4000 + 10 * b + c, 4);  // beam 3: no return
      cap::le(p, static_cast<std::uint64_t>(b + 1), 2);
      cap::le(p, 0, 2);
      cap::le(p, 0, 2);
      cap::le(p, 0, 2);
    }
    cap::le(p, 0xFFFFFFFF, 4);
  }
  return p;
}

}  // namespace

class TestOuster : public QObject {
  Q_OBJECT

 private slots:
  void realCaptureHoldsThreeFullFrames() {
    WL_REQUIRE_DATA(kPcap);
    const CaptureSummary s = summarizeCapture(data(kPcap), {});  // metadata found beside
    QVERIFY2(s.sensor.find("OS-1-128 (RNG15_RFL8_NIR8, 1024 x 128)") != std::string::npos,
             s.sensor.c_str());
    QVERIFY(s.calibration.find("OS-1-128_v2.3.0_1024x10.json") != std::string::npos);
    QCOMPARE(s.frames, std::uint64_t(3));
    QCOMPARE(s.complete_frames, std::uint64_t(3));
    QCOMPARE(s.measurements_median, 128.0 * 1024);
    QVERIFY(s.points_min > 0.7 * 131072 && s.points_max <= 131072);
    // PROVENANCE.txt: 192 lidar + 30 IMU packets; 1024x10: 10 Hz, 640 packets/s.
    QCOMPARE(s.stats.data_packets, std::uint64_t(192));
    QCOMPARE(s.stats.position_packets, std::uint64_t(30));
    QVERIFY2(std::abs(s.rotation_hz - 10) < 0.05, qPrintable(QString::number(s.rotation_hz)));
    QCOMPARE(s.nominal_packet_rate_hz, 640.0);
    // Ranges: the 15-bit field in 8 mm reaches 262 m.
    QVERIFY(s.range_max_m < 262.2 && s.range_min_m > 0.3);
    QCOMPARE(s.stats.dropped, std::uint64_t(0));
  }

  void pixelsFollowTheManualsFormula() {
    WL_REQUIRE_DATA(kPcap);
    const nlohmann::json j = nlohmann::json::parse(wl::test::slurp(data(kJson)));
    const std::string raw = wl::test::slurp(data(kPcap));
    // The first lidar packet in the file: walk the records to the first to port 7502.
    std::size_t at = 24;
    const char* payload = nullptr;
    while (at + 16 < raw.size()) {
      const char* rec = raw.data() + at;
      const auto cl = static_cast<std::uint32_t>(static_cast<unsigned char>(rec[8]) |
                                                 (static_cast<unsigned char>(rec[9]) << 8) |
                                                 (static_cast<unsigned char>(rec[10]) << 16));
      const char* f = rec + 16;
      const int port = (static_cast<unsigned char>(f[36]) << 8) | static_cast<unsigned char>(f[37]);
      if (port == 7502) {
        payload = f + 42;
        break;
      }
      at += 16 + cl;
    }
    QVERIFY(payload);
    auto u16 = [](const char* q) {
      return static_cast<unsigned>(static_cast<unsigned char>(q[0]) |
                                   (static_cast<unsigned char>(q[1]) << 8));
    };
    // Packet header 32 bytes; 16 columns of a 12-byte header (measurement id at 8) and
    // 128 x 4 bytes.
    CaptureReader r(data(kPcap), {});
    LidarFrame f;
    QVERIFY(r.next(f));
    std::size_t k = 0;
    int checked = 0;
    for (int c = 0; c < 16; ++c) {
      const char* col = payload + 32 + c * (12 + 128 * 4);
      const int m = static_cast<int>(u16(col + 8));
      for (int b = 0; b < 128; ++b) {
        const double range = (u16(col + 12 + 4 * b) & 0x7FFF) * 0.008;
        if (range == 0) continue;
        QCOMPARE(int(f.laser[k]), b);
        const double err = (f.points[k].cast<double>() - manualXyz(j, m, b, range)).norm();
        QVERIFY2(err < 1e-4 * range + 1e-4, qPrintable(QString("beam %1: %2 m").arg(b).arg(err)));
        QCOMPARE(f.intensity[k], float(static_cast<unsigned char>(col[12 + 4 * b + 2])));
        ++k;
        ++checked;
      }
    }
    qInfo("%d pixels of the first packet checked", checked);
    QVERIFY(checked > 500);
  }

  void legacyProfile() {
    const fs::path dir = wl::test::scratchDir("ouster_legacy");
    const fs::path meta = dir / "os0.json";
    wl::test::spit(meta, legacyMetadata());
    const OusterMetadata md = readOusterMetadata(meta);
    QCOMPARE(ousterPacketBytes(md), std::size_t(16 * (16 + 16 * 12 + 4)));
    QCOMPARE(md.rotation_hz, 20.0);
    // Frame 7 from column 256 (partial), frame 8 whole, frame 9 up to column 128.
    std::vector<cap::Rec> recs;
    std::int64_t t = 1000000000;
    auto send = [&](int fid, int c0) {
      const std::string p = legacyPacket(fid, c0, static_cast<std::uint64_t>(fid) * 50000000);
      recs.push_back({t, cap::udpFrame(7502, p)});
      t += 1562500;
    };
    for (int c = 256; c < 512; c += 16) send(7, c);
    for (int c = 0; c < 512; c += 16) send(8, c);
    for (int c = 0; c < 128; c += 16) send(9, c);
    const std::string bytes = cap::classicPcap(recs, false, true);
    CaptureOptions o;
    o.calibration = meta;
    CaptureReader r(std::make_unique<MappedFile>("legacy.pcap", bytes.data(), bytes.size()), o);
    std::vector<LidarFrame> frames;
    LidarFrame f;
    while (r.next(f)) frames.push_back(std::move(f));
    QCOMPARE(frames.size(), std::size_t(3));
    QVERIFY(!frames[0].complete && frames[1].complete && !frames[2].complete);
    QCOMPARE(frames[1].measurements, std::uint64_t(512 * 16));
    QCOMPARE(frames[1].size(), std::size_t(512 * 15));  // beam 3 never returns
    // Column 100, beam 5 of frame 8: range 4.150 m + 0.1 mm a column.
    const double range = (4000 + 50 + 100) * 0.001;
    nlohmann::json j = nlohmann::json::parse(legacyMetadata());
    j["data_format"]["columns_per_frame"] = 512;
    const Eigen::Vector3d want = manualXyz(j, 100, 5, range);
    const std::size_t i = 100 * 15 + 4;  // beams 0, 1, 2, 4, 5: the fifth point of column 100
    QCOMPARE(int(frames[1].laser[i]), 5);
    QVERIFY2((frames[1].points[i].cast<double>() - want).norm() < 1e-5, "legacy xyz");
    QCOMPARE(frames[1].intensity[i], 6.0f);
    // Column times: 97,656 ns apart (the sensor's time stamps).
    QVERIFY(std::abs(frames[1].time_s[i] - 100 * 97656e-9) < 1e-6);
  }

  void badMetadataIsNamed() {
    const fs::path dir = wl::test::scratchDir("ouster_bad_meta");
    nlohmann::json j = nlohmann::json::parse(legacyMetadata());
    j.erase("beam_altitude_angles");
    wl::test::spit(dir / "a.json", j.dump());
    wl::test::expectInputError([&] { readOusterMetadata(dir / "a.json"); }, dir / "a.json",
                               std::nullopt, "beam_altitude_angles", false);
    j = nlohmann::json::parse(legacyMetadata());
    j["beam_azimuth_angles"] = {1, 2};
    wl::test::spit(dir / "b.json", j.dump());
    wl::test::expectInputError([&] { readOusterMetadata(dir / "b.json"); }, dir / "b.json",
                               std::nullopt, "16 numbers expected", false);
    j = nlohmann::json::parse(legacyMetadata());
    j["data_format"]["udp_profile_lidar"] = "FUSA_RNG16_RFL8_NIR8_DUAL";
    wl::test::spit(dir / "c.json", j.dump());
    wl::test::expectInputError([&] { readOusterMetadata(dir / "c.json"); }, dir / "c.json",
                               std::nullopt, "is not read", false);
    wl::test::spit(dir / "d.json", "{\"prod_line\": ");
    wl::test::expectInputError([&] { readOusterMetadata(dir / "d.json"); }, dir / "d.json",
                               std::nullopt, "not JSON", false);
    // A capture of Ouster packets with no metadata beside it.
    const std::string bytes =
        cap::classicPcap({{1, cap::udpFrame(7502, std::string(100, '\0'))}}, false, false);
    const fs::path lone = dir / "lone" / "x.pcap";
    fs::create_directories(lone.parent_path());
    wl::test::spit(lone, bytes);
    wl::test::expectInputError([&] { CaptureReader r(lone, {}); }, lone, std::nullopt,
                               "needs its sensor metadata JSON", false);
  }
};

QTEST_APPLESS_MAIN(TestOuster)
#include "test_ouster.moc"
