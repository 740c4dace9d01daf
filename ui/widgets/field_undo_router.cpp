#include "field_undo_router.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QKeyEvent>
#include <QLineEdit>

namespace iastudio::ui {

namespace {

// The text of a field when it was last committed (focus in, Return, focus out).
constexpr const char* kCommitted = "iastudioCommittedText";

/// The line edit a key event to `w` edits: the widget itself or a spin box's own.
QLineEdit* lineEditOf(QObject* w) {
  if (auto* edit = qobject_cast<QLineEdit*>(w)) return edit;
  if (auto* spin = qobject_cast<QAbstractSpinBox*>(w)) return spin->findChild<QLineEdit*>();
  return nullptr;
}

/// Whether the user has typed in the field since its last commit: changed by hand (a
/// programmatic setText, as after an undo, clears the flag) and not back at the committed text.
bool typedSinceCommit(const QLineEdit* edit) {
  return edit->isModified() && edit->text() != edit->property(kCommitted).toString();
}

}  // namespace

FieldUndoRouter::FieldUndoRouter(QWidget* window) : QObject(window), window_(window) {
  qApp->installEventFilter(this);
}

bool FieldUndoRouter::eventFilter(QObject* watched, QEvent* event) {
  const QEvent::Type type = event->type();
  if (type != QEvent::ShortcutOverride && type != QEvent::KeyPress && type != QEvent::FocusIn &&
      type != QEvent::FocusOut)
    return false;
  auto* widget = qobject_cast<QWidget*>(watched);
  if (!widget || !window_->isAncestorOf(widget)) return false;
  QLineEdit* edit = lineEditOf(widget);
  if (!edit) return false;
  if (type == QEvent::FocusIn || type == QEvent::FocusOut) {
    edit->setProperty(kCommitted, edit->text());
    return false;
  }
  auto* key = static_cast<QKeyEvent*>(event);
  if (type == QEvent::KeyPress) {
    if (key->key() == Qt::Key_Return || key->key() == Qt::Key_Enter)
      edit->setProperty(kCommitted, edit->text());
    return false;
  }
  // Not taken by the field: the window's Undo or Redo action gets the shortcut.
  if (key->matches(QKeySequence::Undo) && !typedSinceCommit(edit)) return event->ignore(), true;
  if (key->matches(QKeySequence::Redo) && !(typedSinceCommit(edit) || edit->isRedoAvailable()))
    return event->ignore(), true;
  return false;
}

}  // namespace iastudio::ui
