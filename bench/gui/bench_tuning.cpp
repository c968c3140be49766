// Times the live extrinsic tuning the way a user drives it: the Extrinsics dock's x slider
// pressed and moved one step at a time; per move, the time from QSlider::setValue to the
// re-projected "Sonar (tuning)" layer (ExtrinsicsPanel::reprojected) and to the next frame
// the viewport renders after it (Viewport::frameRendered). Run under Xvfb:
//   xvfb-run -a -s "-screen 0 1920x1200x24 +extension GLX" build/release/bench/bench_tuning
//     --mission MISSION --result COMBINED_RESULT --out bench/results/tuning.json
// Two scenes: the layers the result opens with (mesh, trajectory, the tuning layer) and the
// merged LiDAR map with the tuning layer only.
#include <CLI/CLI.hpp>
#include <QApplication>
#include <QElapsedTimer>
#include <QSlider>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/gui/extrinsics_panel.hpp"
#include "app/gui/layers_panel.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/reconstruction_layers.hpp"
#include "core/io/json_file.hpp"
#include "widgets/cloud_layer.hpp"
#include "widgets/surface_format.hpp"
#include "widgets/viewport.hpp"

using nlohmann::json;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// /proc/loadavg's first three numbers: the machine is shared, the times depend on it.
std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

void settle(int ms) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < ms) QApplication::processEvents(QEventLoop::AllEvents, 5);
}

// moves slider steps, each `ticks` further; per move the two times in ms.
json timeMoves(wl::gui::MainWindow& w, int moves, int ticks) {
  auto* panel = w.extrinsicsPanel();
  auto* slider = w.findChild<QSlider*>(QStringLiteral("extrinsicSlider_x"));
  auto* viewport = w.viewport();
  std::vector<double> reproject_ms, frame_ms;
  QElapsedTimer t;
  qint64 t_reprojected = -1, t_frame = -1;
  const auto c1 = QObject::connect(panel, &wl::gui::ExtrinsicsPanel::reprojected,
                                   [&] { t_reprojected = t.nsecsElapsed(); });
  const auto c2 = QObject::connect(viewport, &wl::widgets::Viewport::frameRendered, [&] {
    if (t_reprojected >= 0 && t_frame < 0) t_frame = t.nsecsElapsed();
  });
  slider->setSliderDown(true);
  for (int k = 1; k <= moves; ++k) {
    settle(50);  // the previous frame drawn, the event loop idle
    t_reprojected = t_frame = -1;
    t.start();
    const int before = slider->value();
    slider->setValue((k % 2 ? 1 : -1) * ticks * ((k + 1) / 2 % 20 + 1));
    if (slider->value() == before) throw std::runtime_error("the slider did not move");
    while (t_frame < 0 && t.elapsed() < 10000)
      QApplication::processEvents(QEventLoop::AllEvents, 5);
    if (t_frame < 0)
      throw std::runtime_error(t_reprojected < 0
                                   ? "no re-projection after a slider move within 10 s"
                                   : "no frame after a re-projection within 10 s");
    reproject_ms.push_back(static_cast<double>(t_reprojected) / 1e6);
    frame_ms.push_back(static_cast<double>(t_frame) / 1e6);
  }
  slider->setSliderDown(false);
  // The same view redrawn with nothing changed: what the renderer alone costs.
  std::vector<double> render_ms;
  for (int k = 0; k < moves; ++k) {
    settle(50);
    t_reprojected = 0;
    t_frame = -1;
    t.start();
    viewport->update();
    while (t_frame < 0 && t.elapsed() < 10000)
      QApplication::processEvents(QEventLoop::AllEvents, 5);
    render_ms.push_back(static_cast<double>(t_frame) / 1e6);
  }
  QObject::disconnect(c1);
  QObject::disconnect(c2);
  return {{"moves", moves},
          {"move_to_reprojected_ms",
           {{"median", median(reproject_ms)},
            {"p90", quantile(reproject_ms, 0.9)},
            {"max", quantile(reproject_ms, 1.0)}}},
          {"move_to_redrawn_ms",
           {{"median", median(frame_ms)},
            {"p90", quantile(frame_ms, 0.9)},
            {"max", quantile(frame_ms, 1.0)}}},
          {"redraw_unchanged_ms",
           {{"median", median(render_ms)},
            {"p90", quantile(render_ms, 0.9)},
            {"max", quantile(render_ms, 1.0)}}}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Slider move to redrawn sonar cloud in the Extrinsics dock"};
  std::string mission, result, out;
  int moves = 40, width = 1280, height = 800;
  cli.add_option("--mission", mission, "the mission the result was made of")->required();
  cli.add_option("--result", result, "a combined reconstruction result folder")->required();
  cli.add_option("--out", out, "JSON file to write");
  cli.add_option("--moves", moves, "slider moves per scene (>= 30)");
  CLI11_PARSE(cli, argc, argv);

  wl::widgets::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  wl::gui::MainWindow w;
  w.resize(width, height);
  w.show();
  settle(500);
  QString error;
  if (!w.openInput(mission, &error)) {
    std::cerr << "cannot open " << mission << ": " << error.toStdString() << "\n";
    return 3;
  }
  QElapsedTimer load;
  load.start();
  if (!w.openResult(result, &error)) {
    std::cerr << "cannot open " << result << ": " << error.toStdString() << "\n";
    return 3;
  }
  const double open_s = static_cast<double>(load.nsecsElapsed()) / 1e9;
  if (!w.extrinsicsPanel()->isTuning()) {
    std::cerr << "not tunable: " << w.extrinsicsPanel()->reason().toStdString() << "\n";
    return 3;
  }
  settle(1000);
  json scenes = json::array();
  json first = timeMoves(w, moves, 5);
  first["layers"] = "as opened (mesh, trajectory, sonar tuning)";
  scenes.push_back(first);
  w.layersPanel()->showOnly({QStringLiteral("map"), QStringLiteral("tuning")}, nullptr);
  settle(1000);
  json second = timeMoves(w, moves, 5);
  second["layers"] = "map, sonar tuning";
  scenes.push_back(second);
  w.layersPanel()->showOnly({QStringLiteral("tuning")}, nullptr);
  settle(1000);
  json third = timeMoves(w, moves, 5);
  third["layers"] = "sonar tuning";
  scenes.push_back(third);

  const json j = {{"benchmark", "extrinsics_tuning"},
                  {"what",
                   "Extrinsics dock x slider move -> re-projected sonar layer and score -> next "
                   "rendered frame of the 3-D view (Xvfb, Mesa llvmpipe)"},
                  {"mission", mission},
                  {"result", result},
                  {"sonar_points", w.reconstructionLayers()->sonarTuningLayer()->pointCount()},
                  {"window", {width, height}},
                  {"open_result_with_tuning_s", open_s},
                  {"hardware_threads", std::thread::hardware_concurrency()},
                  {"load_average_at_end", loadAverage()},
                  {"scenes", scenes}};
  std::cout << j.dump(1) << "\n";
  if (!out.empty()) wl::writeJsonFile(out, j);
  return 0;
}
