#include "bench/registration/basin_problems.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include "core/common/error.hpp"
#include "core/io/ply.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/io/tum.hpp"
#include "core/registration/voxel_grid.hpp"
#include "tests/registration/bunny_poses.hpp"

namespace wl::basin {

namespace fs = std::filesystem;

namespace {

PointCloud pointsOnly(const PointCloud& c) {
  PointCloud out;
  out.points = c.points;
  out.timestamp_s = c.timestamp_s;
  return out;
}

}  // namespace

std::vector<StartRule> drawStarts(int k, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  auto unit = [&] {
    Eigen::Vector3d v;
    do v = Eigen::Vector3d(g(rng), g(rng), g(rng));
    while (v.norm() < 1e-9);
    return Eigen::Vector3d(v.normalized());
  };
  std::vector<StartRule> out;
  for (double t : kStartTransM)
    for (double r : kStartRotDeg) {
      const int n = (t == 0 && r == 0) ? 1 : k;
      for (int i = 0; i < n; ++i) {
        StartRule s;
        s.id = static_cast<int>(out.size());
        s.trans_m = t;
        s.rot_deg = r;
        s.t_dir = unit();
        s.r_axis = unit();
        out.push_back(s);
      }
    }
  return out;
}

Pose perturbation(const StartRule& r, double length_scale) {
  Pose d = Pose::Identity();
  d.linear() = Eigen::AngleAxisd(r.rot_deg * M_PI / 180.0, r.r_axis).toRotationMatrix();
  d.translation() = r.t_dir * (r.trans_m * length_scale);
  return d;
}

std::vector<BasinPair> simulatedPairs(const fs::path& mission, const std::string& scene,
                                      const std::vector<double>& times_s, double gap_s,
                                      const RegistrationParams& rp) {
  const ScanSequence seq = ScanSequence::open(mission);
  const fs::path tum = mission / "truth" / "trajectory.tum";
  if (!fs::exists(tum)) throw InputError(tum, "missing: the mission has no truth trajectory");
  const Trajectory truth = readTum(tum);
  auto nearest = [&](double t) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < seq.size(); ++i)
      if (std::abs(seq.timestamp(i) - t) < std::abs(seq.timestamp(best) - t)) best = i;
    return best;
  };
  std::vector<BasinPair> out;
  for (double t : times_s) {
    const std::size_t i = nearest(seq.timestamp(0) + t), j = nearest(seq.timestamp(i) + gap_s);
    if (i == j) continue;
    PreparedScan si = prepareScan(seq.load(i), i, rp), sj = prepareScan(seq.load(j), j, rp);
    if (si.sampled.empty() || sj.sampled.empty()) {
      std::fprintf(stderr, "bench_basin: skipping %s / %s: too few points after the range crop\n",
                   seq.file(i).string().c_str(), seq.file(j).string().c_str());
      continue;
    }
    BasinPair p;
    p.name = scene + " " + std::to_string(j) + "->" + std::to_string(i);
    p.set = "simulated";
    p.target = pointsOnly(si.sampled);
    p.source = pointsOnly(sj.sampled);
    p.truth = interpolate(truth, seq.timestamp(i)).inverse() * interpolate(truth, seq.timestamp(j));
    p.target_scan = std::move(si);
    p.source_scan = std::move(sj);
    p.params = &rp;
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<BasinPair> bunnyPairs(const fs::path& data, int count, double cell_m,
                                  const RegistrationParams& rp) {
  const fs::path dir = data / "stanford_bunny" / "data";
  const auto poses = bunny::readBunConf(dir / "bun.conf");
  const std::pair<const char*, const char*> pairs[] = {{"bun000.ply", "bun045.ply"},
                                                       {"bun045.ply", "bun090.ply"},
                                                       {"bun180.ply", "bun270.ply"},
                                                       {"bun270.ply", "bun315.ply"},
                                                       {"bun315.ply", "bun000.ply"}};
  std::vector<BasinPair> out;
  for (const auto& [t, s] : pairs) {
    if (static_cast<int>(out.size()) >= count) break;
    BasinPair p;
    p.name = std::string("bunny ") + s + "->" + t;
    p.set = "real";
    p.target = pointsOnly(voxelDownsample(readPlyCloud(dir / t), cell_m));
    p.source = pointsOnly(voxelDownsample(readPlyCloud(dir / s), cell_m));
    p.truth = poses.at(t).inverse() * poses.at(s);
    p.length_scale = kBunnyLengthScale;
    p.success_m = kSuccessBunnyM;
    p.params = &rp;
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace wl::basin
