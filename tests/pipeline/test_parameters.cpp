// The one parameter table and ParameterSet: defaults, validation errors that name the
// parameter and its range, JSON round trip, stage hashes.
#include <QtTest/QtTest>
#include <algorithm>
#include <fstream>

#include "core/common/error.hpp"
#include "core/pipeline/parameter_set.hpp"
#include "core/pipeline/parameter_table.hpp"
#include "core/pipeline/registration_stage.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;

namespace {
template <typename F>
QString usageMessage(F&& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

// Scans that are never loaded: what RegistrationStage::checkInput sees of an input is its
// scan times.
class TimesOnly : public ScanSource {
 public:
  PointCloud load(std::size_t, ReadStats&) const override { return {}; }
  std::string fingerprint() const override { return "times-only"; }
  nlohmann::json report() const override { return nlohmann::json::object(); }
};

ScanSequence scansEvery(double period_s, std::size_t n) {
  std::vector<double> t;
  for (std::size_t i = 0; i < n; ++i) t.push_back(100.0 + period_s * static_cast<double>(i));
  return ScanSequence::fromSource("times-only.bin", t, "test", ScanSequence::TimeSource::Rate,
                                  std::make_shared<TimesOnly>());
}
}  // namespace

class TestParameters : public QObject {
  Q_OBJECT
 private slots:
  void tableIsComplete() {
    // Every flag is the key with '-' for '_'; the older short flags of docs/cli.md and
    // docs/contract.md are aliases.
    const auto aliases = [](const char* key) { return parameterSpec(key).aliases; };
    using Names = std::vector<std::string>;
    QCOMPARE(QString::fromStdString(parameterSpec("cell_size_m").flag()), QString("--cell-size-m"));
    QCOMPARE(aliases("cell_size_m"), Names{"--cell-size"});
    QCOMPARE(QString::fromStdString(parameterSpec("dt_s").flag()), QString("--dt-s"));
    QCOMPARE(aliases("dt_s"), Names{"--dt"});
    QCOMPARE(QString::fromStdString(parameterSpec("voxel_m").flag()), QString("--voxel-m"));
    QCOMPARE(aliases("voxel_m"), Names{"--voxel"});
    QCOMPARE(QString::fromStdString(parameterSpec("trajectory_file").flag()),
             QString("--trajectory-file"));
    QCOMPARE(aliases("trajectory_file"), Names{"--trajectory"});
    QCOMPARE(QString::fromStdString(parameterSpec("occupancy_threshold").flag()),
             QString("--occupancy-threshold"));
    QCOMPARE(QString::fromStdString(parameterSpec("mesher").flag()), QString("--mesher"));
    QCOMPARE(QString::fromStdString(parameterSpec("threads").flag()), QString("--threads"));
    std::set<std::string> keys, flags;
    for (const auto& s : parameterTable()) {
      QVERIFY2(keys.insert(s.key).second, s.key.c_str());
      std::string expected = "--" + s.key;
      std::replace(expected.begin(), expected.end(), '_', '-');
      QCOMPARE(QString::fromStdString(s.flag()), QString::fromStdString(expected));
      QVERIFY2(flags.insert(s.flag()).second, s.flag().c_str());
      for (const auto& a : s.aliases) QVERIFY2(flags.insert(a).second, a.c_str());
      QVERIFY2(!s.help.empty(), s.key.c_str());
      // Every default passes its own validation.
      QVERIFY2(
          validateParameter(s, s.default_value) == s.default_value || s.type == ParamType::Double,
          s.key.c_str());
    }
    QCOMPARE(ParameterSet().getDouble("cell_size_m"), 0.18);
    QCOMPARE(ParameterSet().getDouble("dt_s"), 1.0);
    QCOMPARE(ParameterSet().getDouble("voxel_m"), 0.08);
    const std::string md = parameterTableMarkdown();
    QVERIFY(md.find("| `cell_size_m` | **Cell size** | `--cell-size-m` (alias `--cell-size`) | "
                    "double | m | `0.18` |") != std::string::npos);
  }

  void validationNamesParameterAndRange() {
    ParameterSet p;
    QString m = usageMessage([&] { p.setFromText("cell_size_m", "-1"); });
    QVERIFY2(m.contains("cell_size_m") && m.contains("--cell-size") && m.contains("[0.02, 5] m"),
             qPrintable(m));
    m = usageMessage([&] { p.setFromText("dt_s", "abc"); });
    QVERIFY2(m.contains("dt_s") && m.contains("not a number"), qPrintable(m));
    m = usageMessage([&] { p.setFromText("icp_max_iterations", "2.5"); });
    QVERIFY2(m.contains("not an integer"), qPrintable(m));
    m = usageMessage([&] { p.setFromText("mesher", "marching"); });
    QVERIFY2(m.contains("bpa|poisson|none"), qPrintable(m));
    m = usageMessage([&] { p.setFromText("sonar_to_lidar_rpy_deg", "1,2"); });
    QVERIFY2(m.contains("3 numbers"), qPrintable(m));
    m = usageMessage([&] { p.set("no_such_thing", 1); });
    QVERIFY2(m.contains("unknown parameter"), qPrintable(m));
    // Failed sets leave the value alone.
    QCOMPARE(p.getDouble("cell_size_m"), 0.18);
    p.setFromText("sonar_to_lidar_translation_m", "0.1,-0.3,-1.2");
    QCOMPARE(p.getVec3("sonar_to_lidar_translation_m").y(), -0.3);
    p.setFromText("bpa_radii_m", "0.1,0.2");
    QCOMPARE(p.getList("bpa_radii_m").size(), std::size_t{2});
    QVERIFY(p.isSet("bpa_radii_m") && !p.isSet("voxel_m"));
  }

