#pragma once
// The GUI's message panel: refused edits, failed loads, infeasible solves (errors, red), things
// left undone such as an unswept volume (warnings, amber) and notes (plain), newest first, with
// the entity the engine named. Double-clicking a message selects the first entity it names
// ("curve 12", "surface 4", "volume 1"); the current message is shown in full, every entity a
// link, by the MessageDetail under it. Non-modal, so an engineer keeps working while reading.

#include <QListWidget>
#include <optional>

#include "picked_entity.h"

namespace iastudio::ui {

class MessagePanel : public QListWidget {
  Q_OBJECT

 public:
  enum class Severity { Error, Warning, Note };

  explicit MessagePanel(QWidget* parent = nullptr);
  void report(const QString& message, Severity severity = Severity::Error);
  [[nodiscard]] QString latest() const;
  /// The severity of the newest message (Note when there is none).
  [[nodiscard]] Severity latestSeverity() const;

 signals:
  /// A message naming this entity was double-clicked.
  void entityActivated(iastudio::ui::PickedEntity entity);
  /// The current message changed (a click, or a new message); empty when there is none.
  void messageSelected(const QString& message);
};

/// The first "curve N", "surface N" or "volume N" in a message (a volume is picked as itself).
[[nodiscard]] std::optional<PickedEntity> firstNamedEntity(const QString& message);

}  // namespace iastudio::ui
