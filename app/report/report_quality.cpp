// The report's sections on how the reconstruction went: registration quality (the
// goodness and residual of every scan as vector plots, scans used and rejected with their
// reasons, the track), the mesh and occupancy figures, and the stage times.
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "app/report/report_plots.hpp"
#include "app/report/report_sections.hpp"

using nlohmann::json;

namespace wl::report {
namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

const json& key(const json& j, const char* k) {
  static const json kNull;
  return j.is_object() && j.contains(k) ? j[k] : kNull;
}

bool isRejected(const json& scan) {
  const std::string s = scan.value("status", std::string());
  return s != "used" && s != "tracked";
}

}  // namespace

void writeRegistration(PageLayout& l, const ReportInput& in) {
  l.heading(QStringLiteral("6 Registration quality"));
  const json& r = in.report;
  const json& scans = key(r, "scans");
  Table t{{QStringLiteral("Scans"), QStringLiteral("Count")}, {}, {0.6, 0.4}, {1}};
  t.rows << QStringList{QStringLiteral("available in the input"), integer(key(scans, "available"))}
         << QStringList{QStringLiteral("read (every dt)"), integer(key(scans, "read"))}
         << QStringList{QStringLiteral("used for the map"), integer(key(scans, "used"))}
         << QStringList{QStringLiteral("tracked (registered, not merged)"),
                        integer(key(scans, "tracked"))}
         << QStringList{QStringLiteral("rejected"), integer(key(scans, "rejected"))};
  l.table(t);

  const json& icp = key(r, "icp");
  const json& track = key(r, "track");
  l.paragraph(
      QStringLiteral("ICP: goodness (share of matched points) %1 on average, residual "
                     "%2 m on average, %3 iterations on average, %4 % converged. Track: "
                     "%5 % of the mission tracked, %6 recoveries, %7 relocalisations.")
          .arg(fixed(key(icp, "goodness_mean"), 3), fixed(key(icp, "residual_mean_m"), 3),
               fixed(key(icp, "iterations_mean"), 1),
               key(icp, "converged_share").is_number()
                   ? QString::number(100.0 * key(icp, "converged_share").get<double>(), 'f', 1)
                   : QStringLiteral("n/a"),
               fixed(key(track, "tracked_pct"), 1), integer(key(track, "recoveries")),
               integer(key(track, "relocalisations"))));

  LinePlot goodness{QStringLiteral("scan time (s)"),
                    QStringLiteral("ICP goodness (share of matched points)"),
                    {{QStringLiteral("registered scans"), QColor(150, 170, 200), {}, false},
                     {QStringLiteral("map scans"), QColor(30, 80, 160), {}, true},
                     {QStringLiteral("tracked scans"), QColor(235, 135, 20), {}, true}},
                    {},
                    QStringLiteral("rejected scans"),
                    true};
  LinePlot residual = goodness;
  residual.y_label = QStringLiteral("ICP residual (m)");
  QList<QStringList> rejected_rows;
  const json& detail = key(r, "scans_detail");
  if (detail.is_array())
    for (const json& s : detail) {
      const double t_s = s.value("t", 0.0);
      if (isRejected(s)) {
        goodness.marks_x << t_s;
        residual.marks_x << t_s;
        rejected_rows << QStringList{integer(key(s, "index")), fixed(key(s, "t"), 2),
                                     qs(s.value("status", std::string("rejected")))};
        continue;
      }
      if (!s.value("registered", true)) continue;  // the first scan: nothing to register against
      const int which = s.value("status", std::string()) == "tracked" ? 2 : 1;
      const QPointF g(t_s, s.value("goodness", NAN)), e(t_s, s.value("residual_m", NAN));
      goodness.series[0].points << g;
      residual.series[0].points << e;
      goodness.series[which].points << g;
      residual.series[which].points << e;
    }
  drawLinePlot(l.painter(), l.reserve(62), l.mm(), goodness);
  drawLinePlot(l.painter(), l.reserve(62), l.mm(), residual);
  l.paragraph(QStringLiteral("Per scan, from report.json scans_detail; a red tick on the time "
                             "axis marks each rejected scan."),
              9);

  l.subheading(QStringLiteral("Rejected scans"));
  Table reasons{{QStringLiteral("Reason"), QStringLiteral("Scans")}, {}, {0.6, 0.4}, {1}};
  const json& by = key(scans, "rejected_by_reason");
  if (by.is_object())
    for (auto it = by.begin(); it != by.end(); ++it)
      if (it.value().is_number() && it.value().get<double>() > 0)
        reasons.rows << QStringList{qs(it.key()), integer(it.value())};
  if (reasons.rows.isEmpty()) {
    l.paragraph(QStringLiteral("No scan was rejected."));
  } else {
    l.table(reasons);
    l.table(Table{{QStringLiteral("Scan"), QStringLiteral("Time (s)"), QStringLiteral("Reason")},
                  rejected_rows,
                  {0.2, 0.2, 0.6},
                  {0, 1}});
  }
  const json& lost = key(track, "lost_intervals");
  if (lost.is_array() && !lost.empty()) {
    Table li{{QStringLiteral("Track lost from (s)"), QStringLiteral("to (s)"),
              QStringLiteral("Reason"), QStringLiteral("Recovered by")},
             {},
             {0.2, 0.2, 0.3, 0.3},
             {0, 1}};
    for (const json& i : lost)
      li.rows << QStringList{fixed(key(i, "start_s"), 2), fixed(key(i, "end_s"), 2),
                             qs(i.value("reason", std::string())),
                             qs(i.value("recovered_by", std::string()))};
    l.table(li);
  }
}

