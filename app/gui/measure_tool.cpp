#include "app/gui/measure_tool.hpp"

#include <QAction>
#include <QActionGroup>
#include <QKeyEvent>
#include <QMouseEvent>

#include "widgets/measurement_overlay.hpp"
#include "widgets/viewport.hpp"

namespace wl::gui {
namespace {

// A press and release closer than this (logical pixels) is a click, not a camera drag.
constexpr int kClickSlopPx = 4;

}  // namespace

MeasureTool::MeasureTool(widgets::Viewport* viewport, widgets::MeasurementOverlay* overlay,
                         MeasurementModel* model, QObject* parent)
    : QObject(parent), viewport_(viewport), overlay_(overlay), model_(model) {
  toggle_ = new QAction(QIcon(QStringLiteral(":/icons/measure.svg")), tr("&Measure"), this);
  toggle_->setObjectName(QStringLiteral("actionMeasure"));
  toggle_->setCheckable(true);
  toggle_->setShortcut(QKeySequence(Qt::Key_M));
  toggle_->setToolTip(tr("Measure in the 3-D view: click points of the shown cloud or mesh (M)"));
  kinds_ = new QActionGroup(this);
  kinds_->setExclusive(true);
  struct K {
    Measurement::Kind kind;
    QString text, name, tip;
  };
  const K ks[] = {
      {Measurement::Kind::Point, tr("&Point Coordinates"), QStringLiteral("actionMeasurePoint"),
       tr("One click: the point's coordinates in the map frame")},
      {Measurement::Kind::Distance, tr("&Distance"), QStringLiteral("actionMeasureDistance"),
       tr("Two clicks: the distance between them, with its x, y and z parts")},
      {Measurement::Kind::Polyline, tr("Poly&line Length"), QStringLiteral("actionMeasurePolyline"),
       tr("Clicks along a path; double-click or Enter ends it")},
  };
  for (const K& k : ks) {
    QAction* a = kinds_->addAction(k.text);
    a->setObjectName(k.name);
    a->setCheckable(true);
    a->setToolTip(k.tip);
    a->setData(static_cast<int>(k.kind));
    a->setChecked(k.kind == kind_);
    connect(a, &QAction::triggered, this, [this, kind = k.kind] {
      setKind(kind);
      toggle_->setChecked(true);  // choosing a kind means measuring with it
    });
  }
  connect(toggle_, &QAction::toggled, this, [this](bool on) {
    cancel();
    viewport_->setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
    emit statusMessage(on ? hint() : tr("Measuring off"));
  });
  viewport_->installEventFilter(this);
}

QList<QAction*> MeasureTool::kindActions() const { return kinds_->actions(); }

bool MeasureTool::isActive() const { return toggle_->isChecked(); }

void MeasureTool::setKind(Measurement::Kind kind) {
  if (kind != kind_) cancel();
  kind_ = kind;
  for (QAction* a : kinds_->actions())
    if (a->data().toInt() == static_cast<int>(kind)) a->setChecked(true);
  if (isActive()) emit statusMessage(hint());
}

QString MeasureTool::hint() const {
  switch (kind_) {
    case Measurement::Kind::Point:
      return tr("Measure point: click a point in the view (Esc ends)");
    case Measurement::Kind::Distance:
      return pending_.empty() ? tr("Measure distance: click the first point (Esc ends)")
                              : tr("Measure distance: click the second point (Esc cancels)");
    case Measurement::Kind::Polyline:
      return tr(
          "Measure polyline: click its points, double-click or Enter ends it (Esc "
          "cancels)");
  }
  return {};
}

void MeasureTool::clickAt(const QPoint& pos) {
  if (!isActive()) return;
  const auto p = viewport_->pickShownPoint(pos);
  if (!p) {
    emit statusMessage(tr("No point there: click on the shown cloud or mesh"));
    return;
  }
  pending_.emplace_back(p->x(), p->y(), p->z());
  if (kind_ != Measurement::Kind::Polyline &&
      static_cast<int>(pending_.size()) >= pointsNeeded(kind_)) {
    commit();
    return;
  }
  showPending();
  emit statusMessage(tr("Picked (%1, %2, %3) m. %4")
                         .arg(p->x(), 0, 'f', 3)
                         .arg(p->y(), 0, 'f', 3)
                         .arg(p->z(), 0, 'f', 3)
                         .arg(hint()));
}

void MeasureTool::finish() {
  if (!isActive() || pending_.empty()) return;
  if (static_cast<int>(pending_.size()) < pointsNeeded(kind_)) {
    emit statusMessage(tr("A polyline needs at least two points"));
    return;
  }
  commit();
}

void MeasureTool::cancel() {
  pending_.clear();
  showPending();
}

void MeasureTool::commit() {
  Measurement m;
  m.kind = kind_;
  m.points = std::move(pending_);
  pending_.clear();
  showPending();
  m.name = model_->nextName(m.kind);
  const QString text = tr("%1: %2").arg(m.name, valueText(m));
  model_->add(std::move(m));
  emit statusMessage(text);
}

void MeasureTool::showPending() { overlay_->setPending(pending_); }

bool MeasureTool::eventFilter(QObject* watched, QEvent* event) {
  if (watched != viewport_ || !isActive()) return QObject::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* e = static_cast<QMouseEvent*>(event);
      if (e->button() == Qt::LeftButton && e->modifiers() == Qt::NoModifier) {
        pressed_ = true;
        press_pos_ = e->position().toPoint();
      }
      break;  // the camera still sees it: a drag turns the view
    }
    case QEvent::MouseButtonRelease: {
      auto* e = static_cast<QMouseEvent*>(event);
      if (e->button() == Qt::LeftButton && pressed_) {
        pressed_ = false;
        const QPoint pos = e->position().toPoint();
        if ((pos - press_pos_).manhattanLength() <= kClickSlopPx) clickAt(pos);
      }
      break;
    }
    case QEvent::MouseButtonDblClick: {
      // Qt sends press, release, double-click, release: the first click picked a point,
      // the second ends the polyline (the second release is not a click).
      auto* e = static_cast<QMouseEvent*>(event);
      if (e->button() == Qt::LeftButton && kind_ == Measurement::Kind::Polyline) {
        pressed_ = false;
        finish();
      }
      break;
    }
    case QEvent::ShortcutOverride: {
      // Esc and Enter are the tool's while it measures, even where a window shortcut has them.
      auto* e = static_cast<QKeyEvent*>(event);
      if (e->key() == Qt::Key_Escape || e->key() == Qt::Key_Return || e->key() == Qt::Key_Enter) {
        e->accept();
        return true;
      }
      break;
    }
    case QEvent::KeyPress: {
      auto* e = static_cast<QKeyEvent*>(event);
      if (e->key() == Qt::Key_Escape) {
        if (pending_.empty())
          toggle_->setChecked(false);
        else {
          cancel();
          emit statusMessage(tr("Measurement cancelled. %1").arg(hint()));
        }
        return true;
      }
      if (e->key() == Qt::Key_Return || e->key() == Qt::Key_Enter) {
        finish();
        return true;
      }
      break;
    }
    default:
      break;
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace wl::gui
