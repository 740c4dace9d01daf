// The main window's Curves dock: the table's selection drives the view's, and its bulk edits of
// the selected curves become one undoable settings edit each.

#include "curve_table.h"
#include "main_window.h"
#include "model_session.h"
#include "vtk_view_widget.h"

namespace iastudio::ui {

void MainWindow::connectCurveTable() {
  connect(curves_, &CurveTable::curvesSelected, this, [this](std::vector<Id> curves) {
    if (!session_) return;
    emphasized_ = curves.size() > 1 ? curves : std::vector<Id>{};
    view_->setEmphasizedCurves(emphasized_);
    select(curves.empty()
               ? std::nullopt
               : std::optional<PickedEntity>(PickedEntity{EntityKind::Curve, curves.front()}));
  });
  // Bulk edits: one undoable step for all the selected curves.
  auto bulk = [this](const QString& text, const std::vector<Id>& curves, auto change) {
    if (!session_ || curves.empty()) return;
    Settings s = session_->settings();
    for (Id c : curves) change(s, c);
    applySettings(text.arg(curves.size()), s);
  };
  connect(curves_, &CurveTable::goalRequested, this, [bulk](std::vector<Id> curves, double goal) {
    bulk(tr("Set goal %1 on %2 curves").arg(goal), curves, [goal](Settings& s, Id c) {
      CurveSettings& cs = s.curves[c];
      cs.intervals = goal;
      if (cs.firmness == Firmness::Hard) cs.firmness = Firmness::Soft;
    });
  });
  connect(curves_, &CurveTable::fixRequested, this, [this, bulk](std::vector<Id> curves) {
    if (!solution_ || solution_->result.x.empty()) {
      reportError(tr("no intervals to fix the curves at: solve first"));
      return;
    }
    const std::vector<long> x = solution_->result.x;
    bulk(tr("Fix %1 curves"), curves, [x](Settings& s, Id c) {
      CurveSettings& cs = s.curves[c];
      cs.intervals = static_cast<double>(x[static_cast<size_t>(c - 1)]);
      cs.firmness = Firmness::Hard;
    });
  });
  connect(curves_, &CurveTable::clearRequested, this, [bulk](std::vector<Id> curves) {
    bulk(tr("Clear settings of %1 curves"), curves, [](Settings& s, Id c) { s.curves.erase(c); });
  });
}

}  // namespace iastudio::ui
