// PhasedProgress: each phase's 0..1 lands in its band of the outer bar, messages carry
// the phase's name, and a cancel of the outer Progress stops a phase (update() throws,
// checkCancelled() sees it).
#include <QtTest/QtTest>
#include <vector>

#include "core/common/error.hpp"
#include "core/common/progress.hpp"

using namespace wl;

class TestPhasedProgress : public QObject {
  Q_OBJECT
 private slots:
  void phasesReportIntoTheirBands() {
    std::vector<std::pair<double, std::string>> seen;
    Progress outer([&](const std::string&, double f, const std::string& m) {
      seen.push_back({f, m});
    });
    PhasedProgress phases(outer);
    Progress& a = phases.phase(0.0, 0.2, "normals");
    a.update(50, 100, "half");
    Progress& b = phases.phase(0.2, 1.0, "mesher");
    b.update(1, 4);
    b.update(9, 4);  // beyond 1 is held at the band's end
    b.message("solving");
    QCOMPARE(seen.size(), std::size_t(6));
    QCOMPARE(seen[0].first, 0.0);
    QCOMPARE(seen[0].second, std::string("normals"));
    QCOMPARE(seen[1].first, 0.1);
    QCOMPARE(seen[1].second, std::string("normals: half"));
    QCOMPARE(seen[2].first, 0.2);
    QCOMPARE(seen[3].first, 0.4);
    QCOMPARE(seen[3].second, std::string("mesher"));
    QCOMPARE(seen[4].first, 1.0);
    QCOMPARE(seen[5].first, -1.0);  // a message keeps the bar where it is
    QCOMPARE(seen[5].second, std::string("mesher: solving"));
  }

  void cancelReachesThePhase() {
    Progress outer;
    PhasedProgress phases(outer);
    Progress& p = phases.phase(0.0, 1.0, "work");
    p.update(1, 10);
    outer.cancel();
    QVERIFY(p.cancelled());
    QVERIFY_THROWS_EXCEPTION(CancelledError, p.checkCancelled());
    QVERIFY_THROWS_EXCEPTION(CancelledError, p.update(2, 10));
    QVERIFY_THROWS_EXCEPTION(CancelledError, phases.phase(0.5, 1.0, "next"));
  }
};

QTEST_APPLESS_MAIN(TestPhasedProgress)
#include "test_phased_progress.moc"