void writeMesh(PageLayout& l, const ReportInput& in) {
  l.heading(QStringLiteral("7 Mesh and occupancy grid"));
  const json& stages = key(in.report, "stages");
  const json& mesh = key(stages, "mesh");
  if (!in.mesh) {
    l.paragraph(QStringLiteral("This result has no mesh (mode %1).")
                    .arg(qs(in.report.value("mode", std::string("?")))));
  } else {
    const MeshTopology& topo = in.topology;
    Table t{{QStringLiteral("Mesh (mesh.ply)"), QStringLiteral("Value")}, {}, {0.6, 0.4}, {1}};
    t.rows << QStringList{QStringLiteral("mesher, input"),
                          QStringLiteral("%1, %2").arg(
                              qs(mesh.value("mesher", std::string("?"))),
                              qs(mesh.value("mesh_input", std::string("?"))))}
           << QStringList{QStringLiteral("vertices"), QString::number(in.mesh->vertices.size())}
           << QStringList{QStringLiteral("faces"), QString::number(in.mesh->faces.size())}
           << QStringList{QStringLiteral("area (m²)"), fixed(key(mesh, "area_m2"), 1)}
           << QStringList{QStringLiteral("connected components"), QString::number(topo.components)}
           << QStringList{QStringLiteral("boundary edges"), QString::number(topo.boundary_edges)}
           << QStringList{QStringLiteral("holes (closed chains of boundary edges)"),
                          QString::number(topo.boundary_loops)}
           << QStringList{QStringLiteral("non-manifold edges"),
                          QString::number(topo.non_manifold_edges)}
           << QStringList{QStringLiteral("watertight"),
                          topo.closed() ? QStringLiteral("yes") : QStringLiteral("no")};
    l.table(t);
  }
  const json& occ = key(stages, "occupancy_export");
  if (in.occupancy || occ.is_object()) {
    Table t{{QStringLiteral("Occupancy grid (occupancy.ply)"), QStringLiteral("Value")},
            {},
            {0.6, 0.4},
            {1}};
    t.rows << QStringList{QStringLiteral("voxel size (m)"),
                          fixed(key(in.report["parameters"], "voxel_m"), 3)}
           << QStringList{QStringLiteral("occupied threshold"), fixed(key(occ, "threshold"), 2)}
           << QStringList{QStringLiteral("occupied voxels"), integer(key(occ, "occupied_voxels"))}
           << QStringList{QStringLiteral("occupied volume (m³)"),
                          fixed(key(occ, "occupied_volume_m3"), 2)}
           << QStringList{QStringLiteral("P(occupied) min, mean, max"),
                          QStringLiteral("%1, %2, %3")
                              .arg(fixed(key(occ, "probability_min"), 3),
                                   fixed(key(occ, "probability_mean"), 3),
                                   fixed(key(occ, "probability_max"), 3))};
    l.table(t);
  }
}

void writeStageTimes(PageLayout& l, const ReportInput& in) {
  l.heading(QStringLiteral("8 Stage times"));
  const json& stages = key(in.report, "stages");
  Table t{{QStringLiteral("Stage"), QStringLiteral("Wall time (s)"), QStringLiteral("Cached"),
           QStringLiteral("Peak RSS (MB)")},
          {},
          {0.34, 0.22, 0.22, 0.22},
          {1, 3}};
  QStringList labels;
  QList<double> seconds;
  // The pipeline's order (core/pipeline/default_stages.cpp), then any other stage.
  std::vector<std::string> order = {"registration", "refinement",       "sonar", "dense",
                                    "occupancy",    "occupancy_export", "mesh"};
  if (stages.is_object())
    for (auto it = stages.begin(); it != stages.end(); ++it)
      if (std::find(order.begin(), order.end(), it.key()) == order.end()) order.push_back(it.key());
  for (const std::string& name : order) {
    if (!stages.is_object() || !stages.contains(name)) continue;
    const json& s = stages[name];
    t.rows << QStringList{qs(name), fixed(key(s, "wall_s"), 2),
                          s.value("cached", false) ? QStringLiteral("yes") : QStringLiteral("no"),
                          fixed(key(s, "peak_rss_mb"), 0)};
    labels << qs(name);
    seconds << (key(s, "wall_s").is_number() ? s["wall_s"].get<double>() : 0.0);
  }
  l.table(t);
  drawBarChart(l.painter(), l.reserve(7.0 * std::max<qsizetype>(1, labels.size())), l.mm(), labels,
               seconds, QStringLiteral("s"), 2);
  l.paragraph(QStringLiteral("Whole run: %1 s wall time, peak RSS %2 MB (report.json wall_s, "
                             "peak_rss_mb). A cached stage was served from the stage cache.")
                  .arg(fixed(key(in.report, "wall_s"), 2), fixed(key(in.report, "peak_rss_mb"), 0)),
              9);
}

}  // namespace wl::report
