// CLI flags follow the parameter table's keys (--cell-size-m for cell_size_m) in every
// sub-command, and the older short flags (--cell-size, --voxel, --dt, --trajectory; mesh's
// --depth, --radius, ...) still work and are listed in --help (docs/cli.md).
#include <QtTest/QtTest>

#include "core/pipeline/parameter_table.hpp"
#include "tests/common/cli_runner.hpp"

using namespace wl;
using test::CliRun;
using test::runCli;

namespace {

// flag appears as a whole name (--cell-size, not the start of --cell-size-m).
bool hasFlag(const QString& text, const QString& flag) {
  return text.contains(QRegularExpression(QRegularExpression::escape(flag) + "(?![-\\w])"));
}
bool hasFlag(const QString& text, const std::string& flag) {
  return hasFlag(text, QString::fromStdString(flag));
}

}  // namespace

class TestCliFlags : public QObject {
  Q_OBJECT
 private slots:
  void reconstructHelpListsEveryFlagAndAlias() {
    const CliRun r = runCli({"reconstruct", "--help"});
    QCOMPARE(r.code, 0);
    for (const auto& s : parameterTable()) {
      QVERIFY2(hasFlag(r.out, s.flag()), s.flag().c_str());
      for (const auto& a : s.aliases) QVERIFY2(hasFlag(r.out, a), a.c_str());
    }
  }

  void aliasesAndKeyFlagsBothWork() {
    // Parameters are validated before the input is read: an impossible value exits 2 naming
    // the parameter, whichever name set it; the valid alias before it was accepted.
    const QString dir = QDir::temp().filePath("waterline-test-cli-flags");
    for (const QStringList& flags : {QStringList{"--cell-size", "0.3", "--voxel-m", "0"},
                                     QStringList{"--cell-size-m", "0.3", "--voxel", "0"}}) {
      const CliRun r =
          runCli(QStringList{"reconstruct", dir + "/no-input", "--out", dir + "/out"} + flags);
      QCOMPARE(r.code, 2);
      QVERIFY2(r.err.contains("voxel_m") && !r.err.contains("not expected"), qPrintable(r.err));
    }
  }

  void meshAndSweepFlagsFollowTheKeys() {
    const CliRun mesh = runCli({"mesh", "--help"});
    QCOMPARE(mesh.code, 0);
    for (const char* f :
         {"--bpa-radii-m", "--radius", "--poisson-depth", "--depth", "--poisson-point-weight",
          "--point-weight", "--poisson-trim-distance-m", "--trim-distance",
          "--poisson-trim-quantile", "--trim-quantile", "--normal-neighbours", "--k"})
      QVERIFY2(hasFlag(mesh.out, QString(f)), f);
    // 0 = automatic, inf = no distance trimming: both pass the flag's check (the missing cloud
    // is then exit 3); a negative distance is a usage error.
    const QString none = QDir::temp().filePath("waterline-test-cli-flags/no-cloud.ply");
    const QString out = QDir::temp().filePath("waterline-test-cli-flags/mesh.ply");
    for (const char* v : {"0", "inf"})
      QCOMPARE(runCli({"mesh", none, "--out", out, "--trim-distance", v}).code, 3);
    QCOMPARE(runCli({"mesh", none, "--out", out, "--poisson-trim-distance-m", "-1"}).code, 2);
    const CliRun sweep = runCli({"sweep", "--help"});
    QCOMPARE(sweep.code, 0);
    for (const char* f : {"--dt-s", "--dt", "--cell-size-m", "--cell-size"})
      QVERIFY2(hasFlag(sweep.out, QString(f)), f);
  }
};

QTEST_GUILESS_MAIN(TestCliFlags)
#include "test_cli_flags.moc"
