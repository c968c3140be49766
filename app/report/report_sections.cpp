#include "app/report/report_sections.hpp"

#include <vtkLookupTable.h>

#include <QPainter>
#include <cmath>

#include "app/report/report_plots.hpp"
#include "core/pipeline/parameter_table.hpp"
#include "widgets/colour_map.hpp"

using nlohmann::json;

namespace wl::report {
namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

const json& at(const json& j, std::initializer_list<const char*> path) {
  static const json kNull;
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return kNull;
    p = &(*p)[k];
  }
  return *p;
}

QString text(const json& v, const QString& missing = QStringLiteral("n/a")) {
  if (v.is_string()) return qs(v.get<std::string>());
  if (v.is_null()) return missing;
  return qs(v.dump());
}

QString vec3(const json& v, int decimals) {
  if (!v.is_array() || v.size() != 3) return QStringLiteral("n/a");
  return QStringLiteral("%1, %2, %3")
      .arg(fixed(v[0], decimals), fixed(v[1], decimals), fixed(v[2], decimals));
}

// A parameter value as the table and the CLI write it: numbers in the shortest form.
QString paramText(const json& v) {
  if (v.is_string())
    return v.get<std::string>().empty() ? QStringLiteral("(none)") : qs(v.get<std::string>());
  if (v.is_boolean()) return v.get<bool>() ? QStringLiteral("true") : QStringLiteral("false");
  if (v.is_number_float()) return QString::number(v.get<double>(), 'g', 6);
  if (v.is_array()) {
    QStringList parts;
    for (const json& e : v) parts << paramText(e);
    return parts.join(QStringLiteral(", "));
  }
  return qs(v.dump());
}

bool sameValue(const json& a, const json& b) {
  if (a.is_number() && b.is_number())
    return std::abs(a.get<double>() - b.get<double>()) <=
           1e-9 * std::max(1.0, std::abs(b.get<double>()));
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!sameValue(a[i], b[i])) return false;
    return true;
  }
  return a == b;
}

double ratio(const json& a, const json& b) {
  if (!a.is_number() || !b.is_number() || !(b.get<double>() > 0)) return NAN;
  return a.get<double>() / b.get<double>();
}

QString ratioText(double r) {
  return std::isfinite(r) ? QString::number(r, 'f', 3) : QStringLiteral("n/a");
}

}  // namespace

QString fixed(const json& v, int decimals) {
  if (!v.is_number()) return QStringLiteral("n/a");
  return QString::number(v.get<double>(), 'f', decimals);
}

QString integer(const json& v) {
  if (!v.is_number()) return QStringLiteral("n/a");
  return QString::number(static_cast<long long>(std::llround(v.get<double>())));
}

