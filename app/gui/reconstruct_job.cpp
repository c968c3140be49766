#include "app/gui/reconstruct_job.hpp"

#include <octomap/OcTree.h>

#include <QMetaObject>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <span>

#include "core/common/error.hpp"
#include "core/common/progress.hpp"
#include "core/io/ply.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "core/occupancy/occupancy_fusion.hpp"
#include "core/pipeline/demo.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/pipeline/registration_stage.hpp"
#include "core/surface/mesher.hpp"

namespace wl::gui {
namespace fs = std::filesystem;

// GUI-side stage results of the last run, keyed like the pipeline's cache.
struct ReconstructJob::Caches {
  std::string occupancy_key;
  std::shared_ptr<const octomap::OcTree> tree;
  std::string mesh_key;
  std::optional<TriangleMesh> mesh;
};

struct ReconstructJob::Outcome {
  std::shared_ptr<const ReconstructionResult> result;
  QString error;
  bool cancelled = false;
};

namespace {

double nowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

OccupancyParams occupancyParamsFrom(const ParameterSet& p) {
  OccupancyParams o;
  o.voxel_size_m = p.getDouble("voxel_m");
  o.max_range_m = p.getDouble("max_range_m") > 0 ? p.getDouble("max_range_m") : -1.0;  // 0 = unlimited
  o.prob_hit = p.getDouble("prob_hit");
  o.prob_miss = p.getDouble("prob_miss");
  o.clamp_min = p.getDouble("clamp_min");
  o.clamp_max = p.getDouble("clamp_max");
  o.occupied_threshold = p.getDouble("occupancy_threshold");
  return o;
}

// Seed paper Algorithm 2 line 10: every used scan, cropped like the dense cloud
// (dense_max_range_m) and projected with its pose, fused with its own sensor origin.
std::shared_ptr<const octomap::OcTree> fuse(const ScanSequence& seq, const RegistrationFiles& reg,
                                            const ParameterSet& p, Progress& progress) {
  OccupancyFusion fusion(occupancyParamsFrom(p));
  const float max_r = static_cast<float>(p.getDouble("dense_max_range_m"));
  const std::size_t n = reg.trajectory.size();
  for (std::size_t k = 0; k < n; ++k) {
    progress.update(k, n, "scan " + std::to_string(reg.used_indices[k] + 1));
    const PointCloud scan = seq.load(reg.used_indices[k]);
    const Pose& pose = reg.trajectory[k].pose;
    std::vector<Eigen::Vector3f> in_map;
    in_map.reserve(scan.size());
    for (const auto& q : scan.points)
      if (q.allFinite() && q.norm() <= max_r) in_map.push_back((pose * q.cast<double>()).cast<float>());
    fusion.insertScan(std::span<const Eigen::Vector3f>(in_map), pose.translation(), Progress::null());
  }
  progress.update(n, n);
  return std::shared_ptr<const octomap::OcTree>(fusion.releaseTree());
}

// Mesher input per mesh_input, normals by local PCA oriented toward the nearest pose
// (a sensor position that saw the surface), then meshCloud (core/surface).
TriangleMesh meshFrom(const ReconstructionResult& r, const octomap::OcTree& tree,
                      const ParameterSet& p, Progress& progress) {
  const double threshold = p.getDouble("occupancy_threshold");
  PointCloud cloud;
  if (p.getString("mesh_input") == "filtered_dense") {
    for (const auto& q : r.dense.points) {
      const octomap::OcTreeNode* node = tree.search(q.x(), q.y(), q.z());
      if (node && node->getOccupancy() >= threshold) cloud.points.push_back(q);
    }
  } else {
    for (std::size_t i = 0; i < r.occupancy_probability.size(); ++i)
      if (r.occupancy_probability[i] >= threshold) cloud.points.push_back(r.occupancy_centres.points[i]);
  }
  if (cloud.size() < 10) throw Error("mesh: only " + std::to_string(cloud.size()) +
                                     " input points at occupancy_threshold " + std::to_string(threshold));
  progress.setStage(kStageMesh);
  NormalParams np;
  np.k_neighbours = p.getInt("normal_neighbours");
  estimateNormals(cloud, np, progress);
  std::vector<Eigen::Vector3f> origins(cloud.size(), Eigen::Vector3f::Zero());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    float best = std::numeric_limits<float>::max();
    for (const auto& s : r.trajectory) {
      const Eigen::Vector3f o = s.pose.translation().cast<float>();
      if (const float d = (o - cloud.points[i]).squaredNorm(); d < best) {
        best = d;
        origins[i] = o;
      }
    }
  }
  orientNormalsToward(cloud, origins);
  MeshParams mp;
  mp.mesher = mesherFromString(p.getString("mesher"));
  mp.radii_m = p.getList("bpa_radii_m");
  mp.poisson.depth = p.getInt("poisson_depth");
  mp.poisson.point_weight = p.getDouble("poisson_point_weight");
  mp.poisson.density_trim_quantile = p.getDouble("poisson_trim_quantile");
  mp.normals = np;
  return meshCloud(cloud, mp, progress).mesh;
}

StageRecord guiStage(const std::string& name, const std::string& key, bool cached, double t0) {
  StageRecord s;
  s.name = name;
  s.hash = hex64(fnv1a64(key));
  s.cached = cached;
  s.wall_s = nowS() - t0;
  return s;
}

}  // namespace

