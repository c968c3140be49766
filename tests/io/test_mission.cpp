// mission.json: write/read round trip and every schema rule of docs/formats.md, each
// failure naming mission.json and the offending key.
#include <cmath>

#include "core/io/mission.hpp"
#include "io_test_util.hpp"

using namespace wl;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A mission folder with 3 scans and 2 pings (empty placeholder files) and its json.
json makeMissionDir(const fs::path& dir) {
  fs::create_directories(dir / "lidar");
  fs::create_directories(dir / "sonar");
  for (int i = 0; i < 3; ++i)
    test::spit(dir / "lidar" / ("00000" + std::to_string(i) + ".pcd"), "x");
  for (int i = 0; i < 2; ++i)
    test::spit(dir / "sonar" / ("00000" + std::to_string(i) + ".pgm"), "x");
  test::spit(dir / "sonar" / "background.pgm", "x");
  return json::parse(R"({
    "format": "waterline-mission", "format_version": 1, "name": "t", "created_by": "test",
    "lidar": {"model": "Velodyne HDL-64E S2", "rate_hz": 10.0,
              "scans": [{"file": "lidar/000000.pcd", "t": 0.0}, {"file": "lidar/000001.pcd", "t": 0.1},
                        {"file": "lidar/000002.pcd", "t": 0.2}]},
    "sonar": {"model": "BlueView MB2250-45", "beams": 256, "fan_deg": 45.0, "beam_width_deg": 1.0,
              "range_min_m": 0.5, "range_max_m": 10.0, "range_bins": 380, "background": "sonar/background.pgm",
              "pings": [{"file": "sonar/000000.pgm", "t": 0.031}, {"file": "sonar/000001.pgm", "t": 0.131}]},
    "sonar_to_lidar": {"translation_m": [0.0, -0.3, -1.2], "rpy_deg": [90.0, 0.0, 0.0]}
  })");
}

}  // namespace

class TestMission : public QObject {
  Q_OBJECT