void writeTitlePage(PageLayout& l, const ReportInput& in, const ReportMeta& meta) {
  l.paragraph(QStringLiteral("Waterline inspection report"), 13);
  l.title(qs(in.title()));
  const json& r = in.report;
  Table t{{QStringLiteral("Item"), QStringLiteral("Value")}, {}, {0.3, 0.7}, {}};
  if (in.truth)
    t.rows << QStringList{QStringLiteral("Structure"),
                          QStringLiteral("%1 (simulated mission, seed %2)")
                              .arg(text(at(*in.truth, {"scene"})), text(at(*in.truth, {"seed"})))};
  t.rows << QStringList{QStringLiteral("Survey date"),
                        in.mission && at(*in.mission, {"survey_date"}).is_string()
                            ? text(at(*in.mission, {"survey_date"}))
                            : QStringLiteral("not recorded (mission.json has no survey_date)")};
  const json& start = at(r, {"track", "mission_start_s"});
  const json& end = at(r, {"track", "mission_end_s"});
  if (start.is_number() && end.is_number())
    t.rows << QStringList{QStringLiteral("Survey duration"),
                          QStringLiteral("%1 s (scans from %2 s to %3 s)")
                              .arg(QString::number(end.get<double>() - start.get<double>(), 'f', 1),
                                   fixed(start, 1), fixed(end, 1))};
  if (in.mission) {
    t.rows << QStringList{QStringLiteral("LiDAR"),
                          QStringLiteral("%1, %2 Hz")
                              .arg(text(at(*in.mission, {"lidar", "model"})),
                                   fixed(at(*in.mission, {"lidar", "rate_hz"}), 1))};
    t.rows << QStringList{QStringLiteral("Sonar"), in.mission->contains("sonar")
                                                       ? text(at(*in.mission, {"sonar", "model"}))
                                                       : QStringLiteral("none")};
  }
  t.rows << QStringList{
      QStringLiteral("Scans"),
      QStringLiteral("%1 available, %2 in the map, %3 tracked, %4 rejected")
          .arg(integer(at(r, {"scans", "available"})), integer(at(r, {"scans", "used"})),
               integer(at(r, {"scans", "tracked"})), integer(at(r, {"scans", "rejected"})))};
  t.rows << QStringList{QStringLiteral("Reconstruction"),
                        QStringLiteral("mode %1, Waterline %2")
                            .arg(text(at(r, {"mode"})), text(at(r, {"waterline_version"})))};
  t.rows << QStringList{QStringLiteral("Input"), text(at(r, {"input"}))};
  t.rows << QStringList{QStringLiteral("Result folder"), qs(in.result_dir.string())};
  if (!in.project_file.empty())
    t.rows << QStringList{QStringLiteral("Project"), qs(in.project_file.string())};
  t.rows << QStringList{QStringLiteral("Report software"), meta.generator};
  t.rows << QStringList{QStringLiteral("Date"), meta.date_line};
  l.table(t);
  l.subheading(QStringLiteral("Contents"));
  l.paragraph(QStringLiteral(
      "1 Model views. 2 Characteristic lengths and ratios. 3 Accuracy against the ground "
      "truth. 4 Parameters that differ from the defaults. 5 Sonar extrinsics. 6 Registration "
      "quality. 7 Mesh and occupancy grid. 8 Stage times."));
  l.paragraph(
      QStringLiteral(
          "Coordinates are in the result's map frame: the LiDAR sensor frame of the first scan "
          "the registration used, metres, not georeferenced."),
      9);
}

void writeViews(PageLayout& l, const std::vector<ReportView>& views, const QString& note) {
  l.newPage();
  l.heading(QStringLiteral("1 Model views"));
  if (!note.isEmpty()) {
    l.paragraph(QStringLiteral("The model views were not rendered: %1. Off-screen rendering "
                               "needs an X server with GLX; on a machine without a display "
                               "run the command under xvfb-run.")
                    .arg(note));
    return;
  }
  if (views.empty()) {
    l.paragraph(QStringLiteral("The result holds no mesh, map cloud or occupancy grid to draw."));
    return;
  }
  for (const ReportView& v : views) {
    l.subheading(v.title);
    l.picture(v.image, v.caption, 100, v.probability_range ? 13 : 0);
    if (v.probability_range) {
      const auto [lo, hi] = *v.probability_range;
      const auto lut = widgets::makeLookupTable(widgets::ColourMap::CoolWarm, lo, hi);
      drawColourScale(
          l.painter(), l.reserve(11), l.mm(), lo, hi,
          [&](double p) {
            double rgb[3];
            lut->GetColor(p, rgb);
            return QColor::fromRgbF(float(rgb[0]), float(rgb[1]), float(rgb[2]));
          },
          QStringLiteral("P(occupied)"));
    }
  }
}