Trajectory ReconstructionResult::trajectoryWithRejected(std::vector<std::size_t>* marked) const {
  Trajectory all = trajectory;
  all.insert(all.end(), rejected_poses.begin(), rejected_poses.end());
  std::vector<std::size_t> order(all.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return all[a].t < all[b].t; });
  Trajectory out;
  if (marked) marked->clear();
  for (std::size_t i : order) {
    if (i >= trajectory.size() && marked) marked->push_back(out.size());
    out.push_back(all[i]);
  }
  return out;
}

bool ReconstructionResult::ran(const std::string& stage) const {
  return std::any_of(stages.begin(), stages.end(), [&](const StageRecord& s) { return s.name == stage && !s.cached; });
}

ReconstructJob::ReconstructJob(QObject* parent) : QObject(parent), caches_(std::make_shared<Caches>()) {}

ReconstructJob::~ReconstructJob() {
  if (!thread_) return;
  progress_->cancel();
  thread_->wait();
  delete thread_;
}

fs::path ReconstructJob::defaultOutputDir(const fs::path& input) {
  const fs::path abs = fs::absolute(input).lexically_normal();
  std::string name = abs.filename().string();
  if (name.empty()) name = abs.parent_path().filename().string();
  return demo::cacheDir() / "gui-results" / (name + "-" + hex64(fnv1a64(abs.string())).substr(0, 8));
}

