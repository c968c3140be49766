// `waterline-cli reconstruct` gives byte-identical outputs whatever the thread count and
// from one run to the next (docs/reliability.md "Determinism"): a short simulated jetty
// mission reconstructed offline with --threads 1, --threads 2 and --threads 2 again, each
// into its own folder, with the ball-pivoting mesher and with Poisson (depth 7, which
// takes a quarter of the default 8's time). Every output file
// (trajectory.tum, map.ply, dense.ply, occupancy.bt, occupancy.ply, mesh.ply) must be the
// same bytes; report.json differs only in times, memory and the input path.
#include <QtTest/QtTest>
#include <fstream>
#include <sstream>

#include "tests/common/cli_runner.hpp"
#include "tests/common/sim_mission.hpp"
#include "tests/common/test_support.hpp"
#include "tests/reliability/reliability_support.hpp"

namespace fs = std::filesystem;

namespace {}  // namespace

class TestDeterminism : public QObject {
  Q_OBJECT
  fs::path mission_;

  fs::path run(const QString& mesher, int threads, int repeat) {
    const fs::path out = wl::test::scratchDir(
        QString("determinism_%1_t%2_%3").arg(mesher).arg(threads).arg(repeat).toStdString());
    const auto r =
        wl::test::runCli({"reconstruct", QString::fromStdString(mission_.string()), "--out",
                          QString::fromStdString(out.string()), "--mode", "offline", "--mesher",
                          mesher, "--poisson-depth", "7", "--threads", QString::number(threads)});
    if (r.code != 0) qWarning("%s", qPrintable(r.err));
    return r.code == 0 ? out : fs::path();
  }

 private slots:
  void initTestCase() {
    // 8 s of the jetty in a rough sea, a coarse LiDAR: 9 scans registered, a few seconds.
    mission_ = wl::test::simulatedMission("jetty", 8, 3, "determinism_mission", 900);
  }

  void sameBytesForOneAndTwoThreads_data() {
    QTest::addColumn<QString>("mesher");
    QTest::newRow("bpa") << QString("bpa");
    QTest::newRow("poisson") << QString("poisson");
  }

  void sameBytesForOneAndTwoThreads() {
    QFETCH(QString, mesher);
    const fs::path one = run(mesher, 1, 0), two = run(mesher, 2, 0), again = run(mesher, 2, 1);
    QVERIFY(!one.empty() && !two.empty() && !again.empty());
    for (const char* f : wl::test::kResultOutputs) {
      const std::string a = wl::test::readBytes(one / f);
      QVERIFY2(!a.empty(), f);
      QVERIFY2(a == wl::test::readBytes(two / f),
               qPrintable(QString("%1: --threads 1 and 2 differ").arg(f)));
      QVERIFY2(a == wl::test::readBytes(again / f),
               qPrintable(QString("%1: two runs differ").arg(f)));
    }
  }
};

QTEST_GUILESS_MAIN(TestDeterminism)
#include "test_determinism.moc"
