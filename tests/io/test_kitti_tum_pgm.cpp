// KITTI .bin clouds, TUM trajectories, sonar PGM pings and AtomicFile.
#include <cmath>
#include <limits>
#include <random>

#include "core/io/atomic_file.hpp"
#include "core/io/kitti_bin.hpp"
#include "core/io/sonar_ping.hpp"
#include "core/io/tum.hpp"
#include "io_test_util.hpp"

using namespace wl;
namespace fs = std::filesystem;

class TestKittiTumPgm : public QObject {
  Q_OBJECT

 private slots:
  void kittiRoundTrip() {
    const auto dir = test::scratchDir("kitti");
    PointCloud c;
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(-80, 80);
    for (int i = 0; i < 10000; ++i) {
      c.points.emplace_back(u(rng), u(rng), u(rng) / 10);
      c.intensity.push_back(std::abs(u(rng)) / 80);
    }
    writeKittiBin(dir / "000000.bin", c);
    QCOMPARE(static_cast<std::uintmax_t>(fs::file_size(dir / "000000.bin")),
             std::uintmax_t{16 * 10000});
    // Layout check independent of our reader: the 2nd record's y at byte 16 + 4.
    const std::string raw = test::slurp(dir / "000000.bin");
    float y1;
    std::memcpy(&y1, raw.data() + 20, 4);
    QCOMPARE(y1, c.points[1].y());
    ReadStats stats;
    const PointCloud r = readKittiBin(dir / "000000.bin", stats);
    QVERIFY(r.points == c.points);
    QVERIFY(r.intensity == c.intensity);
    QCOMPARE(stats.format, std::string("kitti bin"));
    // Without intensity the writer stores 0.
    PointCloud p;
    p.points = {{1, 2, 3}};
    writeKittiBin(dir / "p.bin", p);
    QCOMPARE(readKittiBin(dir / "p.bin").intensity[0], 0.0f);
  }

  void kittiBadInput() {
    const auto dir = test::scratchDir("kitti_bad");
    const fs::path odd = dir / "odd.bin";
    test::spit(odd, std::string(16 * 3 + 5, '\0'));
    const std::string msg =
        test::expectInputError([&] { readKittiBin(odd); }, odd, 48, "not a multiple of 16");
    QVERIFY(msg.find("record 3") != std::string::npos);
    const fs::path empty = dir / "empty.bin";
    test::spit(empty, "");
    test::expectInputError([&] { readKittiBin(empty); }, empty, 0, "empty");
    // NaN / Inf records are dropped and counted.
    PointCloud c;
    c.points = {{1, 1, 1},
                {std::numeric_limits<float>::quiet_NaN(), 0, 0},
                {0, 0, std::numeric_limits<float>::infinity()}};
    c.intensity = {0.5f, 0, 0};
    writeKittiBin(dir / "nan.bin", c);
    ReadStats stats;
    const PointCloud r = readKittiBin(dir / "nan.bin", stats);
    QCOMPARE(r.size(), std::size_t{1});
    QCOMPARE(stats.points_in_file, std::uint64_t{3});
    QCOMPARE(stats.dropped_non_finite, std::uint64_t{2});
  }

  void tumRoundTrip() {
    const auto dir = test::scratchDir("tum");
    Trajectory t;
    for (int i = 0; i < 100; ++i) {
      StampedPose sp;
      sp.t = 1700000000.0 + 0.1 * i;  // Unix time: the writer keeps sub-microsecond digits
      sp.pose = poseFromXyzRpyDeg({0.5 * i, -0.1 * i, 2.0}, {i * 1.0, -i * 0.5, i * 3.0});
      t.push_back(sp);
    }
    writeTum(dir / "t.tum", t);
    const Trajectory r = readTum(dir / "t.tum");
    QCOMPARE(r.size(), t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      QVERIFY(std::abs(r[i].t - t[i].t) < 1e-6);
      // %.9g keeps 9 significant digits: ~1e-8 relative on translation, 1e-9 on q.
      QVERIFY((r[i].pose.translation() - t[i].pose.translation()).norm() < 1e-6);
      QVERIFY(rotationAngleDeg(r[i].pose.rotation().transpose() * t[i].pose.rotation()) < 1e-5);
    }
  }