void writeLengths(PageLayout& l, const ReportInput& in) {
  l.heading(QStringLiteral("2 Characteristic lengths and ratios"));
  if (!in.metrics) {
    l.paragraph(QStringLiteral(
        "The characteristic lengths (seed paper Sec. 5: L along the structure, W across, D "
        "the height over the waterline) are measured in the structure frame, so they need "
        "the ground truth: run waterline-cli evaluate RESULT_DIR --truth MISSION_DIR, which "
        "writes metrics.json, and make the report again."));
  } else {
    const json& d = at(*in.metrics, {"details"});
    struct Col {
      const char* key;
      QString name;
    };
    const Col cols[] = {{"lengths_reconstruction", QStringLiteral("reconstruction")},
                        {"lengths_truth_measured", QStringLiteral("truth")},
                        {"lengths_truth_observed", QStringLiteral("truth, observed part")},
                        {"lengths_truth_declared", QStringLiteral("truth.json")}};
    Table t{{QStringLiteral("")}, {}, {0.2, 0.2, 0.2, 0.2, 0.2}, {1, 2, 3, 4}};
    for (const Col& c : cols) t.header << c.name;
    const std::pair<const char*, QString> lens[] = {{"L_m", QStringLiteral("L (m)")},
                                                    {"W_m", QStringLiteral("W (m)")},
                                                    {"D_m", QStringLiteral("D (m)")}};
    for (const auto& [k, name] : lens) {
      QStringList row{name};
      for (const Col& c : cols) row << fixed(at(d, {c.key, k}), 2);
      t.rows << row;
    }
    QStringList lw{QStringLiteral("L/W")}, ld{QStringLiteral("L/D")};
    for (const Col& c : cols) {
      lw << ratioText(ratio(at(d, {c.key, "L_m"}), at(d, {c.key, "W_m"})));
      ld << ratioText(ratio(at(d, {c.key, "L_m"}), at(d, {c.key, "D_m"})));
    }
    t.rows << lw << ld;
    l.table(t);
    l.paragraph(QStringLiteral("Ratio error (mean of the L/W and L/D errors): %1 % against the "
                               "truth, %2 % against the part of it the sensors observed.")
                    .arg(fixed(at(*in.metrics, {"ratio_error_pct"}), 2),
                         fixed(at(*in.metrics, {"ratio_error_observed_pct"}), 2)));
  }
  if (in.mesh && !in.mesh->vertices.empty()) {
    Eigen::Vector3f lo = in.mesh->vertices.front(), hi = lo;
    for (const auto& v : in.mesh->vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const Eigen::Vector3f s = hi - lo;
    l.paragraph(QStringLiteral("Model extent in the map frame (axis-aligned box of mesh.ply): "
                               "%1 x %2 x %3 m.")
                    .arg(QString::number(s.x(), 'f', 2), QString::number(s.y(), 'f', 2),
                         QString::number(s.z(), 'f', 2)));
  }
}

void writeAccuracy(PageLayout& l, const ReportInput& in) {
  l.heading(QStringLiteral("3 Accuracy against the ground truth"));
  if (!in.metrics) {
    l.paragraph(
        QStringLiteral("No metrics.json in the result folder: the mission has no ground "
                       "truth, or waterline-cli evaluate has not been run on it."));
    return;
  }
  const json& m = *in.metrics;
  Table traj{{QStringLiteral("Trajectory"), QStringLiteral("Value")}, {}, {0.6, 0.4}, {1}};
  traj.rows << QStringList{QStringLiteral("ATE RMSE (m)"), fixed(m.value("ate_rmse_m", json()), 3)}
            << QStringList{QStringLiteral("ATE RMSE (% of the path)"),
                           fixed(m.value("ate_rmse_pct", json()), 3)}
            << QStringList{QStringLiteral("RPE translation (%)"),
                           fixed(m.value("rpe_trans_pct", json()), 3)}
            << QStringList{QStringLiteral("RPE rotation (deg/m)"),
                           fixed(m.value("rpe_rot_deg_per_m", json()), 4)};
  l.table(traj);
  Table s{{QStringLiteral("Surface"), QStringLiteral("whole"), QStringLiteral("above water"),
           QStringLiteral("below water")},
          {},
          {0.4, 0.2, 0.2, 0.2},
          {1, 2, 3}};
  const std::tuple<const char*, QString, int> rows[] = {
      {"mesh_accuracy_mean_m", QStringLiteral("accuracy, mean (m)"), 3},
      {"mesh_accuracy_p95_m", QStringLiteral("accuracy, 95th percentile (m)"), 3},
      {"mesh_completeness_pct", QStringLiteral("completeness (%)"), 1},
      {"observed_pct", QStringLiteral("observed by the sensors (%)"), 1},
      {"mesh_completeness_observed_pct", QStringLiteral("completeness of the observed (%)"), 1}};
  for (const auto& [key, name, dec] : rows)
    s.rows << QStringList{name, fixed(m.value(key, json()), dec), fixed(at(m, {"above", key}), dec),
                          fixed(at(m, {"below", key}), dec)};
  l.table(s);
  l.paragraph(QStringLiteral("Surface measured on %1; docs/metrics.md defines each figure.")
                  .arg(text(m.value("mesh_source", json()))),
              9);
}

void writeParameters(PageLayout& l, const ReportInput& in) {
  l.heading(QStringLiteral("4 Parameters that differ from the defaults"));
  const json& p = in.report["parameters"];
  Table t{{QStringLiteral("Parameter"), QStringLiteral("Value"), QStringLiteral("Default"),
           QStringLiteral("Unit")},
          {},
          {0.36, 0.26, 0.26, 0.12},
          {}};
  for (const ParamSpec& s : parameterTable()) {
    if (!p.contains(s.key) || sameValue(p[s.key], s.default_value)) continue;
    t.rows << QStringList{qs(s.key), paramText(p[s.key]), paramText(s.default_value), qs(s.unit)};
  }
  if (t.rows.isEmpty()) {
    l.paragraph(QStringLiteral("Every parameter of the run had its default value."));
    return;
  }
  l.table(t);
  l.paragraph(QStringLiteral("%1 of %2 parameters differ; report.json holds every value.")
                  .arg(t.rows.size())
                  .arg(parameterTable().size()),
              9);
}

void writeExtrinsics(PageLayout& l, const ReportInput& in) {
  l.heading(QStringLiteral("5 Sonar extrinsics"));
  const bool sonar = in.mission && in.mission->contains("sonar");
  if (!sonar && in.extrinsics_history.empty()) {
    l.paragraph(QStringLiteral("The mission has no sonar."));
    return;
  }
  const json& p = in.report["parameters"];
  Table t{{QStringLiteral("Sonar to LiDAR"), QStringLiteral("translation x, y, z (m)"),
           QStringLiteral("roll, pitch, yaw (deg)")},
          {},
          {0.34, 0.33, 0.33},
          {}};
  t.rows << QStringList{QStringLiteral("used by this run"),
                        vec3(at(p, {"sonar_to_lidar_translation_m"}), 3),
                        vec3(at(p, {"sonar_to_lidar_rpy_deg"}), 2)};
  if (in.mission && in.mission->contains("sonar_to_lidar"))
    t.rows << QStringList{QStringLiteral("mission.json"),
                          vec3(at(*in.mission, {"sonar_to_lidar", "translation_m"}), 3),
                          vec3(at(*in.mission, {"sonar_to_lidar", "rpy_deg"}), 2)};
  if (in.truth && in.truth->contains("sonar_to_lidar"))
    t.rows << QStringList{QStringLiteral("ground truth (truth.json)"),
                          vec3(at(*in.truth, {"sonar_to_lidar", "translation_m"}), 3),
                          vec3(at(*in.truth, {"sonar_to_lidar", "rpy_deg"}), 2)};
  l.table(t);
  l.paragraph(QStringLiteral("Clock offset of the sonar used by this run: %1 s.")
                  .arg(fixed(at(p, {"sonar_clock_offset_s"}), 3)),
              9);
  if (in.extrinsics_history.empty()) {
    l.paragraph(QStringLiteral("History: the input was a result folder, not a project file, so "
                               "no history of the extrinsics is known."),
                9);
    return;
  }
  l.subheading(QStringLiteral("History (project file, oldest first)"));
  Table h{{QStringLiteral("Time (UTC)"), QStringLiteral("How"), QStringLiteral("translation (m)"),
           QStringLiteral("roll, pitch, yaw (deg)")},
          {},
          {0.28, 0.14, 0.29, 0.29},
          {}};
  for (const ExtrinsicRecord& r : in.extrinsics_history) {
    const json tj = {r.translation_m.x(), r.translation_m.y(), r.translation_m.z()};
    const json rj = {r.rpy_deg.x(), r.rpy_deg.y(), r.rpy_deg.z()};
    h.rows << QStringList{qs(r.time), qs(r.how), vec3(tj, 3), vec3(rj, 2)};
  }
  l.table(h);
}

}  // namespace wl::report
