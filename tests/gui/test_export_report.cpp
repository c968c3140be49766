// File > Export Report... (docs/user-guide.md "Export Report"): the action exists, is
// disabled until a result is shown, and writes the same PDF as `waterline-cli report`
// through the real QFileDialog (answered by the test); a file name without .pdf gets it.
#include <QAction>
#include <QFileDialog>
#include <QStatusBar>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/gui/main_window.hpp"
#include "tests/common/test_support.hpp"
#include "tests/gui/gui_fixture.hpp"

using wl::gui::MainWindow;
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

    const fs::path dir = wl::test::scratchDir("export_report_out");
    answerFileDialog(dir / "inspection");  // no extension: .pdf is added
    action->trigger();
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

 private:
  fs::path out_;
};

QTEST_MAIN(TestExportReport)
#include "test_export_report.moc"
