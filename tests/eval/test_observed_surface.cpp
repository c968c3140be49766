// Observed-surface figures (docs/metrics.md, "Observed surface"): observed_pct and
// mesh_completeness_observed_pct on a truth of separate flat pieces whose observed and
// reconstructed parts are known exactly, and truth/observed.ply read back or rejected.
#include <QtTest/QtTest>
#include <cmath>
#include <cstring>
#include <fstream>

#include "core/common/error.hpp"
#include "core/eval/observed_points.hpp"
#include "core/eval/surface_metrics.hpp"
#include "core/eval/surface_sampling.hpp"
#include "eval_fixtures.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

// Horizontal rectangle [x0, x1] x [y0, y1] at height z.
void addRect(TriangleMesh& m, float x0, float x1, float y0, float y1, float z,
             std::uint8_t submerged) {
  test::addQuad(m, {x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}, submerged);
}

// A 0.05 m grid over the rectangle, edges included: every point of the rectangle is
// within 0.05 / sqrt(2) = 0.035 m of a grid point, well inside the 0.10 m tolerance.
void addGrid(std::vector<Eigen::Vector3f>& pts, float x0, float x1, float y0, float y1, float z) {
  const int nx = static_cast<int>(std::lround((x1 - x0) / 0.05f)),
            ny = static_cast<int>(std::lround((y1 - y0) / 0.05f));
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j)
      pts.emplace_back(x0 + (x1 - x0) * float(i) / float(nx), y0 + (y1 - y0) * float(j) / float(ny),
                       z);
}

// Five pieces at least 2 m apart (so no piece's points come within 0.10 m of another):
//  P0 above, 4 x 4 m: observed and reconstructed
//  P1 above, 4 x 2 m: observed, not reconstructed
//  P2 above, 2 x 2 m: reconstructed, not observed (e.g. a reconstruction artefact that
//                     happens to lie on the truth, or a spot seen only by another pass)
//  P3 below, 4 x 4 m: observed (sonar) and reconstructed
//  P4 below, 4 x 3 m: neither
struct Pieces {
  TriangleMesh truth;
  std::vector<std::size_t> first_face;  // faces of piece k: [first_face[k], first_face[k+1])
  std::vector<Eigen::Vector3f> observed, reconstruction;
};

Pieces makePieces() {
  Pieces p;
  const auto piece = [&](float x0, float x1, float y1, float z, std::uint8_t sub, bool obs,
                         bool rec) {
    p.first_face.push_back(p.truth.faces.size());
    addRect(p.truth, x0, x1, 0, y1, z, sub);
    if (obs) addGrid(p.observed, x0, x1, 0, y1, z);
    if (rec) addGrid(p.reconstruction, x0, x1, 0, y1, z);
  };
  piece(0, 4, 4, 1, 0, true, true);
  piece(6, 10, 2, 1, 0, true, false);
  piece(12, 14, 2, 1, 0, false, true);
  piece(0, 4, 4, -3, 1, true, true);
  piece(6, 10, 3, -3, 1, false, false);
  p.first_face.push_back(p.truth.faces.size());
  return p;
}

}  // namespace

class TestObservedSurface : public QObject {
  Q_OBJECT
 private slots:
  // The expected figures are counts of the truth samples on each piece (the same
  // deterministic sampler the metric uses, so the comparison is exact), and, within one
  // sample per face, the area ratios (24/28 of the above-water area observed, ...).
  void knownPieces() {
    const Pieces p = makePieces();
    const SurfaceMetricsParams params;
    const SurfaceSamples s = sampleSurface(p.truth, params.truth_spacing_m);
    std::vector<double> n(5, 0.0);
    for (std::uint32_t f : s.face)
      for (int k = 0; k < 5; ++k)
        if (f >= p.first_face[k] && f < p.first_face[k + 1]) ++n[k];
    const SurfaceMetrics m =
        computeSurfaceMetrics(p.reconstruction, p.truth, {}, &p.observed, params, Progress::null());
    QVERIFY(m.above.observed_pct && m.above.completeness_observed_pct);
    QVERIFY(m.below.observed_pct && m.below.completeness_observed_pct);
    QVERIFY(m.all.observed_pct && m.all.completeness_observed_pct);
    QCOMPARE(double(m.above.observed_samples), n[0] + n[1]);
    QCOMPARE(double(m.above.observed_complete_samples), n[0]);
    QCOMPARE(*m.above.observed_pct, 100.0 * (n[0] + n[1]) / (n[0] + n[1] + n[2]));
    QCOMPARE(*m.above.completeness_observed_pct, 100.0 * n[0] / (n[0] + n[1]));
    QCOMPARE(*m.above.completeness_pct, 100.0 * (n[0] + n[2]) / (n[0] + n[1] + n[2]));
    QCOMPARE(*m.below.observed_pct, 100.0 * n[3] / (n[3] + n[4]));
    QCOMPARE(*m.below.completeness_observed_pct, 100.0);
    QCOMPARE(*m.all.observed_pct,
             100.0 * (n[0] + n[1] + n[3]) / (n[0] + n[1] + n[2] + n[3] + n[4]));
    QCOMPARE(*m.all.completeness_observed_pct, 100.0 * (n[0] + n[3]) / (n[0] + n[1] + n[3]));
    // Areas: 16 + 8 of 28 m^2 above observed, 16 of 24 of them reconstructed; below 16 of
    // 28 observed. Error diffusion keeps every run of faces within 2 samples of its
    // area / 0.05^2 share (thousands of samples per piece): a few hundredths of a point;
    // 0.5 asserted.
    QVERIFY(std::abs(*m.above.observed_pct - 100.0 * 24 / 28) < 0.5);
    QVERIFY(std::abs(*m.above.completeness_observed_pct - 100.0 * 16 / 24) < 0.5);
    QVERIFY(std::abs(*m.below.observed_pct - 100.0 * 16 / 28) < 0.5);
    // Without observed points: the old figures are unchanged, the new ones empty.
    const SurfaceMetrics plain =
        computeSurfaceMetrics(p.reconstruction, p.truth, {}, params, Progress::null());
    QCOMPARE(*plain.above.completeness_pct, *m.above.completeness_pct);
    QVERIFY(!plain.above.observed_pct && !plain.all.completeness_observed_pct &&
            !plain.below.observed_pct);
    // Nothing observed: observed_pct 0, completeness over the observed part undefined.
    const std::vector<Eigen::Vector3f> none;
    const SurfaceMetrics blind =
        computeSurfaceMetrics(p.reconstruction, p.truth, {}, &none, params, Progress::null());
    QCOMPARE(*blind.all.observed_pct, 0.0);
    QVERIFY(!blind.all.completeness_observed_pct);
  }

