// The Measure tool in the real window under Xvfb: a scan folder as the project's input and
// a small result (a mesh whose vertices lie on a known 0.4 m grid) shown over it; clicks
// at the screen positions of known vertices (projected with the renderer's world-to-clip
// transform) give a distance, a point's coordinates and a polyline length equal to the
// known ones; a click on empty space adds nothing and says so; Esc drops a measurement
// under way; add, rename and delete are single undo steps; the dock's table, highlight and
// copy; and the measurements come back from a saved project in a new window. The dock's
// characteristic lengths: metrics.json's L, W, D and ratios for a result evaluated against
// its truth, and for one that was not, what to run and the mesh's extent.
#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QDockWidget>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStatusBar>
#include <QTableView>
#include <QTableWidget>
#include <QUndoStack>
#include <cstdlib>
#include <fstream>
#include <memory>

#include "app/gui/main_window.hpp"
#include "app/gui/measure_tool.hpp"
#include "app/gui/measurements.hpp"
#include "app/gui/measurements_panel.hpp"
#include "app/gui/project_document.hpp"
#include "app/gui/project_session.hpp"
#include "core/io/pcd.hpp"
#include "core/io/ply.hpp"
#include "core/project/project_file.hpp"
#include "tests/gui/gui_fixture.hpp"
#include "widgets/measure_geometry.hpp"
#include "widgets/measurement_overlay.hpp"

namespace fs = std::filesystem;
using wl::gui::MainWindow;
using wl::gui::Measurement;
using wl::gui::MeasurementModel;
using wl::test::gui::child;
using wl::test::gui::showExposed;

namespace {

constexpr double kSpacing = 0.4;  // the mesh's vertex grid, m
constexpr float kMeshZ = 1.5f;

// The input: one scan of a few points (the result below is what is measured on).
fs::path writeScanFolder() {
  const fs::path dir = wl::test::scratchDir("measure_scans");
  wl::PointCloud c;
  for (int i = 0; i < 10; ++i) c.points.emplace_back(0.3f * i, 0.0f, 0.0f);
  wl::writePcd(dir / "scan_000.pcd", c);
  std::ofstream(dir / "timestamps.txt") << "100.0\n";
  return dir;
}

// The result: a flat mesh 8 x 6 m at z = kMeshZ, vertices every kSpacing.
constexpr int kNx = 21, kNy = 16;
Eigen::Vector3d vertex(int i, int j) {
  return {static_cast<float>(kSpacing * i), static_cast<float>(kSpacing * j), kMeshZ};
}
fs::path writeResult() {
  const fs::path dir = wl::test::scratchDir("measure_result");
  wl::TriangleMesh mesh;
  for (int j = 0; j < kNy; ++j)
    for (int i = 0; i < kNx; ++i) {
      const Eigen::Vector3d v = vertex(i, j);
      mesh.vertices.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()), kMeshZ);
    }
  for (int j = 0; j + 1 < kNy; ++j)
    for (int i = 0; i + 1 < kNx; ++i) {
      const int a = j * kNx + i;
      mesh.faces.emplace_back(a, a + 1, a + kNx);
      mesh.faces.emplace_back(a + 1, a + kNx + 1, a + kNx);
    }
  wl::writePlyMesh(dir / "mesh.ply", mesh);
  return dir;
}

QPoint screenOf(MainWindow& w, const Eigen::Vector3d& p) {
  const auto s = w.viewport()->worldToWidget(
      QVector3D(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  return s ? QPoint(static_cast<int>(s->x()), static_cast<int>(s->y())) : QPoint(-1, -1);
}

void clickAt(MainWindow& w, const QPoint& p) {
  QTest::mouseClick(w.viewport(), Qt::LeftButton, Qt::NoModifier, p);
  QTest::qWait(10);
}

// Pixels of the overlay's colours in the viewport: its markers and lines (cyan 0x4df2ff),
// the highlighted measurement (yellow 0xffe61a). The mesh is a warm grey, the background
// dark blue-grey: neither comes within 40 levels of both.
struct OverlayPixels {
  long cyan = 0, yellow = 0;
};
OverlayPixels overlayPixels(const QImage& img) {
  OverlayPixels n;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = img.pixel(x, y);
      const int r = qRed(p), g = qGreen(p), b = qBlue(p);
      if (r < 130 && g > 200 && b > 215) ++n.cyan;
      if (r > 215 && g > 195 && b < 90) ++n.yellow;
    }
  return n;
}

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol) {
  return (a - b).norm() <= tol;
}

