// `waterline RESULT_DIR --layers ... --occupancy-threshold P --view iso|top|side
// --screenshot FILE.png [--screenshot-viewport]` (the docs' figures), under Xvfb:
// - a synthetic occupancy grid whose probability rises along x is drawn blue at low x and
//   red at high x (seed paper Fig. 18: low probability blue, high red), from the top and
//   from the side, and raising the threshold removes the blue voxels, not the red ones;
// - a result folder written by the real pipeline on a tiny simulated jetty opens as a
//   result, applyResultView() (the command line's code path) checks exactly the named
//   boxes of the Layers dock, its voxels give blue and red pixels, hidden layers leave
//   the image and the mesh replaces them;
// - colour by source (the Layers dock's box, --colour-by-source): the same ramp with the
//   sonar's voxels at low x and the LiDAR's at high x turns red on the left and blue on
//   the right (by probability it is the other way round), a mesh's vertices likewise;
// - the waterline binary: exit codes of bad --layers / --view, a cropped viewport PNG.
#include <QCheckBox>
#include <QElapsedTimer>
#include <QListWidgetItem>
#include <QProcess>
#include <QSlider>
#include <QStandardPaths>

#include "app/gui/layers_panel.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/reconstruction_layers.hpp"
#include "app/gui/result_view.hpp"
#include "app/gui/screenshot.hpp"
#include "core/common/progress.hpp"
#include "core/io/ply.hpp"
#include "core/pipeline/pipeline.hpp"
#include "tests/common/occupancy_ramp.hpp"
#include "tests/common/test_support.hpp"
#include "tests/gui/gui_fixture.hpp"
#include "tests/widgets/viewport_test_support.hpp"
#include "widgets/layer_list.hpp"
#include "widgets/mesh_layer.hpp"
#include "widgets/occupancy_layer.hpp"

using wl::gui::LayersPanel;
using wl::gui::MainWindow;
using wl::gui::ReconstructionLayers;
using wl::gui::ResultViewOptions;
using wl::test::gui::child;
using wl::widgets::ViewPreset;

namespace {

QImage grab(const MainWindow& w) { return wl::test::gui::grabViewport(w); }

ReconstructionLayers* reconstructionLayers(const MainWindow& w) {
  return child<ReconstructionLayers>(w, "reconstructionLayers");
}

// Pixels of the CoolWarm map's two ends. Its low end is 0x3b4cc0 and its high end
// 0xb40426; shading scales the channels but keeps their order, and the map's middle
// (0xdddddd, grey) and the dark blue-grey background are neither (margins of 40 levels).
struct Hues {
  long blue = 0, red = 0;
  double blue_x = 0, red_x = 0;  // mean column of each
};

Hues hues(const QImage& img) {
  Hues h;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = img.pixel(x, y);
      const int r = qRed(p), g = qGreen(p), b = qBlue(p);
      if (b > r + 40 && b > g + 40)
        ++h.blue, h.blue_x += x;
      else if (r > b + 40 && r > g + 40)
        ++h.red, h.red_x += x;
    }
  if (h.blue) h.blue_x /= static_cast<double>(h.blue);
  if (h.red) h.red_x /= static_cast<double>(h.red);
  return h;
}

QStringList checkedKeys(MainWindow& w) {
  QStringList out;
  auto* panel = child<LayersPanel>(w, "layersPanel");
  for (const QString& k : panel->layerKeys()) {
    QListWidgetItem* item = panel->layerList()->item(panel->layerForKey(k));
    if (!item)
      qWarning() << "no row for layer" << k << panel->layerKeys();
    else if (item->checkState() == Qt::Checked)
      out << k;
  }
  return out;
}

}  // namespace

class TestResultView : public QObject {
  Q_OBJECT
 public:
  static void initMain() { wl::test::gui::prepareApplication(); }

