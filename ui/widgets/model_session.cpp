#include "model_session.h"

#include "iastudio/error.h"

namespace iastudio::ui {

ModelSession::ModelSession(Model model, QObject* parent)
    : QObject(parent),
      model_(std::move(model)),
      system_(buildConstraintSystem(model_, settings_)) {}

std::optional<QString> ModelSession::apply(const Settings& settings) {
  try {
    ConstraintSystem system = buildConstraintSystem(model_, settings);
    settings_ = settings;
    system_ = std::move(system);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  emit changed();
  return std::nullopt;
}

}  // namespace iastudio::ui
