// The mission's PGM pings in the ping model (core/sonar/mission_ping.hpp): the geometry
// as the simulator defines it (core/sim/sonar_model.hpp), a simulated mission's pings
// and background read back, and pings that disagree with mission.json.
#include <QtTest>

#include "core/common/progress.hpp"
#include "core/io/mission.hpp"
#include "core/io/sonar_ping.hpp"
#include "core/sim/simulator.hpp"
#include "core/sim/sonar_model.hpp"
#include "core/sonar/mission_ping.hpp"
#include "core/sonar/sonar_file.hpp"
#include "tests/sonar/sonar_test_util.hpp"

namespace fs = std::filesystem;
using namespace wl;
using namespace wl::sonar;

namespace {

SonarSpec specOf(const sim::SonarModel& m) {
  SonarSpec s;
  s.model = m.model;
  s.beams = m.beams;
  s.fan_deg = m.fan_deg;
  s.beam_width_deg = m.beam_width_deg;
  s.range_min_m = m.range_min_m;
  s.range_max_m = m.range_max_m;
  s.range_bins = m.range_bins;
  return s;
}

SonarPing ramp(int bins, int beams) {
  SonarPing p;
  p.bins = bins;
  p.beams = beams;
  p.intensity.resize(static_cast<std::size_t>(bins) * beams);
  for (std::size_t k = 0; k < p.intensity.size(); ++k) p.intensity[k] = (k * 7) % 256;
  return p;
}

}  // namespace

class TestMissionPing : public QObject {
  Q_OBJECT

 private slots:
  void geometryIsTheSimulators() {
    const sim::SonarModel m;
    const Ping p = missionPing(specOf(m), ramp(m.range_bins, m.beams), 2.5, "x.pgm");
    QCOMPARE(p.beams, 256);
    QCOMPARE(p.bins, 380);
    for (int b = 0; b < m.beams; ++b)
      QVERIFY(std::abs(p.bearing_rad[b] - m.beamAngleDeg(b) * M_PI / 180) < 1e-12);
    for (int r = 0; r < m.range_bins; ++r) QVERIFY(std::abs(p.binRange(r) - m.binRange(r)) < 1e-12);
    QCOMPARE(p.range_start_m, 0.5);
    QVERIFY(std::abs(p.rangeMax() - 10.0) < 1e-12);
    QCOMPARE(p.sound_speed_mps, 1500.0);
    QCOMPARE(p.beam_width_deg, 1.0);
    QCOMPARE(p.bit_depth, 8);
    QCOMPARE(p.t, 2.5);
    QVERIFY(p.row_gain.empty());
    QCOMPARE(int(p.at(3, 5)), int(((3 * 256 + 5) * 7) % 256));
    const BearingSpan s = bearingSpan(p);
    QVERIFY(s.uniform);
    QVERIFY(std::abs(s.min_deg - (-22.5 + 45.0 / 512)) < 1e-9);
  }

  void sizeMustAgreeWithMissionJson() {
    SonarSpec spec = specOf(sim::SonarModel{});
    const fs::path f = "sonar/000003.pgm";
    test::expectInputError([&] { missionPing(spec, ramp(380, 255), 0, f); }, f, 0,
                           "255 columns (beams) but mission.json says sonar.beams = 256");
    test::expectInputError([&] { missionPing(spec, ramp(379, 256), 0, f); }, f, 0,
                           "379 rows (range bins) but mission.json says sonar.range_bins = 380");
    spec.range_bins = 0;  // rows are the bins
    const Ping p = missionPing(spec, ramp(95, 256), 0, f);
    QCOMPARE(p.bins, 95);
    QVERIFY(std::abs(p.bin_size_m - 9.5 / 95) < 1e-15);
  }

  void simulatedMissionReadsBack() {
    sim::SimOptions o;
    o.duration_s = 0.3;
    o.seed = 4;
    o.azimuth_steps = 500;
    o.out = test::scratchDir("mission_ping_sim");
    sim::simulateMission(o, Progress::null());
    const Mission m = readMission(o.out);
    QVERIFY(m.sonar && !m.sonar->pings.empty());
    for (std::size_t i = 0; i < m.sonar->pings.size(); ++i) {
      const Ping p = readMissionPing(m, i);
      const SonarPing pgm = readSonarPgm(m.root / m.sonar->pings[i].file);
      QCOMPARE(p.id, std::uint64_t(i));
      QCOMPARE(p.t, m.sonar->pings[i].t);
      QCOMPARE(p.intensity, std::vector<std::uint16_t>(pgm.intensity.begin(), pgm.intensity.end()));
      QCOMPARE(p.source, std::string("mission PGM"));
    }
    const Ping bg = readMissionBackground(m);
    QCOMPARE(bg.beams, m.sonar->beams);
    QVERIFY_THROWS_EXCEPTION(UsageError, readMissionPing(m, m.sonar->pings.size()));
    Mission none = m;
    none.sonar->background.clear();
    test::expectInputError([&] { readMissionBackground(none); }, m.root / "mission.json",
                           std::nullopt, "sonar.background", false);
  }
};

QTEST_GUILESS_MAIN(TestMissionPing)
#include "test_mission_ping.moc"