 private slots:
  void initTestCase() {
    wl::test::gui::isolateSettings();
    // A 40 x 8 x 3 block of 0.1 m voxels, P rising from 0.5 to 0.97 along x (the range of
    // an export at threshold 0.5 with OctoMap's clamp_max 0.971).
    block_ = wl::test::scratchDir("result_view_block");
    wl::test::writeOccupancyRampResult(block_, 40, 8, 3);

    // The real pipeline on a 3 s simulated jetty (every other scan, small Poisson depth).
    // Half the LiDAR's firings: still ~50k returns per scan.
    mission_ = wl::test::gui::tinyJettyMission("result_view_mission", 11, 2000);
    QElapsedTimer t;
    t.start();
    out_ = wl::test::gui::reconstructForTest(mission_, "result_view_out", 0.2, 7);
    qInfo() << "pipeline" << t.elapsed() << "ms";
    QVERIFY(std::filesystem::exists(out_ / "occupancy.ply"));
    QVERIFY(std::filesystem::exists(out_ / "mesh.ply"));
  }

  void resultFoldersAreToldFromMissions() {
    QVERIFY(wl::gui::isResultFolder(out_));
    QVERIFY(wl::gui::isResultFolder(block_));
    QVERIFY(!wl::gui::isResultFolder(mission_));  // mission.json
    QVERIFY(!wl::gui::isResultFolder(mission_ / "lidar"));
    QVERIFY(!wl::gui::isResultFolder(out_ / "report.json"));  // a file, not a folder
  }

  void occupancyIsBlueLowRedHigh() {
    MainWindow w;
    QVERIFY(wl::test::gui::showExposed(w, QSize(1000, 700)));
    QString error;
    QVERIFY2(w.openResult(block_, &error), qPrintable(error));
    auto* occ = reconstructionLayers(w)->occupancyLayer();
    QCOMPARE(occ->voxelCount(), std::size_t{960});
    occ->setScalarBarVisible(
        false);  // its legend holds both ends of the map: count the voxels only
    // The colour map spans the voxels' own range, so the least likely is blue.
    QCOMPARE(occ->colourRange().first, 0.5);
    QVERIFY(std::abs(occ->colourRange().second - 0.97) < 1e-6);
    for (ViewPreset view : {ViewPreset::Top, ViewPreset::Side}) {
      ResultViewOptions o;
      o.layers = QStringList{"occupancy"};
      o.view = view;
      const auto st = wl::gui::applyResultView(w, o);
      QVERIFY2(st.exit_code == 0, qPrintable(st.error));
      QCOMPARE(checkedKeys(w), QStringList{"occupancy"});
      const Hues h = hues(grab(w));
      qInfo() << (view == ViewPreset::Top ? "top" : "side") << "blue" << h.blue << "at x"
              << h.blue_x << "red" << h.red << "at x" << h.red_x;
      // The 4 x 0.8 m block fills most of the view's width in both views (x across):
      // thousands of pixels of each end of the map, blue on the low-x (left) side.
      QVERIFY(h.blue > 2000);
      QVERIFY(h.red > 2000);
      QVERIFY(h.blue_x + 100 < h.red_x);
    }
    // Raising the threshold removes the low (blue) voxels and keeps the high (red) ones;
    // their colours stay (the range is the voxels', not the threshold's).
    const Hues all = hues(grab(w));
    ResultViewOptions o;
    o.occupancy_threshold = 0.85;
    QCOMPARE(wl::gui::applyResultView(w, o).exit_code, 0);
    QCOMPARE(child<QSlider>(w, "occupancyThreshold")->value(), 85);
    QCOMPARE(occ->threshold(), 0.85);
    const Hues high = hues(grab(w));
    qInfo() << "threshold 0.85: blue" << high.blue << "red" << high.red;
    QVERIFY(high.blue < all.blue / 50);
    QVERIFY(high.red > all.red / 2);
  }

