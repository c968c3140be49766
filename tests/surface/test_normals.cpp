// PCA normals against PCL's NormalEstimation (same k), orientation rules, real data.
#include <pcl/features/normal_3d.h>  // pcl::computePointNormal (header template)
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <QtTest/QtTest>

#include "core/common/error.hpp"
#include "core/io/ply.hpp"
#include "core/surface/mesh_cleanup.hpp"
#include "core/surface/normals.hpp"
#include "surface_samples.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;

class TestNormals : public QObject {
  Q_OBJECT
 private slots:
  void matchesPclNormalEstimation() {
    PointCloud c = test::randomSphere(20000, 1.0, 7);
    c.normals.clear();
    NormalParams p;
    p.k_neighbours = 12;
    estimateNormals(c, p, Progress::null());
    pcl::PointCloud<pcl::PointXYZ>::Ptr pc(new pcl::PointCloud<pcl::PointXYZ>);
    for (const auto& q : c.points) pc->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
    // PCL's NormalEstimation per point: FLANN k-NN, then pcl::computePointNormal.
    pcl::KdTreeFLANN<pcl::PointXYZ> kd;
    kd.setInputCloud(pc);
    std::size_t agree = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      pcl::Indices nn;
      std::vector<float> d2;
      kd.nearestKSearch((*pc)[i], 12, nn, d2);
      Eigen::Vector4f plane;
      float curvature;
      pcl::computePointNormal(*pc, nn, plane, curvature);
      const Eigen::Vector3f r = plane.head<3>();
      agree += std::abs(r.dot(c.normals[i])) > std::cos(0.5 * M_PI / 180);  // within 0.5 deg
    }
    // Same neighbourhoods and the same covariance: only ties among equidistant k-th
    // neighbours can differ.
    QVERIFY2(agree >= c.size() * 999 / 1000, qPrintable(QString::number(agree)));
  }

  void orientsTowardViewpoints() {
    PointCloud c = test::jitteredPlane(1.0, 0.05, 0.01);
    c.normals.clear();
    estimateNormals(c, {}, Progress::null());
    orientNormalsToward(c, Eigen::Vector3d(0.5, 0.5, -3));
    for (const auto& n : c.normals) QVERIFY(n.z() < -0.999f);
    orientNormalsToward(c, Eigen::Vector3d(0.5, 0.5, 3));
    for (const auto& n : c.normals) QVERIFY(n.z() > 0.999f);
    // Per-point sensor origins: the first half seen from below, the rest from above.
    std::vector<std::uint32_t> idx(c.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i < idx.size() / 2 ? 0 : 1;
    orientNormalsToward(c, std::vector<Eigen::Vector3d>{{0, 0, -1}, {0, 0, 1}}, idx);
    for (std::size_t i = 0; i < c.size(); ++i)
      QVERIFY((i < c.size() / 2) == (c.normals[i].z() < 0));
    QVERIFY_THROWS_EXCEPTION(UsageError,
                             orientNormalsToward(c, std::vector<Eigen::Vector3d>{{0, 0, 1}}, idx));
    QVERIFY_THROWS_EXCEPTION(UsageError, estimateNormals(c, NormalParams{2}, Progress::null()));
  }

  // Real data: PCA normals of the bunny's vertices against the normals of its own mesh.
  void bunnyNormals() {
    WL_REQUIRE_DATA("stanford_bunny/reconstruction/bun_zipper.ply");
    TriangleMesh m = readPlyMesh(test::dataDir() / "stanford_bunny/reconstruction/bun_zipper.ply");
    computeVertexNormals(m);
    PointCloud c;
    c.points = m.vertices;
    estimateNormals(c, NormalParams{16}, Progress::null());
    std::vector<float> dev;
    for (std::size_t i = 0; i < c.size(); ++i)
      dev.push_back(std::abs(c.normals[i].dot(m.vertex_normals[i])));
    std::sort(dev.begin(), dev.end());
    const double median_deg = std::acos(double(dev[dev.size() / 2])) * 180 / M_PI;
    const double p10_deg = std::acos(double(dev[dev.size() / 10])) * 180 / M_PI;
    qInfo("bunny normals vs mesh: median %.2f deg, 90 %% within %.2f deg", median_deg, p10_deg);
    QVERIFY(median_deg < 5);  // smooth scanned surface, 16 neighbours ~ 2 mm patch
    QVERIFY(p10_deg < 20);    // ears and creases
  }
};

QTEST_APPLESS_MAIN(TestNormals)
#include "test_normals.moc"
