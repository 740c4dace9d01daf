#pragma once
// The model tree: volumes -> surfaces -> curves, kept in sync with the view's selection.

#include <QTreeWidget>
#include <optional>

#include "iastudio/topology.h"
#include "picked_entity.h"

namespace iastudio::ui {

class ModelTree : public QTreeWidget {
  Q_OBJECT

 public:
  explicit ModelTree(QWidget* parent = nullptr);
  void setModel(const Model* model);
  /// Selects (and scrolls to) the first item of the entity without emitting entitySelected.
  void selectEntity(std::optional<PickedEntity> entity);

 signals:
  void entitySelected(std::optional<iastudio::ui::PickedEntity> entity);

 private:
  bool syncing_ = false;
};

}  // namespace iastudio::ui