  void pipelineResultShowsTheNamedLayers() {
    MainWindow w;
    QVERIFY(wl::test::gui::showExposed(w, QSize(1000, 700)));
    QString error;
    QVERIFY2(w.openResult(out_, &error), qPrintable(error));
    auto* panel = child<LayersPanel>(w, "layersPanel");
    QCOMPARE(panel->layerKeys(),
             (QStringList{"scan", "map", "dense", "trajectory", "occupancy", "mesh", "tuning"}));
    ResultViewOptions o;
    o.view = ViewPreset::Iso;
    o.layers = QStringList{"occupancy"};
    QCOMPARE(wl::gui::applyResultView(w, o).exit_code, 0);
    QCOMPARE(checkedKeys(w), QStringList{"occupancy"});
    for (auto* l : reconstructionLayers(w)->layers())
      QCOMPARE(l->isVisible(), l == reconstructionLayers(w)->occupancyLayer());
    reconstructionLayers(w)->occupancyLayer()->setScalarBarVisible(false);  // voxels only
    const QImage occupancy = grab(w);
    const Hues h = hues(occupancy);
    qInfo() << "fused voxels: blue" << h.blue << "red" << h.red << "pixels";
    // Fused from 15 scans, the grid holds voxels from P = 0.5 (one hit) to clamp_max:
    // both ends of the map show (> 100 pixels each of ~600k).
    QVERIFY(h.blue > 100);
    QVERIFY(h.red > 100);

    o.layers = QStringList{"mesh"};
    QCOMPARE(wl::gui::applyResultView(w, o).exit_code, 0);
    QCOMPARE(checkedKeys(w), QStringList{"mesh"});
    const QImage mesh = grab(w);
    const Hues m = hues(mesh);
    qInfo() << "mesh: blue" << m.blue << "red" << m.red << "; differs from the voxels on"
            << wl::test::compareImages(occupancy, mesh).share_different * 100 << "% of the pixels";
    QVERIFY(m.blue < h.blue / 10 && m.red < h.red / 10);  // the voxels are gone, ...
    QVERIFY(wl::test::compareImages(occupancy, mesh).share_different > 0.01);  // ... the mesh drawn

    o.layers = QStringList{"trajectory", "occupancy"};
    QCOMPARE(wl::gui::applyResultView(w, o).exit_code, 0);
    QCOMPARE(checkedKeys(w), (QStringList{"trajectory", "occupancy"}));
    QVERIFY(wl::test::compareImages(occupancy, grab(w)).share_different > 1e-5);  // the path added

    o.layers = QStringList{"occupancy", "nonsense"};
    const auto bad = wl::gui::applyResultView(w, o);
    QCOMPARE(bad.exit_code, 2);
    QVERIFY(bad.error.contains("nonsense") && bad.error.contains("occupancy, mesh"));
    QCOMPARE(checkedKeys(w), (QStringList{"trajectory", "occupancy"}));  // nothing changed
  }

  void layersTheResultLacksAreErrors() {
    MainWindow w;
    QVERIFY(wl::test::gui::showExposed(w, QSize(1000, 700)));
    QVERIFY(w.openResult(block_));
    ResultViewOptions o;
    o.layers = QStringList{"mesh"};
    const auto st = wl::gui::applyResultView(w, o);
    QCOMPARE(st.exit_code, 3);
    QVERIFY(st.error.contains("mesh.ply"));
  }

  void contentRectFindsWhatIsDrawn() {
    const QColor bottom(18, 22, 30), top(58, 68, 88);
    QImage img(200, 100, QImage::Format_RGB32);
    for (int y = 0; y < 100; ++y) {
      const double t = (99 - y) / 99.0;
      for (int x = 0; x < 200; ++x)
        img.setPixel(x, y,
                     qRgb(18 + static_cast<int>(t * 40 + 0.5), 22 + static_cast<int>(t * 46 + 0.5),
                          30 + static_cast<int>(t * 58 + 0.5)));
    }
    QCOMPARE(wl::gui::contentRect(img, bottom, top), QRect());
    for (int y = 30; y < 41; ++y) img.setPixel(120, y, qRgb(200, 20, 20));
    img.setPixel(50, 35, qRgb(200, 200, 200));
    QCOMPARE(wl::gui::contentRect(img, bottom, top), QRect(QPoint(50, 30), QPoint(120, 40)));
  }

