#include "core/mapping/dense_cloud.hpp"

#include <chrono>
#include <future>

#include "core/common/error.hpp"
#include "core/mapping/streaming_ply_writer.hpp"

namespace wl {

DenseCloudResult writeDenseCloud(const ScanSequence& seq, const Trajectory& trajectory,
                                 const std::vector<std::size_t>& scan_indices,
                                 const std::filesystem::path& file, double max_range_m,
                                 Progress& progress, const SonarPoints* sonar) {
  if (trajectory.size() != scan_indices.size())
    throw UsageError("writeDenseCloud: trajectory and scan indices differ in length");
  const auto t0 = std::chrono::steady_clock::now();
  DenseCloudResult out;
  StreamingPlyWriter writer(file, "dense cloud, seed paper Algorithm 2; scan = trajectory row");
  // Reading the next scan overlaps with transforming and writing the current one.
  std::future<PointCloud> next;
  if (!scan_indices.empty())
    next = std::async(std::launch::async, [&seq, i = scan_indices[0]] { return seq.load(i); });
  for (std::size_t k = 0; k < scan_indices.size(); ++k) {
    PointCloud cloud = next.get();
    if (k + 1 < scan_indices.size())
      next =
          std::async(std::launch::async, [&seq, i = scan_indices[k + 1]] { return seq.load(i); });
    progress.update(k, scan_indices.size(), "scan " + std::to_string(scan_indices[k]));
    writer.append(cloud, trajectory[k].pose, static_cast<std::uint32_t>(k), PointSource::Lidar,
                  max_range_m);
    ++out.scans;
  }
  if (sonar) {
    // One point per detection; scan holds its ping (the cloud's own per-point field).
    PointCloud one;
    one.points.resize(1);
    one.intensity.resize(1);
    const PointCloud& c = sonar->cloud;
    if (sonar->ping.size() != c.size())
      throw UsageError("writeDenseCloud: sonar points and their pings differ in length");
    for (std::size_t i = 0; i < c.size(); ++i) {
      one.points[0] = c.points[i];
      one.intensity[0] = c.hasIntensity() ? c.intensity[i] : 0.0f;
      writer.append(one, Pose::Identity(), sonar->ping[i], PointSource::Sonar);
    }
    out.sonar_points = c.size();
  }
  writer.commit();
  out.points = writer.count();
  progress.update(scan_indices.size(), scan_indices.size(), "dense cloud written");
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

nlohmann::json toJson(const DenseCloudResult& r) {
  nlohmann::json j = {{"points", r.points}, {"scans", r.scans}, {"compute_wall_s", r.wall_s}};
  if (r.sonar_points) j["sonar_points"] = r.sonar_points;
  return j;
}

}  // namespace wl
