// ScanSequence: mission and folder inputs, timestamp sources in documented order,
// natural file order, mixed formats, and streaming (open never reads point data).
#include <cmath>

#include "core/io/kitti_bin.hpp"
#include "core/io/pcd.hpp"
#include "core/io/ply.hpp"
#include "core/io/read_cloud.hpp"
#include "core/io/scan_sequence.hpp"
#include "io_test_util.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

PointCloud smallCloud(int n, float z) {
  PointCloud c;
  for (int i = 0; i < n; ++i) c.points.emplace_back(static_cast<float>(i), 0.0f, z);
  c.intensity.assign(static_cast<std::size_t>(n), 1.0f);
  return c;
}

}  // namespace

class TestScanSequence : public QObject {
  Q_OBJECT

 private slots:
  void folderNaturalOrderAndRate() {
    const auto dir = test::scratchDir("seq_rate");
    for (int i : {10, 2, 1, 0})  // "scan10" after "scan2"
      writePcd(dir / ("scan" + std::to_string(i) + ".pcd"),
               smallCloud(i + 1, static_cast<float>(i)));
    test::spit(dir / "README.txt", "not a scan");  // other files are ignored
    const auto seq = ScanSequence::open(dir);
    QCOMPARE(seq.size(), std::size_t{4});
    QCOMPARE(seq.file(2).filename().string(), std::string("scan2.pcd"));
    QCOMPARE(seq.file(3).filename().string(), std::string("scan10.pcd"));
    QVERIFY(seq.file(0).is_absolute());
    QVERIFY(seq.timeSource() == ScanSequence::TimeSource::Rate);  // small numbers are indices
    QCOMPARE(seq.timestamp(3), 0.3);                              // index / 10 Hz
    const PointCloud c = seq.load(3);
    QCOMPARE(c.size(), std::size_t{11});
    QCOMPARE(c.timestamp_s, 0.3);
    QVERIFY(!seq.mission().has_value());
  }

  void sideFileTimestamps() {
    const auto dir = test::scratchDir("seq_side");
    for (int i = 0; i < 3; ++i)
      writeKittiBin(dir / ("00000" + std::to_string(i) + ".bin"), smallCloud(3, 0));
    test::spit(dir / "timestamps.txt", "# seconds\n12.5\n12.6\n12.75\n");
    const auto seq = ScanSequence::open(dir);
    QVERIFY(seq.timeSource() == ScanSequence::TimeSource::SideFile);
    QCOMPARE(seq.timestamp(2), 12.75);
    QCOMPARE(seq.load(1).timestamp_s, 12.6);
    test::spit(dir / "timestamps.txt", "12.5\n12.6\n");  // one line missing
    test::expectInputError([&] { ScanSequence::open(dir); }, dir / "timestamps.txt", std::nullopt,
                           "3 scan files", false);
    test::spit(dir / "timestamps.txt", "1\n3\n2\n");
    test::expectInputError([&] { ScanSequence::open(dir); }, dir / "timestamps.txt", 4,
                           "increasing");
  }

  void fileNameTimestamps() {
    const auto dir = test::scratchDir("seq_names");
    writePlyCloud(dir / "1317396662.100000.ply", smallCloud(2, 0));
    writePlyCloud(dir / "1317396662.200000.ply", smallCloud(2, 0));
    const auto seq = ScanSequence::open(dir);
    QVERIFY(seq.timeSource() == ScanSequence::TimeSource::FileName);
    QVERIFY(std::abs(seq.timestamp(1) - 1317396662.2) < 1e-6);
    const auto dir2 = test::scratchDir("seq_names_ns");  // integer nanoseconds
    writePcd(dir2 / "cloud_1700000000123456789.pcd", smallCloud(2, 0));
    writePcd(dir2 / "cloud_1700000000223456789.pcd", smallCloud(2, 0));
    const auto ns = ScanSequence::open(dir2);
    QVERIFY(ns.timeSource() == ScanSequence::TimeSource::FileName);
    QVERIFY(std::abs(ns.timestamp(1) - ns.timestamp(0) - 0.1) < 1e-6);
  }

