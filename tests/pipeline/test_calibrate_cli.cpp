// waterline-cli calibrate as a user or a script runs it (docs/cli.md "calibrate",
// docs/formats.md "calibration.json"), on a short simulated jetty with sonar, its poses
// given by the truth trajectory:
// - a mission input runs its stages into --work and writes the documented file; the exit
//   code says whether the fit converged; a parameter the data do not constrain keeps its
//   start, has no sigma and is named with its manoeuvre (here: height, since the jetty's
//   submerged faces are all vertical piles);
// - a second call reuses the work folder's stage cache and gives the same values (the
//   restarts are deterministic); --fix-clock keeps the clock offset at --clock-init;
// - no sonar, no input, or a malformed --init are refused with their exit codes.
// The accuracy of the fit itself is tests/sonar/test_sonar_calibration's (exact truth).
#include <QtTest/QtTest>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/common/progress.hpp"
#include "core/sim/simulator.hpp"
#include "tests/common/cli_runner.hpp"
#include "tests/common/sim_mission.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;
using test::CliRun;
using test::runCli;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* const kNames[] = {"x", "y", "z", "roll", "pitch", "yaw", "clock_offset"};

fs::path g_mission, g_scratch;

QString q(const fs::path& p) { return QString::fromStdString(p.string()); }

json readJson(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

// The seven values of a calibration file's extrinsics block, in kNames order.
std::vector<double> values(const json& e) {
  const json& s = e.at("sonar_to_lidar");
  std::vector<double> v;
  for (int i = 0; i < 3; ++i) v.push_back(s.at("translation_m").at(i).get<double>());
  for (int i = 0; i < 3; ++i) v.push_back(s.at("rpy_deg").at(i).get<double>());
  v.push_back(e.at("clock_offset_s").get<double>());
  return v;
}

std::vector<json> sigmas(const json& j) {
  const json& s = j.at("sigma");
  std::vector<json> v;
  for (int i = 0; i < 3; ++i) v.push_back(s.at("translation_m").at(i));
  for (int i = 0; i < 3; ++i) v.push_back(s.at("rpy_deg").at(i));
  v.push_back(s.at("clock_offset_s"));
  return v;
}

// The truth 5 cm off in x and 2 degrees off in yaw, as --init text, and as seven values.
std::vector<double> g_start;
QString startText() {
  return QString("%1 %2 %3 %4 %5 %6")
      .arg(g_start[0])
      .arg(g_start[1])
      .arg(g_start[2])
      .arg(g_start[3])
      .arg(g_start[4])
      .arg(g_start[5]);
}

QStringList calibrateArgs(const fs::path& out) {
  return {"calibrate",
          q(g_mission),
          "--out",
          q(out),
          "--work",
          q(g_scratch / "work"),
          "--trajectory-file",
          q(g_mission / "truth/trajectory.tum"),
          "--init",
          startText()};
}

json withoutTime(json j) {
  j.erase("wall_s");
  return j;
}

std::size_t cacheEntries() {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(g_scratch / "work/.cache")) n += e.is_directory();
  return n;
}

}  // namespace

