// The named sea states (sea_state.hpp, docs/sim.md): rough is the SeaParams defaults,
// calm and moderate make the same draws with smaller values, so for one seed the kayak
// rolls and tilts less and meets fewer and weaker ship wakes, moderate in between;
// unknown names are usage errors. The sea and the vehicle track are simulated without
// ray casting (a 60 s track with its scene takes tens of milliseconds); one short
// mission checks the wiring through simulateMission and truth.json.
#include <QtTest/QtTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/io/mission.hpp"
#include "core/sim/scene.hpp"
#include "core/sim/sea_state.hpp"
#include "core/sim/simulator.hpp"
#include "core/sim/vehicle.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;
using namespace wl::sim;
namespace fs = std::filesystem;

namespace {

// What one sea state does to the kayak over a mission, drawn as simulateMission draws it.
struct Ride {
  double max_roll_deg = 0, max_tilt_deg = 0, max_cross_track_m = 0;
  std::size_t wakes = 0;  // arriving during the mission
  double wake_amp_sum_deg = 0;
  double current_mean_mps = 0;
};

Ride ride(const std::string& sea_name, std::uint64_t seed, double duration_s) {
  const SeaStateProfile& profile = seaStateProfile(sea_name);
  Rng root(seed);
  Rng sea_rng = root.fork(1), scene_rng = root.fork(2);
  SeaParams p = profile.sea;
  p.current_mean_mps = sea_rng.uniform(profile.current_mean_min_mps, profile.current_mean_max_mps);
  const SeaState sea(p, sea_rng.fork(7), duration_s);
  Scene scene = makeScene("platform", scene_rng, sea.waterLevel(0.5 * duration_s));
  scene.speed_mps *= profile.speed_factor;
  VehicleParams vp;
  vp.max_turn_rate_deg_s = profile.max_turn_rate_deg_s;
  const VehicleTrack track = VehicleTrack::simulate(scene, sea, duration_s, vp);
  Ride r;
  r.max_roll_deg = track.maxRollDeg();
  r.max_tilt_deg = track.maxTiltDeg();
  r.max_cross_track_m = track.maxCrossTrackM();
  for (const Wake& w : sea.wakes())
    if (w.t0_s < duration_s) {
      ++r.wakes;
      r.wake_amp_sum_deg += w.amplitude_deg;
    }
  r.current_mean_mps = p.current_mean_mps;
  return r;
}

// Ship wakes arriving within duration_s, without the vehicle.
std::size_t wakesDuring(const std::string& sea_name, std::uint64_t seed, double duration_s) {
  const SeaStateProfile& profile = seaStateProfile(sea_name);
  Rng sea_rng = Rng(seed).fork(1);
  SeaParams p = profile.sea;
  p.current_mean_mps = sea_rng.uniform(profile.current_mean_min_mps, profile.current_mean_max_mps);
  const SeaState sea(p, sea_rng.fork(7), duration_s);
  return static_cast<std::size_t>(std::count_if(
      sea.wakes().begin(), sea.wakes().end(), [&](const Wake& w) { return w.t0_s < duration_s; }));
}

}  // namespace

class TestSimSea : public QObject {
  Q_OBJECT
 private slots:
  void roughIsTheDefault() {
    QCOMPARE(std::string(kDefaultSeaState), std::string("rough"));
    QCOMPARE(SimOptions().sea, std::string("rough"));
    QCOMPARE(seaStateNames(), (std::vector<std::string>{"calm", "moderate", "rough"}));
    // The rough profile's sea is SeaParams' defaults: the same draws give the same sea.
    const SeaStateProfile& rough = seaStateProfile("rough");
    SeaParams defaults;
    SeaParams from_profile = rough.sea;
    from_profile.current_mean_mps = defaults.current_mean_mps = 1.3;
    QCOMPARE(SeaState(from_profile, Rng(9), 120).toJson().dump(),
             SeaState(defaults, Rng(9), 120).toJson().dump());
    QCOMPARE(rough.max_turn_rate_deg_s, VehicleParams().max_turn_rate_deg_s);
    QCOMPARE(rough.speed_factor, 1.0);
  }

