// One default per parameter: for each stage with a core struct, the struct built from the
// default ParameterSet (what a CLI/GUI run at defaults uses) equals the struct's own default
// (what a core caller or a unit test gets), field by field. The table reads those defaults
// from the structs (core/pipeline/parameter_table.cpp), so this fails when a row is given a
// literal that differs from its struct, when a stage reads the wrong key or converts a value
// wrongly, or when a struct default changes under a row that does not read it. A second
// check moves each of the stage's parameters off its default and expects the struct to
// change, so a row the stage forgets to read is caught too.
#include <QtTest/QtTest>
#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "core/pipeline/mesh_stage.hpp"
#include "core/pipeline/occupancy_stage.hpp"
#include "core/pipeline/parameter_set.hpp"
#include "core/pipeline/parameter_table.hpp"
#include "core/pipeline/refinement_stage.hpp"
#include "core/pipeline/registration_stage.hpp"
#include "core/pipeline/sonar_stage.hpp"

using namespace wl;

namespace {

// Appends the name of every field that differs between a and b.
#define WL_FIELD(field) \
  if (!(a.field == b.field)) out << QStringLiteral(#field)

QStringList diff(const IcpParams& a, const IcpParams& b, const QString& prefix) {
  QStringList out;
  WL_FIELD(max_iterations);
  WL_FIELD(max_correspondence_m);
  WL_FIELD(convergence_translation_m);
  WL_FIELD(convergence_rotation_deg);
  WL_FIELD(metric);
  WL_FIELD(kernel);
  WL_FIELD(kernel_scale_m);
  WL_FIELD(overlap_distance_m);
  WL_FIELD(min_correspondences);
  WL_FIELD(normal_neighbours);
  WL_FIELD(damping);
  WL_FIELD(point_fallback);
  WL_FIELD(prior_sigma_m);
  WL_FIELD(prior_translation);
  WL_FIELD(max_step_deg);
  WL_FIELD(gicp_epsilon);
  WL_FIELD(source_neighbours);
  for (QString& s : out) s.prepend(prefix);
  return out;
}

QStringList diff(const RegistrationParams& a, const RegistrationParams& b) {
  QStringList out;
  WL_FIELD(cell_size_m);
  WL_FIELD(dt_s);
  WL_FIELD(scan.min_range_m);
  WL_FIELD(scan.max_scan_range_m);
  WL_FIELD(scan.min_points_per_scan);
  WL_FIELD(prediction.constant_velocity);
  WL_FIELD(prediction.predict_rotation);
  WL_FIELD(prediction.predict_heave);
  WL_FIELD(prediction.max_speed_mps);
  WL_FIELD(prediction.max_accel_mps2);
  WL_FIELD(prediction.correspondence_margin_m);
  WL_FIELD(prediction.heave_span_s);
  WL_FIELD(attitude.roll_pitch_deg);
  WL_FIELD(attitude.yaw_deg);
  WL_FIELD(attitude.step_deg);
  WL_FIELD(attitude.radius_m);
  WL_FIELD(attitude.score_points);
  WL_FIELD(coarse.cell_m);
  WL_FIELD(coarse.map_cell_m);
  WL_FIELD(coarse.correspondence_m);
  WL_FIELD(coarse.iterations);
  WL_FIELD(coarse.metric);
  WL_FIELD(coarse.prior_sigma_m);
  out << diff(a.fine.icp, b.fine.icp, "fine.icp.");
  WL_FIELD(fine.correspondence_m);
  WL_FIELD(fine.hypothesis_m);
  WL_FIELD(fine.prior_share);
  WL_FIELD(rejection.min_goodness);
  WL_FIELD(rejection.min_overlap_share);
  WL_FIELD(rejection.max_residual_ratio);
  WL_FIELD(rejection.max_jump_m);
  WL_FIELD(rejection.max_rotation_deg);
  WL_FIELD(rejection.beyond_bound_overlap_gain);
  WL_FIELD(map.voxel_m);
  WL_FIELD(map.points_per_voxel);
  WL_FIELD(map.radius_m);
  WL_FIELD(tracking.bootstrap_s);
  WL_FIELD(tracking.adaptive);
  WL_FIELD(tracking.rotation_budget_share);
  WL_FIELD(tracking.min_tracked_pct);
  WL_FIELD(recovery.failures_before_relocalise);
  WL_FIELD(recovery.relocalise_every_s);
  WL_FIELD(recovery.segment_after_s);
  WL_FIELD(recovery.rejoin_every_s);
  WL_FIELD(recovery.feature_cell_m);
  WL_FIELD(recovery.normal_radius_m);
  WL_FIELD(recovery.feature_radius_m);
  WL_FIELD(recovery.search_radius_m);
  return out;
}

QStringList diff(const RefinementParams& a, const RefinementParams& b) {
  QStringList out;
  WL_FIELD(method);
  WL_FIELD(map_passes);
  WL_FIELD(map_prior_sigma_m);
  WL_FIELD(sequential_neighbours);
  WL_FIELD(loop_radius_m);
  WL_FIELD(loop_min_separation_s);
  WL_FIELD(loop_neighbours);
  WL_FIELD(pair_correspondence_m);
  WL_FIELD(min_overlap);
  WL_FIELD(max_change_m);
  WL_FIELD(max_change_deg);
  return out;
}

QStringList diff(const OccupancyParams& a, const OccupancyParams& b) {
  QStringList out;
  WL_FIELD(voxel_size_m);
  WL_FIELD(max_range_m);
  WL_FIELD(prob_hit);
  WL_FIELD(prob_miss);
  WL_FIELD(clamp_min);
  WL_FIELD(clamp_max);
  WL_FIELD(occupied_threshold);
  WL_FIELD(grazing_clearance_voxels);
  WL_FIELD(grazing_angle_deg);
  return out;
}

// min_trim_distance_m is left out: the stage derives it from voxel_m (see meshDefaults).
QStringList diff(const MeshParams& a, const MeshParams& b) {
  QStringList out;
  WL_FIELD(mesher);
  WL_FIELD(radii_m);
  WL_FIELD(auto_radius_spacing_factor);
  WL_FIELD(poisson.depth);
  WL_FIELD(poisson.point_weight);
  WL_FIELD(poisson.samples_per_node);
  WL_FIELD(poisson.scale);
  WL_FIELD(poisson.trim_distance_m);
  WL_FIELD(poisson.density_trim_quantile);
  WL_FIELD(normals.k_neighbours);
  WL_FIELD(reestimate_normals);
  WL_FIELD(viewpoint);
  WL_FIELD(cleanup.merge_distance_m);
  WL_FIELD(cleanup.min_component_faces);
  WL_FIELD(cleanup.min_component_area_m2);
  WL_FIELD(cleanup.fix_non_manifold_edges);
  WL_FIELD(cleanup.orient);
  WL_FIELD(cleanup.split_non_manifold_vertices);
  WL_FIELD(cleanup.remove_unreferenced_vertices);
  return out;
}
QStringList diff(const sonar::SonarMappingParams& a, const sonar::SonarMappingParams& b) {
  QStringList out;
  if (!a.sonar_to_lidar.isApprox(b.sonar_to_lidar)) out << "sonar_to_lidar";
  WL_FIELD(sound_speed_mps);
  WL_FIELD(clock_offset_s);
  WL_FIELD(pose_rule);
  WL_FIELD(max_pose_gap_s);
  WL_FIELD(water.up_sonar);
  WL_FIELD(water.depth_m);
  WL_FIELD(water.margin_m);
  WL_FIELD(occupancy.voxel_m);
  WL_FIELD(occupancy.prob_hit);
  WL_FIELD(occupancy.prob_miss);
  WL_FIELD(occupancy.clamp_min);
  WL_FIELD(occupancy.clamp_max);
  WL_FIELD(occupancy.interval_m);
  WL_FIELD(occupancy.interval_deg);
  WL_FIELD(occupancy.aperture_deg);
  WL_FIELD(occupancy_on);
  return out;
}

QStringList diff(const sonar::DetectorParams& a, const sonar::DetectorParams& b) {
  QStringList out;
  WL_FIELD(regions.regions);
  WL_FIELD(cfar.pfa);
  WL_FIELD(beam.pfa);
  WL_FIELD(support.beams);
  WL_FIELD(support.bins);
  WL_FIELD(support.min_beams);
  WL_FIELD(near.min_range_m);
  WL_FIELD(near.ringdown_factor);
  return out;
}

#undef WL_FIELD

// A valid value other than the row's default.
nlohmann::json otherValue(const ParamSpec& s) {
  const nlohmann::json& d = s.default_value;
  switch (s.type) {
    case ParamType::Bool:
      return !d.get<bool>();
    case ParamType::Int: {
      const int v = d.get<int>();
      return v < s.max ? v + 1 : v - 1;
    }
    case ParamType::Double: {
      const double v = d.get<double>();
      return v < s.max ? 0.5 * (v + s.max) : 0.5 * (s.min + v);
    }
    case ParamType::Choice:
      for (const auto& c : s.choices)
        if (c != d.get<std::string>() && c != "none") return c;
      break;
    case ParamType::DoubleList:
      return nlohmann::json::array({0.2, 0.3});
    case ParamType::Vec3: {
      nlohmann::json v = d;
      v[0] = v[0].get<double>() < s.max - 1 ? v[0].get<double>() + 1 : v[0].get<double>() - 1;
      return v;
    }
    default:
      break;
  }
  return d;
}

// Every key in `keys` moved off its default changes the struct `from` builds.
template <typename Params>
void eachKeyIsRead(const std::set<std::string>& keys,
                   const std::function<Params(const ParameterSet&)>& from) {
  const Params base = from(ParameterSet());
  for (const std::string& key : keys) {
    ParameterSet p;
    p.set(key, otherValue(parameterSpec(key)));
    QVERIFY2(!diff(from(p), base).isEmpty(), ("the stage does not read " + key).c_str());
  }
}

// The table's keys of `stage`, less `skip` (read by the stage itself, not in its struct).
std::set<std::string> keysOf(const std::string& stage, const std::set<std::string>& skip) {
  std::set<std::string> keys;
  for (const auto& s : parameterTable())
    if (s.stage == stage && !skip.count(s.key)) keys.insert(s.key);
  return keys;
}

}  // namespace

class TestStageDefaults : public QObject {
  Q_OBJECT
 private slots:
  void registrationDefaults() {
    const QStringList d = diff(registrationParamsFrom(ParameterSet()), RegistrationParams{});
    QVERIFY2(d.isEmpty(), qPrintable("differ from RegistrationParams{}: " + d.join(", ")));
    std::set<std::string> keys = keysOf(kStageRegistration, {"trajectory_file"});
    keys.insert("min_tracked_pct");  // stage none (a verdict), but RegistrationParams holds it
    eachKeyIsRead<RegistrationParams>(keys, registrationParamsFrom);
  }

