#pragma once
// One open model with the user's settings and the engine's constraint system for them, and the
// undo history of every edit. Edits go through edit(): the engine validates and recomputes; a
// refused edit changes nothing and is not put on the history, so no work is lost.
// The model and the system are immutable and shared (views, panels, the solver and the undo
// history hold the same objects): an edit makes a new system and a merge a new model instead of
// changing them in place, so whoever still holds the old ones holds valid objects, and nothing
// is copied per edit.

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <memory>
#include <optional>

#include "iastudio/constraint_system.h"
#include "iastudio/project.h"
#include "iastudio/settings.h"
#include "iastudio/topology.h"

namespace iastudio::ui {

/// A model made ready for a session (its display triangles and constraint system built): the
/// work of opening a model, done off the GUI thread.
struct PreparedModel {
  Model model;
  Settings settings;
  ConstraintSystem system;
};
/// @throws InputError when `settings` fail on this model.
[[nodiscard]] PreparedModel prepareModel(Model model, Settings settings);

/// A prepared model with what a session needs beside it (the spec it was opened from).
struct OpenedModel {
  PreparedModel prepared;
  QString modelSpec;
  bool merged = false;
  std::optional<ProjectCamera> camera;  ///< a project's saved view
};

class ModelSession : public QObject {
  Q_OBJECT

 public:
  /// @throws InputError when `settings` already fail on this model.
  ModelSession(Model model, QString modelSpec, Settings settings = {}, bool merged = false,
               QObject* parent = nullptr);
  ModelSession(PreparedModel prepared, QString modelSpec, bool merged = false,
               QObject* parent = nullptr);

  [[nodiscard]] const Model& model() const { return *model_; }
  [[nodiscard]] const std::shared_ptr<const Model>& sharedModel() const { return model_; }
  [[nodiscard]] const QString& modelSpec() const { return spec_; }
  [[nodiscard]] const Settings& settings() const { return settings_; }
  [[nodiscard]] const ConstraintSystem& system() const { return *system_; }
  [[nodiscard]] const std::shared_ptr<const ConstraintSystem>& sharedSystem() const {
    return system_;
  }
  [[nodiscard]] QUndoStack* undoStack() { return &undo_; }

  /// An undoable edit named `text` ("Set scheme of surface 4 to pave"). Returns the engine's
  /// message when it refuses the new settings; then nothing changes. Settings equal to the
  /// current ones change nothing and make no history entry.
  std::optional<QString> edit(const QString& text, const Settings& settings);

  /// Sets validated settings without history (used by the undo commands).
  void restore(const Settings& settings);

  /// Whether the model is imprinted and merged (a project saved from it merges on loading).
  [[nodiscard]] bool merged() const { return merged_; }
  /// Replaces the model by its imprinted and merged form as one undoable step named `text`.
  /// Volume ids stay, so volume sizes and sweeps by direction or automatic stay; surface and
  /// curve settings, user rows and sweeps by surface ids refer to ids the merge renumbers and
  /// are dropped (undo brings them back with the old model). Returns the engine's message when
  /// the settings kept fail on the merged model; then nothing changes.
  std::optional<QString> adoptMerged(const QString& text, Model merged);
  /// Sets a model, its settings and merge state without history (used by the undo commands).
  void restoreModel(std::shared_ptr<const Model> model, const Settings& settings, bool merged);

 signals:
  /// The model itself was replaced (merge, or its undo): views holding it must take the new one.
  /// Emitted before changed().
  void modelReplaced();
  /// The settings and the constraint system changed.
  void changed();

 private:
  std::shared_ptr<const Model> model_;
  QString spec_;
  Settings settings_;
  std::shared_ptr<const ConstraintSystem> system_;
  /// Built by edit() (or adoptMerged()), taken by the redo it pushes.
  std::shared_ptr<const ConstraintSystem> pending_;
  QUndoStack undo_;
  bool merged_ = false;

  /// The system of `settings` on the current model: from the current system when only goals
  /// change (rebuildGoals: a size edit on plate-holes-3000 in milliseconds), else built anew.
  [[nodiscard]] std::shared_ptr<const ConstraintSystem> systemFor(const Settings& settings) const;
};

}  // namespace iastudio::ui