bool ReconstructJob::start(ReconstructRequest request) {
  if (thread_) return false;
  progress_ = std::make_shared<Progress>();
  outcome_ = std::make_shared<Outcome>();
  // Stages of this run in order, for one overall fraction.
  std::vector<std::string> plan;
  if (request.demo) plan.push_back("simulate");
  plan.push_back(kStageRegistration);
  if (request.mode != ReconstructMode::Online) {
    plan.insert(plan.end(), {kStageDense, kStageOccupancy});
    if (request.params.getString("mesher") != "none") plan.push_back(kStageMesh);
  }
  auto last_emit = std::make_shared<double>(0.0);
  progress_->setCallback([this, plan, last_emit](const std::string& stage, double f, const std::string& msg) {
    auto it = std::find(plan.begin(), plan.end(), stage);
    const double index = it == plan.end() ? 0.0 : static_cast<double>(it - plan.begin());
    const double overall = std::clamp((index + std::clamp(f, 0.0, 1.0)) / static_cast<double>(plan.size()), 0.0, 1.0);
    const double t = nowS();
    if (t - *last_emit < 0.05 && f > 0.0 && f < 1.0) return;  // at most ~20 updates a second
    *last_emit = t;
    QMetaObject::invokeMethod(this, [this, overall, s = QString::fromStdString(stage), m = QString::fromStdString(msg)] {
      emit progressChanged(overall, s, m);
    }, Qt::QueuedConnection);
  });

  auto progress = progress_;
  auto outcome = outcome_;
  auto caches = caches_;
  thread_ = QThread::create([request = std::move(request), progress, outcome, caches]() mutable {
    try {
      Progress& pr = *progress;
      auto r = std::make_shared<ReconstructionResult>();
      if (request.demo && request.input.empty()) request.input = demo::ensureMission(pr);
      if (request.out_dir.empty())
        request.out_dir = request.demo ? demo::resultDir() : ReconstructJob::defaultOutputDir(request.input);
      ReconstructOptions o;
      o.input = request.input;
      o.out_dir = request.out_dir;
      o.mode = request.mode;
      o.params = request.params;
      const ReconstructResult pr_result = Pipeline().run(o, pr);
      r->input = o.input;
      r->out_dir = o.out_dir;
      r->stages = pr_result.stages;
      r->report = pr_result.report;
      const ScanSequence seq = ScanSequence::open(o.input);
      const ParameterSet params = effectiveParameters(o.params, seq);
      const StageRecord* reg_rec = nullptr;
      for (const auto& s : pr_result.stages)
        if (s.name == kStageRegistration) reg_rec = &s;
      if (!reg_rec) throw Error("the pipeline did not run the registration");
      const RegistrationFiles reg = loadRegistrationFiles(reg_rec->dir);
      r->trajectory = reg.trajectory;
      for (const auto& rec : reg.scans) {
        if (rec.status == ScanStatus::Used || reg.trajectory.empty()) continue;
        r->rejected.push_back(rec);
        r->rejected_poses.push_back({rec.t, interpolate(reg.trajectory, rec.t)});
      }
      if (fs::exists(o.out_dir / "map.ply")) r->map = readPlyCloud(o.out_dir / "map.ply");
      if (fs::exists(o.out_dir / "dense.ply")) r->dense = readPlyCloud(o.out_dir / "dense.ply");

      if (o.mode != ReconstructMode::Online) {
        // Occupancy: upstream = the registration's cache hash, own = occupancy (+ the
        // dense crop it shares with the dense stage).
        const std::string occ_key = reg_rec->hash + "|" +
                                    hex64(params.hashOfStages({kStageOccupancy, kStageDense}));
        double t0 = nowS();
        pr.setStage(kStageOccupancy);
        const bool occ_cached = caches->tree && caches->occupancy_key == occ_key;
        if (!occ_cached) {
          caches->tree.reset();
          caches->mesh.reset();
          caches->tree = fuse(seq, reg, params, pr);
          caches->occupancy_key = occ_key;
        }
        r->stages.push_back(guiStage(kStageOccupancy, occ_key, occ_cached, t0));
        // Deliver every voxel a single miss cannot produce (P > prob_miss), or lower when
        // the threshold asks for it: the slider re-filters these without re-fusing.
        r->occupancy_threshold = params.getDouble("occupancy_threshold");
        r->occupancy_floor = std::clamp(std::min(params.getDouble("prob_miss") + 0.005, r->occupancy_threshold), 0.001, 0.999);
        OccupiedVoxels v = occupiedCentres(*caches->tree, r->occupancy_floor);
        r->occupancy_centres = std::move(v.centres);
        r->occupancy_probability = std::move(v.probability);
        r->voxel_size_m = v.voxel_size_m;

        if (params.getString("mesher") != "none") {
          const std::string mesh_key = occ_key + "|" +
                                       hex64(params.hashOfStages({kStageOccupancyExport, kStageMesh}));
          t0 = nowS();
          const bool mesh_cached = caches->mesh && caches->mesh_key == mesh_key;
          if (!mesh_cached) {
            caches->mesh = meshFrom(*r, *caches->tree, params, pr);
            caches->mesh_key = mesh_key;
          }
          r->mesh = caches->mesh;
          r->stages.push_back(guiStage(kStageMesh, mesh_key, mesh_cached, t0));
        }
      }
      outcome->result = std::move(r);
    } catch (const CancelledError&) {
      outcome->cancelled = true;
    } catch (const std::exception& e) {
      outcome->error = QString::fromStdString(e.what());
    }
  });
  connect(thread_, &QThread::finished, this, &ReconstructJob::onWorkerDone);
  thread_->start();
  emit runningChanged(true);
  return true;
}

void ReconstructJob::cancel() {
  if (progress_) progress_->cancel();
}

bool ReconstructJob::wait(int timeout_ms) {
  if (!thread_) return true;
  return thread_->wait(QDeadlineTimer(timeout_ms));
}

void ReconstructJob::onWorkerDone() {
  if (!thread_) return;
  thread_->wait();
  thread_->deleteLater();
  thread_ = nullptr;
  const auto outcome = outcome_;
  emit runningChanged(false);
  if (outcome->cancelled) emit cancelled();
  else if (outcome->result) emit finished(outcome->result);
  else emit failed(outcome->error);
}

}  // namespace wl::gui
