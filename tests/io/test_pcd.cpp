// PCD reader/writer: PCL's test clouds (ascii, binary_compressed) against PCL's own
// reader, PCL-written files, every field layout PCD allows, round trips, bad input.
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "core/io/lzf.hpp"
#include "core/io/pcd.hpp"
#include "io_test_util.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

PointCloud randomCloud(std::size_t n, bool intensity, bool normals, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> d(0.0f, 20.0f);
  PointCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.points.emplace_back(d(rng), d(rng), d(rng));
    if (intensity) c.intensity.push_back(std::abs(d(rng)));
    if (normals) c.normals.push_back(Eigen::Vector3f(d(rng), d(rng), d(rng)).normalized());
  }
  return c;
}

std::string binaryPcdHeader(const std::string& fields, const std::string& sizes,
                            const std::string& types, const std::string& counts, std::size_t n,
                            const std::string& data = "binary") {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " + types +
         "\nCOUNT " + counts + "\nWIDTH " + std::to_string(n) +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(n) + "\nDATA " + data +
         "\n";
}

template <class T>
void put(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}

}  // namespace

class TestPcd : public QObject {
  Q_OBJECT

 private slots:
  void realFiles_data() {
    QTest::addColumn<QString>("name");
    for (const char* f : {"bun0.pcd", "bun01.pcd", "bun02.pcd", "bun03.pcd", "bun4.pcd",
                          "bunny.pcd", "car6.pcd", "lamppost.pcd", "milk.pcd"})
      QTest::newRow(f) << QString(f);
  }

  // Point count from the header (regex), every point equal to PCL's loadPCDFile.
  void realFiles() {
    QFETCH(QString, name);
    const std::string rel = "pcl_testdata/" + name.toStdString();
    WL_REQUIRE_DATA(rel);
    const fs::path file = test::dataDir() / rel;
    const std::string text = test::slurp(file);
    const auto points = test::headerNumber(text, "POINTS");
    QVERIFY(points.has_value());
    ReadStats stats;
    const PointCloud c = readPcd(file, stats);
    QCOMPARE(stats.points_in_file, *points);
    QCOMPARE(stats.dropped_non_finite, std::uint64_t{0});  // these files hold no NaN
    QCOMPARE(static_cast<std::uint64_t>(c.size()), *points);
    const bool compressed = text.find("DATA binary_compressed") != std::string::npos;
    QCOMPARE(stats.format, std::string(compressed ? "pcd binary_compressed" : "pcd ascii"));

    pcl::PointCloud<pcl::PointXYZ> ref;
    QCOMPARE(pcl::io::loadPCDFile(file.string(), ref), 0);
    QCOMPARE(static_cast<std::size_t>(ref.size()), c.size());
    // Both readers round ASCII decimals to the nearest float (from_chars vs strtof), and
    // copy binary floats bit for bit: the clouds must be identical.
    for (std::size_t i = 0; i < c.size(); ++i)
      QVERIFY2(c.points[i] == ref[i].getVector3fMap(),
               qPrintable(QString("point %1 differs").arg(i)));
  }

  // Documented contents: bun0 has normals and curvature besides x y z; they are ignored.
  void bun0Bounds() {
    WL_REQUIRE_DATA("pcl_testdata/bun0.pcd");
    const PointCloud c = readPcd(test::dataDir() / "pcl_testdata/bun0.pcd");
    QCOMPARE(c.size(), std::size_t{397});
    QVERIFY(!c.hasIntensity() && !c.hasNormals());
    // First record of the file, "0.0054215998 0.11349 0.040748999 ...".
    QCOMPARE(c.points[0].x(), 0.0054215998f);
    QCOMPARE(c.points[0].z(), 0.040748999f);
    const Bounds3f b = c.bounds();  // a bunny about 0.15 m across, metres
    QVERIFY(b.size().x() > 0.1f && b.size().x() < 0.2f);
  }

  void roundTrip_data() {
    QTest::addColumn<int>("encoding");
    QTest::addColumn<bool>("intensity");
    QTest::addColumn<bool>("normals");
    for (int e = 0; e < 3; ++e)
      for (int ch = 0; ch < 3; ++ch)
        QTest::newRow(qPrintable(QString("enc%1-ch%2").arg(e).arg(ch)))
            << e << (ch >= 1) << (ch == 2);
  }

