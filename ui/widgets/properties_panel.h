#pragma once
// The side panel: what the engine knows about the selected surface, curve or volume.

#include <QTextBrowser>
#include <optional>

#include "iastudio/constraint_system.h"
#include "iastudio/topology.h"
#include "picked_entity.h"

namespace iastudio::ui {

class PropertiesPanel : public QTextBrowser {
  Q_OBJECT

 public:
  explicit PropertiesPanel(QWidget* parent = nullptr);
  /// `system` (may be null) adds what the engine decided: a volume's sweep or why it has none.
  void show(const Model* model, const ConstraintSystem* system, std::optional<PickedEntity> entity);
};

/// The panel's HTML for one entity (also used by tests).
[[nodiscard]] QString describeEntity(const Model& model, const ConstraintSystem* system,
                                     PickedEntity entity);

}  // namespace iastudio::ui
