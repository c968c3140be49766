// Surface accuracy / completeness on meshes with known distances (docs/metrics.md).
#include <QtTest/QtTest>
#include <cmath>

#include "core/common/error.hpp"
#include "core/eval/surface_metrics.hpp"
#include "core/eval/surface_sampling.hpp"
#include "core/eval/truth_description.hpp"
#include "eval_fixtures.hpp"

using namespace wl;

namespace {

TriangleMesh plane(float size_m, float z, int n = 8) {
  TriangleMesh m;
  test::addQuad(m, {0, 0, z}, {size_m, 0, z}, {size_m, size_m, z}, {0, size_m, z}, 0, n);
  return m;
}

// Vertical wall x = x0 over y in [0, 10], z in [z0, z1], one quad per half so the
// waterline z = 0 is a face boundary; faces below it flagged submerged.
void addWall(TriangleMesh& m, float x0, float z0, float z1) {
  if (z1 > 0)
    test::addQuad(m, {x0, 0, std::max(z0, 0.f)}, {x0, 10, std::max(z0, 0.f)}, {x0, 10, z1},
                  {x0, 0, z1}, 0);
  if (z0 < 0)
    test::addQuad(m, {x0, 0, z0}, {x0, 10, z0}, {x0, 10, std::min(z1, 0.f)},
                  {x0, 0, std::min(z1, 0.f)}, 1);
}

}  // namespace

class TestSurfaceMetrics : public QObject {
  Q_OBJECT
 private slots:
  // One sample per spacing^2: the total is area/spacing^2 to within one sample, every
  // sample lies on its face, and the sampling is identical run to run.
  void samplingDensityAndDeterminism() {
    const TriangleMesh m = test::box({0, 0, 0}, {4, 2, 1});
    const SurfaceSamples s = sampleSurface(m, 0.02);
    QVERIFY(std::abs(s.area_m2 - 28.0) < 1e-4);  // 2 (8 + 4 + 2)
    QVERIFY(std::abs(double(s.size()) - 28.0 / 0.0004) <= 1.0);
    for (std::size_t i = 0; i < s.size(); i += 97) {
      const Eigen::Vector3i& f = m.faces[s.face[i]];
      const Eigen::Vector3f n = (m.vertices[f[1]] - m.vertices[f[0]])
                                    .cross(m.vertices[f[2]] - m.vertices[f[0]])
                                    .normalized();
      QVERIFY(std::abs(n.dot(s.points[i] - m.vertices[f[0]])) < 1e-5f);
    }
    const SurfaceSamples again = sampleSurface(m, 0.02);
    QVERIFY(again.points == s.points);
    // Uniform: each of the 1 x 1 m cells of the top face (z = 1) gets 2500 +- 2 % samples.
    std::vector<int> cells(8, 0);
    for (const auto& p : s.points)
      if (std::abs(p.z() - 1.f) < 1e-6f)
        ++cells[std::min(3, int(p.x())) * 2 + std::min(1, int(p.y()))];
    for (int c : cells) QVERIFY2(std::abs(c - 2500) < 50, qPrintable(QString::number(c)));
  }

  // Uniform inside the triangles too: a 1 m square (two triangles) at 1 cm spacing,
  // counted in 0.1 m cells (100 expected each). Random sampling would scatter the counts
  // by +-10 (Poisson, 1 sigma: a third of the 100 cells would be off by more than 10);
  // the low-discrepancy sequence keeps every cell within +-5 (measured), asserted +-10.
  void samplingUniformWithinFaces() {
    const SurfaceSamples s = sampleSurface(plane(1, 0, 1), 0.01);
    QCOMPARE(s.size(), std::size_t(10000));
    std::vector<int> cells(100, 0);
    for (const auto& p : s.points)
      ++cells[std::min(9, int(p.x() * 10)) * 10 + std::min(9, int(p.y() * 10))];
    int worst = 0;
    for (int c : cells) worst = std::max(worst, std::abs(c - 100));
    qInfo("largest deviation from 100 samples per cell: %d", worst);
    QVERIFY(worst <= 10);
  }