  // Our writer -> our reader is lossless, and PCL's reader agrees with our files.
  void roundTrip() {
    QFETCH(int, encoding);
    QFETCH(bool, intensity);
    QFETCH(bool, normals);
    const auto dir = test::scratchDir("pcd_roundtrip");
    const PointCloud c = randomCloud(5000, intensity, normals, 7);
    const fs::path f = dir / "c.pcd";
    writePcd(f, c, static_cast<PcdEncoding>(encoding));
    QCOMPARE(std::distance(fs::directory_iterator(dir), fs::directory_iterator()),
             1);  // no temp file left
    const PointCloud r = readPcd(f);
    QCOMPARE(r.size(), c.size());
    QCOMPARE(r.hasIntensity(), intensity);
    for (std::size_t i = 0; i < c.size(); ++i) {
      QVERIFY(r.points[i] == c.points[i]);  // to_chars shortest repr round-trips exactly
      if (intensity) QCOMPARE(r.intensity[i], c.intensity[i]);
    }
    pcl::PointCloud<pcl::PointXYZI> ref;
    QCOMPARE(pcl::io::loadPCDFile(f.string(), ref), 0);
    QCOMPARE(static_cast<std::size_t>(ref.size()), c.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
      QVERIFY(ref[i].getVector3fMap() == c.points[i]);
      if (intensity) QCOMPARE(ref[i].intensity, c.intensity[i]);
    }
  }

  void emptyCloudRoundTrip() {
    const auto dir = test::scratchDir("pcd_empty");
    for (auto e : {PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed}) {
      writePcd(dir / "e.pcd", PointCloud{}, e);
      QCOMPARE(readPcd(dir / "e.pcd").size(), std::size_t{0});
    }
  }