// The picked points are the mesh's stored vertices (floats): exact to float precision.
constexpr double kPickTolerance = 1e-5;

fs::path g_scans, g_result;

struct Window {
  std::unique_ptr<MainWindow> w = std::make_unique<MainWindow>();
  MeasurementModel* model() const { return w->document()->measurements(); }
};

}  // namespace

class TestMeasure : public QObject {
  Q_OBJECT
 public:
  static void initMain() { wl::test::gui::prepareApplication(); }

 private slots:
  void initTestCase() {
    wl::test::gui::isolateSettings();
    QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
    g_scans = writeScanFolder();
    g_result = writeResult();
  }

  void measureUndoSaveReopen() {
    Window win;
    MainWindow& w = *win.w;
    QVERIFY(showExposed(w, QSize(1200, 800)));
    QString error;
    QVERIFY2(w.openInput(g_scans, &error), qPrintable(error));
    QVERIFY2(w.openResult(g_result, &error), qPrintable(error));
    w.viewport()->setViewPreset(wl::widgets::ViewPreset::Top);
    QTest::qWait(50);
    MeasurementModel* model = win.model();
    QCOMPARE(model->count(), 0);

    // The grid's neighbours are far apart on the screen compared with the pick radius
    // (6 px) and the half-pixel a click is off the projection: the nearest shown point to
    // the click is the vertex aimed at, so the picked point is that vertex exactly.
    const QPoint s00 = screenOf(w, vertex(3, 3)), s10 = screenOf(w, vertex(4, 3));
    QVERIFY2((s10 - s00).manhattanLength() > 20, "grid too dense on the screen for the test");

    // The toolbar toggle and the kind: Distance is the default; M toggles it.
    auto* toggle = child<QAction>(w, "actionMeasure");
    QVERIFY(!toggle->isChecked());
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    w.viewport()->setFocus();
    QTest::keyClick(w.viewport(), Qt::Key_M);
    QVERIFY(toggle->isChecked());
    QVERIFY(child<QAction>(w, "actionMeasureDistance")->isChecked());

    // Distance between two known vertices.
    const Eigen::Vector3d a = vertex(2, 3), b = vertex(17, 12);
    clickAt(w, screenOf(w, a));
    QCOMPARE(model->count(), 0);  // one point of two
    QCOMPARE(w.measureTool()->pending().size(), std::size_t{1});
    clickAt(w, screenOf(w, b));
    QCOMPARE(model->count(), 1);
    const Measurement& d = model->at(0);
    QCOMPARE(d.kind, Measurement::Kind::Distance);
    QVERIFY(near(d.points[0], a, kPickTolerance));
    QVERIFY(near(d.points[1], b, kPickTolerance));
    const double known = (b - a).norm();  // 15 x 0.4 by 9 x 0.4: 6.997 m
    QVERIFY(std::abs((d.points[1] - d.points[0]).norm() - known) < 2 * kPickTolerance);
    QCOMPARE(d.name, QStringLiteral("Distance 1"));
    auto* table = child<QTableView>(w, "measurementTable");
    QCOMPARE(table->model()->rowCount(), 1);
    const QString value = table->model()->index(0, MeasurementModel::ValueColumn).data().toString();
    QVERIFY2(value.startsWith(QString::number(known, 'f', 3) + " m"), qPrintable(value));
    QVERIFY2(value.contains(QString::number(b.x() - a.x(), 'f', 3)), qPrintable(value));
    QVERIFY2(w.statusBar()->currentMessage().contains(QString::number(known, 'f', 3)),
             qPrintable(w.statusBar()->currentMessage()));
    auto* overlay = child<wl::widgets::MeasurementOverlay>(w, "measurementOverlay");
    QCOMPARE(overlay->labelCount(), 1);
    // Drawn: the two markers and the line between them (7 m across ~500 px).
    const OverlayPixels drawn = overlayPixels(wl::test::gui::grabViewport(w));
    qInfo("overlay pixels with one distance: cyan %ld, yellow %ld", drawn.cyan, drawn.yellow);
    QVERIFY(drawn.cyan > 300);
    QCOMPARE(drawn.yellow, 0L);

    // A click on empty space (the top-left corner, beyond the mesh) adds nothing.
    clickAt(w, QPoint(3, 3));
    QCOMPARE(model->count(), 0 + 1);
    QVERIFY(w.measureTool()->pending().empty());
    QVERIFY2(w.statusBar()->currentMessage().contains("No point there"),
             qPrintable(w.statusBar()->currentMessage()));

    // Undo removes it, redo brings it back.
    QUndoStack* undo = w.document()->undoStack();
    undo->undo();
    QCOMPARE(model->count(), 0);
    QCOMPARE(overlay->labelCount(), 0);
    QCOMPARE(overlayPixels(wl::test::gui::grabViewport(w)).cyan, 0L);  // gone from the view
    undo->redo();
    QCOMPARE(model->count(), 1);
    QVERIFY(near(model->at(0).points[1], b, kPickTolerance));
    QVERIFY(w.isWindowModified());

    // Esc drops a measurement under way, a second Esc turns the tool off.
    clickAt(w, screenOf(w, a));
    QCOMPARE(w.measureTool()->pending().size(), std::size_t{1});
    QTest::keyClick(w.viewport(), Qt::Key_Escape);
    QVERIFY(w.measureTool()->pending().empty());
    QVERIFY(toggle->isChecked());
    QTest::keyClick(w.viewport(), Qt::Key_Escape);
    QVERIFY(!toggle->isChecked());
    clickAt(w, screenOf(w, a));  // the tool is off: a click measures nothing
    QCOMPARE(model->count(), 1);

    // A point's coordinates (choosing the kind turns the tool on).
    child<QAction>(w, "actionMeasurePoint")->trigger();
    QVERIFY(toggle->isChecked());
    const Eigen::Vector3d c = vertex(10, 7);
    clickAt(w, screenOf(w, c));
    QCOMPARE(model->count(), 2);
    QCOMPARE(model->at(1).kind, Measurement::Kind::Point);
    QVERIFY(near(model->at(1).points[0], c, kPickTolerance));

    // A polyline: three clicks and Enter, then two clicks ended by a double-click.
    child<QAction>(w, "actionMeasurePolyline")->trigger();
    const Eigen::Vector3d p0 = vertex(1, 1), p1 = vertex(5, 1), p2 = vertex(5, 10);
    for (const auto& p : {p0, p1, p2}) clickAt(w, screenOf(w, p));
    QCOMPARE(model->count(), 2);
    QTest::keyClick(w.viewport(), Qt::Key_Return);
    QCOMPARE(model->count(), 3);
    const Measurement& pl = model->at(2);
    QCOMPARE(pl.points.size(), std::size_t{3});
    QVERIFY(std::abs(wl::widgets::polylineLength(pl.points) - (4 * kSpacing + 9 * kSpacing)) <
            3 * kPickTolerance);
    // A real double-click is press, release, double-click, release (QTest's widget
    // mouseDClick sends the double-click event only): its first click picks the point.
    clickAt(w, screenOf(w, p0));
    clickAt(w, screenOf(w, p2));
    QTest::mouseDClick(w.viewport(), Qt::LeftButton, Qt::NoModifier, screenOf(w, p2));
    QTest::mouseRelease(w.viewport(), Qt::LeftButton, Qt::NoModifier, screenOf(w, p2));
    QCOMPARE(model->count(), 4);
    QCOMPARE(model->at(3).points.size(), std::size_t{2});
    QVERIFY(near(model->at(3).points[1], p2, kPickTolerance));

    // Rename in the table: one undo step.
    // (a double-click on the name opens its editor; type, Enter)
    const QModelIndex name0 = model->index(0, MeasurementModel::NameColumn);
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier,
                      table->visualRect(name0).center());
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, Qt::NoModifier,
                       table->visualRect(name0).center());
    auto* editor = table->viewport()->findChild<QLineEdit*>();
    QVERIFY2(editor && editor->isVisible(), "no name editor after a double-click");
    QCOMPARE(editor->text(), QStringLiteral("Distance 1"));
    editor->selectAll();
    QTest::keyClicks(editor, "Pier span");
    QTest::keyClick(editor, Qt::Key_Return);
    QTest::qWait(20);  // the delegate commits through a queued call
    QCOMPARE(model->at(0).name, QStringLiteral("Pier span"));
    undo->undo();
    QCOMPARE(model->at(0).name, QStringLiteral("Distance 1"));
    undo->redo();
    QCOMPARE(model->at(0).name, QStringLiteral("Pier span"));

    // Select to highlight; delete (undoable); copy as text.
    table->selectRow(2);
    QCOMPARE(overlay->highlighted(), 2);
    const OverlayPixels hi = overlayPixels(wl::test::gui::grabViewport(w));
    QVERIFY2(hi.yellow > 300, qPrintable(QString::number(hi.yellow)));
    if (const char* shot = std::getenv("WATERLINE_MEASURE_SCREENSHOT")) w.grab().save(shot);
    QTest::mouseClick(child<QPushButton>(w, "deleteMeasurement"), Qt::LeftButton);
    QCOMPARE(model->count(), 3);
    undo->undo();
    QCOMPARE(model->count(), 4);
    QCOMPARE(model->at(2).points.size(), std::size_t{3});
    table->clearSelection();
    QTest::mouseClick(child<QPushButton>(w, "copyMeasurements"), Qt::LeftButton);
    const QString text = QApplication::clipboard()->text();
    QVERIFY2(text.contains("Pier span\tDistance\t" + QString::number(known, 'f', 3)),
             qPrintable(text));
    QCOMPARE(text.count('\n'), 3);  // four rows
    // The keys in the list: Ctrl+C copies the selected row only, Delete deletes it.
    table->setFocus();
    table->selectRow(1);
    QTest::keyClick(table, Qt::Key_C, Qt::ControlModifier);
    const QString one = QApplication::clipboard()->text();
    QVERIFY2(one.startsWith("Point 1\t") && !one.contains('\n'), qPrintable(one));
    QTest::keyClick(table, Qt::Key_Delete);
    QCOMPARE(model->count(), 3);
    undo->undo();
    QCOMPARE(model->count(), 4);
    QCOMPARE(model->at(1).name, QStringLiteral("Point 1"));

    // Save, then reopen the project in a new window: the measurements are there.
    const fs::path file = wl::test::scratchDir("measure_project") / "measured.wlproj";
    QVERIFY2(w.session()->saveTo(file, &error), qPrintable(error));
    QCOMPARE(wl::readProjectFile(file).measurements.size(), std::size_t{4});
    const std::vector<Measurement> saved = model->measurements();
    QVERIFY(w.close());
    win.w.reset();

    Window win2;
    QVERIFY(showExposed(*win2.w, QSize(1200, 800)));
    QVERIFY2(win2.w->session()->openProject(file, &error), qPrintable(error));
    MeasurementModel* m2 = win2.model();
    QCOMPARE(m2->count(), 4);
    for (int i = 0; i < 4; ++i) {
      QCOMPARE(m2->at(i).name, saved[static_cast<std::size_t>(i)].name);
      QCOMPARE(m2->at(i).kind, saved[static_cast<std::size_t>(i)].kind);
      QCOMPARE(m2->at(i).points.size(), saved[static_cast<std::size_t>(i)].points.size());
      for (std::size_t k = 0; k < m2->at(i).points.size(); ++k)
        QVERIFY(near(m2->at(i).points[k], saved[static_cast<std::size_t>(i)].points[k], 1e-12));
    }
    QCOMPARE(child<wl::widgets::MeasurementOverlay>(*win2.w, "measurementOverlay")->labelCount(),
             4);
    QCOMPARE(child<QTableView>(*win2.w, "measurementTable")->model()->rowCount(), 4);
    QVERIFY(!win2.w->isWindowModified());
    QVERIFY(!win2.w->document()->undoStack()->canUndo());  // opening is not an edit
    QVERIFY(win2.w->close());
  }

  void characteristicLengthsOfTheResult() {
    Window win;
    MainWindow& w = *win.w;
    QVERIFY(showExposed(w, QSize(1200, 800)));
    QString error;
    QVERIFY2(w.openInput(g_scans, &error), qPrintable(error));
    // The scan's points are picked too (a cloud layer): the fourth of them, 0.9 m along x.
    w.viewport()->setViewPreset(wl::widgets::ViewPreset::Top);
    const Eigen::Vector3d q(0.9f, 0.0f, 0.0f);
    const auto on_scan = w.viewport()->pickShownPoint(screenOf(w, q));
    QVERIFY(on_scan);
    QVERIFY(near(Eigen::Vector3d(on_scan->x(), on_scan->y(), on_scan->z()), q, kPickTolerance));
    auto* box = child<QGroupBox>(w, "characteristicLengths");
    QVERIFY(!box->isVisibleTo(&w));  // no result shown
    // Not evaluated: no metrics.json beside the mesh.
    QVERIFY2(w.openResult(g_result, &error), qPrintable(error));
    QVERIFY(box->isVisibleTo(&w));
    auto* table = child<QTableWidget>(w, "characteristicLengthsTable");
    QVERIFY(!table->isVisibleTo(&w));
    const QString note = child<QLabel>(w, "characteristicLengthsNote")->text();
    QVERIFY2(note.contains("waterline-cli evaluate") && note.contains("8.00 x 6.00 x 0.00 m"),
             qPrintable(note));

    // Evaluated: the lengths and ratios as `evaluate` wrote them (metrics_json.cpp's keys).
    const fs::path dir = wl::test::scratchDir("measure_result_evaluated");
    fs::copy_file(g_result / "mesh.ply", dir / "mesh.ply");
    std::ofstream(dir / "metrics.json")
        << R"({"ratio_error_pct": 2.19, "ratio_error_observed_pct": 0.5, "details": {)"
        << R"("lengths_reconstruction": {"L_m": 48.06, "W_m": 8.35, "D_m": 3.51},)"
        << R"("lengths_truth_measured": {"L_m": 48.06, "W_m": 8.0, "D_m": 3.51}}})";
    QVERIFY2(w.openResult(dir, &error), qPrintable(error));
    QVERIFY(table->isVisibleTo(&w));
    auto cell = [&](int r, int c) { return table->item(r, c)->text(); };
    QCOMPARE(cell(0, 0), QStringLiteral("48.06"));
    QCOMPARE(cell(1, 0), QStringLiteral("8.35"));
    QCOMPARE(cell(2, 1), QStringLiteral("3.51"));
    QCOMPARE(cell(3, 0), QString::number(48.06 / 8.35, 'f', 3));  // L/W
    QCOMPARE(cell(3, 1), QString::number(48.06 / 8.0, 'f', 3));
    QCOMPARE(cell(4, 0), QString::number(48.06 / 3.51, 'f', 3));  // L/D
    const QString note2 = child<QLabel>(w, "characteristicLengthsNote")->text();
    QVERIFY2(note2.contains("2.19 %") && note2.contains("0.50 %"), qPrintable(note2));
    // A new input clears the result and its lengths.
    QVERIFY2(w.openInput(g_scans, &error), qPrintable(error));
    QVERIFY(!box->isVisibleTo(&w));
    QVERIFY(w.close());
  }
};

QTEST_MAIN(TestMeasure)
#include "test_measure.moc"
