#include "app/gui/result_view.hpp"

#include <system_error>

#include "app/gui/layers_panel.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/reconstruction_layers.hpp"
#include "widgets/layer.hpp"

namespace wl::gui {
namespace fs = std::filesystem;

namespace {

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// The file a layer of a result is read from (for the error message).
QString sourceFileOf(const QString& key) {
  if (key == QLatin1String("map")) return QStringLiteral("map.ply");
  if (key == QLatin1String("dense")) return QStringLiteral("dense.ply");
  if (key == QLatin1String("trajectory")) return QStringLiteral("trajectory.tum");
  if (key == QLatin1String("occupancy")) return QStringLiteral("occupancy.ply");
  if (key == QLatin1String("mesh")) return QStringLiteral("mesh.ply");
  if (key == QLatin1String("tuning")) return QStringLiteral("the sonar stage's detections.bin");
  return QStringLiteral("a scan");
}

}  // namespace

bool isResultFolder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  if (isFile(dir / "report.json")) return true;
  if (isFile(dir / "mission.json")) return false;
  return isFile(dir / "trajectory.tum") || isFile(dir / "occupancy.ply") ||
         isFile(dir / "mesh.ply");
}

QString parseLayerList(const QString& csv, QStringList* keys) {
  QStringList out;
  for (const QString& part : csv.split(QLatin1Char(','))) {
    const QString k = part.trimmed().toLower();
    if (k.isEmpty())
      return QStringLiteral(
                 "--layers wants a comma list of layer names, e.g. occupancy,trajectory; got "
                 "\"%1\"")
          .arg(csv);
    if (!out.contains(k)) out << k;
  }
  if (keys) *keys = out;
  return {};
}

QString parseThreshold(const QString& text, double* p) {
  bool ok = false;
  const double v = text.toDouble(&ok);
  if (!ok || !(v >= 0.0 && v <= 1.0))
    return QStringLiteral("--occupancy-threshold wants a probability in [0, 1], not \"%1\"")
        .arg(text);
  if (p) *p = v;
  return {};
}

QString parseViewPreset(const QString& text, widgets::ViewPreset* preset) {
  widgets::ViewPreset v;
  if (text == QLatin1String("iso"))
    v = widgets::ViewPreset::Iso;
  else if (text == QLatin1String("top"))
    v = widgets::ViewPreset::Top;
  else if (text == QLatin1String("side"))
    v = widgets::ViewPreset::Side;
  else
    return QStringLiteral("--view wants iso, top or side, not \"%1\"").arg(text);
  if (preset) *preset = v;
  return {};
}

ResultViewStatus applyResultView(MainWindow& window, const ResultViewOptions& o) {
  LayersPanel* panel = window.layersPanel();
  // Every name listed and filled: the layers, else the error (option: "--layers").
  auto check = [&](const QStringList& keys, const char* option,
                   QList<widgets::Layer*>* out) -> ResultViewStatus {
    for (const QString& k : keys) {
      widgets::Layer* l = panel->layerForKey(k);
      if (!l)
        return {QStringLiteral("%1: no layer \"%2\"; the layers are %3")
                    .arg(QLatin1String(option), k, panel->layerKeys().join(QStringLiteral(", "))),
                2};
      if (!l->bounds())
        return {QStringLiteral("%1: layer %2 is empty here (no %3 in this result)")
                    .arg(QLatin1String(option), k, sourceFileOf(k)),
                3};
      if (out) out->append(l);
    }
    return {};
  };
  QList<widgets::Layer*> framed;
  if (o.frame)
    if (ResultViewStatus st = check(*o.frame, "--frame", &framed); st.exit_code) return st;
  if (o.layers) {
    if (ResultViewStatus st = check(*o.layers, "--layers", nullptr); st.exit_code == 2)
      return st;  // nothing changed
    panel->showOnly(*o.layers);
    if (ResultViewStatus st = check(*o.layers, "--layers", nullptr); st.exit_code) return st;
  }
  if (o.occupancy_threshold) {
    const auto& r = window.reconstructionLayers()->result();
    if (!r || !r->hasOccupancy())
      return {QStringLiteral("--occupancy-threshold: no occupancy.ply in this result"), 3};
    panel->setThreshold(*o.occupancy_threshold);  // the slider, as a drag would
  }
  if (o.colour_by_source) panel->setColourBySource(true);
  if (o.z_down) window.viewport()->setZDown(true);
  if (o.view)
    window.viewport()->setViewPreset(*o.view);
  else if ((o.layers || o.z_down) && !o.frame)
    window.viewport()->resetCamera();  // frame what is now visible
  if (o.frame) window.viewport()->frameLayers(framed);
  return {};
}

}  // namespace wl::gui
