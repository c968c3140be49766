// Frames decoded from the real captures registered with the project's ICP
// (core/registration/icp.hpp): the static HDL-32E (GPS speed 0, PROVENANCE.txt) frame to
// frame must come out within 2 cm and 0.2 degrees of identity, and the Ouster OS-1-128
// frames within 5 cm and 0.5 degrees of the poses recorded with the capture (KITTI
// layout, the vendor's own odometry: an estimated reference). A decoding error in
// angles, ranges, beam offsets or time order would leave the frames inconsistent with
// each other and with the poses. Frames are not de-skewed here (the sensor is static;
// the Ouster moves about 2.5 m/s, 25 cm within a sweep, so its figures include that).
#include <QtTest>
#include <cmath>
#include <fstream>

#include "core/capture/capture_reader.hpp"
#include "core/registration/icp.hpp"
#include "core/registration/voxel_grid.hpp"
#include "tests/capture/capture_test_util.hpp"
#include "tests/capture/kitti_poses.hpp"

namespace fs = std::filesystem;
using namespace wl;
using namespace wl::capture;

namespace {

const char* kHdl32 = "velodyne_pcap_veloview/monterey-first-100-packets_HDL-32E.pcap";
const char* kOuster = "ouster_pcap_with_poses/OS-1-128_v2.3.0_1024x10_lb_n3.pcap";
const char* kPoses = "ouster_pcap_with_poses/OS-1-128_v2.3.0_1024x10_lb_n3_poses_kitti.txt";

std::vector<LidarFrame> frames(const char* rel, bool complete_only) {
  CaptureReader r(wl::test::dataDir() / rel, {});
  std::vector<LidarFrame> out;
  LidarFrame f;
  while (r.next(f))
    if (f.complete || !complete_only) out.push_back(std::move(f));
  return out;
}

// Points from min_m to max_m away (the near field is the vehicle or the operator).
PointCloud cloudOf(const LidarFrame& f, double min_m, double max_m, double cell_m) {
  PointCloud c;
  for (const auto& p : f.points)
    if (p.norm() > min_m && p.norm() < max_m) c.points.push_back(p);
  return voxelDownsample(c, cell_m);
}

IcpResult align(const PointCloud& target, const PointCloud& source, const Pose& start) {
  IcpParams p;
  p.metric = IcpMetric::PointToPlane;
  p.max_correspondence_m = 0.5;
  p.max_iterations = 60;
  p.kernel = RobustKernel::Huber;
  p.kernel_scale_m = 0.05;
  p.convergence_translation_m = 1e-5;
  return icp(target, source, start, p);
}

}  // namespace

class TestCaptureRegistration : public QObject {
  Q_OBJECT

 private slots:
  // PROVENANCE.txt calls the sensor static (GPS speed 0). The GPS reports once a second,
  // and its last fix (000.0 knots) arrives 0.85 s before the capture ends; the frames
  // after it show the sensor moving forward (about 0.45 m from the first to the last
  // frame by direct registration, 2 to 7 cm more each frame), so the identity bound is
  // checked on the pairs up to the last fix, and the rest are reported.
  void staticHdl32FramesRegisterToIdentity() {
    WL_REQUIRE_DATA(kHdl32);
    CaptureReader reader(wl::test::dataDir() / kHdl32, {});
    std::vector<LidarFrame> f;
    LidarFrame frame;
    while (reader.next(frame))
      if (frame.complete) f.push_back(std::move(frame));
    QVERIFY(f.size() >= 16);
    QVERIFY(!reader.positions().empty());
    // The sensor repeats the latest sentence about 200 times a second: the last fix is
    // the first packet that carries the last sentence.
    const std::string last = reader.positions().back().sentence;
    QVERIFY(last.find(",000.0,") != std::string::npos);
    double last_fix_s = 0;
    for (const PositionRecord& p : reader.positions())
      if (p.sentence == last) {
        last_fix_s = p.time_s;
        break;
      }
    double worst_t = 0, worst_r = 0;
    std::size_t checked = 0;
    for (std::size_t k = 1; k < f.size(); ++k) {
      const PointCloud target = cloudOf(f[k - 1], 2, 60, 0.2), source = cloudOf(f[k], 2, 60, 0.2);
      const IcpResult r = align(target, source, Pose::Identity());
      QVERIFY(r.converged);
      const Eigen::Vector3d t = r.transform.translation();
      const double deg = rotationAngleDeg(r.transform.linear());
      const bool covered = f[k].end_s < last_fix_s;
      qInfo("frames %zu -> %zu: %.4f %.4f %.4f m, %.4f deg, rmse %.3f m%s", k, k - 1, t.x(), t.y(),
            t.z(), deg, r.residual_rmse_m, covered ? " (GPS: static)" : "");
      if (!covered) continue;
      worst_t = std::max(worst_t, t.norm());
      worst_r = std::max(worst_r, deg);
      ++checked;
    }
    const IcpResult whole =
        align(cloudOf(f.front(), 2, 60, 0.2), cloudOf(f.back(), 2, 60, 0.2), Pose::Identity());
    qInfo(
        "HDL-32E: %zu pairs while the GPS says static: worst %.4f m, %.4f deg; first to last "
        "frame %.3f m",
        checked, worst_t, worst_r, whole.transform.translation().norm());
    QVERIFY(checked >= 5);
    QVERIFY2(worst_t < 0.02 && worst_r < 0.2, "frame to frame beyond 2 cm / 0.2 deg");
  }

  void ousterFramesMatchTheRecordedPoses() {
    WL_REQUIRE_DATA(kOuster);
    WL_REQUIRE_DATA(kPoses);
    const std::vector<LidarFrame> f = frames(kOuster, false);
    const std::vector<Pose> poses = wl::test::cap::kittiPoses(wl::test::dataDir() / kPoses);
    QCOMPARE(f.size(), std::size_t(3));
    QCOMPARE(poses.size(), std::size_t(3));
    const PointCloud target = cloudOf(f[0], 2, 80, 0.2);
    for (std::size_t k = 1; k < 3; ++k) {
      const Pose truth = poses[0].inverse() * poses[k];
      const IcpResult r = align(target, cloudOf(f[k], 2, 80, 0.2), Pose::Identity());
      const Pose err = truth.inverse() * r.transform;
      const double te = err.translation().norm(), re = rotationAngleDeg(err.linear());
      qInfo("Ouster frame %zu -> 0: ICP %.3f m, poses %.3f m; difference %.4f m, %.4f deg", k,
            r.transform.translation().norm(), truth.translation().norm(), te, re);
      QVERIFY(r.converged);
      QVERIFY2(te < 0.05 && re < 0.5, "beyond 5 cm / 0.5 deg of the recorded pose");
    }
  }
};

QTEST_APPLESS_MAIN(TestCaptureRegistration)
#include "test_capture_registration.moc"
