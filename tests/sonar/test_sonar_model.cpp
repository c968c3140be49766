// The ping model's consistency checks and the echo-truth file (docs/sonar.md,
// docs/formats.md "Sonar echo truth").
#include <QtTest>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/common/error.hpp"
#include "core/sonar/echo_truth.hpp"
#include "core/sonar/ping.hpp"

namespace fs = std::filesystem;
using namespace wl;
using namespace wl::sonar;

namespace {
fs::path tmpDir() {
  const char* env = std::getenv("WATERLINE_TEST_TMP");
  fs::path d = fs::path(env ? env : "/tmp") / "test_sonar_model";
  fs::create_directories(d);
  return d;
}
Ping uniformPing() {
  Ping p;
  p.bins = 4;
  p.beams = 3;
  p.bearing_rad = {-0.1, 0.0, 0.1};
  p.range_start_m = 0.5;
  p.bin_size_m = 0.025;
  p.intensity.assign(12, 7);
  return p;
}
}  // namespace

class TestSonarModel : public QObject {
  Q_OBJECT
 private slots:
  void rangesScaleWithTheSoundSpeed() {
    const Ping p = uniformPing();
    QCOMPARE(p.binRange(0), 0.5125);
    // 1445 m/s true against 1500 m/s assumed: 10 m reads 38 cm long (docs/sonar.md).
    const double measured = 10.0, true_c = 1445;
    QVERIFY(std::abs(measured * true_c / p.sound_speed_mps - 9.6333) < 1e-3);
    QVERIFY(std::abs(p.binRange(3, 1445) - p.binRange(3) * 1445 / 1500) < 1e-12);
  }
  void validateNamesWhatIsWrong() {
    Ping p = uniformPing();
    p.validate();
    p.bearing_rad = {0.1, 0.0, 0.2};
    QVERIFY_THROWS_EXCEPTION(UsageError, p.validate());
    p = uniformPing();
    p.intensity.pop_back();
    try {
      p.validate();
      QFAIL("accepted 11 samples for 4 x 3");
    } catch (const UsageError& e) {
      QVERIFY(std::string(e.what()).find("11 samples") != std::string::npos);
    }
    p = uniformPing();
    p.sound_speed_mps = 340;  // air
    QVERIFY_THROWS_EXCEPTION(UsageError, p.validate());
    p = uniformPing();
    p.bit_depth = 12;
    QVERIFY_THROWS_EXCEPTION(UsageError, p.validate());
  }
  void echoTruthRoundTripsAndRefusesDamage() {
    EchoTruth t;
    t.pings = 2;
    t.beams = 3;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    t.structure_m = {1.5f, nan, 2.25f, nan, nan, 9.5f};
    t.seabed_m = {nan, 4.0f, nan, 3.0f, 3.1f, nan};
    const fs::path f = tmpDir() / "echoes.bin";
    writeEchoTruth(f, t);
    const EchoTruth r = readEchoTruth(f);
    QCOMPARE(r.pings, 2);
    QCOMPARE(r.beams, 3);
    QCOMPARE(r.structure(0, 2), 2.25f);
    QVERIFY(std::isnan(r.structure(0, 1)));
    QCOMPARE(r.seabed(1, 1), 3.1f);
    fs::resize_file(f, fs::file_size(f) - 1);
    QVERIFY_THROWS_EXCEPTION(InputError, readEchoTruth(f));
    {
      std::ofstream o(f, std::ios::binary);
      o << "WLECHO 1 1000000 4000\n";  // claims 32 GB, holds nothing
    }
    QVERIFY_THROWS_EXCEPTION(InputError, readEchoTruth(f));
  }
};

QTEST_GUILESS_MAIN(TestSonarModel)
#include "test_sonar_model.moc"
