// waterline-cli report (docs/cli.md "report"): a 4 s simulated jetty with the sonar on,
// reconstructed offline and evaluated, then reported. The text pdftotext extracts holds
// report.json's and metrics.json's figures to the digits the report shows (the formats
// of app/report/report_sections.cpp); pdfinfo's page count is the one the command
// printed; two runs give the same text apart from the date line, and with
// SOURCE_DATE_EPOCH the same bytes; a project file adds the extrinsics history; bad
// input is exit 3 naming the file with no PDF left behind; without DISPLAY the report is
// still written, with a note instead of the model views.
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QtTest/QtTest>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/common/progress.hpp"
#include "core/sim/simulator.hpp"
#include "tests/common/cli_runner.hpp"
#include "tests/common/test_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path g_dir, g_mission, g_result;
json g_report, g_metrics;

QString q(const fs::path& p) { return QString::fromStdString(p.string()); }

json readJson(const fs::path& f) {
  std::ifstream in(f);
  return json::parse(in);
}

QString fixed(const json& v, int decimals) {
  return QString::number(v.get<double>(), 'f', decimals);
}

// pdftotext / pdfinfo, or why the test cannot run: a skip on a developer's machine
// without poppler-utils, a failure in CI (packaging/install-deps.sh installs it).
bool havePoppler() {
  if (!QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty() &&
      !QStandardPaths::findExecutable(QStringLiteral("pdfinfo")).isEmpty())
    return true;
  return false;
}

#define REQUIRE_POPPLER()                                                                        \
  do {                                                                                           \
    if (!havePoppler()) {                                                                        \
      if (wl::test::runningInCI())                                                               \
        QFAIL("pdftotext / pdfinfo not found (poppler-utils), and CI=true");                     \
      QSKIP("pdftotext / pdfinfo not found: install poppler-utils (packaging/install-deps.sh)"); \
    }                                                                                            \
  } while (0)

// The text of pdf; the fi, ff, fl ligatures the font draws as single glyphs spelled out.
QString pdfText(const fs::path& pdf) {
  const auto r = wl::test::runProgram(
      QStringLiteral("pdftotext"), {QStringLiteral("-layout"), q(pdf), QStringLiteral("-")}, 60000);
  if (r.code != 0) return {};
  QString t = r.out;
  return t.replace(QChar(0xFB01), QStringLiteral("fi"))
      .replace(QChar(0xFB00), QStringLiteral("ff"))
      .replace(QChar(0xFB02), QStringLiteral("fl"));
}

int pdfPages(const fs::path& pdf) {
  const auto r = wl::test::runProgram(QStringLiteral("pdfinfo"), {q(pdf)}, 60000);
  const QRegularExpressionMatch m =
      QRegularExpression(QStringLiteral(R"(Pages:\s+(\d+))")).match(r.out);
  return m.hasMatch() ? m.captured(1).toInt() : -1;
}

wl::test::CliRun report(const fs::path& input, const fs::path& out,
                        const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment()) {
  return wl::test::runProgram(wl::test::cliPath(),
                              {QStringLiteral("report"), q(input), QStringLiteral("--out"), q(out)},
                              300000, env);
}

QString withoutDateLine(QString text) {
  return text.remove(
      QRegularExpression(QStringLiteral(R"(Generated \d{4}-\d\d-\d\d \d\d:\d\d UTC)")));
}

// No PDF and no temporary of one in dir.
bool nothingWritten(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find("out.pdf") != std::string::npos) return false;
  return true;
}

}  // namespace

