// The main window's Quality dock: the histogram of f, whose bars select their curves in the table
// and the view.

#include "curve_table.h"
#include "main_window.h"
#include "ratio_histogram.h"
#include "vtk_view_widget.h"

namespace iastudio::ui {

void MainWindow::connectHistogram() {
  connect(histogram_, &RatioHistogram::curvesPicked, this, [this](std::vector<Id> curves) {
    if (!session_ || curves.empty()) return;
    emphasized_ = curves.size() > 1 ? curves : std::vector<Id>{};
    view_->setEmphasizedCurves(emphasized_);
    curves_->selectCurves(curves);
    select(PickedEntity{EntityKind::Curve, curves.front()});
  });
}

}  // namespace iastudio::ui