  void tumParsing() {
    const auto dir = test::scratchDir("tum_parse");
    test::spit(
        dir / "a.tum",
        "# comment\n\n0 1 2 3 0 0 0 1\n  # indented comment\n0.5 0 0 0 0 0 0.7071068 0.7071068\n");
    const Trajectory a = readTum(dir / "a.tum");
    QCOMPARE(a.size(), std::size_t{2});
    QCOMPARE(a[0].pose.translation(), Eigen::Vector3d(1, 2, 3));
    QVERIFY(std::abs(rotationAngleDeg(a[1].pose.rotation()) - 90.0) < 1e-4);  // qz = qw = sqrt(1/2)
    const fs::path bad = dir / "bad.tum";
    test::spit(bad, "0 1 2 3 0 0 0 1\n1 1 2 3 0 0\n");
    const std::string msg =
        test::expectInputError([&] { readTum(bad); }, bad, 16, "expected 8 numbers");
    QVERIFY(msg.find("line 2") != std::string::npos);
    const fs::path norm = dir / "norm.tum";
    test::spit(norm, "0 1 2 3 0 0 0 2\n");
    test::expectInputError([&] { readTum(norm); }, norm, 0, "unit length");
    const fs::path nan = dir / "nan.tum";
    test::spit(nan, "0 nan 2 3 0 0 0 1\n");
    test::expectInputError([&] { readTum(nan); }, nan, 0);
  }

  void pgmRoundTrip() {
    const auto dir = test::scratchDir("pgm");
    SonarPing p;
    p.bins = 380;
    p.beams = 256;
    for (int r = 0; r < p.bins; ++r)
      for (int b = 0; b < p.beams; ++b)
        p.intensity.push_back(static_cast<std::uint8_t>((r * 7 + b * 3) % 256));
    writeSonarPgm(dir / "000000.pgm", p);
    const SonarPing q = readSonarPgm(dir / "000000.pgm");
    QCOMPARE(q.bins, 380);
    QCOMPARE(q.beams, 256);
    QVERIFY(q.intensity == p.intensity);
    QCOMPARE(q.at(10, 20), static_cast<std::uint8_t>((70 + 60) % 256));
    // The file is a standard P5 image: header "P5 <width=beams> <height=bins> 255".
    const std::string raw = test::slurp(dir / "000000.pgm");
    QVERIFY(raw.rfind("P5\n", 0) == 0);
    QVERIFY(raw.find("\n256 380\n255\n") != std::string::npos);
    QCOMPARE(raw.size(), raw.find("255\n") + 4 + 380 * 256);
  }

  void pgmBadInput() {
    const auto dir = test::scratchDir("pgm_bad");
    const fs::path magic = dir / "magic.pgm";
    test::spit(magic, "P2\n2 2\n255\n0 0 0 0\n");
    test::expectInputError([&] { readSonarPgm(magic); }, magic, 0, "P5");
    const fs::path trunc = dir / "trunc.pgm";
    test::spit(trunc, "P5\n4 4\n255\n" + std::string(10, 'x'));
    test::expectInputError([&] { readSonarPgm(trunc); }, trunc, std::nullopt, "truncated");
    const fs::path depth = dir / "depth.pgm";
    test::spit(depth, "P5\n4 4\n65535\n" + std::string(32, 'x'));
    test::expectInputError([&] { readSonarPgm(depth); }, depth, 7, "maxval");
  }

  void atomicFile() {
    const auto dir = test::scratchDir("atomic");
    const fs::path target = dir / "out.txt";
    test::spit(target, "old");
    {
      AtomicFile f(target);
      f.stream() << "new";
      QCOMPARE(test::slurp(target), std::string("old"));  // untouched until commit
      QVERIFY(fs::exists(f.tempPath()));
      f.commit();
    }
    QCOMPARE(test::slurp(target), std::string("new"));
    try {
      AtomicFile f(target);
      f.stream() << "half-written";
      throw std::runtime_error("simulated failure");
    } catch (const std::runtime_error&) {
    }
    QCOMPARE(test::slurp(target), std::string("new"));  // the old content survives
    QCOMPARE(std::distance(fs::directory_iterator(dir), fs::directory_iterator()),
             1);  // no temp left
    QVERIFY_THROWS_EXCEPTION(wl::Error, AtomicFile(dir / "no_such_folder" / "x.txt"));
  }
};

QTEST_APPLESS_MAIN(TestKittiTumPgm)
#include "test_kitti_tum_pgm.moc"