class TestCliReport : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    g_dir = wl::test::scratchDir("cli_report");
    g_mission = g_dir / "jetty4";
    wl::sim::SimOptions o;
    o.scene = "jetty";
    o.duration_s = 4;
    o.seed = 3;
    o.sea = "calm";
    o.azimuth_steps = 2000;
    o.out = g_mission;
    wl::sim::simulateMission(o, wl::Progress::null());
    g_result = g_dir / "result";
    auto r = wl::test::runCli({"reconstruct", q(g_mission), "--out", q(g_result), "--dt-s", "0.5",
                               "--poisson-depth", "8"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    r = wl::test::runCli({"evaluate", q(g_result), "--truth", q(g_mission)});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    g_report = readJson(g_result / "report.json");
    g_metrics = readJson(g_result / "metrics.json");
  }

  void holdsTheFiguresOfReportAndMetrics() {
    REQUIRE_POPPLER();
    const fs::path pdf = g_dir / "report.pdf";
    const auto r = report(g_result, pdf);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const int pages = pdfPages(pdf);
    QVERIFY(pages >= 6);
    QVERIFY2(r.out.contains(QStringLiteral("(%1 pages,").arg(pages)), qPrintable(r.out));
    QVERIFY2(r.out.contains(QStringLiteral("4 model views")), qPrintable(r.out));
    const QString text = pdfText(pdf);
    QVERIFY(!text.isEmpty());
    QStringList expect;
    const json& s = g_report["scans"];
    expect << QStringLiteral("%1 available, %2 in the map, %3 tracked, %4 rejected")
                  .arg(s["available"].get<int>())
                  .arg(s["used"].get<int>())
                  .arg(s["tracked"].get<int>())
                  .arg(s["rejected"].get<int>());
    expect << QStringLiteral("goodness (share of matched points) %1 on average")
                  .arg(fixed(g_report["icp"]["goodness_mean"], 3))
           << QStringLiteral("residual %1 m on average")
                  .arg(fixed(g_report["icp"]["residual_mean_m"], 3))
           << QStringLiteral("%1 % of the mission tracked")
                  .arg(fixed(g_report["track"]["tracked_pct"], 1));
    for (auto it = g_report["stages"].begin(); it != g_report["stages"].end(); ++it)
      expect << QString::fromStdString(it.key()) + QStringLiteral(" ") +
                    fixed(it.value()["wall_s"], 2);
    const json& mesh = g_report["stages"]["mesh"];
    expect << QStringLiteral("faces %1").arg(mesh["faces"].get<long long>())
           << QStringLiteral("area (m²) %1").arg(fixed(mesh["area_m2"], 1));
    const json& occ = g_report["stages"]["occupancy_export"];
    expect << QStringLiteral("occupied voxels %1").arg(occ["occupied_voxels"].get<long long>());
    expect
        << QStringLiteral("ATE RMSE (m) %1").arg(fixed(g_metrics["ate_rmse_m"], 3))
        << QStringLiteral("ATE RMSE (% of the path) %1").arg(fixed(g_metrics["ate_rmse_pct"], 3))
        << QStringLiteral("accuracy, mean (m) %1").arg(fixed(g_metrics["mesh_accuracy_mean_m"], 3))
        << QStringLiteral("completeness (%) %1").arg(fixed(g_metrics["mesh_completeness_pct"], 1))
        << QStringLiteral("%1 % against the").arg(fixed(g_metrics["ratio_error_pct"], 2));
    const json& lengths = g_metrics["details"]["lengths_reconstruction"];
    expect << QStringLiteral("L (m) %1").arg(fixed(lengths["L_m"], 2));
    expect << QStringLiteral("Waterline %1")
                  .arg(QString::fromStdString(g_report["waterline_version"]));
    // pdftotext -layout keeps a table row on one line, its cells apart by spaces: compare
    // with runs of white space made one space.
    const QString flat =
        QString(text).replace(QRegularExpression(QStringLiteral(R"(\s+)")), QStringLiteral(" "));
    for (const QString& e : expect)
      QVERIFY2(flat.contains(e), qPrintable(QStringLiteral("missing: ") + e));
  }

  void sameInputsSamePdf() {
    REQUIRE_POPPLER();
    const fs::path a = g_dir / "a.pdf", b = g_dir / "b.pdf";
    QCOMPARE(report(g_result, a).code, 0);
    QCOMPARE(report(g_result, b).code, 0);
    QCOMPARE(withoutDateLine(pdfText(a)), withoutDateLine(pdfText(b)));
    // With SOURCE_DATE_EPOCH the date line and the PDF's creation date are fixed too.
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("SOURCE_DATE_EPOCH"), QStringLiteral("1798156800"));
    QCOMPARE(report(g_result, a, env).code, 0);
    QCOMPARE(report(g_result, b, env).code, 0);
    std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
    const std::string ba((std::istreambuf_iterator<char>(fa)), {}),
        bb((std::istreambuf_iterator<char>(fb)), {});
    QVERIFY(!ba.empty());
    QVERIFY2(ba == bb, "two reports of the same inputs differ with SOURCE_DATE_EPOCH set");
    QVERIFY(ba.find("/CreationDate (D:20261225") != std::string::npos);
    QVERIFY(pdfText(a).contains(QStringLiteral("Generated 2026-12-25 00:00 UTC")));
  }

  void projectAddsTheExtrinsicsHistory() {
    REQUIRE_POPPLER();
    const fs::path project = g_dir / "jetty4.wlproj";
    const auto c = wl::test::runCli(
        {"project", "create", q(g_mission), "--out", q(project), "--result", q(g_result)});
    QVERIFY2(c.code == 0, qPrintable(c.err));
    const fs::path pdf = g_dir / "project.pdf";
    const auto r = report(project, pdf);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QString text = pdfText(pdf);
    QVERIFY(text.contains(QStringLiteral("History (project file, oldest first)")));
    QVERIFY(text.contains(QStringLiteral("mission")));
    QVERIFY(text.contains(q(fs::absolute(project).lexically_normal())));
  }

  void badInputIsExit3WithNoPdf() {
    const fs::path dir = wl::test::scratchDir("cli_report_bad");
    const fs::path out = dir / "out.pdf";
    // a folder that does not exist
    auto r = report(dir / "nowhere", out);
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains(QStringLiteral("nowhere")), qPrintable(r.err));
    // a folder without report.json
    const fs::path empty = dir / "empty";
    fs::create_directories(empty);
    r = report(empty, out);
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains(QStringLiteral("report.json")), qPrintable(r.err));
    // a damaged report.json
    const fs::path damaged = dir / "damaged";
    fs::create_directories(damaged);
    std::ofstream(damaged / "report.json") << "{\"parameters\": {";
    r = report(damaged, out);
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains(QStringLiteral("report.json")), qPrintable(r.err));
    // a report.json of the wrong shape
    std::ofstream(damaged / "report.json") << "{\"parameters\": 3}";
    r = report(damaged, out);
    QCOMPARE(r.code, 3);
    // a damaged mesh next to a good report.json
    const fs::path bad_mesh = dir / "bad_mesh";
    fs::create_directories(bad_mesh);
    fs::copy_file(g_result / "report.json", bad_mesh / "report.json");
    std::ofstream(bad_mesh / "mesh.ply")
        << "ply\nformat binary_little_endian 1.0\nelement vertex 9\n";
    r = report(bad_mesh, out);
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains(QStringLiteral("mesh.ply")), qPrintable(r.err));
    QVERIFY(nothingWritten(dir));
    // an existing report is left as it was by a failed one
    std::ofstream(out) << "old";
    QCOMPARE(report(empty, out).code, 3);
    std::ifstream in(out);
    std::string old;
    in >> old;
    QCOMPARE(old, std::string("old"));
  }

  void withoutDisplayTheViewsAreLeftOut() {
    REQUIRE_POPPLER();
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    const fs::path pdf = g_dir / "no_display.pdf";
    const auto r = report(g_result, pdf, env);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.err.contains(QStringLiteral("DISPLAY is not set")), qPrintable(r.err));
    QVERIFY(r.out.contains(QStringLiteral("0 model views")));
    const QString text = pdfText(pdf);
    QVERIFY(text.contains(QStringLiteral("The model views were not rendered")));
    QVERIFY(text.contains(QStringLiteral("ATE RMSE")));
  }
};

QTEST_GUILESS_MAIN(TestCliReport)
#include "test_cli_report.moc"
