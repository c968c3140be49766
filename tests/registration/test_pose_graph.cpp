// The pose graph (core/registration/pose_graph.hpp) against known answers: exact
// measurements from a perturbed start recover the true poses; a wrong loop closure is
// switched off; noisy measurements are averaged.
#include <QtTest>
#include <random>

#include "core/registration/pose_graph.hpp"

using namespace wl;

namespace {

// 24 poses around a 20 m circle, rolling and pitching like a kayak in waves.
std::vector<Pose> truthLoop() {
  std::vector<Pose> out;
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * M_PI * k / 24;
    out.push_back(poseFromXyzRpyDeg({20 * std::cos(a), 20 * std::sin(a), 0.3 * std::sin(3 * a)},
                                    {8 * std::sin(2 * a), 5 * std::cos(a), a * 180 / M_PI + 90}));
  }
  return out;
}

// A pairwise registration's information: 0.2 degree and 2 cm standard deviations.
Matrix6d information() {
  Vector6d d;
  const double sr = 0.2 * M_PI / 180, st = 0.02;
  d << 1 / (sr * sr), 1 / (sr * sr), 1 / (sr * sr), 1 / (st * st), 1 / (st * st), 1 / (st * st);
  return d.asDiagonal();
}

std::vector<PoseGraphEdge> edgesOf(const std::vector<Pose>& T, bool loops) {
  std::vector<PoseGraphEdge> e;
  const std::size_t n = T.size();
  for (std::size_t i = 0; i + 1 < n; ++i)
    e.push_back({i, i + 1, T[i].inverse() * T[i + 1], information()});
  if (loops)
    for (std::size_t i = 0; i + 12 < n; i += 3)
      e.push_back({i, i + 12, T[i].inverse() * T[i + 12], information()});
  e.push_back({0, n - 1, T[0].inverse() * T[n - 1], information()});
  return e;
}

double worstError(const std::vector<Pose>& a, const std::vector<Pose>& b) {
  double w = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    w = std::max(w, (a[k].translation() - b[k].translation()).norm());
  return w;
}

}  // namespace

class TestPoseGraph : public QObject {
  Q_OBJECT
 private slots:
  void exactMeasurementsRecoverTheTruth() {
    const std::vector<Pose> truth = truthLoop();
    std::vector<Pose> start = truth;
    std::mt19937 rng(3);
    std::normal_distribution<double> n(0, 1);
    // Drift: every pose off by an accumulating 0.3 m / 2 degrees per step.
    for (std::size_t k = 1; k < start.size(); ++k)
      start[k] = start[k] * poseFromXyzRpyDeg({0.3 * n(rng), 0.3 * n(rng), 0.1 * n(rng)},
                                              {2 * n(rng), 2 * n(rng), 2 * n(rng)});
    const PoseGraphResult r = optimisePoseGraph(start, edgesOf(truth, true));
    qInfo("iterations %d, cost %.3g -> %.3g, worst error %.2e m", r.iterations, r.initial_cost,
          r.final_cost, worstError(r.poses, truth));
    // Exact measurements: the optimum is the truth; Gauss-Newton from a few decimetres
    // and degrees off converges to it to numerical precision.
    QVERIFY(worstError(r.poses, truth) < 1e-6);
    QVERIFY(r.iterations < 15);
    QCOMPARE(r.outliers, std::size_t{0});
  }

  void aWrongLoopClosureIsSwitchedOff() {
    const std::vector<Pose> truth = truthLoop();
    std::vector<PoseGraphEdge> e = edgesOf(truth, true);
    // One loop closure 3 m and 20 degrees off (a pillar row aliased).
    e.push_back({5, 17, truth[5].inverse() * truth[17] * poseFromXyzRpyDeg({3, 0, 0}, {0, 0, 20}),
                 information()});
    const PoseGraphResult r = optimisePoseGraph(truth, e);
    qInfo("outliers %zu, last active %d, iterations %d", r.outliers, int(r.active.back()),
          r.iterations);
    QVERIFY(!r.active.back());
    QVERIFY2(worstError(r.poses, truth) < 1e-6,
             qPrintable(QString::number(worstError(r.poses, truth))));
  }

  void noisyMeasurementsAreAveraged() {
    const std::vector<Pose> truth = truthLoop();
    std::vector<PoseGraphEdge> e = edgesOf(truth, true);
    std::mt19937 rng(5);
    std::normal_distribution<double> n(0, 1);
    for (auto& x : e)
      x.measured = x.measured * poseFromXyzRpyDeg({0.02 * n(rng), 0.02 * n(rng), 0.02 * n(rng)},
                                                  {0.1 * n(rng), 0.1 * n(rng), 0.1 * n(rng)});
    // Dead reckoning along the chain alone accumulates the noise; the graph with loops
    // stays within a few centimetres (2 cm, 0.1 degree per edge at 20 m lever arms).
    std::vector<Pose> chain{truth[0]};
    for (std::size_t k = 0; k + 1 < truth.size(); ++k)
      chain.push_back(chain.back() * e[k].measured);
    const PoseGraphResult r = optimisePoseGraph(chain, e);
    qInfo("dead reckoning worst %.3f m, graph worst %.3f m", worstError(chain, truth),
          worstError(r.poses, truth));
    QVERIFY(worstError(r.poses, truth) < 0.5 * worstError(chain, truth));
    QVERIFY(worstError(r.poses, truth) < 0.15);
  }
};

QTEST_GUILESS_MAIN(TestPoseGraph)
#include "test_pose_graph.moc"