  void nonFiniteValuesAreShownAsWritten() {
    // JSON has no NaN: the message shows what the user typed, not "null".
    ParameterSet p;
    QString m = usageMessage([&] { p.setFromText("cell_size_m", "nan"); });
    QVERIFY2(m.contains("= nan: not finite") && m.contains("[0.02, 5] m"), qPrintable(m));
    m = usageMessage([&] { p.setFromText("sonar_to_lidar_translation_m", "0,inf,0"); });
    QVERIFY2(m.contains("= [0.0,inf,0.0]: not finite"), qPrintable(m));
    m = usageMessage([&] { p.setFromText("occupancy_threshold", "-inf"); });
    QVERIFY2(m.contains("= -inf: not finite"), qPrintable(m));
    m = usageMessage([&] { p.setFromText("sonar_to_lidar_rpy_deg", "0,0,1e300"); });
    QVERIFY2(m.contains("out of range") && m.contains("sonar_to_lidar_rpy_deg"), qPrintable(m));
  }

  void parametersImpossibleForTheInputAreRefused() {
    const RegistrationStage stage;
    const ScanSequence scans = scansEvery(0.1, 50);
    ParameterSet p;
    stage.checkInput(scans, p);  // defaults: dt 1 s
    p.set("dt_s", 0.0);          // every scan
    stage.checkInput(scans, p);
    p.set("dt_s", 0.1);  // the period itself, and a little under it (jittered capture times)
    stage.checkInput(scans, p);
    p.set("dt_s", 0.095);
    stage.checkInput(scans, p);
    p.set("dt_s", 0.05);
    QString m = usageMessage([&] { stage.checkInput(scans, p); });
    QVERIFY2(m.contains("dt_s (--dt-s) = 0.05") && m.contains("scan period") &&
                 m.contains("0.1 s") && m.contains("0 (every scan)"),
             qPrintable(m));
    // One scan has no period: any dt is possible.
    stage.checkInput(scansEvery(0.1, 1), p);

    ParameterSet v;
    v.set("map_voxel_m", 5.0);
    v.set("map_radius_m", 4.0);
    m = usageMessage([&] { stage.checkInput(scans, v); });
    QVERIFY2(m.contains("map_voxel_m (--map-voxel-m) = 5") && m.contains("map_radius_m = 4"),
             qPrintable(m));
    v.set("map_radius_m", 5.0);
    stage.checkInput(scans, v);
  }

  void jsonRoundTripAndConfigFile() {
    ParameterSet p;
    p.set("cell_size_m", 0.3);
    p.set("icp_metric", "point_to_plane");
    const ParameterSet q = ParameterSet::fromJson(p.toJson());
    QCOMPARE(q.toJson(), p.toJson());
    const auto dir = test::scratchDir("parameters_config");
    {
      std::ofstream(dir / "ok.json") << R"({"parameters": {"dt_s": 0.5, "mesher": "bpa"}})";
      std::ofstream(dir / "bad.json") << R"({"dt_s": 0.5,,})";
      std::ofstream(dir / "range.json") << R"({"voxel_m": 7})";
    }
    ParameterSet c;
    c.mergeConfigFile(dir / "ok.json");
    QCOMPARE(c.getDouble("dt_s"), 0.5);
    QCOMPARE(QString::fromStdString(c.getString("mesher")), QString("bpa"));
    bool input_error = false;
    try {
      c.mergeConfigFile(dir / "bad.json");
    } catch (const InputError& e) {
      input_error = e.byteOffset().has_value() && e.file() == dir / "bad.json";
    }
    QVERIFY(input_error);
    const QString m = usageMessage([&] { c.mergeConfigFile(dir / "range.json"); });
    QVERIFY2(m.contains("range.json") && m.contains("voxel_m"), qPrintable(m));
  }

  void stageHashesChangeOnlyWithTheirParameters() {
    ParameterSet a, b;
    b.set("occupancy_threshold", 0.7);
    QCOMPARE(a.hashOfStages({kStageRegistration}), b.hashOfStages({kStageRegistration}));
    QCOMPARE(a.hashOfStages({kStageOccupancy}), b.hashOfStages({kStageOccupancy}));
    QVERIFY(a.hashOfStages({kStageOccupancyExport}) != b.hashOfStages({kStageOccupancyExport}));
    b.set("threads", 1);  // affects no result
    QCOMPARE(a.hashOfStages({kStageRegistration, kStageDense}),
             b.hashOfStages({kStageRegistration, kStageDense}));
    b.set("cell_size_m", 0.3);
    QVERIFY(a.hashOfStages({kStageRegistration}) != b.hashOfStages({kStageRegistration}));
  }
};

QTEST_APPLESS_MAIN(TestParameters)
#include "test_parameters.moc"