class TestCalibrateCli : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    g_mission = test::sonarJettyMission("calibrate_cli_mission");
    g_scratch = test::scratchDir("calibrate_cli");
    const json truth = readJson(g_mission / "truth/truth.json");
    json t = {{"sonar_to_lidar", truth.at("sonar_to_lidar")}, {"clock_offset_s", 0.0}};
    g_start = values(t);
    g_start[0] += 0.05;
    g_start[5] += 2.0;
  }

  void missionInputWritesTheDocumentedFile() {
    const fs::path out = g_scratch / "cal.json";
    const CliRun r = runCli(calibrateArgs(out) << "--json");
    QVERIFY2(r.code == 0 || r.code == 4, qPrintable(r.err));
    QVERIFY(fs::exists(out));
    const json j = readJson(out);
    QCOMPARE(json::parse(r.out.toStdString()), j);  // --json: stdout is the file, alone
    QCOMPARE(j.at("converged").get<bool>(), r.code == 0);
    if (r.code == 4) QVERIFY(r.err.contains("did not converge"));
    for (const char* k : {"sonar_to_lidar", "clock_offset_s", "sigma", "restart_spread",
                          "observable", "unobservable", "start", "tolerance", "residuals",
                          "iterations", "converged", "wall_s", "mission", "result_dir"})
      QVERIFY2(j.contains(k), k);
    QVERIFY(j.at("residuals").at("lidar").get<std::size_t>() > 1000);
    // The start is the --init given; a parameter is observable exactly when it has a
    // sigma, and one that is not keeps its start.
    const std::vector<double> start = values(j.at("start")), fitted = values(j);
    const std::vector<json> sigma = sigmas(j);
    for (int k = 0; k < 7; ++k) {
      QVERIFY2(std::abs(start[k] - g_start[k]) < 1e-9, kNames[k]);
      bool obs = false;
      for (const auto& n : j.at("observable")) obs |= n.get<std::string>() == kNames[k];
      QCOMPARE(!sigma[k].is_null(), obs);
      if (!obs) QVERIFY2(std::abs(fitted[k] - start[k]) < 1e-12, kNames[k]);
    }
    // Only vertical piles below the water: height is among the directions not constrained,
    // with the manoeuvre that would constrain it.
    bool height = false;
    for (const auto& w : j.at("unobservable")) {
      QVERIFY(!w.at("manoeuvre").get<std::string>().empty());
      height |= std::abs(w.at("direction_in_tolerance_units").at("z").get<double>()) > 0.9 &&
                w.at("manoeuvre").get<std::string>().find("horizontal") != std::string::npos;
    }
    QVERIFY2(height, j.at("unobservable").dump().c_str());
  }

  void secondCallReusesTheWorkAndAgrees() {
    const std::size_t entries = cacheEntries();
    QVERIFY(entries >= 3);  // registration, refinement, sonar
    const fs::path a = g_scratch / "cal.json", b = g_scratch / "cal_again.json";
    const CliRun r = runCli(calibrateArgs(b));
    QVERIFY2(r.code == 0 || r.code == 4, qPrintable(r.err));
    QVERIFY(r.out.contains("wrote"));
    QCOMPARE(cacheEntries(), entries);
    QCOMPARE(withoutTime(readJson(b)), withoutTime(readJson(a)));
  }

  void fixedClockStaysAtItsStart() {
    const fs::path out = g_scratch / "cal_fixed.json";
    const CliRun r = runCli(calibrateArgs(out) << "--fix-clock"
                                               << "--clock-init"
                                               << "0.02");
    QVERIFY2(r.code == 0 || r.code == 4, qPrintable(r.err));
    const json j = readJson(out);
    QCOMPARE(j.at("clock_offset_s").get<double>(), 0.02);
    QCOMPARE(j.at("start").at("clock_offset_s").get<double>(), 0.02);
    QVERIFY(j.at("sigma").at("clock_offset_s").is_null());
  }

  void badInputIsRefused() {
    const fs::path no_sonar =
        test::simulatedMission("boat", 2, sim::SimOptions{}.seed, "calibrate_cli_nosonar", 500);
    const CliRun none = runCli({"calibrate", q(no_sonar), "--out", q(g_scratch / "none.json"),
                                "--work", q(g_scratch / "none.work")});
    QCOMPARE(none.code, 3);
    QVERIFY2(none.err.contains("mission.json"), qPrintable(none.err));
    QVERIFY(!fs::exists(g_scratch / "none.json"));
    const CliRun missing =
        runCli({"calibrate", q(g_scratch / "nothere"), "--out", q(g_scratch / "x.json")});
    QCOMPARE(missing.code, 3);
    QVERIFY2(missing.err.contains("nothere"), qPrintable(missing.err));
    const CliRun init =
        runCli({"calibrate", q(g_mission), "--out", q(g_scratch / "x.json"), "--init", "1 2 3"});
    QCOMPARE(init.code, 2);
    QVERIFY2(init.err.contains("six numbers"), qPrintable(init.err));
    QVERIFY(!fs::exists(g_scratch / "x.json"));
  }
};

QTEST_GUILESS_MAIN(TestCalibrateCli)
#include "test_calibrate_cli.moc"
