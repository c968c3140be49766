#pragma once
// The project's measurements (docs/user-guide.md "Measuring"): points picked in the
// view, in the map frame, as a point's coordinates, a distance between two points or a
// polyline's length, each with a name. MeasurementModel is the list the Measurements dock
// shows (columns Name, Kind, Value; the name editable in place) and the project file's
// `measurements` array (docs/formats.md); adding, renaming and deleting go through undo
// commands on the document's undo stack, one step each.
#include <Eigen/Core>
#include <QAbstractTableModel>
#include <QString>
#include <nlohmann/json.hpp>
#include <vector>

class QUndoStack;

namespace wl::gui {

struct Measurement {
  enum class Kind { Point, Distance, Polyline };
  Kind kind = Kind::Point;
  std::vector<Eigen::Vector3d> points;  // map frame, m
  QString name;
};

// Points a measurement of this kind needs before it is complete (Polyline: at least 2,
// ended by the user).
int pointsNeeded(Measurement::Kind kind);
// "point", "distance", "polyline": the project file's `kind`.
const char* kindKey(Measurement::Kind kind);
// The kind as the dock shows it (translated).
QString kindText(Measurement::Kind kind);
// The value with its unit: "(x, y, z) m", "d m (Δx, Δy, Δz)" or "L m (n points)".
QString valueText(const Measurement& m);
// The value only, for the label in the view: "12.345 m".
QString shortValueText(const Measurement& m);

class MeasurementModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { NameColumn, KindColumn, ValueColumn, ColumnCount };
  explicit MeasurementModel(QUndoStack* undo, QObject* parent = nullptr);

  const std::vector<Measurement>& measurements() const { return items_; }
  const Measurement& at(int row) const { return items_.at(static_cast<std::size_t>(row)); }
  int count() const { return static_cast<int>(items_.size()); }

  // Undoable edits (one undo step each).
  void add(Measurement m);  // an empty name becomes "Distance 3" etc.
  void rename(int row, const QString& name);
  void remove(int row);
  void remove(QList<int> rows);  // one undo step for all of them

  // The project file's array (schema in docs/formats.md) and back; setFromJson replaces
  // the list without an undo step (opening a project). Throws nothing: the project
  // reader has checked the schema.
  nlohmann::json toJson() const;
  void setFromJson(const nlohmann::json& array);
  // A name not yet used: the kind's text and the next number.
  QString nextName(Measurement::Kind kind) const;

  // The rows as tab-separated text (name, kind, value, points), for the clipboard.
  QString toText(const QList<int>& rows) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation o, int role) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;

  // The commands' raw edits (no undo step).
  void insertRaw(int row, Measurement m);
  void removeRaw(int row);
  void renameRaw(int row, const QString& name);

 signals:
  // Anything drawn changed (a measurement added, removed or renamed).
  void measurementsChanged();

 private:
  QUndoStack* undo_;
  std::vector<Measurement> items_;
};

}  // namespace wl::gui