  void colouredBySource() {
    const auto dir = wl::test::scratchDir("result_view_sources");
    wl::OccupiedVoxels v = wl::test::writeOccupancyRampResult(dir, 40, 8, 3);
    for (const auto& c : v.centres.points) v.centres.source.push_back(c.x() < 2.0f ? 1 : 0);
    wl::writeOccupancyPly(dir / "occupancy.ply", v);
    // A flat 4 x 0.8 m strip above the voxels, its vertices sonar at low x, LiDAR at high x.
    wl::TriangleMesh mesh;
    for (int i = 0; i <= 20; ++i)
      for (int j = 0; j <= 1; ++j) {
        mesh.vertices.emplace_back(0.2f * i, 0.8f * j, 0.5f);
        mesh.vertex_source.push_back(i < 10 ? 1 : 0);
      }
    for (int i = 0; i < 20; ++i) {
      mesh.faces.emplace_back(2 * i, 2 * i + 2, 2 * i + 1);
      mesh.faces.emplace_back(2 * i + 1, 2 * i + 2, 2 * i + 3);
    }
    wl::writePlyMesh(dir / "mesh.ply", mesh);
    MainWindow w;
    QVERIFY(wl::test::gui::showExposed(w, QSize(1000, 700)));
    QString error;
    QVERIFY2(w.openResult(dir, &error), qPrintable(error));
    reconstructionLayers(w)->occupancyLayer()->setScalarBarVisible(false);
    auto* box = child<QCheckBox>(w, "colourBySource");
    for (const char* layer : {"occupancy", "mesh"}) {
      box->setChecked(false);
      ResultViewOptions o;
      o.layers = QStringList{layer};
      o.view = ViewPreset::Top;
      QCOMPARE(wl::gui::applyResultView(w, o).exit_code, 0);
      const Hues plain = hues(grab(w));
      o.colour_by_source = true;
      QCOMPARE(wl::gui::applyResultView(w, o).exit_code, 0);
      QVERIFY(box->isChecked());
      const Hues by_source = hues(grab(w));
      qInfo() << layer << "plain blue" << plain.blue << "at" << plain.blue_x << "red" << plain.red
              << "at" << plain.red_x << "| by source blue" << by_source.blue << "at"
              << by_source.blue_x << "red" << by_source.red << "at" << by_source.red_x;
      // By source: thousands of pixels of each, the sonar's (red) on the low-x side.
      QVERIFY(by_source.blue > 2000 && by_source.red > 2000);
      QVERIFY(by_source.red_x + 100 < by_source.blue_x);
      if (std::string(layer) == "occupancy")  // by probability: blue low x, red high x
        QVERIFY(plain.blue_x + 100 < plain.red_x);
      else  // shaded in one warm grey: neither
        QVERIFY(plain.blue < 200 && plain.red < 200);
    }
  }

  void commandLine() {
    const auto dir = wl::test::scratchDir("result_view_cli");
    auto run = [&](const QStringList& args) {
      QProcess proc;
      QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
      env.insert("XDG_CONFIG_HOME",
                 QString::fromStdString((dir / "config").string()));  // no saved layout
      proc.setProcessEnvironment(env);
      proc.start(QStringLiteral(WATERLINE_BINARY_DIR "/bin/waterline"), args);
      if (!proc.waitForFinished(60000)) return -1;
      if (proc.exitCode() != 0) qInfo() << proc.readAllStandardError().right(1000);
      return proc.exitCode();
    };
    const QString out = QString::fromStdString(out_.string());
    const QString png = QString::fromStdString((dir / "occ.png").string());
    QCOMPARE(run({out, "--layers", "occupancy,nonsense", "--screenshot", png}), 2);
    QCOMPARE(run({out, "--view", "diagonal", "--screenshot", png}), 2);
    QCOMPARE(run({out, "--occupancy-threshold", "1.5", "--screenshot", png}), 2);
    QCOMPARE(
        run({QString::fromStdString(block_.string()), "--layers", "mesh", "--screenshot", png}), 3);
    QVERIFY(!std::filesystem::exists(dir / "occ.png"));
    QCOMPARE(run({out, "--layers", "occupancy", "--occupancy-threshold", "0.5", "--view", "top",
                  "--screenshot-viewport", "--window-size", "900x700", "--screenshot", png}),
             0);
    const QImage img(png);
    QVERIFY(!img.isNull());
    qInfo() << "viewport screenshot" << img.size();
    QVERIFY(img.width() <= 900 && img.height() <= 700);
    const Hues h = hues(img.convertToFormat(QImage::Format_RGB32));
    QVERIFY(h.blue > 100 && h.red > 100);
  }

 private:
  std::filesystem::path block_, mission_, out_;
};

QTEST_MAIN(TestResultView)
#include "test_result_view.moc"
