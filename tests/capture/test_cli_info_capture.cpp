// waterline-cli info on packet captures (docs/cli.md "info"): the text and --json
// reports on the real VLP-16 and Ouster captures, --model and --calibration, and exit
// codes: 3 for a capture without LiDAR packets (naming the file and the port most used)
// or an HDL-64E without its db.xml, 2 for an unknown model or capture options on
// another input.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "tests/capture/capture_test_util.hpp"
#include "tests/common/cli_runner.hpp"

namespace fs = std::filesystem;
namespace cap = wl::test::cap;

namespace {

const char* kVlp16 = "velodyne_pcap_veloview/vlp-16-test-90deg-1-50-frames_VLP-16.pcap";
const char* kOuster = "ouster_pcap_with_poses/OS-1-128_v2.3.0_1024x10_lb_n3.pcap";

QString data(const char* rel) {
  return QString::fromStdString((wl::test::dataDir() / rel).string());
}

wl::test::CliRun cli(const QStringList& args) { return wl::test::runCli(args, 120000); }

QJsonObject json(const wl::test::CliRun& r) {
  QJsonParseError pe;
  const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8(), &pe).object();
  if (pe.error != QJsonParseError::NoError)
    QTest::qFail(qPrintable(r.out + r.err), __FILE__, __LINE__);
  return j;
}

}  // namespace

class TestCliInfoCapture : public QObject {
  Q_OBJECT

 private slots:
  void vlp16Json() {
    WL_REQUIRE_DATA(kVlp16);
    const wl::test::CliRun r = cli({"info", data(kVlp16), "--json"});
    QCOMPARE(r.code, 0);
    const QJsonObject j = json(r);
    for (const char* k : {"sensor", "scans", "points_per_scan", "pings", "duration_s", "bounds_m"})
      QVERIFY2(j.contains(k), k);  // the keys every info --json has (docs/contract.md)
    QVERIFY(j["sensor"].toString().contains("VLP-16"));
    QCOMPARE(j["scans"].toInt(), 52);
    const QJsonObject c = j["capture"].toObject();
    QVERIFY(c["model_decided_by"].toString().contains("not trusted"));
    QCOMPARE(c["model"].toString(), QString("VLP-16"));
    QCOMPARE(c["return_mode"].toString(), QString("strongest"));
    QCOMPARE(c["lasers"].toInt(), 16);
    QCOMPARE(c["frames"].toObject()["complete"].toInt(), 50);
    QCOMPARE(c["frames"].toObject()["partial"].toInt(), 2);
    QCOMPARE(c["points_per_frame"].toArray().size(), 52);
    QVERIFY(std::abs(c["rotation_hz"].toDouble() - 20) < 0.2);
    QCOMPARE(c["packets"].toObject()["data"].toInt(), 1902);
    QCOMPARE(c["positions"].toObject()["packets"].toInt(), 367);
    QVERIFY(j["points_per_scan"].toObject()["median"].toDouble() > 13000);
  }

  void ousterText() {
    WL_REQUIRE_DATA(kOuster);
    const wl::test::CliRun r = cli({"info", data(kOuster)});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("Ouster OS-1-128 (RNG15_RFL8_NIR8, 1024 x 128)"), qPrintable(r.out));
    QVERIFY2(r.out.contains("frames           3: 3 complete, 0 partial"), qPrintable(r.out));
  }

  void modelAndCalibrationOptions() {
    WL_REQUIRE_DATA(kVlp16);
    const wl::test::CliRun given = cli({"info", data(kVlp16), "--model", "HDL-32E"});
    QCOMPARE(given.code, 0);
    QVERIFY2(given.out.contains("given by the user; the packets look like a VLP-16"),
             qPrintable(given.out));
    QCOMPARE(cli({"info", data(kVlp16), "--model", "HDL-128"}).code, 2);
    WL_REQUIRE_DATA("pcl_testdata/bun0.pcd");
    const wl::test::CliRun other =
        cli({"info", data("pcl_testdata/bun0.pcd"), "--model", "VLP-16"});
    QCOMPARE(other.code, 2);
    QVERIFY(other.err.contains("packet captures only"));
  }

  void capturesWithoutLidarPacketsAreExit3() {
    const std::string payload(1206, '\0');
    const fs::path f = cap::writeCapture(
        "cli_info_capture", "dns.pcap",
        cap::classicPcap({{1, cap::udpFrame(53, "query")}, {2, cap::udpFrame(53, "answer")}}, false,
                         false));
    const wl::test::CliRun r = cli({"info", QString::fromStdString(f.string())});
    QCOMPARE(r.code, 3);
    QVERIFY2(
        r.err.contains(QString::fromStdString(f.string())) && r.err.contains("most to port 53: 2"),
        qPrintable(r.err));
    // An HDL-64E capture (lower blocks) without --calibration.
    std::vector<std::uint16_t> ids, az;
    for (int b = 0; b < 12; ++b) {
      ids.push_back(b % 2 ? 0xDDFF : 0xEEFF);
      az.push_back(static_cast<std::uint16_t>(100 * (b / 2)));
    }
    const std::string p = cap::velodynePayload(
        ids, az, [](int, int) { return 1000; }, 0, 0, 0);
    const fs::path h =
        cap::writeCapture("cli_info_capture_64", "hdl64.pcap",
                          cap::classicPcap({{1, cap::udpFrame(2368, p)}}, false, false));
    const wl::test::CliRun m = cli({"info", QString::fromStdString(h.string())});
    QCOMPARE(m.code, 3);
    QVERIFY2(m.err.contains("--calibration db.xml"), qPrintable(m.err));
  }
};

QTEST_APPLESS_MAIN(TestCliInfoCapture)
#include "test_cli_info_capture.moc"
