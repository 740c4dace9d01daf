// The main window's size commands, as Cubit has them: a default interval size for the whole
// model, a size on a volume or a surface (the selection's), the fewest intervals of a closed
// curve. Each is one undoable edit; the engine derives every curve's goal from them
// (curve_goals.h: the curve's own size, else its surfaces' smallest, else its volumes'
// smallest, else the default).

#include <QInputDialog>
#include <QMenu>

#include "edit_names.h"
#include "main_window.h"
#include "model_session.h"

namespace iastudio::ui {

void MainWindow::addSizeActions(QMenu* edit) {
  describe(edit->addAction(tr("Default interval &size..."), this,
                           [this] {
                             if (!session_) return;
                             bool ok = false;
                             const double diagonal = session_->model().boundingBox().diagonal();
                             const double now = session_->settings().size.value_or(diagonal / 20);
                             const double size = QInputDialog::getDouble(
                                 this, tr("Default interval size"),
                                 tr("Size for every curve without its own:"), now, 1e-9, 1e9, 4,
                                 &ok);
                             if (ok) setSize(std::nullopt, size);
                           }),
           tr("The size every curve without its own size, or its surfaces' or volumes', gets"));
  describe(edit->addAction(
               tr("Size of the selected &volume or surface..."), this,
               [this] {
                 if (!session_ || !selection_ ||
                     (selection_->kind != EntityKind::Volume &&
                      selection_->kind != EntityKind::Surface)) {
                   reportError(
                       tr("select a volume or a surface first (a curve's size is in its panel)"));
                   return;
                 }
                 bool ok = false;
                 const QString name =
                     QString::fromStdString(displayName(selection_->kind, selection_->id));
                 const double size = QInputDialog::getDouble(
                     this, tr("Interval size"), tr("Size on %1 (0 clears it):").arg(name), 0, 0,
                     1e9, 4, &ok);
                 if (ok) setSize(selection_, size > 0 ? std::optional<double>(size) : std::nullopt);
               }),
           tr("A size for the curves of the selected volume or surface (the smallest wins)"));
  describe(
      edit->addAction(tr("&Closed curve minimum..."), this,
                      [this] {
                        if (!session_) return;
                        bool ok = false;
                        const int now = static_cast<int>(
                            session_->settings().closedCurveMinimum.value_or(kClosedCurveMinimum));
                        const int minimum = QInputDialog::getInt(
                            this, tr("Closed curve minimum"),
                            tr("Fewest intervals on a full circle:"), now, 1, 1000000, 1, &ok);
                        if (ok) setClosedCurveMinimum(minimum);
                      }),
      tr("The fewest intervals a full circle gets (3 unless set)"));
}

bool MainWindow::setSize(std::optional<PickedEntity> entity, std::optional<double> size) {
  if (!session_) return false;
  Settings s = session_->settings();
  if (!entity) {
    const QString before = sizeText(s.size, tr("none"));
    s.size = size;
    return applySettings(changeName(tr("default size"), before, sizeText(size, tr("none"))), s);
  }
  const QString name = QString::fromStdString(displayName(entity->kind, entity->id));
  std::optional<double>* slot = nullptr;
  switch (entity->kind) {
    case EntityKind::Volume:
      slot = &s.volumes[session_->model().volume(entity->id).id].size;
      break;
    case EntityKind::Surface:
      slot = &s.surfaces[session_->model().surface(entity->id).id].size;
      break;
    case EntityKind::Curve:
      slot = &s.curves[session_->model().curve(entity->id).id].size;
      break;
    default:
      return false;
  }
  const QString before = sizeText(*slot, tr("inherited"));
  *slot = size;
  return applySettings(changeName(name + tr(" size"), before, sizeText(size, tr("inherited"))), s);
}

bool MainWindow::setClosedCurveMinimum(long minimum) {
  if (!session_) return false;
  Settings s = session_->settings();
  const long before = s.closedCurveMinimum.value_or(kClosedCurveMinimum);
  s.closedCurveMinimum = minimum;
  return applySettings(
      changeName(tr("closed curve minimum"), QString::number(before), QString::number(minimum)), s);
}

}  // namespace iastudio::ui
