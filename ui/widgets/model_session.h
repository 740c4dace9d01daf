#pragma once
// One open model with the user's settings and the engine's constraint system for them. Every
// edit goes through apply(): the engine validates and recomputes; a refused edit leaves the
// previous settings and system in place, so no work is lost.

#include <QObject>
#include <QString>
#include <optional>

#include "iastudio/constraint_system.h"
#include "iastudio/settings.h"
#include "iastudio/topology.h"

namespace iastudio::ui {

class ModelSession : public QObject {
  Q_OBJECT

 public:
  /// @throws InputError when the default settings already fail (an unusable model).
  explicit ModelSession(Model model, QObject* parent = nullptr);

  [[nodiscard]] const Model& model() const { return model_; }
  [[nodiscard]] const Settings& settings() const { return settings_; }
  [[nodiscard]] const ConstraintSystem& system() const { return system_; }

  /// Validates and applies new settings. Returns the engine's message when they are refused.
  std::optional<QString> apply(const Settings& settings);

 signals:
  /// The settings and the constraint system changed.
  void changed();

 private:
  Model model_;
  Settings settings_;
  ConstraintSystem system_;
};

}  // namespace iastudio::ui
