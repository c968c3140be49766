// LAS 1.4 writer (core/io/las) against the specification (ASPRS LAS 1.4 R15), read back by
// a reader written here from the specification's tables alone (no code shared with the
// writer): the public header block's fixed fields and the rules for point formats 6-10
// (legacy counts 0, WKT bit set, a WKT VLR), the bounds, scale and offset, and every
// record's coordinates to half the scale, intensity, return numbers and user data.
#include <QtTest/QtTest>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/io/las.hpp"
#include "las_test_reader.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;
using namespace wl::test;
namespace fs = std::filesystem;

namespace {

PointCloud sample(std::size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  PointCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.points.emplace_back(1523.25f + 40 * u(rng), -812.5f + 8 * u(rng), -3 + 5 * u(rng));
    c.intensity.push_back(0.5f + 0.5f * u(rng));
    c.source.push_back(i % 3 == 0 ? 1 : 0);
  }
  return c;
}

}  // namespace

class TestLas : public QObject {
  Q_OBJECT
 private slots:
  void headerFollowsTheSpecification() {
    const fs::path f = test::scratchDir("las_header") / "cloud.las";
    const PointCloud c = sample(70000);  // more than one write chunk
    LasWriteOptions o;
    o.creation_day = 352;
    o.creation_year = 2026;
    const LasWriteStats st = writeLas(f, c, o);
    QCOMPARE(st.points, std::uint64_t(c.size()));
    const LasFile l = load(f);
    QCOMPARE(l.text(0, 4), std::string("LASF"));
    QCOMPARE(int(l.at<std::uint8_t>(24)), 1);  // version 1.4
    QCOMPARE(int(l.at<std::uint8_t>(25)), 4);
    QCOMPARE(int(l.at<std::uint16_t>(94)), 375);  // header size of 1.4
    QVERIFY(l.at<std::uint16_t>(6) & (1u << 4));  // formats 6-10: WKT bit must be set
    QCOMPARE(int(l.at<std::uint8_t>(104)), 6);
    QCOMPARE(int(l.at<std::uint16_t>(105)), 30);
    QCOMPARE(l.at<std::uint32_t>(107), 0u);  // legacy counts: 0 for formats 6-10
    for (int k = 0; k < 5; ++k) QCOMPARE(l.at<std::uint32_t>(111 + 4 * k), 0u);
    QCOMPARE(l.at<std::uint64_t>(247), std::uint64_t(c.size()));
    QCOMPARE(l.at<std::uint64_t>(255), std::uint64_t(c.size()));  // all first returns
    QCOMPARE(int(l.at<std::uint16_t>(90)), 352);
    QCOMPARE(int(l.at<std::uint16_t>(92)), 2026);
    QVERIFY(l.text(58, 32).rfind("waterline ", 0) == 0);
    // One VLR right after the header: the WKT, NUL-terminated, then the points.
    QCOMPARE(l.at<std::uint32_t>(100), 1u);
    QCOMPARE(l.text(375 + 2, 16), std::string("LASF_Projection"));
    QCOMPARE(int(l.at<std::uint16_t>(375 + 18)), 2112);
    const auto wkt_len = l.at<std::uint16_t>(375 + 20);
    const std::string wkt = l.text(375 + 54, wkt_len);
    QVERIFY2(wkt.rfind("LOCAL_CS[\"Waterline map frame\"", 0) == 0, wkt.c_str());
    QCOMPARE(l.bytes[375 + 54 + wkt_len - 1], '\0');
    QCOMPARE(std::size_t(l.at<std::uint32_t>(96)), std::size_t(375 + 54 + wkt_len));
    QCOMPARE(l.bytes.size(), std::size_t(l.at<std::uint32_t>(96)) + 30 * c.size());
    // Bounds are the points' extremes; offsets whole metres below them.
    double lo[3] = {1e30, 1e30, 1e30}, hi[3] = {-1e30, -1e30, -1e30};
    for (const auto& p : c.points)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], double(p[a]));
        hi[a] = std::max(hi[a], double(p[a]));
      }
    for (int a = 0; a < 3; ++a) {
      QCOMPARE(l.at<double>(179 + 16 * a), hi[a]);
      QCOMPARE(l.at<double>(187 + 16 * a), lo[a]);
      QCOMPARE(l.at<double>(131 + 8 * a), 0.001);
      const double off = l.at<double>(155 + 8 * a);
      QCOMPARE(off, std::floor(lo[a]));
    }
    // Records: coordinates to half the scale (0.5 mm; float input, so exact in double),
    // intensity 0..1 -> 0..65535, return 1 of 1, class 0, source in user data, time 0.
    const std::vector<LasPoint> r = points(l);
    QCOMPARE(r.size(), c.size());
    for (std::size_t i = 0; i < r.size(); ++i) {
      QVERIFY(std::abs(r[i].x - c.points[i].x()) <= 0.0005 + 1e-9);
      QVERIFY(std::abs(r[i].y - c.points[i].y()) <= 0.0005 + 1e-9);
      QVERIFY(std::abs(r[i].z - c.points[i].z()) <= 0.0005 + 1e-9);
      QVERIFY(std::abs(int(r[i].intensity) - c.intensity[i] * 65535.0) <= 0.5 + 1e-6);
      QCOMPARE(int(r[i].returns & 0x0f), 1);
      QCOMPARE(int(r[i].returns >> 4), 1);
      QCOMPARE(int(r[i].classification), 0);
      QCOMPARE(int(r[i].user_data), int(c.source[i]));
      QCOMPARE(r[i].gps_time, 0.0);
    }
  }

  void badPointsAreCountedAndNothingHalfWritten() {
    const fs::path dir = test::scratchDir("las_bad");
    PointCloud c = sample(10);
    c.points[3].x() = std::numeric_limits<float>::quiet_NaN();
    c.points[7].z() = std::numeric_limits<float>::infinity();
    const LasWriteStats st = writeLas(dir / "a.las", c);
    QCOMPARE(st.skipped_non_finite, std::uint64_t(2));
    QCOMPARE(st.points, std::uint64_t(8));
    const LasFile l = load(dir / "a.las");
    QCOMPARE(l.at<std::uint64_t>(247), std::uint64_t(8));
    const std::vector<LasPoint> r = points(l);  // the finite points, in order
    QVERIFY(std::abs(r[3].x - c.points[4].x()) <= 0.0005 + 1e-9);
    QVERIFY(std::abs(r[6].z - c.points[8].z()) <= 0.0005 + 1e-9);
    // More than int32 at 1 mm (2147 km): refused, and the old file is kept.
    PointCloud wide = sample(2);
    wide.points[1].x() = 3.0e6f;
    QVERIFY_THROWS_EXCEPTION(UsageError, writeLas(dir / "a.las", wide));
    QCOMPARE(load(dir / "a.las").at<std::uint64_t>(247), std::uint64_t(8));
    for (const auto& e : fs::directory_iterator(dir))
      QVERIFY2(e.path().filename().string().find(".tmp-") == std::string::npos,
               qPrintable(QString::fromStdString(e.path().string())));
    // An empty cloud is a valid file with no record.
    writeLas(dir / "empty.las", PointCloud{});
    const LasFile e = load(dir / "empty.las");
    QCOMPARE(e.at<std::uint64_t>(247), std::uint64_t(0));
    QCOMPARE(e.bytes.size(), std::size_t(e.at<std::uint32_t>(96)));
  }
};

QTEST_APPLESS_MAIN(TestLas)
#include "test_las.moc"
