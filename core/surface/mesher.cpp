#include "core/surface/mesher.hpp"

#include <chrono>

#include "core/common/error.hpp"
#include "core/common/stopwatch.hpp"

namespace wl {
namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

Mesher mesherFromString(const std::string& name) {
  if (name == "bpa" || name == "ball-pivoting") return Mesher::BallPivoting;
  if (name == "poisson") return Mesher::Poisson;
  throw UsageError("unknown mesher '" + name + "' (expected bpa or poisson)");
}

const char* mesherName(Mesher m) { return m == Mesher::Poisson ? "poisson" : "bpa"; }

MeshResult meshCloud(const PointCloud& input, const MeshParams& params, Progress& progress) {
  const auto t0 = Clock::now();
  if (input.empty()) throw UsageError("cannot mesh an empty cloud");
  input.checkConsistent();
  MeshResult result;
  result.input_points = input.size();

  const PointCloud* cloud = &input;
  PointCloud with_normals;
  if (!input.hasNormals() || params.reestimate_normals) {
    const auto tn = Clock::now();
    with_normals.points = input.points;
    progress.setStage("normals");
    estimateNormals(with_normals, params.normals, progress);
    if (params.viewpoint) {
      orientNormalsToward(with_normals, *params.viewpoint);
    } else {
      // Away from the centroid: orient toward the mirror of the centroid through the point.
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto& p : with_normals.points) c += p.cast<double>();
      c /= double(with_normals.size());
      std::vector<Eigen::Vector3f> away(with_normals.size());
      for (std::size_t i = 0; i < away.size(); ++i)
        away[i] = (2.0 * with_normals.points[i].cast<double>() - c).cast<float>();
      orientNormalsToward(with_normals, away);
    }
    cloud = &with_normals;
    result.normals_estimated = true;
    result.normals_s = secondsSince(tn);
  }

  const auto tm = Clock::now();
  if (params.mesher == Mesher::BallPivoting) {
    BallPivotingParams bp;
    bp.radii_m = params.radii_m;
    if (bp.radii_m.empty()) {
      const double r = estimateBallRadius(*cloud, params.auto_radius_spacing_factor);
      bp.radii_m = {r, 2 * r, 4 * r};
    }
    progress.setStage("ball pivoting");
    BallPivotingResult bpa = ballPivoting(*cloud, bp, progress);
    result.radii_m = bp.radii_m;
    result.used_points = bpa.used_points;
    result.mesh = std::move(bpa.mesh);
  } else {
    progress.setStage("poisson");
    PoissonResult pr = poissonReconstruct(*cloud, params.poisson, progress);
    result.mesh = std::move(pr.mesh);
  }
  result.mesh_s = secondsSince(tm);

  const auto tc = Clock::now();
  progress.setStage("mesh clean-up");
  progress.checkCancelled();
  result.cleanup = cleanMesh(result.mesh, params.cleanup);
  result.cleanup_s = secondsSince(tc);
  result.wall_s = secondsSince(t0);
  return result;
}

nlohmann::json toJson(const MeshResult& r) {
  const MeshTopology topo = meshTopology(r.mesh);
  return {{"input_points", r.input_points},
          {"used_points", r.used_points},
          {"vertices", r.mesh.vertexCount()},
          {"faces", r.mesh.faceCount()},
          {"area_m2", r.mesh.area()},
          {"components", topo.components},
          {"boundary_edges", topo.boundary_edges},
          {"non_manifold_edges", topo.non_manifold_edges},
          {"radii_m", r.radii_m},
          {"cleanup", toJson(r.cleanup)},
          {"mesh_s", r.mesh_s},
          {"cleanup_s", r.cleanup_s}};
}

}  // namespace wl
