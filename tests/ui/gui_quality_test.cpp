// The quality picture (Xvfb, real widgets): the histogram of f holds every curve in the bin of
// its ratio, a click on a bar selects that bar's curves in the table and the view, and the curve
// panel says what limits the selected curve.

#include "gui_fixture.h"
#include "iastudio/curve_limits.h"
#include "offscreen_render.h"
#include "ratio_histogram.h"

#include <map>

using namespace iastudio;
using namespace iastudio::ui;
using namespace guitest;

TEST_F(GuiTest, TheHistogramBinsEveryCurveByFAndABarClickSelectsItsCurves) {
  // Goals that the rows cannot all meet spread the curves over the bins.
  CurveTable* table = window_->curveTable();
  waitForSolution(*window_);
  table->view()->sortByColumn(CurveTable::Id, Qt::AscendingOrder);
  table->view()->selectionModel()->select(
      QItemSelection(table->view()->model()->index(0, 0), table->view()->model()->index(3, 0)),
      QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  table->goalBox()->setValue(2.6);
  table->setGoalButton()->click();
  const ModelSolution& solution = waitForSolution(*window_);
  ASSERT_FALSE(solution.result.x.empty());
  const ConstraintSystem& system = window_->session()->system();

  RatioHistogram* histogram = window_->histogram();
  window_->findChild<QDockWidget*>("qualityDock")->raise();
  QApplication::processEvents();
  const std::vector<double>& edges = ratioBinEdges();
  size_t binned = 0;
  int worstBin = -1;
  for (int b = 0; b < histogram->binCount(); ++b) {
    int coarser = 0;
    for (Id c : histogram->binCurves(b)) {
      const CurveGoal& g = system.curves[c];
      const long x = intervalOf(solution.result.x, c);
      const double f = goalRatio(g.goal, x);
      EXPECT_GE(f, edges[static_cast<size_t>(b)] * (1 - 1e-9)) << "curve " << c;
      if (static_cast<size_t>(b) + 1 < edges.size()) {
        EXPECT_LT(f, edges[static_cast<size_t>(b) + 1]);
      }
      coarser += static_cast<double>(x) > g.goal;
    }
    EXPECT_EQ(histogram->coarserIn(b), coarser);
    binned += histogram->binCurves(b).size();
    if (!histogram->binCurves(b).empty()) worstBin = b;
  }
  EXPECT_EQ(binned, system.curves.size());
  ASSERT_GT(worstBin, 0) << "the new goals should push some curve past f 1.05";
  window_->grab().save(QString(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-quality.png");  // docs

  // A click on the worst bar selects its curves, in the table too.
  const QRect bar = histogram->barRect(worstBin);
  ASSERT_FALSE(bar.isEmpty());
  EXPECT_EQ(histogram->binAt(bar.center()), worstBin);
  QTest::mouseClick(histogram, Qt::LeftButton, {}, bar.center());
  const std::vector<Id>& picked = histogram->binCurves(worstBin);
  ASSERT_TRUE(window_->selection().has_value());
  EXPECT_EQ(window_->selection()->id, picked.front());
  if (picked.size() > 1) {
    EXPECT_EQ(table->selectedCurves(), picked);
  }

  // The panel says what holds the selected curve, as the engine computes it.
  const CurveLimits limits = curveLimits(system, solution.result.x, picked.front());
  const QString shown = window_->curvePanel()->limitsLabel()->text();
  ASSERT_NE(limits.direction, 0) << "a curve past f 1.05 is not at its best count here";
  ASSERT_FALSE(limits.limits.empty());
  // The first six of each move are listed, the rest counted.
  std::map<int, int> perStep;
  for (const CurveLimit& l : limits.limits) {
    if (++perStep[l.step] > 6) continue;
    const QString what = l.row ? QString::fromStdString(system.row(l.row).text).toHtmlEscaped()
                               : QString("its bound");
    EXPECT_TRUE(shown.contains(what)) << shown.toStdString();
  }
  for (const auto& [step, count] : perStep) {
    EXPECT_TRUE(count <= 6 || shown.contains(QString("and %1 more").arg(count - 6)));
  }
  EXPECT_TRUE(
      shown.contains(limits.direction > 0 ? "more would be better" : "fewer would be better"))
      << shown.toStdString();
}

TEST_F(GuiTest, AnImageExportCanCarryTheHistogramInItsCornerAndLeavesTheRestAsTheView) {
  const ModelSolution& solution = waitForSolution(*window_);
  ASSERT_FALSE(solution.result.x.empty());
  const QString dir = QString(IASTUDIO_TEST_OUTPUT_DIR);
  ASSERT_TRUE(window_->exportImage(dir + "/gui-export-plain.png", 960, 720));
  ASSERT_TRUE(window_->exportImage(dir + "/gui-export-histogram.png", 960, 720, true))
      << window_->messages()->latest().toStdString();
  const QImage plain(dir + "/gui-export-plain.png"), with(dir + "/gui-export-histogram.png");
  ASSERT_EQ(plain.size(), QSize(960, 720));
  ASSERT_EQ(with.size(), plain.size());
  // The inset: at least 440x190 (a third of the width, a quarter of the height beyond) at the
  // view's scale, times the picture's scale against the view (its text reads as in the view),
  // lower right, mostly new pixels; the picture elsewhere untouched.
  const double scale =
      exportPixelScale(960, 720, window_->view()->width(), window_->view()->height());
  const int w = static_cast<int>(440 * scale), h = static_cast<int>(190 * scale);
  auto differing = [&](const QRect& r) {
    int n = 0;
    for (int y = r.top(); y <= r.bottom(); ++y)
      for (int x = r.left(); x <= r.right(); ++x) n += plain.pixel(x, y) != with.pixel(x, y);
    return n;
  };
  const QRect inset(960 - w - 8, 720 - h - 8, w, h);
  EXPECT_GT(differing(inset), inset.width() * inset.height() / 4);
  EXPECT_EQ(differing(QRect(0, 0, 960, 720 - h - 16)), 0);
  EXPECT_EQ(differing(QRect(0, 0, 960 - w - 16, 720)), 0);
  // No intervals (an infeasible edit): the export is the plain view, no empty histogram.
  Settings s = window_->session()->settings();
  s.curves[3].hi = 1;
  s.curves[1].lo = 50;
  ASSERT_TRUE(window_->applySettings("Bound curves 1 and 3", s));
  ASSERT_TRUE(waitForSolution(*window_).result.x.empty());
  ASSERT_TRUE(window_->exportImage(dir + "/gui-export-none.png", 960, 720, true));
  const QImage none(dir + "/gui-export-none.png");
  EXPECT_EQ(none.size(), QSize(960, 720));
}
