#pragma once
// Ctrl+Z and Ctrl+Shift+Z inside a text or number field of a window: the field's own undo while
// the user has typed in it since its last commit, the window's Undo and Redo (the edit history)
// otherwise. A QLineEdit claims every Undo key for itself, even with nothing of its own to take
// back, so in the panels' fields Ctrl+Z did nothing at all after a committed edit.

#include <QObject>

class QWidget;

namespace iastudio::ui {

class FieldUndoRouter : public QObject {
 public:
  /// Watches the fields inside `window` (installed on the application; removed with this
  /// object, which `window` owns).
  explicit FieldUndoRouter(QWidget* window);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QWidget* window_;
};

}  // namespace iastudio::ui
