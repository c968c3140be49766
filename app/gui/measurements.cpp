#include "app/gui/measurements.hpp"

#include <QUndoCommand>
#include <QUndoStack>
#include <algorithm>
#include <utility>

#include "widgets/measure_geometry.hpp"

namespace wl::gui {
namespace {

QString metres(double v) { return QStringLiteral("%1").arg(v, 0, 'f', 3); }

class AddCommand : public QUndoCommand {
 public:
  AddCommand(MeasurementModel* model, int row, Measurement m)
      : QUndoCommand(MeasurementModel::tr("Add measurement %1").arg(m.name)),
        model_(model),
        row_(row),
        m_(std::move(m)) {}
  void redo() override { model_->insertRaw(row_, m_); }
  void undo() override { model_->removeRaw(row_); }

 private:
  MeasurementModel* model_;
  int row_;
  Measurement m_;
};

class RemoveCommand : public QUndoCommand {
 public:
  RemoveCommand(MeasurementModel* model, int row)
      : QUndoCommand(MeasurementModel::tr("Delete measurement %1").arg(model->at(row).name)),
        model_(model),
        row_(row),
        m_(model->at(row)) {}
  void redo() override { model_->removeRaw(row_); }
  void undo() override { model_->insertRaw(row_, m_); }

 private:
  MeasurementModel* model_;
  int row_;
  Measurement m_;
};

class RenameCommand : public QUndoCommand {
 public:
  RenameCommand(MeasurementModel* model, int row, QString name)
      : QUndoCommand(MeasurementModel::tr("Rename measurement %1").arg(model->at(row).name)),
        model_(model),
        row_(row),
        old_(model->at(row).name),
        new_(std::move(name)) {}
  void redo() override { model_->renameRaw(row_, new_); }
  void undo() override { model_->renameRaw(row_, old_); }

 private:
  MeasurementModel* model_;
  int row_;
  QString old_, new_;
};

}  // namespace

int pointsNeeded(Measurement::Kind kind) {
  switch (kind) {
    case Measurement::Kind::Point:
      return 1;
    case Measurement::Kind::Distance:
    case Measurement::Kind::Polyline:
      return 2;
  }
  return 1;
}

const char* kindKey(Measurement::Kind kind) {
  switch (kind) {
    case Measurement::Kind::Point:
      return "point";
    case Measurement::Kind::Distance:
      return "distance";
    case Measurement::Kind::Polyline:
      return "polyline";
  }
  return "point";
}

QString kindText(Measurement::Kind kind) {
  switch (kind) {
    case Measurement::Kind::Point:
      return MeasurementModel::tr("Point");
    case Measurement::Kind::Distance:
      return MeasurementModel::tr("Distance");
    case Measurement::Kind::Polyline:
      return MeasurementModel::tr("Polyline");
  }
  return {};
}

QString shortValueText(const Measurement& m) {
  if (m.points.empty()) return {};
  switch (m.kind) {
    case Measurement::Kind::Point: {
      const Eigen::Vector3d& p = m.points.front();
      return MeasurementModel::tr("(%1, %2, %3) m")
          .arg(metres(p.x()), metres(p.y()), metres(p.z()));
    }
    case Measurement::Kind::Distance:
    case Measurement::Kind::Polyline:
      return MeasurementModel::tr("%1 m").arg(metres(widgets::polylineLength(m.points)));
  }
  return {};
}

QString valueText(const Measurement& m) {
  if (m.kind == Measurement::Kind::Distance && m.points.size() >= 2) {
    const Eigen::Vector3d d = m.points[1] - m.points[0];
    return MeasurementModel::tr("%1 m (\u0394x %2, \u0394y %3, \u0394z %4 m)")
        .arg(metres(d.norm()), metres(d.x()), metres(d.y()), metres(d.z()));
  }
  if (m.kind == Measurement::Kind::Polyline)
    return MeasurementModel::tr("%1 m (%n point(s))", nullptr, static_cast<int>(m.points.size()))
        .arg(metres(widgets::polylineLength(m.points)));
  return shortValueText(m);
}

MeasurementModel::MeasurementModel(QUndoStack* undo, QObject* parent)
    : QAbstractTableModel(parent), undo_(undo) {}

QString MeasurementModel::nextName(Measurement::Kind kind) const {
  const QString base = kindText(kind);
  for (int n = 1;; ++n) {
    const QString name = QStringLiteral("%1 %2").arg(base).arg(n);
    bool used = false;
    for (const Measurement& m : items_) used = used || m.name == name;
    if (!used) return name;
  }
}

void MeasurementModel::add(Measurement m) {
  if (m.name.trimmed().isEmpty()) m.name = nextName(m.kind);
  undo_->push(new AddCommand(this, count(), std::move(m)));
}

void MeasurementModel::rename(int row, const QString& name) {
  if (row < 0 || row >= count()) return;
  const QString n = name.trimmed();
  if (n.isEmpty() || n == at(row).name) return;
  undo_->push(new RenameCommand(this, row, n));
}

void MeasurementModel::remove(int row) {
  if (row < 0 || row >= count()) return;
  undo_->push(new RemoveCommand(this, row));
}

void MeasurementModel::remove(QList<int> rows) {
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  rows.removeIf([this](int r) { return r < 0 || r >= count(); });
  if (rows.size() == 1) remove(rows.front());
  if (rows.size() <= 1) return;
  undo_->beginMacro(tr("Delete %n measurement(s)", nullptr, static_cast<int>(rows.size())));
  // From the last row, so the earlier rows keep their numbers.
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) remove(*it);
  undo_->endMacro();
}