  // Over 60 s and eight seeds: calm < moderate < rough in max roll and max tilt for each
  // seed and measurably so summed over the seeds, in wake count (the same exponential
  // gaps stretched by the mean gap, so the order is certain) and in wake amplitude; the
  // current is drawn from each state's range; the gentler turn-rate limits still hold
  // the planned loop.
  void calmerStatesRideCalmer() {
    const double duration_s = 60;
    std::array<double, 3> roll_sum_deg{}, tilt_sum_deg{};  // calm, moderate, rough
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const std::array<Ride, 3> r{ride("calm", seed, duration_s),
                                  ride("moderate", seed, duration_s),
                                  ride("rough", seed, duration_s)};
      const Ride &calm = r[0], &moderate = r[1], &rough = r[2];
      const QString what =
          QString(
              "seed %1: max roll %2 / %3 / %4 deg, max tilt %5 / %6 / %7 deg, wakes %8 / %9 / %10, "
              "max cross-track %11 / %12 m")
              .arg(seed)
              .arg(calm.max_roll_deg)
              .arg(moderate.max_roll_deg)
              .arg(rough.max_roll_deg)
              .arg(calm.max_tilt_deg)
              .arg(moderate.max_tilt_deg)
              .arg(rough.max_tilt_deg)
              .arg(calm.wakes)
              .arg(moderate.wakes)
              .arg(rough.wakes)
              .arg(calm.max_cross_track_m)
              .arg(moderate.max_cross_track_m);
      for (int i = 0; i < 3; ++i) {
        roll_sum_deg[i] += r[i].max_roll_deg;
        tilt_sum_deg[i] += r[i].max_tilt_deg;
      }
      QVERIFY2(
          calm.max_roll_deg < moderate.max_roll_deg && moderate.max_roll_deg < rough.max_roll_deg,
          qPrintable(what));
      QVERIFY2(
          calm.max_tilt_deg < moderate.max_tilt_deg && moderate.max_tilt_deg < rough.max_tilt_deg,
          qPrintable(what));
      QVERIFY2(calm.wakes >= 1 && calm.wakes <= moderate.wakes && moderate.wakes <= rough.wakes,
               qPrintable(what));
      QVERIFY2(
          calm.wake_amp_sum_deg / calm.wakes < moderate.wake_amp_sum_deg / moderate.wakes &&
              moderate.wake_amp_sum_deg / moderate.wakes < rough.wake_amp_sum_deg / rough.wakes,
          qPrintable(what));
      QVERIFY(calm.current_mean_mps >= 0.1 && calm.current_mean_mps < 0.5);
      QVERIFY(moderate.current_mean_mps >= 0.5 && moderate.current_mean_mps < 1.2);
      QVERIFY(rough.current_mean_mps >= 1.0 && rough.current_mean_mps < 2.0);
      // Seen: at most 1.5 m (calm) and 1.7 m (moderate) over these seeds, rough 3.0 m.
      QVERIFY2(calm.max_cross_track_m < 2.5 && moderate.max_cross_track_m < 2.5, qPrintable(what));
    }
    // A single maximum is a tail figure (one seed's moderate roll can come close to
    // rough's); summed over the seeds each state stays well under the next (seen: roll
    // 0.52 and 0.59, tilt 0.54 and 0.55 of the next state's).
    const QString sums = QString("summed max roll %1 / %2 / %3 deg, max tilt %4 / %5 / %6 deg")
                             .arg(roll_sum_deg[0])
                             .arg(roll_sum_deg[1])
                             .arg(roll_sum_deg[2])
                             .arg(tilt_sum_deg[0])
                             .arg(tilt_sum_deg[1])
                             .arg(tilt_sum_deg[2]);
    QVERIFY2(roll_sum_deg[0] < 0.7 * roll_sum_deg[1] && roll_sum_deg[1] < 0.7 * roll_sum_deg[2],
             qPrintable(sums));
    QVERIFY2(tilt_sum_deg[0] < 0.7 * tilt_sum_deg[1] && tilt_sum_deg[1] < 0.7 * tilt_sum_deg[2],
             qPrintable(sums));
    // Over 10 minutes the wake rates show (0.5, 1 and 2 per minute; the first wake within
    // 8 s and the 6 s shortest gap add a little to the milder states).
    std::array<std::size_t, 3> wakes{};
    for (std::uint64_t seed = 1; seed <= 8; ++seed)
      for (std::size_t i = 0; i < 3; ++i) wakes[i] += wakesDuring(seaStateNames()[i], seed, 600);
    const QString counts =
        QString("8 x 600 s: %1 / %2 / %3 wakes").arg(wakes[0]).arg(wakes[1]).arg(wakes[2]);
    // Seen: 46 / 91 / 169, i.e. 0.58 / 1.14 / 2.11 per minute.
    for (std::size_t i = 0; i < 3; ++i) {
      const double expected = seaStateProfile(seaStateNames()[i]).sea.wake_rate_per_min * 8 * 10;
      QVERIFY2(std::abs(wakes[i] / expected - 1.0) < 0.35, qPrintable(counts));
    }
  }

  // A short calm mission: the sea state's name and ranges are in truth.json's sea
  // section, the mission name carries it, the summary names it.
  void seaStateInTheMission() {
    const fs::path dir = test::scratchDir("sim_sea_calm");
    SimOptions o;
    o.scene = "platform";
    o.duration_s = 1.0;
    o.seed = 2;
    o.sonar = false;
    o.azimuth_steps = 64;
    o.sea = "calm";
    o.out = dir;
    const SimSummary s = simulateMission(o, Progress::null());
    QCOMPARE(s.sea_state, std::string("calm"));
    QVERIFY(s.current_mean_mps >= 0.1 && s.current_mean_mps < 0.5);
    std::ifstream truth_file(dir / "truth/truth.json");
    const auto tj = nlohmann::json::parse(truth_file);
    const auto& st = tj.at("sea").at("sea_state");
    QCOMPARE(st.at("name").get<std::string>(), std::string("calm"));
    QCOMPARE(st, seaStateProfile("calm").toJson());
    QCOMPARE(st.at("max_turn_rate_deg_s").get<double>(), 20.0);
    QCOMPARE(tj.at("sea").at("current_mean_mps").get<double>(), s.current_mean_mps);
    QCOMPARE(tj.at("sea").at("roll_sigma_deg").get<double>(), 1.0);
    QCOMPARE(readMission(dir).name, std::string("platform-seed2-calm"));
  }

  void unknownSeaStateIsAUsageError() {
    try {
      seaStateProfile("stormy");
      QFAIL("no error for an unknown sea state");
    } catch (const UsageError& e) {
      const std::string msg = e.what();
      QVERIFY2(msg.find("'stormy'") != std::string::npos &&
                   msg.find("calm, moderate or rough") != std::string::npos,
               e.what());
    }
    // simulateMission refuses it before it creates the output folder.
    const fs::path dir = test::scratchDir("sim_sea_unknown") / "mission";
    SimOptions o;
    o.duration_s = 1;
    o.sea = "Rough";  // names are case-sensitive, like the CLI's
    o.out = dir;
    QVERIFY_THROWS_EXCEPTION(UsageError, simulateMission(o, Progress::null()));
    QVERIFY(!fs::exists(dir));
  }
};

QTEST_APPLESS_MAIN(TestSimSea)
#include "test_sim_sea.moc"