  void refinementDefaults() {
    const QStringList d = diff(refinementParamsFrom(ParameterSet()), RefinementParams{});
    QVERIFY2(d.isEmpty(), qPrintable("differ from RefinementParams{}: " + d.join(", ")));
    eachKeyIsRead<RefinementParams>(keysOf(kStageRefinement, {"refine_trajectory"}),
                                    refinementParamsFrom);
  }

  void occupancyDefaults() {
    const QStringList d = diff(occupancyParamsFrom(ParameterSet()), OccupancyParams{});
    QVERIFY2(d.isEmpty(), qPrintable("differ from OccupancyParams{}: " + d.join(", ")));
    eachKeyIsRead<OccupancyParams>(keysOf(kStageOccupancy, {}), occupancyParamsFrom);
    // occupancy_threshold is the export stage's (occupancyThresholdFrom), not the tree's.
    QCOMPARE(occupancyThresholdFrom(ParameterSet()), OccupancyParams{}.occupied_threshold);
  }

  void meshDefaults() {
    const MeshParams m = meshParamsFrom(ParameterSet());
    const QStringList d = diff(m, MeshParams{});
    QVERIFY2(d.isEmpty(), qPrintable("differ from MeshParams{}: " + d.join(", ")));
    // Both mesher inputs are no denser than one sample per voxel: the trim's lower bound is
    // the occupancy voxel, not a mesh default.
    QCOMPARE(m.poisson.min_trim_distance_m, OccupancyParams{}.voxel_size_m);
    eachKeyIsRead<MeshParams>(
        keysOf(kStageMesh, {"mesh_input", "mesh_min_cluster_voxels", "mesh_cluster_reach_voxels"}),
        meshParamsFrom);
  }

