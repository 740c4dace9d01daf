#pragma once
// One open model with the user's settings and the engine's constraint system for them, and the
// undo history of every edit. Edits go through edit(): the engine validates and recomputes; a
// refused edit changes nothing and is not put on the history, so no work is lost.

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <optional>

#include "iastudio/constraint_system.h"
#include "iastudio/settings.h"
#include "iastudio/topology.h"

namespace iastudio::ui {

class ModelSession : public QObject {
  Q_OBJECT

 public:
  /// @throws InputError when `settings` already fail on this model.
  ModelSession(Model model, QString modelSpec, Settings settings = {}, QObject* parent = nullptr);

  [[nodiscard]] const Model& model() const { return model_; }
  [[nodiscard]] const QString& modelSpec() const { return spec_; }
  [[nodiscard]] const Settings& settings() const { return settings_; }
  [[nodiscard]] const ConstraintSystem& system() const { return system_; }
  [[nodiscard]] QUndoStack* undoStack() { return &undo_; }

  /// An undoable edit named `text` ("Set scheme of surface 4 to pave"). Returns the engine's
  /// message when it refuses the new settings; then nothing changes.
  std::optional<QString> edit(const QString& text, const Settings& settings);

  /// Sets validated settings without history (used by the undo commands).
  void restore(const Settings& settings);

 signals:
  /// The settings and the constraint system changed.
  void changed();

 private:
  Model model_;
  QString spec_;
  Settings settings_;
  ConstraintSystem system_;
  std::optional<ConstraintSystem> pending_;  ///< built by edit(), taken by the redo it pushes
  QUndoStack undo_;
};

}  // namespace iastudio::ui
