#include "model_tree.h"

#include <QHeaderView>
#include <QSignalBlocker>
#include <set>

namespace iastudio::ui {

namespace {
constexpr int kKindRole = Qt::UserRole;
constexpr int kIdRole = Qt::UserRole + 1;

QTreeWidgetItem* makeItem(QTreeWidgetItem* parent, EntityKind kind, Id id, const QString& detail) {
  auto* item = new QTreeWidgetItem(parent);
  item->setText(0, QString::fromStdString(displayName(kind, id)));
  item->setText(1, detail);
  item->setData(0, kKindRole, static_cast<int>(kind));
  item->setData(0, kIdRole, id);
  return item;
}
}  // namespace

ModelTree::ModelTree(QWidget* parent) : QTreeWidget(parent) {
  setColumnCount(2);
  setHeaderLabels({tr("Entity"), tr("Geometry")});
  header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  // Every row one line high, and the name column sized from a sample of rows, not by measuring
  // each of a large model's thousands (every volume opens expanded).
  setUniformRowHeights(true);
  header()->setResizeContentsPrecision(200);
  setSelectionMode(QAbstractItemView::SingleSelection);
  connect(this, &QTreeWidget::itemSelectionChanged, this, [this] {
    if (syncing_) return;
    const auto items = selectedItems();
    if (items.isEmpty()) {
      emit entitySelected(std::nullopt);
      return;
    }
    const QVariant kind = items.front()->data(0, kKindRole);
    if (!kind.isValid()) return;
    emit entitySelected(PickedEntity{static_cast<EntityKind>(kind.toInt()),
                                     items.front()->data(0, kIdRole).toInt()});
  });
  connect(this, &QTreeWidget::itemExpanded, this, &ModelTree::fillCurves);
}

void ModelTree::fillCurves(QTreeWidgetItem* item) {
  if (!model_ || !item || item->childCount() > 0 ||
      item->data(0, kKindRole).toInt() != static_cast<int>(EntityKind::Surface))
    return;
  const Surface& surface = model_->surface(item->data(0, kIdRole).toInt());
  std::set<Id> seen;
  for (Id loopId : surface.loops)
    for (const CurveUse& use : model_->loop(loopId).uses)
      if (seen.insert(use.curve).second)
        makeItem(item, EntityKind::Curve, use.curve,
                 QString::fromStdString(model_->curve(use.curve).geometry));
}

void ModelTree::setModel(const Model* model) {
  syncing_ = true;
  clear();
  model_ = model;
  surfaceItems_.assign(model ? model->surfaces().size() : 0, nullptr);
  if (model) {
    for (const Volume& volume : model->volumes()) {
      auto* v = new QTreeWidgetItem(this);
      v->setText(0, QString::fromStdString(displayName(EntityKind::Volume, volume.id)));
      v->setText(1, tr("%1 surfaces").arg(volume.surfaces.size()));
      v->setData(0, kKindRole, static_cast<int>(EntityKind::Volume));
      v->setData(0, kIdRole, volume.id);
      for (Id s : volume.surfaces) {
        const Surface& surface = model->surface(s);
        auto* item = makeItem(v, EntityKind::Surface, s, QString::fromStdString(surface.geometry));
        item->setChildIndicatorPolicy(QTreeWidgetItem::ShowIndicator);  // curves on opening
        if (!surfaceItems_[static_cast<size_t>(s - 1)])
          surfaceItems_[static_cast<size_t>(s - 1)] = item;
      }
      v->setExpanded(true);
    }
  }
  syncing_ = false;
}

void ModelTree::selectEntity(std::optional<PickedEntity> entity) {
  syncing_ = true;
  clearSelection();
  // A curve's row is under its first surface's (made there if not yet).
  if (entity && entity->kind == EntityKind::Curve && model_ && entity->id >= 1 &&
      static_cast<size_t>(entity->id) <= model_->curves().size())
    for (Id s : model_->surfacesOfCurve(entity->id)) {
      fillCurves(surfaceItems_[static_cast<size_t>(s - 1)]);
      break;
    }
  if (entity) {
    for (QTreeWidgetItemIterator it(this); *it; ++it) {
      QTreeWidgetItem* item = *it;
      if (item->data(0, kKindRole).toInt() == static_cast<int>(entity->kind) &&
          item->data(0, kIdRole).toInt() == entity->id) {
        item->setSelected(true);
        scrollToItem(item);
        break;
      }
    }
  }
  syncing_ = false;
}

}  // namespace iastudio::ui
