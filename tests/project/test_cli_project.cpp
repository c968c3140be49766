// waterline-cli with project files (docs/cli.md "project"): `project create` writes every
// parameter with the --set ones changed (validated, exit 2), `project show` prints it (text
// and --json); `reconstruct PROJECT --out DIR` gives the very results of reconstruct on
// the project's input with its parameters on the command line (same effective parameters,
// the same stage hashes, the same files, and a run of one into the other's folder takes
// every stage from the cache); `export PROJECT` reads the project's result folder; a
// damaged project or one of an unknown version is exit 3 naming the file.
#include <QtTest/QtTest>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/io/json_file.hpp"
#include "project_test_util.hpp"
#include "tests/common/cli_runner.hpp"

using namespace wl;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path g_mission;

QString q(const fs::path& p) { return QString::fromStdString(p.string()); }

std::string bytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The parameters that make the equivalence worth proving: one per kind of stage.
const QStringList kSets = {"--set", "dt_s=0.5",  "--set", "occupancy_threshold=0.6",
                           "--set", "mesher=bpa"};
const QStringList kFlags = {"--dt-s", "0.5", "--occupancy-threshold", "0.6", "--mesher", "bpa"};

}  // namespace

class TestCliProject : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { g_mission = test::smallSonarMission("cli_project"); }

  void createAndShow() {
    const fs::path dir = test::scratchDir("cli_project_create");
    const fs::path file = dir / "survey.wlproj";
    const test::CliRun c =
        test::runCli({"project", "create", q(g_mission), "--out", q(file), "--set",
                      "cell_size_m=0.3", "--set", "bpa_radii_m=0.1,0.2"});
    QVERIFY2(c.code == 0, qPrintable(c.err));
    const json stored = readJsonFile(file);
    QCOMPARE(stored["format"].get<std::string>(), std::string("waterline-project"));
    QCOMPARE(stored["input"]["path"].get<std::string>(), std::string("../cli_project/mission"));
    QCOMPARE(stored["result_dir"].get<std::string>(), std::string("survey-result"));

    const test::CliRun j = test::runCli({"project", "show", q(file), "--json"});
    QVERIFY2(j.code == 0, qPrintable(j.err));
    const json shown = json::parse(j.out.toStdString());
    QCOMPARE(shown["parameters"]["cell_size_m"].get<double>(), 0.3);
    QCOMPARE(shown["parameters"]["bpa_radii_m"], json::array({0.1, 0.2}));
    QCOMPARE(fs::path(shown["input"]["path"].get<std::string>()),
             fs::absolute(g_mission).lexically_normal());
    QCOMPARE(shown["sonar_extrinsics"]["history"][0]["how"].get<std::string>(),
             std::string("mission"));

    const test::CliRun t = test::runCli({"project", "show", q(file)});
    QVERIFY2(t.code == 0, qPrintable(t.err));
    QVERIFY2(t.out.contains("cell_size_m = 0.3 (default 0.18)"), qPrintable(t.out));
    QVERIFY2(t.out.contains("mission"), qPrintable(t.out));
  }

  void createRefusesBadUsage() {
    const fs::path dir = test::scratchDir("cli_project_usage");
    const QString out = q(dir / "p.wlproj");
    const struct {
      QStringList args;
      int code;
      const char* says;
    } cases[] = {
        {{"--set", "cell_size_m=99"}, 2, "cell_size_m"},
        {{"--set", "no_such_key=1"}, 2, "no_such_key"},
        {{"--set", "cell_size_m"}, 2, "KEY=VALUE"},
        {{"--set", "mesher=marching_cubes"}, 2, "mesher"},
    };
    for (const auto& c : cases) {
      const test::CliRun r =
          test::runCli(QStringList{"project", "create", q(g_mission), "--out", out} + c.args);
      QVERIFY2(r.code == c.code && r.err.contains(c.says), qPrintable(r.err));
    }
    QVERIFY(!fs::exists(dir / "p.wlproj"));
    QCOMPARE(test::runCli({"project", "create", q(g_mission), "--out", q(dir / "p.json")}).code, 2);
    const test::CliRun missing =
        test::runCli({"project", "create", q(dir / "no-mission"), "--out", out});
    QVERIFY2(missing.code == 3 && missing.err.contains("no-mission"), qPrintable(missing.err));
  }

  void badProjectFilesAreExit3() {
    const fs::path dir = test::scratchDir("cli_project_bad");
    const fs::path damaged = dir / "damaged.wlproj";
    test::writeText(damaged, "{\"format\": \"waterline-project\", \"version\": 1, \"inp");
    const fs::path future = dir / "future.wlproj";
    test::writeText(future, R"({"format": "waterline-project", "version": 9})");
    for (const QStringList& cmd :
         {QStringList{"project", "show"}, QStringList{"reconstruct"},
          QStringList{"export", "--what", "mesh", "--out", q(dir / "m.ply")}}) {
      for (const fs::path& f : {damaged, future}) {
        QStringList args = cmd;
        args.insert(cmd[0] == "project" ? 2 : 1, q(f));
        if (cmd[0] == "reconstruct") args << "--out" << q(dir / "out");
        const test::CliRun r = test::runCli(args);
        QVERIFY2(r.code == 3 && r.err.contains(q(f)), qPrintable(args.join(' ') + ": " + r.err));
        if (f == future) QVERIFY2(r.err.contains("version 9"), qPrintable(r.err));
      }
    }
    QCOMPARE(test::runCli({"project", "show", q(dir / "absent.wlproj")}).code, 3);
  }

  void reconstructFromTheProjectEqualsTheCommandLine() {
    const fs::path dir = test::scratchDir("cli_project_reconstruct");
    const fs::path by_flags = dir / "by-flags", by_project = dir / "by-project";
    const test::CliRun a = test::runCli(
        QStringList{"reconstruct", q(g_mission), "--out", q(by_flags), "--mode", "combined"} +
        kFlags);
    QVERIFY2(a.code == 0, qPrintable(a.err + a.out));
    const fs::path file = dir / "p.wlproj";
    QCOMPARE(test::runCli(QStringList{"project", "create", q(g_mission), "--out", q(file), "--mode",
                                      "combined"} +
                          kSets)
                 .code,
             0);
    const test::CliRun b = test::runCli({"reconstruct", q(file), "--out", q(by_project)});
    QVERIFY2(b.code == 0, qPrintable(b.err + b.out));

    const json ra = readJsonFile(by_flags / "report.json");
    const json rb = readJsonFile(by_project / "report.json");
    QCOMPARE(rb["parameters"], ra["parameters"]);
    QCOMPARE(rb["mode"], ra["mode"]);
    QCOMPARE(rb["input"], ra["input"]);
    QCOMPARE(rb["stages"].size(), ra["stages"].size());
    for (const auto& [name, stage] : ra["stages"].items())
      QVERIFY2(rb["stages"][name]["hash"] == stage["hash"], name.c_str());
    for (const char* f : {"trajectory.tum", "map.ply", "dense.ply", "sonar.ply", "occupancy.ply",
                          "occupancy.bt", "mesh.ply"})
      QVERIFY2(bytes(by_project / f) == bytes(by_flags / f) && !bytes(by_flags / f).empty(), f);

    // The project into the command line's folder: every stage from the cache.
    const test::CliRun again = test::runCli({"reconstruct", q(file), "--out", q(by_flags)});
    QVERIFY2(again.code == 0, qPrintable(again.err));
    QVERIFY2(!again.out.contains("ran   "), qPrintable(again.out));
    QCOMPARE(again.out.count("cached"), static_cast<int>(ra["stages"].size()));
  }

  void exportUsesTheProjectsResultFolder() {
    const fs::path dir = test::scratchDir("cli_project_export");
    const fs::path file = dir / "p.wlproj";
    QCOMPARE(test::runCli({"project", "create", q(g_mission), "--out", q(file), "--mode", "online",
                           "--result", q(dir / "results")})
                 .code,
             0);
    // No results yet: the project's result folder is missing (exit 3, named).
    const test::CliRun none =
        test::runCli({"export", q(file), "--what", "trajectory", "--out", q(dir / "t.tum")});
    QVERIFY2(none.code == 3 && none.err.contains("results"), qPrintable(none.err));
    const test::CliRun r = test::runCli({"reconstruct", q(file)});  // --out: the project's
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(fs::exists(dir / "results" / "report.json"));
    const test::CliRun e =
        test::runCli({"export", q(file), "--what", "trajectory", "--out", q(dir / "t.tum")});
    QVERIFY2(e.code == 0, qPrintable(e.err));
    QCOMPARE(bytes(dir / "t.tum"), bytes(dir / "results" / "trajectory.tum"));
    const json side = readJsonFile(dir / "t.tum.frame.json");
    QCOMPARE(fs::path(side["project"].get<std::string>()), file);
    QCOMPARE(fs::path(side["result_dir"].get<std::string>()), dir / "results");
  }
};

QTEST_GUILESS_MAIN(TestCliProject)
#include "test_cli_project.moc"