  // Files written by PCL itself, with extra fields (rgb, normals, curvature) around ours.
  void pclWrittenFiles() {
    const auto dir = test::scratchDir("pcd_pcl_written");
    pcl::PointCloud<pcl::PointXYZINormal> src;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-50, 50);
    for (int i = 0; i < 3000; ++i) {
      pcl::PointXYZINormal p;
      p.x = u(rng), p.y = u(rng), p.z = u(rng), p.intensity = u(rng) + 50;
      p.normal_x = 1, p.normal_y = 0, p.normal_z = 0, p.curvature = 0.5f;
      src.push_back(p);
    }
    pcl::PCDWriter w;
    for (int mode = 0; mode < 3; ++mode) {
      const fs::path f = dir / ("pcl" + std::to_string(mode) + ".pcd");
      if (mode == 0) QCOMPARE(w.writeASCII(f.string(), src, 9), 0);
      if (mode == 1) QCOMPARE(w.writeBinary(f.string(), src), 0);
      if (mode == 2) QCOMPARE(w.writeBinaryCompressed(f.string(), src), 0);
      const PointCloud c = readPcd(f);
      QCOMPARE(c.size(), std::size_t{3000});
      QVERIFY(c.hasIntensity());
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (mode == 0) {  // ascii with 9 significant digits: float round trip is exact
          QCOMPARE(c.points[i].x(), src[i].x);
        } else {
          QVERIFY(c.points[i] == src[i].getVector3fMap());
        }
        QCOMPARE(c.intensity[i], src[i].intensity);
      }
    }
  }

  // Any order, size, type and count PCD allows: intensity as U1, x as F8, y as I4,
  // z as F4, a COUNT 3 field in between, and padding; binary and binary_compressed.
  void anyFieldLayout() {
    const auto dir = test::scratchDir("pcd_layout");
    const std::size_t n = 50;
    std::string body;
    for (std::size_t i = 0; i < n; ++i) {
      put<std::uint8_t>(body, static_cast<std::uint8_t>(i));                // intensity U1
      put<float>(body, 1.f), put<float>(body, 2.f), put<float>(body, 3.f);  // rgbish F4 x3
      put<double>(body, 0.25 * static_cast<double>(i));                     // x F8
      put<std::int32_t>(body, -static_cast<std::int32_t>(i));               // y I4
      put<float>(body, 1.5f);                                               // z F4
      put<std::uint16_t>(body, 0xBEEF);                                     // _ padding U2
    }
    const std::string hdr =
        binaryPcdHeader("intensity foo x y z _", "1 4 8 4 4 2", "U F F I F U", "1 3 1 1 1 1", n);
    test::spit(dir / "bin.pcd", hdr + body);
    // binary_compressed stores the same fields column by column.
    const std::size_t rec = 1 + 12 + 8 + 4 + 4 + 2;
    std::string soa;
    const std::size_t widths[] = {1, 12, 8, 4, 4, 2};
    std::size_t off = 0;
    for (std::size_t w : widths) {
      for (std::size_t i = 0; i < n; ++i) soa.append(body, i * rec + off, w);
      off += w;
    }
    const auto packed = lzfCompress(reinterpret_cast<const std::uint8_t*>(soa.data()), soa.size());
    std::string cbody;
    put<std::uint32_t>(cbody, static_cast<std::uint32_t>(packed.size()));
    put<std::uint32_t>(cbody, static_cast<std::uint32_t>(soa.size()));
    cbody.append(reinterpret_cast<const char*>(packed.data()), packed.size());
    test::spit(dir / "cmp.pcd",
               binaryPcdHeader("intensity foo x y z _", "1 4 8 4 4 2", "U F F I F U", "1 3 1 1 1 1",
                               n, "binary_compressed") +
                   cbody);
    for (const char* name : {"bin.pcd", "cmp.pcd"}) {
      const PointCloud c = readPcd(dir / name);
      QCOMPARE(c.size(), n);
      for (std::size_t i = 0; i < n; ++i) {
        QCOMPARE(c.points[i].x(), 0.25f * static_cast<float>(i));
        QCOMPARE(c.points[i].y(), -static_cast<float>(i));
        QCOMPARE(c.points[i].z(), 1.5f);
        QCOMPARE(c.intensity[i], static_cast<float>(i));
      }
    }
  }

  void lzfRoundTrip() {
    std::mt19937 rng(11);
    for (std::size_t n : {0u, 1u, 2u, 3u, 31u, 32u, 33u, 1000u, 70000u}) {
      std::vector<std::uint8_t> in(n);
      for (std::size_t i = 0; i < n; ++i)
        in[i] = static_cast<std::uint8_t>((i % 97 < 50) ? i % 7 : rng());
      const auto packed = lzfCompress(in.data(), in.size());
      std::vector<std::uint8_t> out;
      QVERIFY(!lzfDecompress(packed.data(), packed.size(), out, n).has_value());
      QVERIFY(out == in);
      if (n == 70000) QVERIFY(packed.size() < n);  // repetitive input compresses
    }
  }

  // NaN and Inf points are dropped and counted, in every encoding.
  void nonFinitePoints() {
    const auto dir = test::scratchDir("pcd_nan");
    const float nan = std::numeric_limits<float>::quiet_NaN(),
                inf = std::numeric_limits<float>::infinity();
    test::spit(dir / "a.pcd",
               "VERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 "
               "1\nWIDTH 5\nHEIGHT 1\n"
               "POINTS 5\nDATA ascii\n1 2 3 4\nnan 0 0 1\n0 inf 0 1\n0 0 -inf 1\n5 6 7 8\n");
    PointCloud c;
    c.points = {{1, 2, 3}, {nan, 0, 0}, {0, inf, 0}, {0, 0, -inf}, {5, 6, 7}};
    c.intensity = {4, 1, 1, 1, 8};
    writePcd(dir / "b.pcd", c, PcdEncoding::Binary);
    writePcd(dir / "c.pcd", c, PcdEncoding::BinaryCompressed);
    for (const char* name : {"a.pcd", "b.pcd", "c.pcd"}) {
      ReadStats stats;
      const PointCloud r = readPcd(dir / name, stats);
      QCOMPARE(r.size(), std::size_t{2});
      QCOMPARE(stats.points_in_file, std::uint64_t{5});
      QCOMPARE(stats.dropped_non_finite, std::uint64_t{3});
      QCOMPARE(r.points[1], Eigen::Vector3f(5, 6, 7));
      QCOMPARE(r.intensity[1], 8.0f);
    }
  }

  void badInput() {
    const auto dir = test::scratchDir("pcd_bad");
    const PointCloud c = randomCloud(100, true, false, 5);
    writePcd(dir / "good.pcd", c, PcdEncoding::Binary);
    const std::string good = test::slurp(dir / "good.pcd");
    const std::size_t data_at = good.find("DATA binary\n") + 12;

    // Truncated binary: 50 whole records of 16 bytes, then 7 bytes of the 51st.
    const fs::path trunc = dir / "trunc.pcd";
    test::spit(trunc, good.substr(0, data_at + 50 * 16 + 7));
    test::expectInputError([&] { readPcd(trunc); }, trunc, data_at + 50 * 16, "truncated");

    const fs::path empty = dir / "empty.pcd";
    test::spit(empty, "");
    test::expectInputError([&] { readPcd(empty); }, empty, 0, "empty");

    const fs::path magic = dir / "magic.pcd";
    test::spit(magic, "ply\nformat ascii 1.0\nend_header\n");
    test::expectInputError([&] { readPcd(magic); }, magic, 0, "not a PCD file");

    const fs::path garbage = dir / "garbage.pcd";
    std::string junk(4096, '\0');
    for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<char>(i * 7919 % 251);
    test::spit(garbage, junk);
    test::expectInputError([&] { readPcd(garbage); }, garbage);

    // WIDTH x HEIGHT disagrees with POINTS.
    const fs::path mismatch = dir / "mismatch.pcd";
    std::string m = good;
    m.replace(m.find("POINTS 100"), 10, "POINTS 120");
    test::spit(mismatch, m);
    test::expectInputError([&] { readPcd(mismatch); }, mismatch, std::nullopt, "POINTS");

    // Header claims more points than the ascii data holds.
    const fs::path few = dir / "few.pcd";
    test::spit(few,
               "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nPOINTS "
               "3\nDATA ascii\n"
               "1 2 3\n4 5 6\n");
    const std::string few_msg =
        test::expectInputError([&] { readPcd(few); }, few, std::nullopt, "POINTS 3");
    QVERIFY(few_msg.find("record 2") != std::string::npos);

    const fs::path extra = dir / "extra.pcd";
    test::spit(extra,
               "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 "
               "2 3\n4 5 6\n");
    test::expectInputError([&] { readPcd(extra); }, extra, std::nullopt, "more records");

    const fs::path badnum = dir / "badnum.pcd";
    const std::string hdr =
        "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 2\nDATA ascii\n";
    test::spit(badnum, hdr + "1 2 3\n4 x 6\n");
    test::expectInputError([&] { readPcd(badnum); }, badnum, hdr.size() + 8, "not a number");

    const fs::path type = dir / "type.pcd";
    test::spit(
        type,
        "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F Q F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
    test::expectInputError([&] { readPcd(type); }, type, 35, "unknown TYPE");

    const fs::path size = dir / "size.pcd";
    test::spit(
        size,
        "VERSION .7\nFIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
    test::expectInputError([&] { readPcd(size); }, size, std::nullopt, "SIZE 3");

    const fs::path f2 = dir / "f2.pcd";  // TYPE F with SIZE 2 does not exist
    test::spit(f2,
               "VERSION .7\nFIELDS x y z\nSIZE 4 4 2\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA "
               "binary\n123456789012");
    test::expectInputError([&] { readPcd(f2); }, f2, std::nullopt, "does not define");

    const fs::path noxyz = dir / "noxyz.pcd";
    test::spit(noxyz,
               "VERSION .7\nFIELDS x y intensity\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA "
               "ascii\n1 2 3\n");
    test::expectInputError([&] { readPcd(noxyz); }, noxyz, std::nullopt, "\"z\"");

    const fs::path nodata = dir / "nodata.pcd";
    test::spit(nodata, "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\n");
    test::expectInputError([&] { readPcd(nodata); }, nodata, std::nullopt, "no DATA");

    // binary_compressed: truncated block, corrupt LZF stream, wrong declared size.
    writePcd(dir / "goodc.pcd", c, PcdEncoding::BinaryCompressed);
    const std::string gc = test::slurp(dir / "goodc.pcd");
    const std::size_t cat = gc.find("DATA binary_compressed\n") + 23;
    const fs::path ctrunc = dir / "ctrunc.pcd";
    test::spit(ctrunc, gc.substr(0, gc.size() - 10));
    test::expectInputError([&] { readPcd(ctrunc); }, ctrunc, std::nullopt, "truncated");
    const fs::path ccorrupt = dir / "ccorrupt.pcd";
    std::string cc = gc;
    cc[cat + 8] = static_cast<char>(0xE0);  // first control byte: a back-reference into nothing
    test::spit(ccorrupt, cc);
    test::expectInputError([&] { readPcd(ccorrupt); }, ccorrupt, cat + 8, "LZF");
    const fs::path csize = dir / "csize.pcd";
    std::string cs = gc;
    cs[cat + 4] = static_cast<char>(cs[cat + 4] + 16);
    test::spit(csize, cs);
    test::expectInputError([&] { readPcd(csize); }, csize, cat + 4, "uncompressed size");

    const fs::path missing = dir / "does_not_exist.pcd";
    test::expectInputError([&] { readPcd(missing); }, missing, std::nullopt, "cannot open", false);
  }

  // Random corruption of real files never crashes: it reads or throws InputError.
  void fuzzNeverCrashes() {
    const auto dir = test::scratchDir("pcd_fuzz");
    const PointCloud c = randomCloud(300, true, false, 9);
    std::mt19937 rng(1);
    for (auto e : {PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed}) {
      writePcd(dir / "g.pcd", c, e);
      const std::string g = test::slurp(dir / "g.pcd");
      for (int k = 0; k < 300; ++k) {
        std::string b = g;
        const int flips = 1 + static_cast<int>(rng() % 8);
        for (int j = 0; j < flips; ++j) b[rng() % b.size()] = static_cast<char>(rng());
        if (k % 3 == 0) b.resize(rng() % b.size());
        test::spit(dir / "f.pcd", b);
        try {
          (void)readPcd(dir / "f.pcd");
        } catch (const InputError&) {
        }
      }
    }
  }
};

QTEST_APPLESS_MAIN(TestPcd)
#include "test_pcd.moc"
