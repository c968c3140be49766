// waterline-cli info on sonar files (docs/cli.md "info"): the real Oculus captures and
// ARIS frames of ../shared/data, their figures in text and --json, the exit codes for
// ambiguous, unknown and corrupt files, and a mission's sonar geometry.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include "core/common/progress.hpp"
#include "core/sim/simulator.hpp"
#include "tests/common/cli_runner.hpp"
#include "tests/sonar/sonar_test_util.hpp"

namespace fs = std::filesystem;
using namespace wl;

namespace {

QString q(const fs::path& p) { return QString::fromStdString(p.string()); }
fs::path oculus(const char* name) { return test::dataDir() / test::kOculusDir / name; }
fs::path aris(const char* name) { return test::dataDir() / test::kArisDir / name; }

QJsonObject infoJson(const QStringList& args) {
  const test::CliRun r = test::runCli(QStringList{"info"} + args + QStringList{"--json"}, 120000);
  if (r.code != 0) qWarning("%s", qPrintable(r.err));
  QJsonParseError pe;
  const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8(), &pe).object();
  if (r.code != 0 || pe.error != QJsonParseError::NoError) return {};
  return j;
}

bool near(const QJsonValue& v, double want, double tol) {
  return std::abs(v.toDouble() - want) <= tol;
}

}  // namespace

class TestSonarInfo : public QObject {
  Q_OBJECT

 private slots:
  void oculusCaptureJson() {
    WL_REQUIRE_DATA("oculus_sonar_pings/three_pings_8bit.raw");
    const QJsonObject j = infoJson({q(oculus("three_pings_8bit.raw"))});
    QVERIFY(!j.isEmpty());
    // The keys docs/contract.md promises for every input.
    for (const char* k : {"sensor", "scans", "points_per_scan", "pings", "duration_s", "bounds_m"})
      QVERIFY2(j.contains(k), k);
    QCOMPARE(j["format"].toString(), QString("Oculus SimplePingResult"));
    QCOMPARE(j["pings"].toInt(), 3);
    QCOMPARE(j["scans"].toInt(), 0);
    QCOMPARE(j["beams"].toInt(), 256);
    QCOMPARE(j["bins"].toInt(), 703);
    const QJsonObject b = j["bearing_deg"].toObject();
    QVERIFY(near(b["min"], -30.0, 1e-9) && near(b["max"], 30.0, 1e-9));
    QCOMPARE(b["uniform"].toBool(), false);
    QVERIFY(near(j["range_resolution_m"], 0.0028, 0.00005));
    QVERIFY(near(j["range_max_m"], 2.0, 0.01));
    QVERIFY(near(j["sound_speed_mps"], 1490.7, 0.05));
    QCOMPARE(j["bit_depth"].toInt(), 8);
    QCOMPARE(j["gain_sent"].toBool(), false);
    QCOMPARE(j["ping_ids"].toArray(), (QJsonArray{415323, 415324, 415325}));
    QCOMPARE(j["oculus"].toObject()["version"].toInt(), 1);
    QVERIFY(near(j["oculus"].toObject()["frequency_hz"], 2098881, 1));
  }

  void oculusCaptureText() {
    WL_REQUIRE_DATA("oculus_sonar_pings/three_pings_8bit.raw");
    const test::CliRun r = test::runCli({"info", q(oculus("three_pings_8bit.raw"))}, 120000);
    QCOMPARE(r.code, 0);
    for (const char* line :
         {"sensor           Oculus SimplePingResult v1",
          "pings            3, ids 415323-415325 (consecutive)",
          "beams            256, bearings -30 to 30 deg (not uniform)",
          "range bins       703 x 0.00284219 m, 0 to 1.99806 m", "sound speed      1490.66 m/s",
          "samples          8-bit, gain sent: no"})
      QVERIFY2(r.out.contains(line), qPrintable(r.out));
  }

  void arisFrameInferred() {
    WL_REQUIRE_DATA("aris_sonar_sdk_raw_frames/input_pingmode_1_1200.dat");
    const QJsonObject j = infoJson({q(aris("input_pingmode_1_1200.dat"))});
    QVERIFY(!j.isEmpty());
    QCOMPARE(j["format"].toString(), QString("ARIS frame"));
    QCOMPARE(j["pings"].toInt(), 1);
    QCOMPARE(j["beams"].toInt(), 48);
    QCOMPARE(j["bins"].toInt(), 512);
    QVERIFY(near(j["bearing_deg"].toObject()["min"], -13.5735, 1e-9));
    QCOMPARE(j["bearing_deg"].toObject()["uniform"].toBool(), false);
    const QJsonObject a = j["aris"].toObject();
    QCOMPARE(a["ping_mode"].toInt(), 1);
    QCOMPARE(a["order"].toString(), QString("as sent"));
    QVERIFY(a["ping_mode_inferred"].toBool() && a["order_inferred"].toBool());
    // The same frame after Reorder(): the other order, the same ping mode.
    const QJsonObject e = infoJson({q(aris("expected_pingmode_1_1200.dat"))});
    QCOMPARE(e["aris"].toObject()["order"].toString(), QString("reordered"));
    QCOMPARE(e["aris"].toObject()["ping_mode"].toInt(), 1);
  }

