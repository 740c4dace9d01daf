#pragma once
// The model tree: volumes -> surfaces -> curves, kept in sync with the view's selection.

#include <QTreeWidget>
#include <optional>
#include <vector>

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
  /// A surface's curves, made when it is first opened or one of them selected: plate-holes-1000
  /// has 9,012 curve rows under its 3,006 surfaces, most never looked at.
  void fillCurves(QTreeWidgetItem* surface);

  bool syncing_ = false;
  const Model* model_ = nullptr;                // the model shown (the session's)
  std::vector<QTreeWidgetItem*> surfaceItems_;  // by surface id - 1 (owned by the tree)
};

}  // namespace iastudio::ui