  void missionInput() {
    const auto dir = test::scratchDir("seq_mission");
    fs::create_directories(dir / "lidar");
    Mission m;
    m.root = dir;
    m.name = "m";
    m.lidar_model = "Velodyne HDL-64E S2";
    for (int i = 0; i < 3; ++i) {
      const fs::path rel = fs::path("lidar") / ("00000" + std::to_string(i) + ".pcd");
      writePcd(dir / rel, smallCloud(5 + i, 0));
      m.scans.push_back({rel, 100.0 + 0.1 * i});
    }
    writeMissionJson(m);
    const auto seq = ScanSequence::open(dir);
    QCOMPARE(seq.size(), std::size_t{3});
    QCOMPARE(seq.sensor(), std::string("Velodyne HDL-64E S2"));
    QVERIFY(seq.mission().has_value());
    QVERIFY(seq.timeSource() == ScanSequence::TimeSource::Mission);
    QCOMPARE(seq.timestamp(2), 100.2);
    QCOMPARE(seq.load(2).size(), std::size_t{7});
    QVERIFY_THROWS_EXCEPTION(UsageError, seq.load(3));
  }

  void singleFile() {
    const auto dir = test::scratchDir("seq_single");
    writePcd(dir / "one.pcd", smallCloud(4, 0));
    const auto seq = ScanSequence::open(dir / "one.pcd");
    QCOMPARE(seq.size(), std::size_t{1});
    QCOMPARE(seq.load(0).size(), std::size_t{4});
  }

  // Decision (docs/formats.md): a folder holding two scan formats is an error that
  // names both, rather than a guess at which files are the scans.
  void mixedFormats() {
    const auto dir = test::scratchDir("seq_mixed");
    writePcd(dir / "a.pcd", smallCloud(2, 0));
    writePcd(dir / "b.pcd", smallCloud(2, 0));
    writePlyCloud(dir / "c.ply", smallCloud(2, 0));
    const std::string msg =
        test::expectInputError([&] { ScanSequence::open(dir); }, dir, std::nullopt, "mixed", false);
    QVERIFY(msg.find("2 pcd") != std::string::npos);
    QVERIFY(msg.find("1 ply") != std::string::npos);
  }

  void emptyAndMissing() {
    const auto dir = test::scratchDir("seq_empty");
    test::expectInputError([&] { ScanSequence::open(dir); }, dir, std::nullopt, "no scan files",
                           false);
    test::expectInputError([&] { ScanSequence::open(dir / "nope"); }, dir / "nope", std::nullopt,
                           "no such", false);
    test::spit(dir / "x.txt", "hello");
    test::expectInputError([&] { ScanSequence::open(dir / "x.txt"); }, dir / "x.txt", std::nullopt,
                           "not a scan", false);
  }

  // 1,000 scans: open() lists them without reading point data. Proof without timing:
  // every payload is corrupt (the header promises 100 points, the file holds none), yet
  // open() succeeds; load() of any of them then fails with the file and offset.
  void thousandScansStream() {
    const auto dir = test::scratchDir("seq_1000");
    const std::string header =
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 100\nHEIGHT "
        "1\nPOINTS 100\nDATA binary\n";
    for (int i = 0; i < 1000; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "%06d.pcd", i);
      test::spit(dir / name, header);
    }
    const auto seq = ScanSequence::open(dir);
    QCOMPARE(seq.size(), std::size_t{1000});
    QCOMPARE(seq.file(999).filename().string(), std::string("000999.pcd"));
    QCOMPARE(seq.timestamp(999), 99.9);
    test::expectInputError([&] { seq.load(500); }, seq.file(500), header.size(), "truncated");
    // Repairing one file makes exactly that one loadable.
    writePcd(seq.file(7), smallCloud(100, 1));
    QCOMPARE(seq.load(7).size(), std::size_t{100});
  }
};

QTEST_APPLESS_MAIN(TestScanSequence)
#include "test_scan_sequence.moc"
