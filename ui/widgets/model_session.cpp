#include "model_session.h"

#include <QUndoCommand>

#include "iastudio/error.h"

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

}  // namespace

ModelSession::ModelSession(Model model, QString modelSpec, Settings settings, QObject* parent)
    : QObject(parent),
      model_(std::move(model)),
      spec_(std::move(modelSpec)),
      settings_(std::move(settings)),
      system_(buildConstraintSystem(model_, settings_)) {}

std::optional<QString> ModelSession::edit(const QString& text, const Settings& settings) {
  try {
    pending_ = buildConstraintSystem(model_, settings);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  // push() runs the command's redo() at once, which takes the system just built: one build per
  // edit, validation and application alike.
  undo_.push(new SettingsEdit(this, settings_, settings, text));
  pending_.reset();
  return std::nullopt;
}

void ModelSession::restore(const Settings& settings) {
  if (pending_) {
    system_ = std::move(*pending_);
    pending_.reset();
  } else {
    system_ = buildConstraintSystem(model_, settings);  // validated when the edit was made
  }
  settings_ = settings;
  emit changed();
}

}  // namespace iastudio::ui