  void arisFrameGivenLayoutAndWindow() {
    WL_REQUIRE_DATA("aris_sonar_sdk_raw_frames/expected_pingmode_9.dat");
    const QJsonObject j = infoJson({q(aris("expected_pingmode_9.dat")), "--ping-mode", "9",
                                    "--aris-order", "reordered", "--aris-window", "2", "5"});
    QVERIFY(!j.isEmpty());
    QCOMPARE(j["beams"].toInt(), 128);
    QCOMPARE(j["bins"].toInt(), 512);
    QVERIFY(near(j["range_start_m"], 2, 1e-12) && near(j["range_max_m"], 7, 1e-12));
    QVERIFY(near(j["range_resolution_m"], 5.0 / 512, 1e-15));
    QVERIFY(near(j["bearing_deg"].toObject()["max"], 14.705, 1e-9));
    QCOMPARE(j["aris"].toObject()["ping_mode_inferred"].toBool(), false);
    QCOMPARE(j["aris"].toObject()["order_inferred"].toBool(), false);
  }

  void ambiguousArisFrameNeedsThePingMode() {
    WL_REQUIRE_DATA("aris_sonar_sdk_raw_frames/input_pingmode_6.dat");
    const test::CliRun r = test::runCli({"info", q(aris("input_pingmode_6.dat"))}, 120000);
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("--ping-mode"), qPrintable(r.err));
    const QJsonObject j = infoJson({q(aris("input_pingmode_6.dat")), "--ping-mode", "6"});
    QCOMPARE(j["beams"].toInt(), 64);
    QCOMPARE(j["bins"].toInt(), 410);
    QCOMPARE(test::runCli({"info", q(aris("input_pingmode_6.dat")), "--ping-mode", "2"}).code, 2);
  }

  void neitherFormatIsExit3() {
    WL_REQUIRE_DATA("aris_sonar_sdk_raw_frames/PROVENANCE.txt");
    const test::CliRun r = test::runCli({"info", q(aris("PROVENANCE.txt"))}, 120000);
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("neither an Oculus capture"), qPrintable(r.err));
    QVERIFY(r.err.contains(q(aris("PROVENANCE.txt"))));
  }

  void corruptCaptureIsExit3() {
    WL_REQUIRE_DATA("oculus_sonar_pings/one_ping_8bit.raw");
    const fs::path f = test::scratchDir("sonar_info_corrupt") / "cut.raw";
    test::spit(f, test::slurp(oculus("one_ping_8bit.raw")).substr(0, 100000));
    const test::CliRun r = test::runCli({"info", q(f), "--json"}, 120000);
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains(q(f)) && r.err.contains("at byte 10"), qPrintable(r.err));
    QVERIFY(r.err.contains("Oculus message 0"));
  }

  void missionReportsSonarGeometry() {
    sim::SimOptions o;
    o.duration_s = 0.3;
    o.seed = 2;
    o.azimuth_steps = 500;
    o.out = test::scratchDir("sonar_info_mission");
    sim::simulateMission(o, Progress::null());
    const QJsonObject j = infoJson({q(o.out)});
    QVERIFY(!j.isEmpty());
    QVERIFY(j["pings"].toInt() > 0);
    const QJsonObject g = j["sonar_geometry"].toObject();
    QCOMPARE(g["beams"].toInt(), 256);
    QCOMPARE(g["bins"].toInt(), 380);
    QCOMPARE(g["bearing_deg"].toObject()["uniform"].toBool(), true);
    QVERIFY(near(g["bearing_deg"].toObject()["max"], 22.5 - 45.0 / 512, 1e-9));
    QVERIFY(near(g["range_start_m"], 0.5, 1e-12) && near(g["range_max_m"], 10, 1e-12));
    QVERIFY(near(g["sound_speed_mps"], 1500, 0));
    QCOMPARE(j["sonar_background"].toBool(), true);
    const test::CliRun r = test::runCli({"info", q(o.out)}, 120000);
    QVERIFY2(r.out.contains("sonar geometry   256 beams"), qPrintable(r.out));
    QCOMPARE(test::runCli({"info", q(o.out), "--ping-mode", "1"}).code, 2);
  }
};

QTEST_GUILESS_MAIN(TestSonarInfo)
#include "test_sonar_info.moc"