  void surfaceVoxelDefaults() {
    const SurfaceVoxelParams d = surfaceVoxelParamsFrom(ParameterSet()), s{};
    QCOMPARE(d.min_cluster_voxels, s.min_cluster_voxels);
    QCOMPARE(d.cluster_reach_voxels, s.cluster_reach_voxels);
    QCOMPARE(d.voxel_m, OccupancyParams{}.voxel_size_m);  // the fused tree's, not a mesh default
    for (const char* key : {"mesh_min_cluster_voxels", "mesh_cluster_reach_voxels", "voxel_m"}) {
      ParameterSet p;
      p.set(key, otherValue(parameterSpec(key)));
      const SurfaceVoxelParams o = surfaceVoxelParamsFrom(p);
      QVERIFY2(o.min_cluster_voxels != d.min_cluster_voxels ||
                   o.cluster_reach_voxels != d.cluster_reach_voxels || o.voxel_m != d.voxel_m,
               key);
    }
  }

  void sonarDefaults() {
    const auto from = [](const ParameterSet& p) { return sonarMappingParamsFrom(p, nullptr); };
    const QStringList d = diff(from(ParameterSet()), sonar::SonarMappingParams{});
    QVERIFY2(d.isEmpty(), qPrintable("differ from SonarMappingParams{}: " + d.join(", ")));
    // The detector's rows, and sonar_depth_m (it needs a mission's surface), apart.
    const std::set<std::string> detector = {
        "sonar_detector",    "sonar_clusters",      "sonar_cfar_pfa",
        "sonar_edge_pfa",    "sonar_support_beams", "sonar_support_bins",
        "sonar_support_min", "sonar_min_range_m",   "sonar_ringdown_factor"};
    std::set<std::string> skip = detector;
    skip.insert("sonar_depth_m");
    eachKeyIsRead<sonar::SonarMappingParams>(keysOf(kStageSonar, skip), from);
    const QStringList dd = diff(detectorParamsFrom(ParameterSet()), sonar::DetectorParams{});
    QVERIFY2(dd.isEmpty(), qPrintable("differ from DetectorParams{}: " + dd.join(", ")));
    std::set<std::string> dkeys = detector;
    dkeys.erase("sonar_detector");
    eachKeyIsRead<sonar::DetectorParams>(dkeys, detectorParamsFrom);
  }

