// `waterline-cli evaluate` end to end on a hand-made mission and result folder, written
// with core/io's writers (docs/contract.md, docs/metrics.md).
#include <QtTest/QtTest>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/geometry/pose.hpp"
#include "core/io/ply.hpp"
#include "core/io/tum.hpp"
#include "eval_fixtures.hpp"
#include "tests/common/cli_runner.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

test::CliRun cli(const QStringList& args) { return test::runCli(args, 60000); }

QStringList evalArgs(const fs::path& result, const fs::path& mission) {
  return {"evaluate", QString::fromStdString(result.string()), "--truth",
          QString::fromStdString(mission.string())};
}

nlohmann::json readJson(const fs::path& f) {
  std::ifstream in(f);
  return nlohmann::json::parse(in);
}

// Truth: a 10 x 10 m wall x = 0 from z = -5 to 5 (lower half submerged) with a 3 m deck
// at z = 2 behind it, over a sea bed at z = -6 marked in truth.json; the vehicle drives
// 30 m along the wall at 1 m/s.
struct Mission {
  fs::path dir;
  Trajectory truth;
  TriangleMesh mesh;
};

Mission makeMission(const fs::path& dir) {
  Mission m{dir, {}, {}};
  fs::create_directories(dir / "truth");
  for (int k = 0; k <= 300; ++k)
    m.truth.push_back(
        {0.1 * k, poseFromXyzRpyDeg({4.0, -10 + 0.1 * k, 0.5}, {180, 2 * std::sin(0.3 * k), 90})});
  test::addQuad(m.mesh, {0, 0, 0}, {0, 10, 0}, {0, 10, 5}, {0, 0, 5}, 0);
  test::addQuad(m.mesh, {0, 0, -5}, {0, 10, -5}, {0, 10, 0}, {0, 0, 0}, 1);
  test::addQuad(m.mesh, {-3, 0, 2}, {0, 0, 2}, {0, 10, 2}, {-3, 10, 2}, 0);
  const std::size_t wall_faces = m.mesh.faces.size();
  test::addQuad(m.mesh, {-10, -15, -6}, {10, -15, -6}, {10, 25, -6}, {-10, 25, -6}, 1);
  writeTum(dir / "truth" / "trajectory.tum", m.truth);
  writePlyMesh(dir / "truth" / "structure.ply", m.mesh);
  const nlohmann::json tj = {
      {"scene", "wall"},
      {"seabed_faces", {wall_faces, m.mesh.faces.size() - wall_faces}},
      {"characteristic_lengths", {{"L_m", 10.0}, {"W_m", 3.0}, {"D_m", 10.0}}}};
  std::ofstream(dir / "truth" / "truth.json") << tj.dump(2);
  return m;
}

}  // namespace

