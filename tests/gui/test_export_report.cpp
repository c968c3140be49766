// File > Export Report... (docs/user-guide.md "Inspection report"): the action exists, is
// disabled until a result is shown, and writes the same PDF as `waterline-cli report`
// through the real QFileDialog (answered by the test); a file name without .pdf gets it.
// The report is written in the background: a timer on the GUI thread keeps ticking while
// it is written, and Cancel in its progress dialog ends it within a second with no file.
#include <QAction>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTimer>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/gui/main_window.hpp"
#include "app/gui/report_export.hpp"
#include "tests/common/test_support.hpp"
#include "tests/gui/gui_fixture.hpp"

using wl::gui::MainWindow;
using wl::gui::ReportExport;
using wl::test::gui::child;
namespace fs = std::filesystem;

namespace {

// Answers the next QFileDialog the code under test opens with file.
void answerFileDialog(const fs::path& file) {
  wl::test::gui::whenModal<QFileDialog>([file](QFileDialog* d) {
    d->selectFile(QString::fromStdString(file.string()));
    static_cast<QDialog*>(d)->accept();  // QFileDialog::accept, public through QDialog
  });
}

std::string head(const fs::path& f, std::size_t n) {
  std::ifstream in(f, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), std::streamsize(n));
  s.resize(std::size_t(in.gcount()));
  return s;
}

}  // namespace

class TestExportReport : public QObject {
  Q_OBJECT
 public:
  static void initMain() { wl::test::gui::prepareApplication(); }

 private slots:
  void initTestCase() {
    wl::test::gui::isolateSettings();
    QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
    const fs::path mission = wl::test::gui::tinyJettyMission("export_report_mission", 7, 2000);
    out_ = wl::test::gui::reconstructForTest(mission, "export_report_result", 0.5, 7);
    QVERIFY(fs::exists(out_ / "report.json"));
  }

  void exportReportWritesThePdf() {
    MainWindow w;
    QVERIFY(wl::test::gui::showExposed(w));
    auto* action = child<QAction>(w, "exportReportAction");
    QVERIFY(!action->isEnabled());  // nothing shown yet
    QString error;
    QVERIFY2(w.openResult(out_, &error), qPrintable(error));
    QVERIFY(action->isEnabled());

    auto* report = child<ReportExport>(w, "reportExport");
    QSignalSpy ended(report, &ReportExport::reportEnded);

    // The GUI thread's event loop while the report is written: a 20 ms timer's ticks, and
    // the longest time between two of them.
    QElapsedTimer clock;
    qint64 last = 0, longest = 0;
    int ticks = 0;
    QTimer ticker;
    ticker.setInterval(20);
    connect(&ticker, &QTimer::timeout, [&] {
      const qint64 now = clock.elapsed();
      longest = std::max(longest, now - last);
      last = now;
      ++ticks;
    });

    const fs::path dir = wl::test::scratchDir("export_report_out");
    answerFileDialog(dir / "inspection");  // no extension: .pdf is added
    action->trigger();
    QVERIFY(report->isRunning());
    QVERIFY(!action->isEnabled());  // one report at a time
    QVERIFY(child<QProgressDialog>(w, "reportProgressDialog")->isVisible());
    clock.start();
    ticker.start();
    QVERIFY(wl::test::gui::waitForSignal(ended, 120000));
    const qint64 took = clock.elapsed();
    ticker.stop();
    QVERIFY2(ended.first().first().toBool(), qPrintable(report->lastError()));
    qInfo("report written in %lld ms; GUI timer: %d ticks, longest gap %lld ms", took, ticks,
          longest);
    // Written on the GUI thread, the whole report was one gap (no tick at all); now the
    // longest gap is one model view (the occupancy grid's, 0.3 to 0.7 s here).
    QVERIFY2(longest < took * 4 / 5, qPrintable(QString::number(longest)));
    QVERIFY2(ticks >= 5, qPrintable(QString::number(ticks)));
    QVERIFY(action->isEnabled());
    const fs::path pdf = dir / "inspection.pdf";
    QVERIFY(fs::exists(pdf));
    QCOMPARE(head(pdf, 5), std::string("%PDF-"));
    QVERIFY(fs::file_size(pdf) > 20000);
    const QString status = w.statusBar()->currentMessage();
    QVERIFY2(status.contains(QStringLiteral("inspection.pdf")), qPrintable(status));
    QVERIFY2(!status.contains(QStringLiteral("no model views")), qPrintable(status));
    // The file holds the model's pictures: the views are the large part of it.
    QVERIFY2(fs::file_size(pdf) > 200000, qPrintable(QString::number(fs::file_size(pdf))));
  }

  void cancelledReportLeavesNoFile_data() {
    // The progress dialog's text when Cancel is clicked: empty for at once (reading).
    QTest::addColumn<QString>("phase");
    QTest::newRow("while reading") << QString();
    QTest::newRow("while rendering the views") << "Rendering the model views (1 of";
    QTest::newRow("while writing the pages") << "Writing the pages";
  }

  void cancelledReportLeavesNoFile() {
    QFETCH(QString, phase);
    MainWindow w;
    QVERIFY(wl::test::gui::showExposed(w));
    QString error;
    QVERIFY2(w.openResult(out_, &error), qPrintable(error));
    auto* report = child<ReportExport>(w, "reportExport");
    QSignalSpy ended(report, &ReportExport::reportEnded);
    const fs::path dir = wl::test::scratchDir("export_report_cancel");
    const fs::path pdf = dir / "cancelled.pdf";
    QVERIFY2(report->start(pdf, &error), qPrintable(error));
    auto* dialog = child<QProgressDialog>(w, "reportProgressDialog");
    QPushButton* cancel = dialog->findChild<QPushButton*>();
    QVERIFY(cancel);
    // A timer clicks Cancel once the dialog shows the phase: it runs in whatever event
    // loop is turning then (the views' own, between two of them).
    QElapsedTimer t;
    QString clicked_at;
    QTimer clicker;
    clicker.setInterval(5);
    connect(&clicker, &QTimer::timeout, [&] {
      if (!dialog->labelText().startsWith(phase)) return;
      clicked_at = dialog->labelText();
      clicker.stop();
      t.start();
      cancel->click();
    });
    clicker.start();
    QVERIFY(wl::test::gui::waitForSignal(ended, 60000));
    QVERIFY2(!clicked_at.isEmpty(), "the report ended before the phase");
    qInfo("cancelled at '%s': ended %lld ms later", qPrintable(clicked_at), t.elapsed());
    QVERIFY2(t.elapsed() < 1000, qPrintable(QString::number(t.elapsed())));
    QVERIFY(!ended.first().first().toBool());
    QVERIFY(!report->isRunning());
    QVERIFY(!fs::exists(pdf));
    QVERIFY(fs::is_empty(dir));  // no temporary file either
    QVERIFY2(w.statusBar()->currentMessage().contains(QStringLiteral("cancelled")),
             qPrintable(w.statusBar()->currentMessage()));
  }

 private:
  fs::path out_;
};

QTEST_MAIN(TestExportReport)
#include "test_export_report.moc"
