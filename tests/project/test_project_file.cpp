// The project file's schema (core/project/project_file.hpp, docs/formats.md "Project
// file"): a new project on a simulated mission takes the mission's extrinsics, a project
// written and read back is the same project, paths are stored relative to the file (a
// folder moved with its mission still opens), version 0 is migrated, and damaged JSON, a
// version this build does not know, a key of the wrong type and a parameter out of range
// are refused with the file (and the version, the key) named.
#include <QtTest/QtTest>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/common/error.hpp"
#include "core/geometry/pose.hpp"
#include "core/io/json_file.hpp"
#include "core/io/mission.hpp"
#include "core/project/project_file.hpp"
#include "project_test_util.hpp"

using namespace wl;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path g_mission;

// The InputError message reading `text` as `file` gives ("" when it was accepted).
std::string refusal(const fs::path& file, const std::string& text) {
  test::writeText(file, text);
  try {
    readProjectFile(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

json minimalV1(const std::string& input = "/data/mission") {
  return {{"format", "waterline-project"},
          {"version", 1},
          {"input", {{"path", input}, {"kind", "mission"}}},
          {"parameters", json::object()}};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

class TestProjectFile : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { g_mission = test::smallSonarMission("project_file"); }

  void newProjectTakesTheMissionsExtrinsics() {
    const Mission m = readMission(g_mission);
    QVERIFY(m.sonar.has_value());
    const Project p = newProject(g_mission, ParameterSet{});
    QCOMPARE(p.input_kind, std::string("mission"));
    QCOMPARE(p.input, fs::absolute(g_mission).lexically_normal());
    const ExtrinsicRecord now = currentExtrinsics(p.parameters);
    QVERIFY((now.translation_m - m.sonar_to_lidar.translation()).norm() < 1e-12);
    QVERIFY((now.rpy_deg - rpyDegFromRotation(m.sonar_to_lidar.linear())).norm() < 1e-9);
    QCOMPARE(p.extrinsics_history.size(), std::size_t(1));
    QCOMPARE(p.extrinsics_history[0].how, std::string("mission"));
    QCOMPARE(p.extrinsics_history[0].translation_m, now.translation_m);
    // Every key of the table is explicit: the file is the whole configuration.
    for (const auto& s : parameterTable()) QVERIFY2(p.parameters.isSet(s.key), s.key.c_str());

    // Extrinsics typed in: the mission's value first, then the user's ("hand").
    ParameterSet given;
    given.set("sonar_to_lidar_translation_m", json::array({0.1, 0.2, -1.0}));
    const Project h = newProject(g_mission, given);
    QCOMPARE(h.extrinsics_history.size(), std::size_t(2));
    QCOMPARE(h.extrinsics_history[0].how, std::string("mission"));
    QCOMPARE(h.extrinsics_history[1].how, std::string("hand"));
    QCOMPARE(h.extrinsics_history[1].translation_m, Eigen::Vector3d(0.1, 0.2, -1.0));
    QCOMPARE(h.extrinsics_history[1].rpy_deg, now.rpy_deg);  // the mission's rotation kept
  }

  void roundTrip() {
    const fs::path dir = test::scratchDir("project_round_trip");
    Project p = newProject(g_mission, ParameterSet{}, ReconstructMode::Combined);
    p.parameters.set("cell_size_m", 0.3);
    p.parameters.set("mesher", "bpa");
    p.parameters.set("bpa_radii_m", json::array({0.12, 0.2}));
    p.parameters.set("sonar_to_lidar_rpy_deg", json::array({90.5, -1.25, 3}));
    QVERIFY(recordExtrinsics(p, "refined", "2026-12-25T06:00:00Z"));
    QVERIFY(!recordExtrinsics(p, "hand", "2026-12-25T06:01:00Z"));  // unchanged: no record
    p.result_dir = dir / "result";
    ProjectView v;
    v.current_scan = 7;
    v.colouring = "intensity";
    v.colour_map = "cool_warm";
    v.point_size_px = 3.5;
    v.accumulate = true;
    v.camera = CameraState{{1.5, -20.25, 7}, {3, 4, -0.5}, {0, 0, 1}, 42.0};
    p.views = {v, ProjectView{}};
    p.measurements = json::array(
        {{{"kind", "distance"}, {"points_m", {{0, 0, 0}, {1, 2, 3}}}, {"label", "pillar"}}});
    const fs::path file = dir / "p.wlproj";
    writeProjectFile(file, p);
    const Project r = readProjectFile(file);
    QCOMPARE(r.input, p.input);
    QCOMPARE(r.input_kind, p.input_kind);
    QVERIFY(r.mode == ReconstructMode::Combined);
    QCOMPARE(r.parameters.toJson(), p.parameters.toJson());
    QCOMPARE(r.extrinsics_history.size(), std::size_t(2));
    QVERIFY(r.extrinsics_history == p.extrinsics_history);
    QCOMPARE(r.result_dir, p.result_dir);
    QVERIFY(r.views == p.views);
    QCOMPARE(r.measurements, p.measurements);
    // Written again, the same bytes: nothing is lost or reordered on the way.
    const json first = readJsonFile(file);
    writeProjectFile(dir / "again.wlproj", r);
    QCOMPARE(readJsonFile(dir / "again.wlproj"), first);
    QCOMPARE(first.at("version").get<int>(), 1);
    QCOMPARE(first.at("parameters").size(), parameterTable().size());
    for (const auto& e : fs::directory_iterator(dir))  // atomic: no temporary left
      QVERIFY2(!contains(e.path().filename().string(), ".tmp-"), e.path().c_str());
  }

  void pathsAreRelativeToTheProjectFile() {
    const fs::path root = test::scratchDir("project_relative");
    fs::create_directories(root / "a" / "projects");
    fs::create_directories(root / "a" / "scans");
    Project p;
    p.input = root / "a" / "scans";
    p.input_kind = "scans";
    p.result_dir = root / "a" / "projects" / "out";
    p.parameters.set("trajectory_file", (root / "a" / "poses.tum").string());
    writeProjectFile(root / "a" / "projects" / "p.wlproj", p);
    const json j = readJsonFile(root / "a" / "projects" / "p.wlproj");
    QCOMPARE(j["input"]["path"].get<std::string>(), std::string("../scans"));
    QCOMPARE(j["result_dir"].get<std::string>(), std::string("out"));
    QCOMPARE(j["parameters"]["trajectory_file"].get<std::string>(), std::string("../poses.tum"));
    // The folder moved with its data: the project still points at it.
    fs::rename(root / "a", root / "b");
    const Project r = readProjectFile(root / "b" / "projects" / "p.wlproj");
    QCOMPARE(r.input, root / "b" / "scans");
    QCOMPARE(r.result_dir, root / "b" / "projects" / "out");
    QCOMPARE(fs::path(r.parameters.getString("trajectory_file")), root / "b" / "poses.tum");
  }

  void versionZeroIsMigrated() {
    const fs::path dir = test::scratchDir("project_v0");
    const fs::path file = dir / "old.wlproj";
    test::writeText(file, R"({"format": "waterline-project", "version": 0,
      "input": "../mission", "mode": "online",
      "parameters": {"cell_size_m": 0.25, "dt_s": 0.5},
      "sonar_to_lidar": {"translation_m": [0.1, -0.3, -1.2], "rpy_deg": [90, 0, 1.5]},
      "result_dir": "out"})");
    const Project p = readProjectFile(file);
    QCOMPARE(p.input, (dir.parent_path() / "mission").lexically_normal());
    QCOMPARE(p.input_kind, std::string("scans"));  // no mission.json there
    QVERIFY(p.mode == ReconstructMode::Online);
    QCOMPARE(p.parameters.getDouble("cell_size_m"), 0.25);
    QCOMPARE(p.parameters.getDouble("dt_s"), 0.5);
    QCOMPARE(p.parameters.value("voxel_m"), parameterSpec("voxel_m").default_value);
    QCOMPARE(currentExtrinsics(p.parameters).translation_m, Eigen::Vector3d(0.1, -0.3, -1.2));
    QCOMPARE(p.extrinsics_history.size(), std::size_t(1));
    QCOMPARE(p.extrinsics_history[0].how, std::string("hand"));
    QCOMPARE(p.extrinsics_history[0].rpy_deg, Eigen::Vector3d(90, 0, 1.5));
    QVERIFY(p.extrinsics_history[0].time.rfind("19", 0) != 0);  // the file's time, not 1970
    QCOMPARE(p.views.size(), std::size_t(1));
    QVERIFY(p.views[0] == ProjectView{});
    QVERIFY(p.measurements.is_array() && p.measurements.empty());
    QCOMPARE(p.result_dir, dir / "out");
    // Saved again, it is a version-1 file.
    writeProjectFile(file, p);
    QCOMPARE(readJsonFile(file).at("version").get<int>(), 1);
    QCOMPARE(readProjectFile(file).parameters.toJson(), p.parameters.toJson());
  }

  void unknownVersionRefusedWithTheVersion() {
    const fs::path file = test::scratchDir("project_version") / "future.wlproj";
    json j = minimalV1();
    j["version"] = 7;
    const std::string e = refusal(file, j.dump());
    QVERIFY2(contains(e, file.string()) && contains(e, "version 7"), e.c_str());
    j["version"] = "1";
    const std::string s = refusal(file, j.dump());
    QVERIFY2(contains(s, file.string()) && contains(s, "\"version\""), s.c_str());
  }

  void damagedFilesRefused() {
    const fs::path file = test::scratchDir("project_damaged") / "bad.wlproj";
    const std::string text = minimalV1().dump();
    const std::string cut = refusal(file, text.substr(0, text.size() / 2));
    QVERIFY2(contains(cut, file.string()) && contains(cut, "not valid JSON"), cut.c_str());
    QVERIFY2(contains(refusal(file, "[1, 2]"), "not a Waterline project"), "array");
    json other = minimalV1();
    other["format"] = "waterline-mission";
    QVERIFY(contains(refusal(file, other.dump()), "not a Waterline project"));
    QVERIFY(contains(refusal(file, "\x89PNG\r\n\x1a\n"), file.string()));
    QVERIFY(contains(refusal(file, ""), file.string()));  // empty: not JSON either
    fs::remove(file);
    try {
      readProjectFile(file);
      QFAIL("a missing file was read");
    } catch (const InputError& e) {
      QVERIFY(contains(e.what(), file.string()));
    }
  }

  void keysOfTheWrongTypeRefused() {
    const fs::path file = test::scratchDir("project_types") / "p.wlproj";
    QCOMPARE(refusal(file, minimalV1().dump()), std::string());  // the minimal file is fine
    struct Case {
      const char* key;
      json value;
      const char* named;
    };
    const Case cases[] = {
        {"input", 5, "\"input\""},
        {"parameters", json::array(), "\"parameters\""},
        {"mode", "fast", "\"mode\""},
        {"result_dir", false, "\"result_dir\""},
        {"views", json::array({{{"point_size_px", "big"}}}), "views[0].point_size_px"},
        {"views", json::array({{{"colouring", "rainbow"}}}), "views[0].colouring"},
        {"views", json::array({{{"camera", {{"position", {1, 2}}}}}}), "views[0].camera.position"},
        {"views", json::array(), "\"views\""},
        {"measurements", json::object(), "\"measurements\""},
        {"measurements", json::array({{{"kind", "area"}, {"points_m", json::array()}}}),
         "measurements[0].kind"},
        {"measurements", json::array({{{"kind", "distance"}, {"points_m", {{0, 0, 0}}}}}),
         "measurements[0].points_m\": a distance needs 2 points, not 1"},
        {"measurements", json::array({{{"kind", "point"}, {"points_m", json::array()}}}),
         "measurements[0].points_m\": a point needs 1 point, not 0"},
        {"measurements",
         json::array({{{"kind", "point"}, {"points_m", {{0, 0, 0}}}},
                      {{"kind", "polyline"}, {"points_m", {{0, 0, 0}}}}}),
         "measurements[1].points_m\": a polyline needs at least 2 points, not 1"},
        {"sonar_extrinsics",
         {{"history", {{{"translation_m", {0, 0, 0}}}}}},
         "sonar_extrinsics.history[0].rpy_deg"},
    };
    for (const Case& c : cases) {
      json j = minimalV1();
      j[c.key] = c.value;
      const std::string e = refusal(file, j.dump());
      QVERIFY2(contains(e, file.string()) && contains(e, c.named), (c.named + (": " + e)).c_str());
    }
    // Unknown top-level keys are a newer writer's additions: ignored.
    json extra = minimalV1();
    extra["timeline"] = {{"anything", 1}};
    QCOMPARE(refusal(file, extra.dump()), std::string());
  }

  void parametersOutOfRangeRefusedWithTheKey() {
    const fs::path file = test::scratchDir("project_range") / "p.wlproj";
    json j = minimalV1();
    j["parameters"] = {{"cell_size_m", 99.0}};
    const std::string e = refusal(file, j.dump());
    QVERIFY2(contains(e, file.string()) && contains(e, "parameters.cell_size_m") &&
                 contains(e, "[0.02, 5]"),
             e.c_str());
    j["parameters"] = {{"mesher", "marching_cubes"}};
    QVERIFY(contains(refusal(file, j.dump()), "parameters.mesher"));
    j["parameters"] = {{"no_such_parameter", 1}};
    QVERIFY(contains(refusal(file, j.dump()), "parameters.no_such_parameter"));
  }
};

QTEST_GUILESS_MAIN(TestProjectFile)
#include "test_project_file.moc"