class TestEvaluateCli : public QObject {
  Q_OBJECT
 private slots:
  // The result is the truth every 1 s, in the map frame of its first pose (what
  // reconstruct writes), and its mesh is the truth wall 0.04 m off along its normal and
  // the deck 0.04 m above (kept 0.04 m clear of the wall): every sample is 0.04 m from
  // the truth, so ATE 0, accuracy 0.04 above and below, completeness 100 %.
  void endToEnd() {
    const fs::path root = test::scratchDir("eval_cli_end_to_end");
    const Mission m = makeMission(root / "mission");
    const fs::path result = root / "result";
    fs::create_directories(result);
    const Pose to_map = m.truth.front().pose.inverse();
    Trajectory res;
    for (std::size_t k = 0; k < m.truth.size(); k += 10)
      res.push_back({m.truth[k].t, to_map * m.truth[k].pose});
    writeTum(result / "trajectory.tum", res);
    TriangleMesh rec;
    test::addQuad(rec, {0.04f, 0, -5}, {0.04f, 10, -5}, {0.04f, 10, 5}, {0.04f, 0, 5}, 0);
    test::addQuad(rec, {-3, 0, 2.04f}, {-0.04f, 0, 2.04f}, {-0.04f, 10, 2.04f}, {-3, 10, 2.04f}, 0);
    writePlyMesh(result / "mesh.ply", test::transformed(rec, to_map.cast<float>()));

    const test::CliRun r = cli(evalArgs(result, m.dir));
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.out.contains("ATE RMSE"));
    const nlohmann::json j = readJson(result / "metrics.json");
    for (const char* k : {"ate_rmse_m", "ate_rmse_pct", "rpe_trans_pct", "rpe_rot_deg_per_m",
                          "mesh_accuracy_mean_m", "mesh_accuracy_p95_m", "mesh_completeness_pct",
                          "above", "below", "ratio_error_pct", "mesh_source"})
      QVERIFY2(j.contains(k), k);
    // Poses travel through float text (%.9g): 1e-6 m.
    QVERIFY(j["ate_rmse_m"].get<double>() < 1e-5);
    QVERIFY(j["rpe_trans_pct"].get<double>() < 1e-3);
    QCOMPARE(j["mesh_source"].get<std::string>(), std::string("mesh.ply"));
    for (const char* part : {"above", "below"}) {
      const auto& s = j[part];
      for (const char* k : {"mesh_accuracy_mean_m", "mesh_accuracy_p95_m", "mesh_completeness_pct"})
        QVERIFY(s.contains(k));
      // Float vertices in a frame a few metres away: 1e-5 m.
      QVERIFY(std::abs(s["mesh_accuracy_mean_m"].get<double>() - 0.04) < 1e-5);
      QVERIFY(std::abs(s["mesh_accuracy_p95_m"].get<double>() - 0.04) < 1e-5);
      QCOMPARE(s["mesh_completeness_pct"].get<double>(), 100.0);
    }
    QCOMPARE(j["mesh_completeness_pct"].get<double>(), 100.0);
    QVERIFY(std::abs(j["details"]["truth_path_length_m"].get<double>() - 30.0) < 1e-6);
    QVERIFY(j["details"]["excluded_truth_faces"].get<std::size_t>() > 0);
    // W (across the wall, 1st to 99th percentile) is 0.04 m longer than the truth's
    // 2.87 m, L and D the same: about 0.7 %.
    QVERIFY(j["ratio_error_pct"].is_number());
    QVERIFY(j["ratio_error_pct"].get<double>() < 2.0);
    for (const auto& e : fs::directory_iterator(result))  // no temporary left behind
      QVERIFY2(e.path().filename().string().find(".tmp") == std::string::npos,
               qPrintable(QString::fromStdString(e.path().string())));
  }

  // Without a mesh, dense.ply is used, else map.ply, and metrics.json says which.
  void cloudFallback() {
    const fs::path root = test::scratchDir("eval_cli_fallback");
    const Mission m = makeMission(root / "mission");
    const fs::path result = root / "result";
    fs::create_directories(result);
    writeTum(result / "trajectory.tum", m.truth);  // identity map frame works as well
    PointCloud c;
    for (int i = 0; i <= 100; ++i)
      for (int k = 0; k <= 100; ++k)
        c.points.emplace_back(0.03f, 0.1f * float(i), -5 + 0.1f * float(k));
    for (int i = 0; i <= 100; ++i)  // the deck, 0.03 m above, ending 0.1 m short of the wall
      for (int k = 0; k < 30; ++k)
        c.points.emplace_back(-3 + 0.1f * float(k), 0.1f * float(i), 2.03f);
    writePlyCloud(result / "map.ply", c);
    test::CliRun r = cli(evalArgs(result, m.dir));
    QVERIFY2(r.code == 0, qPrintable(r.err));
    nlohmann::json j = readJson(result / "metrics.json");
    QCOMPARE(j["mesh_source"].get<std::string>(), std::string("map.ply"));
    QVERIFY(std::abs(j["mesh_accuracy_mean_m"].get<double>() - 0.03) < 1e-5);
    // 0.1 m grids 0.03 m off: every truth sample is within sqrt(0.03^2 + 2 * 0.05^2) = 0.077 m
    // (the deck's last 0.1 m is covered by the wall's row at z = 2, within 0.094 m).
    QCOMPARE(j["mesh_completeness_pct"].get<double>(), 100.0);
    writePlyCloud(result / "dense.ply", c);
    r = cli(evalArgs(result, m.dir));
    QCOMPARE(r.code, 0);
    QCOMPARE(readJson(result / "metrics.json")["mesh_source"].get<std::string>(),
             std::string("dense.ply"));
  }

  // truth/observed.ply (docs/metrics.md, "Observed surface"): observed points on the
  // whole wall above the water (x = 0, z 0 .. 5). Observed truth samples: the wall's 50
  // m^2 above, plus the strips within 0.10 m of those points on the deck (x > -0.10: 1
  // m^2 of its 30) and on the submerged wall (z > -0.10: 1 m^2 of 50). The result is the
  // truth itself (identity map frame), so everything observed is reproduced. Without the
  // file the keys are null and details say why; a damaged one is exit 3 naming it.
  void observedSurface() {
    const fs::path root = test::scratchDir("eval_cli_observed");
    const Mission m = makeMission(root / "mission");
    const fs::path result = root / "result";
    fs::create_directories(result);
    writeTum(result / "trajectory.tum", m.truth);
    TriangleMesh rec;
    for (std::size_t f = 0; f < m.mesh.faces.size(); ++f) {
      const auto& ix = m.mesh.faces[f];
      if (m.mesh.vertices[ix[0]].z() < -5.5f) continue;  // not the sea bed
      const int base = static_cast<int>(rec.vertices.size());
      for (int k = 0; k < 3; ++k) rec.vertices.push_back(m.mesh.vertices[ix[k]]);
      rec.faces.emplace_back(base, base + 1, base + 2);
    }
    writePlyMesh(result / "mesh.ply", rec);
    PointCloud obs;
    for (int i = 0; i <= 200; ++i)  // 0.05 m grid: every wall point within 0.035 m of one
      for (int k = 0; k <= 100; ++k) {
        obs.points.emplace_back(0.0f, 0.05f * float(i), 0.05f * float(k));
        obs.source.push_back(0);
      }
    const fs::path obs_file = m.dir / "truth" / "observed.ply";
    writePlyCloud(obs_file, obs);

    test::CliRun r = cli(evalArgs(result, m.dir));
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("observed by sensors") && r.out.contains("completeness of obs."),
             qPrintable(r.out));
    nlohmann::json j = readJson(result / "metrics.json");
    // Areas are sampled one per (0.05 m)^2, each strip within a few samples (400 per m^2)
    // of its area: 0.2 points asserted.
    QVERIFY2(std::abs(j["above"]["observed_pct"].get<double>() - 100.0 * 51 / 80) < 0.2,
             qPrintable(QString::fromStdString(j.dump())));
    QVERIFY(std::abs(j["below"]["observed_pct"].get<double>() - 100.0 * 1 / 50) < 0.2);
    QVERIFY(std::abs(j["observed_pct"].get<double>() - 100.0 * 52 / 130) < 0.2);
    for (const auto* part : {&j, &j["above"], &j["below"]}) {
      QCOMPARE((*part)["mesh_completeness_observed_pct"].get<double>(), 100.0);
      QCOMPARE((*part)["mesh_completeness_pct"].get<double>(), 100.0);
    }
    QCOMPARE(j["details"]["observed"]["file"].get<std::string>(),
             std::string("truth/observed.ply"));
    QCOMPARE(j["details"]["observed"]["points"].get<std::size_t>(), obs.size());
    QVERIFY(j["details"]["observed"]["note"].is_null());
    // The ratio against the observed truth: that surface is the wall (y 0..10, z 0..5 above
    // the water) and a 0.1 m strip of the deck (1 of its 51 m^2), so its robust x extent
    // (1st-99th percentile) lies inside the strip while the reconstruction (the whole
    // truth) spans the deck's 3 m: L/W and L/D are off by over 90 %.
    const auto& lo = j["details"]["lengths_truth_observed"];
    QVERIFY2(std::abs(lo["W_m"].get<double>() - 9.8) < 0.1,
             qPrintable(QString::fromStdString(lo.dump())));
    QVERIFY(std::abs(lo["D_m"].get<double>() - 4.95) < 0.05);
    QVERIFY(lo["L_m"].get<double>() < 0.1);
    QVERIFY(j["ratio_error_observed_pct"].get<double>() > 90.0);
    QVERIFY(j["ratio_error_pct"].get<double>() < 2.0);
    {  // observed everywhere above the water: the two references agree within sampling
      PointCloud all = obs;
      for (int i = 0; i <= 200; ++i)
        for (int k = 0; k <= 60; ++k) {
          all.points.emplace_back(-0.05f * float(k), 0.05f * float(i), 2.0f);
          all.source.push_back(0);
        }
      writePlyCloud(obs_file, all);
      QCOMPARE(cli(evalArgs(result, m.dir)).code, 0);
      const nlohmann::json ja = readJson(result / "metrics.json");
      QVERIFY2(std::abs(ja["ratio_error_observed_pct"].get<double>() -
                        ja["ratio_error_pct"].get<double>()) < 0.5,
               qPrintable(QString::fromStdString(ja.dump())));
      writePlyCloud(obs_file, obs);
    }

    fs::remove(obs_file);  // an older mission: keys present, null, and why
    r = cli(evalArgs(result, m.dir));
    QCOMPARE(r.code, 0);
    j = readJson(result / "metrics.json");
    for (const auto* part : {&j, &j["above"], &j["below"]}) {
      QVERIFY(part->contains("observed_pct") && (*part)["observed_pct"].is_null());
      QVERIFY(part->contains("mesh_completeness_observed_pct") &&
              (*part)["mesh_completeness_observed_pct"].is_null());
      QCOMPARE((*part)["mesh_completeness_pct"].get<double>(), 100.0);
    }
    QVERIFY(j["ratio_error_observed_pct"].is_null() &&
            j["details"]["lengths_truth_observed"].is_null());
    QVERIFY(j["details"]["observed"]["file"].is_null());
    QVERIFY(j["details"]["observed"]["note"].get<std::string>().find("absent") !=
            std::string::npos);

    writePlyCloud(obs_file, obs);  // truncated: exit 3, the file and the byte named
    fs::resize_file(obs_file, fs::file_size(obs_file) - 7);
    fs::remove(result / "metrics.json");
    r = cli(evalArgs(result, m.dir));
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("observed.ply") && r.err.contains("at byte"), qPrintable(r.err));
    QVERIFY(!fs::exists(result / "metrics.json"));
  }

  // Missing inputs are bad input (exit 3) and the message names the missing file.
  void missingFilesExit3() {
    const fs::path root = test::scratchDir("eval_cli_missing");
    const Mission m = makeMission(root / "mission");
    const fs::path result = root / "result";
    fs::create_directories(result);
    test::CliRun r = cli(evalArgs(result, m.dir));
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("trajectory.tum"), qPrintable(r.err));
    writeTum(result / "trajectory.tum", m.truth);
    r = cli(evalArgs(result, m.dir));
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("mesh.ply") && r.err.contains("map.ply"), qPrintable(r.err));
    writePlyMesh(result / "mesh.ply", m.mesh);
    fs::remove(m.dir / "truth" / "truth.json");
    r = cli(evalArgs(result, m.dir));
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("truth.json"), qPrintable(r.err));
    std::ofstream(m.dir / "truth" / "truth.json") << "{\"seabed_faces\": [0, ";  // truncated
    r = cli(evalArgs(result, m.dir));
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("truth.json"), qPrintable(r.err));
    QVERIFY(!fs::exists(result / "metrics.json"));
    // No result pose inside the truth's time span.
    Trajectory late = m.truth;
    for (auto& s : late) s.t += 1000;
    writeTum(result / "trajectory.tum", late);
    fs::remove(m.dir / "truth" / "truth.json");
    std::ofstream(m.dir / "truth" / "truth.json") << "{}";
    r = cli(evalArgs(result, m.dir));
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("time span"), qPrintable(r.err));
  }
};

QTEST_GUILESS_MAIN(TestEvaluateCli)
#include "test_evaluate_cli.moc"