  // A 10 m plane against itself shifted by d along its normal: every reconstruction sample
  // is exactly d from the truth (it projects inside the truth plane), so mean and p95 equal
  // d to float rounding (1e-6 m). Completeness: a truth sample's nearest reconstruction
  // sample is sqrt(d^2 + r^2) away, r the in-plane gap (below 0.02 m for a (0.02 m)^2
  // sampling), so 100 % for d = 0.05 and 0.09, and 0 % once d > 0.10.
  void shiftedPlane() {
    const TriangleMesh truth = plane(10, 0);
    for (double d : {0.0, 0.05, 0.09, 0.11, 0.15}) {
      const SurfaceSamples rec = sampleSurface(plane(10, float(d)), 0.02);
      const SurfaceMetrics m = computeSurfaceMetrics(rec.points, truth, {}, {}, Progress::null());
      QVERIFY(m.all.accuracy_mean_m && m.all.accuracy_p95_m && m.all.completeness_pct);
      QVERIFY2(std::abs(*m.all.accuracy_mean_m - d) < 1e-6,
               qPrintable(QString::number(*m.all.accuracy_mean_m)));
      QVERIFY(std::abs(*m.all.accuracy_p95_m - d) < 1e-6);
      QCOMPARE(*m.all.completeness_pct, d < 0.10 ? 100.0 : 0.0);
      // 100 m^2 / (0.05 m)^2, to within the one sample the rounding carry may lose.
      QVERIFY(std::abs(double(m.all.completeness_samples) - 40000) <= 1);
      // No face is flagged submerged: all is above, nothing is below.
      QCOMPARE(*m.above.completeness_pct, *m.all.completeness_pct);
      QVERIFY(!m.below.completeness_pct && !m.below.accuracy_mean_m);
    }
  }

  // The waterline split. Truth: a wall x = 0, z in [-5, 5] (faces below z = 0 submerged).
  // Reconstruction: the upper half 0.03 m off, the lower half 0.07 m off and only from
  // z = -2.5 up. Accuracy is split by the nearest truth face: 0.03 above, 0.07 below.
  // Completeness above 100 %; below, the covered 2.5 m plus the band where
  // sqrt(0.07^2 + dz^2) <= 0.10, dz <= 0.0714 m, out of 5 m: 51.43 %. Tolerance 0.5
  // points: the band's edge is resolved to about one reconstruction sample gap (0.02 m,
  // 0.4 % of 5 m).
  void waterlineSplit() {
    TriangleMesh truth;
    addWall(truth, 0, -5, 5);
    TriangleMesh rec_mesh;
    addWall(rec_mesh, 0.03f, 0, 5);
    addWall(rec_mesh, 0.07f, -2.5, 0);
    const SurfaceSamples rec = sampleSurface(rec_mesh, 0.02);
    const SurfaceMetrics m = computeSurfaceMetrics(rec.points, truth, {}, {}, Progress::null());
    QVERIFY(std::abs(*m.above.accuracy_mean_m - 0.03) < 1e-5);
    QVERIFY(std::abs(*m.above.accuracy_p95_m - 0.03) < 1e-5);
    QVERIFY(std::abs(*m.below.accuracy_mean_m - 0.07) < 1e-5);
    QVERIFY(std::abs(*m.below.accuracy_p95_m - 0.07) < 1e-5);
    // All: 50 m^2 at 0.03 and 25 m^2 at 0.07 -> mean 0.04333; p95 in the 0.07 part.
    QVERIFY(std::abs(*m.all.accuracy_mean_m - (50 * 0.03 + 25 * 0.07) / 75) < 1e-4);
    QVERIFY(std::abs(*m.all.accuracy_p95_m - 0.07) < 1e-5);
    QCOMPARE(*m.above.completeness_pct, 100.0);
    const double below = 100 * (2.5 + std::sqrt(0.1 * 0.1 - 0.07 * 0.07)) / 5;
    QVERIFY2(std::abs(*m.below.completeness_pct - below) < 0.5,
             qPrintable(QString::number(*m.below.completeness_pct)));
    QVERIFY(std::abs(*m.all.completeness_pct - (100 + below) / 2) < 0.5);
    QVERIFY(std::abs(m.above.truth_area_m2 - 50) < 1e-3 &&
            std::abs(m.below.truth_area_m2 - 50) < 1e-3);
  }

