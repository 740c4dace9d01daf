#include "model_session.h"

#include <QUndoCommand>

#include "iastudio/error.h"
#include "iastudio/settings.h"

namespace iastudio::ui {

namespace {

/// Replaces the whole settings; undo puts the old ones back. Settings are small, so whole copies
/// keep every command exact and independent of what kind of edit it was.
class SettingsEdit : public QUndoCommand {
 public:
  SettingsEdit(ModelSession* session, Settings before, Settings after, const QString& text)
      : QUndoCommand(text),
        session_(session),
        before_(std::move(before)),
        after_(std::move(after)) {}
  void redo() override { session_->restore(after_); }
  void undo() override { session_->restore(before_); }

 private:
  ModelSession* session_;
  Settings before_, after_;
};

/// Replaces the model with its settings (a merge); undo puts the old model and settings back.
class ModelSwap : public QUndoCommand {
 public:
  struct State {
    std::shared_ptr<const Model> model;
    Settings settings;
    bool merged;
  };
  ModelSwap(ModelSession* session, State before, State after, const QString& text)
      : QUndoCommand(text),
        session_(session),
        before_(std::move(before)),
        after_(std::move(after)) {}
  void redo() override { session_->restoreModel(after_.model, after_.settings, after_.merged); }
  void undo() override { session_->restoreModel(before_.model, before_.settings, before_.merged); }

 private:
  ModelSession* session_;
  State before_, after_;
};

/// What survives a merge: the settings keyed by volume (volume ids stay).
Settings volumeLevelSettings(const Settings& s) {
  Settings kept;
  kept.size = s.size;
  kept.closedCurveMinimum = s.closedCurveMinimum;
  kept.volumes = s.volumes;
  for (const auto& [volume, sweep] : s.sweeps)
    if (sweep.automatic || sweep.direction) kept.sweeps[volume] = sweep;
  return kept;
}

}  // namespace

PreparedModel prepareModel(Model model, Settings settings) {
  // Display triangles first, before any worker thread shares the model's geometry (topology.h).
  model.prepareDisplay();
  ConstraintSystem system = buildConstraintSystem(model, settings);
  return {std::move(model), std::move(settings), std::move(system)};
}

ModelSession::ModelSession(Model model, QString modelSpec, Settings settings, bool merged,
                           QObject* parent)
    : ModelSession(prepareModel(std::move(model), std::move(settings)), std::move(modelSpec),
                   merged, parent) {}

ModelSession::ModelSession(PreparedModel prepared, QString modelSpec, bool merged, QObject* parent)
    : QObject(parent),
      model_(std::make_shared<const Model>(std::move(prepared.model))),
      spec_(std::move(modelSpec)),
      settings_(std::move(prepared.settings)),
      system_(std::make_shared<const ConstraintSystem>(std::move(prepared.system))),
      merged_(merged) {}

std::optional<QString> ModelSession::adoptMerged(const QString& text, Model merged) {
  const Settings kept = volumeLevelSettings(settings_);
  merged.prepareDisplay();
  try {
    pending_ = std::make_shared<const ConstraintSystem>(buildConstraintSystem(merged, kept));
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  undo_.push(new ModelSwap(this, {model_, settings_, merged_},
                           {std::make_shared<const Model>(std::move(merged)), kept, true}, text));
  pending_.reset();
  return std::nullopt;
}

void ModelSession::restoreModel(std::shared_ptr<const Model> model, const Settings& settings,
                                bool merged) {
  model_ = std::move(model);
  merged_ = merged;
  // The current system belongs to the model replaced: no goal-only shortcut from it.
  if (!pending_)
    pending_ = std::make_shared<const ConstraintSystem>(buildConstraintSystem(*model_, settings));
  emit modelReplaced();
  restore(settings);
}

std::optional<QString> ModelSession::edit(const QString& text, const Settings& settings) {
  // Nothing changed (a spin box reports Return and then the focus leaving it): no history entry.
  if (settingsToJson(settings) == settingsToJson(settings_)) return std::nullopt;
  try {
    pending_ = systemFor(settings);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  // push() runs the command's redo() at once, which takes the system just built: one build per
  // edit, validation and application alike.
  undo_.push(new SettingsEdit(this, settings_, settings, text));
  pending_.reset();
  return std::nullopt;
}

std::shared_ptr<const ConstraintSystem> ModelSession::systemFor(const Settings& settings) const {
  return std::make_shared<const ConstraintSystem>(
      systemAfterEdit(*system_, settings_, *model_, settings));
}

void ModelSession::restore(const Settings& settings) {
  if (pending_) {
    system_ = std::move(pending_);  // leaves pending_ empty
  } else {                          // undo, redo: validated when the edit was made
    system_ = systemFor(settings);
  }
  settings_ = settings;
  emit changed();
}

}  // namespace iastudio::ui