void MeasurementModel::insertRaw(int row, Measurement m) {
  row = std::clamp(row, 0, count());
  beginInsertRows({}, row, row);
  items_.insert(items_.begin() + row, std::move(m));
  endInsertRows();
  emit measurementsChanged();
}

void MeasurementModel::removeRaw(int row) {
  if (row < 0 || row >= count()) return;
  beginRemoveRows({}, row, row);
  items_.erase(items_.begin() + row);
  endRemoveRows();
  emit measurementsChanged();
}

void MeasurementModel::renameRaw(int row, const QString& name) {
  if (row < 0 || row >= count()) return;
  items_[static_cast<std::size_t>(row)].name = name;
  emit dataChanged(index(row, NameColumn), index(row, NameColumn));
  emit measurementsChanged();
}

nlohmann::json MeasurementModel::toJson() const {
  nlohmann::json out = nlohmann::json::array();
  for (const Measurement& m : items_) {
    nlohmann::json pts = nlohmann::json::array();
    for (const Eigen::Vector3d& p : m.points) pts.push_back({p.x(), p.y(), p.z()});
    out.push_back({{"kind", kindKey(m.kind)}, {"points_m", pts}, {"label", m.name.toStdString()}});
  }
  return out;
}

void MeasurementModel::setFromJson(const nlohmann::json& array) {
  beginResetModel();
  items_.clear();
  if (array.is_array())
    for (const auto& j : array) {
      Measurement m;
      const std::string kind = j.value("kind", std::string("point"));
      m.kind = kind == "distance"   ? Measurement::Kind::Distance
               : kind == "polyline" ? Measurement::Kind::Polyline
                                    : Measurement::Kind::Point;
      if (j.contains("points_m"))
        for (const auto& p : j["points_m"])
          m.points.emplace_back(p.at(0).get<double>(), p.at(1).get<double>(),
                                p.at(2).get<double>());
      m.name = QString::fromStdString(j.value("label", std::string()));
      items_.push_back(std::move(m));
    }
  // Unnamed ones (the label is optional in the file) get a name as the tool would give.
  for (Measurement& m : items_)
    if (m.name.isEmpty()) m.name = nextName(m.kind);
  endResetModel();
  emit measurementsChanged();
}

QString MeasurementModel::toText(const QList<int>& rows) const {
  QStringList lines;
  for (int row : rows) {
    if (row < 0 || row >= count()) continue;
    const Measurement& m = at(row);
    QStringList pts;
    for (const Eigen::Vector3d& p : m.points)
      pts << QStringLiteral("(%1, %2, %3)").arg(metres(p.x()), metres(p.y()), metres(p.z()));
    lines << QStringList{m.name, kindText(m.kind), valueText(m), pts.join(QLatin1Char(' '))}.join(
        QLatin1Char('\t'));
  }
  return lines.join(QLatin1Char('\n'));
}

int MeasurementModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : count();
}

int MeasurementModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant MeasurementModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= count()) return {};
  const Measurement& m = at(index.row());
  if (role == Qt::DisplayRole || role == Qt::EditRole) {
    switch (index.column()) {
      case NameColumn:
        return m.name;
      case KindColumn:
        return kindText(m.kind);
      case ValueColumn:
        return valueText(m);
      default:
        return {};
    }
  }
  if (role == Qt::ToolTipRole && index.column() == NameColumn) return tr("Double-click to rename");
  return {};
}

QVariant MeasurementModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case NameColumn:
      return tr("Name");
    case KindColumn:
      return tr("Kind");
    case ValueColumn:
      return tr("Value");
    default:
      return {};
  }
}

Qt::ItemFlags MeasurementModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (index.isValid() && index.column() == NameColumn) f |= Qt::ItemIsEditable;
  return f;
}

bool MeasurementModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!index.isValid() || index.column() != NameColumn || role != Qt::EditRole) return false;
  rename(index.row(), value.toString());
  return true;
}

}  // namespace wl::gui