  // The observed point's distance decides, with the completeness tolerance: a copy of
  // P0's observed grid lifted 0.09 m still observes every P0 sample, lifted 0.11 m none.
  void toleranceIsTheCompletenessThreshold() {
    TriangleMesh truth;
    addRect(truth, 0, 4, 0, 4, 1, 0);
    for (float dz : {0.09f, 0.11f}) {
      std::vector<Eigen::Vector3f> obs;
      addGrid(obs, 0, 4, 0, 4, 1 + dz);
      const SurfaceMetrics m = computeSurfaceMetrics(obs, truth, {}, &obs, {}, Progress::null());
      // Grid point straight above a sample or up to 0.035 m aside: sqrt(0.09^2 + 0.035^2)
      // = 0.097 <= 0.10 for every sample; 0.11 > 0.10 for all.
      QCOMPARE(*m.all.observed_pct, dz < 0.1f ? 100.0 : 0.0);
    }
  }

  // What the simulator writes reads back; damaged files are InputErrors naming the file
  // and the byte offset.
  void readAndReject() {
    const fs::path dir = test::scratchDir("eval_observed_read");
    const auto write = [&](const std::string& name, const std::string& body) {
      std::ofstream(dir / name, std::ios::binary) << body;
      return dir / name;
    };
    const std::string header =
        "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float "
        "y\n"
        "property float z\nproperty uchar source\nend_header\n";
    const auto record = [](float x, float y, float z, unsigned char s) {
      std::string r(13, '\0');
      const float v[3] = {x, y, z};
      std::memcpy(r.data(), v, 12);
      r[12] = static_cast<char>(s);
      return r;
    };
    const std::string good = header + record(1, 2, 3, 0) + record(4, 5, 6, 1);
    const ObservedPoints o = readObservedPly(write("good.ply", good));
    QCOMPARE(o.points.size(), std::size_t(2));
    QCOMPARE(o.lidar, std::size_t(1));
    QCOMPARE(o.sonar, std::size_t(1));
    QVERIFY(o.points[1] == Eigen::Vector3f(4, 5, 6));
    const auto rejects = [&](const std::string& name, const std::string& body,
                             std::uint64_t offset) {
      try {
        readObservedPly(write(name, body));
      } catch (const InputError& e) {
        QVERIFY2(e.byteOffset().has_value() && *e.byteOffset() == offset, e.what());
        QVERIFY2(QString(e.what()).contains(QString::fromStdString(name)), e.what());
        return;
      }
      QFAIL(qPrintable(QString::fromStdString(name + " was accepted")));
    };
    rejects("truncated.ply", good.substr(0, good.size() - 5),
            good.size() - 5);  // where the data ends
    rejects("trailing.ply", good + "xx", good.size());
    rejects("badsource.ply", header + record(1, 2, 3, 0) + record(4, 5, 6, 7),
            header.size() + 13 + 12);
    rejects("nan.ply", header + record(1, std::nanf(""), 3, 0) + record(4, 5, 6, 1), header.size());
    rejects("notply.ply", "hello\n", 0);
    std::string no_source = header;
    no_source.replace(no_source.find("property uchar source\n"), 22, "property uchar other\n");
    rejects("nosource.ply", no_source + record(1, 2, 3, 0) + record(4, 5, 6, 1), 0);
  }
};

QTEST_APPLESS_MAIN(TestObservedSurface)
#include "test_observed_surface.moc"