 private slots:
  void readDocumentedExample() {
    const auto dir = test::scratchDir("mission_read");
    test::spit(dir / "mission.json", makeMissionDir(dir).dump(2));
    const Mission m = readMission(dir);
    QCOMPARE(m.name, std::string("t"));
    QCOMPARE(m.lidar_model, std::string("Velodyne HDL-64E S2"));
    QCOMPARE(m.scans.size(), std::size_t{3});
    QCOMPARE(m.scans[1].file, fs::path("lidar/000001.pcd"));
    QCOMPARE(m.scans[2].t, 0.2);
    QVERIFY(m.sonar.has_value());
    QCOMPARE(m.sonar->range_bins, 380);
    QCOMPARE(m.sonar->pings.size(), std::size_t{2});
    QCOMPARE(m.sonar->background, fs::path("sonar/background.pgm"));
    // Extrinsics: roll 90 deg maps the sonar's y axis onto the LiDAR's z axis.
    const Eigen::Vector3d y = m.sonar_to_lidar.rotation() * Eigen::Vector3d::UnitY();
    QVERIFY((y - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
    QVERIFY((m.sonar_to_lidar.translation() - Eigen::Vector3d(0, -0.3, -1.2)).norm() < 1e-12);
    QVERIFY(!m.hasTruth());
    fs::create_directories(dir / "truth");
    test::spit(dir / "truth" / "trajectory.tum", "");
    QVERIFY(m.hasTruth());
  }

  void writeReadRoundTrip() {
    const auto dir = test::scratchDir("mission_roundtrip");
    test::spit(dir / "mission.json", makeMissionDir(dir).dump());
    Mission m = readMission(dir);
    m.name = "renamed";
    m.sonar_to_lidar = poseFromXyzRpyDeg({0.1, 0.2, 0.3}, {10, -20, 30});
    writeMissionJson(m);
    const Mission r = readMission(dir);
    QCOMPARE(r.name, std::string("renamed"));
    QCOMPARE(r.scans.size(), m.scans.size());
    QCOMPARE(r.sonar->pings[1].t, 0.131);
    QVERIFY(r.sonar_to_lidar.isApprox(m.sonar_to_lidar, 1e-12));
    const json e = extrinsicsToJson(m.sonar_to_lidar);
    QVERIFY(std::abs(e["rpy_deg"][1].get<double>() + 20) < 1e-9);
    QVERIFY(extrinsicsFromJson(e, "x.json").isApprox(m.sonar_to_lidar, 1e-12));
    // LiDAR-only mission: no sonar, no extrinsics needed.
    json j = json::parse(test::slurp(dir / "mission.json"));
    j.erase("sonar");
    j.erase("sonar_to_lidar");
    test::spit(dir / "mission.json", j.dump());
    QVERIFY(!readMission(dir).sonar.has_value());
  }

  void schemaViolations_data() {
    QTest::addColumn<QString>("patch");  // JSON pointer = value ("" value = remove)
    QTest::addColumn<QString>("value");
    QTest::addColumn<QString>("key");  // must appear in the message
    QTest::newRow("format") << "/format"
                            << "\"other\""
                            << "format";
    QTest::newRow("no format") << "/format"
                               << ""
                               << "format";
    QTest::newRow("version") << "/format_version"
                             << "2"
                             << "format_version";
    QTest::newRow("version type") << "/format_version"
                                  << "\"1\""
                                  << "format_version";
    QTest::newRow("no lidar") << "/lidar"
                              << ""
                              << "lidar";
    QTest::newRow("no scans") << "/lidar/scans"
                              << ""
                              << "lidar.scans";
    QTest::newRow("scan missing file") << "/lidar/scans/1/file"
                                       << "\"lidar/nope.pcd\""
                                       << "lidar.scans[1].file";
    QTest::newRow("scan absolute") << "/lidar/scans/1/file"
                                   << "\"/etc/passwd\""
                                   << "lidar.scans[1].file";
    QTest::newRow("scan outside") << "/lidar/scans/1/file"
                                  << "\"../x.pcd\""
                                  << "lidar.scans[1].file";
    QTest::newRow("scan t order") << "/lidar/scans/2/t"
                                  << "0.05"
                                  << "lidar.scans[2].t";
    QTest::newRow("scan t missing") << "/lidar/scans/0/t"
                                    << ""
                                    << "lidar.scans[0].t";
    QTest::newRow("scan t string") << "/lidar/scans/0/t"
                                   << "\"0\""
                                   << "lidar.scans[0].t";
    QTest::newRow("rate") << "/lidar/rate_hz"
                          << "-10"
                          << "lidar.rate_hz";
    QTest::newRow("ping order") << "/sonar/pings/1/t"
                                << "0.031"
                                << "sonar.pings[1].t";
    QTest::newRow("ping file") << "/sonar/pings/0/file"
                               << "\"sonar/x.pgm\""
                               << "sonar.pings[0].file";
    QTest::newRow("beams") << "/sonar/beams"
                           << "0"
                           << "sonar.beams";
    QTest::newRow("fan") << "/sonar/fan_deg"
                         << "-45"
                         << "sonar.fan_deg";
    QTest::newRow("range order") << "/sonar/range_min_m"
                                 << "20"
                                 << "sonar.range_max_m";
    QTest::newRow("background") << "/sonar/background"
                                << "\"sonar/bg.pgm\""
                                << "sonar.background";
    QTest::newRow("extrinsics missing") << "/sonar_to_lidar"
                                        << ""
                                        << "sonar_to_lidar";
    QTest::newRow("extrinsics short") << "/sonar_to_lidar/rpy_deg"
                                      << "[1, 2]"
                                      << "sonar_to_lidar.rpy_deg";
    QTest::newRow("extrinsics type") << "/sonar_to_lidar/translation_m"
                                     << "[1, \"a\", 2]"
                                     << "sonar_to_lidar.translation_m";
  }

  void schemaViolations() {
    QFETCH(QString, patch);
    QFETCH(QString, value);
    QFETCH(QString, key);
    const auto dir = test::scratchDir("mission_schema");
    json j = makeMissionDir(dir);
    const json::json_pointer ptr(patch.toStdString());
    if (value.isEmpty())
      j[ptr.parent_pointer()].erase(ptr.back());
    else
      j[ptr] = json::parse(value.toStdString());
    test::spit(dir / "mission.json", j.dump(2));
    test::expectInputError([&] { readMission(dir); }, dir / "mission.json", std::nullopt,
                           "key \"" + key.toStdString() + "\"", /*require_location=*/false);
  }

  void badJson() {
    const auto dir = test::scratchDir("mission_badjson");
    test::spit(dir / "mission.json", "{\"format\": \"waterline-mission\",, }");
    const std::string msg = test::expectInputError([&] { readMission(dir); }, dir / "mission.json",
                                                   std::nullopt, "invalid JSON");
    QVERIFY(msg.find("at byte 31") != std::string::npos);  // the second comma
    test::spit(dir / "mission.json", "");
    test::expectInputError([&] { readMission(dir); }, dir / "mission.json", std::nullopt,
                           "invalid JSON");
    fs::remove(dir / "mission.json");
    test::expectInputError([&] { readMission(dir); }, dir / "mission.json", std::nullopt,
                           "cannot open", false);
    test::spit(dir / "mission.json", "[1, 2]");
    test::expectInputError([&] { readMission(dir); }, dir / "mission.json", std::nullopt,
                           "JSON object", false);
  }
};

QTEST_APPLESS_MAIN(TestMission)
#include "test_mission.moc"
