#include "core/sonar/sonar_mapping.hpp"

#include <chrono>
#include <cmath>

#include "core/common/stopwatch.hpp"

namespace wl::sonar {

nlohmann::json toJson(const SonarMappingStats& s) {
  return {{"pings_read", s.pings_read},
          {"pings_used", s.pings_used},
          {"pings_without_pose", s.pings_without_pose},
          {"pings_without_detections", s.pings_empty},
          {"detections", s.detections},
          {"accepted", s.accepted},
          {"rejected",
           {{"above_water", s.rejected_above_water},
            {"surface_ghost", s.rejected_ghost},
            {"out_of_range", s.rejected_out_of_range}}},
          {"read_s", s.read_s},
          {"detect_s", s.detect_s},
          {"place_s", s.place_s},
          {"occupancy_s", s.occupancy_s}};
}

namespace {

using Clock = std::chrono::steady_clock;

// The beams of one ping for the occupancy grid: each beam's first accepted return, or
// free water up to where the beam stops seeing (its range or the water surface).
std::vector<BeamObservation> beamObservations(const Ping& ping, const WaterPlane& water,
                                              const std::vector<double>& first_hit) {
  std::vector<BeamObservation> beams(static_cast<std::size_t>(ping.beams));
  for (int b = 0; b < ping.beams; ++b) {
    BeamObservation& o = beams[static_cast<std::size_t>(b)];
    o.bearing_rad = ping.bearing_rad[static_cast<std::size_t>(b)];
    o.hit = std::isfinite(first_hit[static_cast<std::size_t>(b)]);
    const double see = std::min(
        ping.rangeMax(), water.surfaceRange(polarToSonar(1.0, o.bearing_rad)) - water.margin_m);
    o.range_m = o.hit ? first_hit[static_cast<std::size_t>(b)] : see;
  }
  return beams;
}

}  // namespace

Eigen::Vector3d waterUpInMap(const std::vector<double>& ping_t, const PingPoser& poser,
                             const WaterPlane& w) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  if (!w.known()) return sum;
  for (const double t : ping_t)
    if (const std::optional<Pose> pose = poser.sonarInMap(t)) sum += pose->linear() * w.up_sonar;
  return sum.norm() > 0 ? Eigen::Vector3d(sum.normalized()) : sum;
}

SonarMappingResult mapSonar(const PingSource& src, const Detector& detector,
                            const Trajectory& lidar_in_map, const SonarMappingParams& p,
                            Progress& progress) {
  SonarMappingResult r;
  SonarMappingStats& st = r.stats;
  const PingPoser poser(lidar_in_map, p.sonar_to_lidar, p.pose_rule, p.clock_offset_s,
                        p.max_pose_gap_s);
  std::unique_ptr<SonarOccupancy> occ;
  if (p.occupancy_on) occ = std::make_unique<SonarOccupancy>(p.occupancy);
  for (std::size_t i = 0; i < src.count; ++i) r.detections.ping_t.push_back(src.time(i));
  const Eigen::Vector3d up_map = waterUpInMap(r.detections.ping_t, poser, p.water);
  r.up_map = up_map;
  for (std::size_t i = 0; i < src.count; ++i) {
    progress.update(i, src.count, "sonar ping " + std::to_string(i + 1));
    progress.checkCancelled();
    const double t = r.detections.ping_t[i];
    const std::optional<Pose> pose = poser.sonarInMap(t);
    r.ping_origin.push_back(pose ? Eigen::Vector3f(pose->translation().cast<float>())
                                 : Eigen::Vector3f::Constant(NAN));
    if (!pose) {
      ++st.pings_without_pose;  // counted, never extrapolated
      continue;
    }
    WaterPlane water = p.water;  // this ping's surface, tilted by its roll and pitch
    if (water.known()) water.up_sonar = pose->linear().transpose() * up_map;
    auto c = Clock::now();
    const Ping ping = src.load(i);
    ++st.pings_read;
    st.read_s += secondsSince(c);
    c = Clock::now();
    const std::vector<Detection> dets = detector.detect(ping);
    st.detect_s += secondsSince(c);
    c = Clock::now();
    ++st.pings_used;
    if (dets.empty()) ++st.pings_empty;
    std::vector<double> first_hit(static_cast<std::size_t>(ping.beams), NAN);
    for (const Detection& d : dets) {
      ++st.detections;
      if (d.beam < 0 || d.beam >= ping.beams || !(d.bin >= 0) || d.bin >= ping.bins) {
        ++st.rejected_out_of_range;
        continue;
      }
      const double bearing = ping.bearing_rad[static_cast<std::size_t>(d.beam)];
      const double range = detectionRange(ping, d.bin, p.sound_speed_mps);
      const Eigen::Vector3d u = polarToSonar(1.0, bearing);
      const Rejection why = classifyDetection(water, u, range);
      if (why != Rejection::None) {
        (why == Rejection::SurfaceGhost ? st.rejected_ghost : st.rejected_above_water)++;
        continue;
      }
      ++st.accepted;
      double& first = first_hit[static_cast<std::size_t>(d.beam)];
      if (!std::isfinite(first) || range < first) first = range;
      r.points.push_back((*pose * (range * u)).cast<float>());
      r.strength.push_back(d.strength);
      r.ping.push_back(static_cast<std::uint32_t>(i));
      r.detections.ping.push_back(static_cast<std::uint32_t>(i));
      r.detections.bearing_rad.push_back(static_cast<float>(bearing));
      r.detections.range_m.push_back(static_cast<float>(range));
      r.detections.strength.push_back(d.strength);
    }
    st.place_s += secondsSince(c);
    if (occ) {
      c = Clock::now();
      occ->insertPing(*pose, beamObservations(ping, water, first_hit));
      st.occupancy_s += secondsSince(c);
    }
  }
  if (occ) {
    const auto c = Clock::now();
    r.occupancy = occ->stats();
    r.tree = occ->releaseTree();
    r.occupancy = occ->stats();
    st.occupancy_s += secondsSince(c);
  }
  progress.update(src.count, src.count);
  return r;
}

}  // namespace wl::sonar
