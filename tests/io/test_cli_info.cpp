// waterline-cli info: exit codes (0 ok, 2 usage, 3 bad input), --json keys of
// docs/contract.md, figures against the file's own header and PCL's reading of it.
#include <pcl/common/common.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>

#include "io_test_util.hpp"
#include "tests/common/cli_runner.hpp"

namespace fs = std::filesystem;

namespace {

wl::test::CliRun cli(const QStringList& args) { return wl::test::runCli(args, 120000); }

}  // namespace

class TestCliInfo : public QObject {
  Q_OBJECT

 private slots:
  void jsonOnRealFile() {
    WL_REQUIRE_DATA("pcl_testdata/bun0.pcd");
    const fs::path file = wl::test::dataDir() / "pcl_testdata/bun0.pcd";
    const wl::test::CliRun r = cli({"info", QString::fromStdString(file.string()), "--json"});
    QCOMPARE(r.code, 0);
    QJsonParseError pe;
    const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8(), &pe).object();
    QVERIFY2(pe.error == QJsonParseError::NoError, qPrintable(r.out));
    for (const char* k : {"sensor", "scans", "points_per_scan", "pings", "duration_s", "bounds_m"})
      QVERIFY2(j.contains(k), k);
    QVERIFY(j["sensor"].isString());
    QCOMPARE(j["scans"].toInt(), 1);
    QCOMPARE(j["pings"].toInt(), 0);
    const auto points = wl::test::headerNumber(wl::test::slurp(file), "POINTS");
    const QJsonObject pps = j["points_per_scan"].toObject();
    for (const char* k : {"min", "median", "max"})
      QCOMPARE(pps[k].toDouble(), static_cast<double>(*points));
    const QJsonArray mn = j["bounds_m"].toObject()["min"].toArray();
    const QJsonArray mx = j["bounds_m"].toObject()["max"].toArray();
    QCOMPARE(mn.size(), 3);
    QCOMPARE(mx.size(), 3);
    // The box against PCL's: pcl::getMinMax3D of the file as pcl::io reads it, every axis
    // (the file's coordinates are float32: equal to float precision).
    pcl::PointCloud<pcl::PointXYZ> ref;
    QCOMPARE(pcl::io::loadPCDFile(file.string(), ref), 0);
    pcl::PointXYZ lo, hi;
    pcl::getMinMax3D(ref, lo, hi);
    const float want_min[3] = {lo.x, lo.y, lo.z}, want_max[3] = {hi.x, hi.y, hi.z};
    for (int a = 0; a < 3; ++a) {
      QVERIFY2(std::abs(mn[a].toDouble() - want_min[a]) <= 1e-6 * (1 + std::abs(want_min[a])),
               qPrintable(
                   QString("min[%1] %2 vs PCL %3").arg(a).arg(mn[a].toDouble()).arg(want_min[a])));
      QVERIFY2(std::abs(mx[a].toDouble() - want_max[a]) <= 1e-6 * (1 + std::abs(want_max[a])),
               qPrintable(
                   QString("max[%1] %2 vs PCL %3").arg(a).arg(mx[a].toDouble()).arg(want_max[a])));
    }
  }

  void textOnScanFolder() {
    WL_REQUIRE_DATA("stanford_bunny/data/bun000.ply");
    const wl::test::CliRun r = cli(
        {"info", QString::fromStdString((wl::test::dataDir() / "stanford_bunny/data").string())});
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.contains("scans            10"));
    QVERIFY(r.out.contains("min 30379"));  // bun090, PROVENANCE.txt
    QVERIFY(r.out.contains("max 40256"));  // bun000
    const wl::test::CliRun s =
        cli({"info", QString::fromStdString((wl::test::dataDir() / "stanford_bunny/data").string()),
             "--sample", "3", "--json"});
    QCOMPARE(s.code, 0);
    const QJsonObject j = QJsonDocument::fromJson(s.out.toUtf8()).object();
    QCOMPARE(j["scans"].toInt(), 10);
    QCOMPARE(j["scans_read"].toInt(), 3);
    QVERIFY(j["sampled"].toBool());
  }

  void corruptFileExit3() {
    const auto dir = wl::test::scratchDir("cli_corrupt");
    const fs::path bad = dir / "bad.pcd";
    wl::test::spit(bad,
                   "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 10\nPOINTS 10\nDATA "
                   "binary\n12345");
    const wl::test::CliRun r = cli({"info", QString::fromStdString(bad.string()), "--json"});
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains(QString::fromStdString(bad.string())), qPrintable(r.err));
    QVERIFY2(r.err.contains("at byte"), qPrintable(r.err));
    const wl::test::CliRun m = cli({"info", QString::fromStdString((dir / "missing").string())});
    QCOMPARE(m.code, 3);
  }

  void usageAndVersion() {
    QCOMPARE(cli({"info"}).code, 2);
    QCOMPARE(cli({"info", "--bogus", "x"}).code, 2);
    const wl::test::CliRun v = cli({"info", "--version"});
    QCOMPARE(v.code, 0);
    QVERIFY(v.out.contains("waterline-cli"));
    const wl::test::CliRun h = cli({"info", "--help"});
    QCOMPARE(h.code, 0);
    QVERIFY(h.out.contains("--json"));
  }
};

QTEST_GUILESS_MAIN(TestCliInfo)
#include "test_cli_info.moc"
