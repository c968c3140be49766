#pragma once
// How `waterline RESULT_DIR` shows a reconstruction result folder (the figures of issue
// 5): which layers are checked, the occupied threshold of the voxels, the camera
// direction. It goes through the same calls as the Layers dock's check boxes and slider
// (LayersPanel::showOnly, LayersPanel::setThreshold), so a test that calls
// applyResultView() drives the command line's code path in-process.
#include <QString>
#include <QStringList>
#include <filesystem>
#include <optional>

#include "widgets/viewport.hpp"

namespace wl::gui {

class MainWindow;

struct ResultViewOptions {
  std::optional<QStringList> layers;          // --layers: these checked, all others not
  std::optional<double> occupancy_threshold;  // --occupancy-threshold, in [0, 1]
  std::optional<widgets::ViewPreset> view;    // --view iso|top|side
  std::optional<QStringList> frame;           // --frame: the camera frames these layers
  bool z_down = false;                        // --z-down: the map's z axis points down
  bool colour_by_source = false;              // --colour-by-source: the Layers dock's box
};

// What went wrong applying the options; exit_code 0 = nothing.
struct ResultViewStatus {
  QString error;
  int exit_code = 0;  // 2: bad usage (unknown name), 3: the result lacks what was asked for
};

// True when dir holds reconstruction outputs (docs/contract.md names): report.json, or
// trajectory.tum / occupancy.ply / mesh.ply without a mission.json. `waterline DIR` then
// opens it as a result (nothing runs), not as a folder of scans.
bool isResultFolder(const std::filesystem::path& dir);

// Command-line parsers; each returns an error message (empty when the text is fine).
QString parseLayerList(const QString& csv, QStringList* keys);  // "occupancy,trajectory"
QString parseThreshold(const QString& text, double* p);         // a number in [0, 1]
QString parseViewPreset(const QString& text, widgets::ViewPreset* preset);

// Applies the options to the window's current result: layers first (an unknown name is a
// usage error naming the known ones; a named layer that this result leaves empty, e.g.
// mesh without mesh.ply, is exit code 3), then the threshold slider (3 without
// occupancy.ply), then colour by source (the Layers dock's box), then the camera: the preset if
// given, else the current direction re-framed when the layers changed (framing follows the visible
// layers); with frame, the named layers are framed whether shown or not (the same camera for
// pictures of different layers; same errors as for layers).
ResultViewStatus applyResultView(MainWindow& window, const ResultViewOptions& options);

}  // namespace wl::gui