  void everyRowHasALabelUniqueInItsGroup() {
    // The GUI shows the label, not the key (docs/user-guide.md): each row needs one, and
    // two rows of one group (or of one stage: the panel's sections) must not read alike.
    std::map<std::string, std::set<std::string>> by_group, by_stage;
    std::set<std::string> all;
    for (const ParamSpec& s : parameterTable()) {
      const QString key = QString::fromStdString(s.key);
      QVERIFY2(!s.label.empty(), qPrintable(key + ": no label"));
      QVERIFY2(s.label != s.key, qPrintable(key + ": the label is the key"));
      QVERIFY2(std::isupper(static_cast<unsigned char>(s.label.front())),
               qPrintable(key + ": a label starts with a capital"));
      QVERIFY2(by_group[s.group].insert(s.label).second,
               qPrintable(key + ": label \"" + QString::fromStdString(s.label) +
                          "\" twice in group " + QString::fromStdString(s.group)));
      QVERIFY2(by_stage[s.stage].insert(s.label).second,
               qPrintable(key + ": label twice in stage " + QString::fromStdString(s.stage)));
      all.insert(s.label);
    }
    QCOMPARE(all.size(), parameterTable().size());  // and unique over the whole table
  }

  void theSeedPapersParametersAreNotAdvanced() {
    // Listed first in the GUI (outside the Advanced parts): cell size s, dt, the OctoMap
    // voxel, the occupancy threshold and the sonar-to-LiDAR extrinsics (Eq. 5).
    for (const char* key : {"cell_size_m", "dt_s", "voxel_m", "occupancy_threshold",
                            "sonar_to_lidar_translation_m", "sonar_to_lidar_rpy_deg"})
      QVERIFY2(!parameterSpec(key).advanced, key);
    std::size_t advanced = 0;
    for (const ParamSpec& s : parameterTable()) advanced += s.advanced ? 1 : 0;
    QVERIFY(advanced > parameterTable().size() / 2);  // most are expert ones
  }

  void everyStageOfTheTableHasATitle() {
    const std::vector<std::string> stages = parameterStages();
    for (const ParamSpec& s : parameterTable())
      QVERIFY2(std::find(stages.begin(), stages.end(), s.stage) != stages.end(),
               qPrintable(QString::fromStdString(s.key)));
    QCOMPARE(stages.front(), std::string(kStageRegistration));
    QCOMPARE(stages.back(), std::string(kStageNone));
    std::set<std::string> titles;
    for (const std::string& stage : stages) {
      const std::string title = stageLabel(stage);
      QVERIFY2(title != stage && !title.empty(), qPrintable(QString::fromStdString(stage)));
      QVERIFY(titles.insert(title).second);
    }
  }

  void docsListTheTable() {
    // docs/pipeline.md pastes parameterTableMarkdown(): every row, default and help text a
    // reader sees there is the table's, so a new or changed parameter fails here until the
    // page is regenerated (waterline-cli reconstruct --help-params).
    QFile f(QStringLiteral(WATERLINE_SOURCE_DIR "/docs/pipeline.md"));
    QVERIFY2(f.open(QIODevice::ReadOnly), "docs/pipeline.md");
    const QString page = QString::fromUtf8(f.readAll());
    const QStringList rows = QString::fromStdString(parameterTableMarkdown()).split('\n');
    int checked = 0;
    for (const QString& row : rows) {
      if (!row.startsWith('|')) continue;
      QVERIFY2(page.contains(row), qPrintable("docs/pipeline.md lacks or differs: " + row));
      ++checked;
    }
    QVERIFY(checked > 50);
  }
};

QTEST_APPLESS_MAIN(TestStageDefaults)
#include "test_stage_defaults.moc"