  // A sea bed marked in truth.json is left out of completeness, and reconstruction samples
  // nearest to it are left out of accuracy; without the mark the unscanned sea bed would
  // count as missing surface.
  void seabedExcluded() {
    TriangleMesh truth;
    addWall(truth, 0, -5, 5);
    const std::size_t wall_faces = truth.faces.size();
    test::addQuad(truth, {-20, -10, -6}, {20, -10, -6}, {20, 20, -6}, {-20, 20, -6}, 1);
    const std::size_t seabed_faces = truth.faces.size() - wall_faces;
    const nlohmann::json j = {{"seabed_faces", {wall_faces, seabed_faces}}};
    const TruthDescription desc = describeTruth(j, truth, "truth.json");
    QCOMPARE(desc.structure_faces.size(), truth.faces.size());

    TriangleMesh rec_mesh;
    addWall(rec_mesh, 0.02f, -5, 5);
    test::addQuad(rec_mesh, {2, 0, -6.5f}, {6, 0, -6.5f}, {6, 4, -6.5f}, {2, 4, -6.5f},
                  1);  // 16 m^2 of sea bed, 0.5 m off
    const SurfaceSamples rec = sampleSurface(rec_mesh, 0.02);
    const SurfaceMetrics m =
        computeSurfaceMetrics(rec.points, truth, desc.structure_faces, {}, Progress::null());
    QCOMPARE(m.excluded_truth_faces, seabed_faces);
    QVERIFY(std::abs(double(m.excluded_reconstruction_samples) - 16 / 0.0004) < 2);
    QVERIFY(std::abs(*m.all.accuracy_mean_m - 0.02) < 1e-5);
    QCOMPARE(*m.all.completeness_pct, 100.0);
    QVERIFY(std::abs(m.all.truth_area_m2 - 100) < 1e-3);

    const SurfaceMetrics unmasked =
        computeSurfaceMetrics(rec.points, truth, {}, {}, Progress::null());
    QVERIFY(*unmasked.all.completeness_pct < 10.0);  // 100 of 1300 m^2 are the wall
    QVERIFY(*unmasked.all.accuracy_p95_m > 0.4);     // 14 % of the samples are 0.5 m off
  }

  void badTruthJsonIsInputError() {
    TriangleMesh truth = plane(1, 0, 1);
    QVERIFY_THROWS_EXCEPTION(InputError,
                             describeTruth({{"seabed_faces", {0, 5}}}, truth, "truth.json"));
    QVERIFY_THROWS_EXCEPTION(InputError,
                             describeTruth({{"seabed_faces", "all"}}, truth, "truth.json"));
    QVERIFY_THROWS_EXCEPTION(
        InputError,
        describeTruth({{"characteristic_lengths", {{"L_m", 40}, {"W_m", -1}, {"D_m", 3}}}}, truth,
                      "truth.json"));
  }

  void percentileMatchesNumpy() {
    // numpy.percentile([1..10], 95) = 9.55 (linear interpolation).
    std::vector<float> v = {10, 3, 1, 7, 2, 9, 8, 4, 6, 5};
    QVERIFY(std::abs(percentile(v, 95) - 9.55) < 1e-6);
    QVERIFY(std::abs(percentile(v, 50) - 5.5) < 1e-6);
    QCOMPARE(percentile(v, 100), 10.0);
  }
};

QTEST_APPLESS_MAIN(TestSurfaceMetrics)
#include "test_surface_metrics.moc"
