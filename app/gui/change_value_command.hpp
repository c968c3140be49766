#pragma once
// One undoable edit of one typed document value (after Tiled's ChangeValue): remembers the
// old and new value, applies them through the document's setter, and merges consecutive
// edits of the same value into one undo step (a slider drag or spin-box scroll).
#include <QUndoCommand>
#include <functional>
#include <utility>

namespace wl::gui {

// Command ids: one per document value, so QUndoStack only merges edits of the same value.
enum class ValueId : int { PointSize = 1, Colouring, ColourMap, Accumulate };

template <typename T>
class ChangeValueCommand : public QUndoCommand {
 public:
  using Apply = std::function<void(const T&)>;
  ChangeValueCommand(ValueId id, const QString& text, T old_value, T new_value, Apply apply)
      : QUndoCommand(text),
        id_(id),
        old_(std::move(old_value)),
        new_(std::move(new_value)),
        apply_(std::move(apply)) {}

  void redo() override { apply_(new_); }
  void undo() override { apply_(old_); }
  int id() const override { return static_cast<int>(id_); }
  bool mergeWith(const QUndoCommand* other) override {
    if (other->id() != id()) return false;
    new_ = static_cast<const ChangeValueCommand<T>*>(other)->new_;
    if (new_ == old_) setObsolete(true);  // dragged back to where it started
    return true;
  }

 private:
  ValueId id_;
  T old_, new_;
  Apply apply_;
};

}  // namespace wl::gui
