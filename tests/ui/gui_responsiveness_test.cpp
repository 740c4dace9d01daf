// The window keeps handling events while a large model opens, solves and is edited: a 10 ms
// timer measures the longest wait of the event loop (issue: the GUI never freezes).

#include "gui_fixture.h"
#include "model_scene.h"
#include "solve_indicator.h"

using namespace iastudio;
using namespace iastudio::ui;

namespace guitest {
namespace {

/// The longest time between two ticks of a 10 ms timer while it runs.
class GapProbe {
 public:
  GapProbe() {
    timer_.setInterval(10);
    QObject::connect(&timer_, &QTimer::timeout, [this] {
      const qint64 now = clock_.elapsed();
      longest_ = std::max(longest_, now - last_);
      last_ = now;
    });
  }
  void start() {
    clock_.start();
    last_ = 0;
    longest_ = 0;
    timer_.start();
  }
  qint64 stop() {
    timer_.stop();
    longest_ = std::max(longest_, clock_.elapsed() - last_);
    return longest_;
  }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 last_ = 0, longest_ = 0;
};

/// Runs the event loop for `ms` (frames requested by the last change get drawn).
void settle(int ms) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < ms) QApplication::processEvents(QEventLoop::AllEvents, 10);
}

}  // namespace

TEST_F(GuiTest, AThousandHolePlateOpensSolvesAndTakesEditsWithoutFreezingTheWindow) {
  GapProbe probe;
  probe.start();
  ASSERT_TRUE(window_->openModel("example:plate-holes-1000"));
  const std::vector<long> x = waitForSolution(*window_).result.x;  // a copy: edits replace it
  ASSERT_EQ(x.size(), 3012u);
  settle(300);
  const qint64 openGap = probe.stop();
  window_->grab().save(QString(IASTUDIO_TEST_OUTPUT_DIR) +
                       "/gui-plate-holes-1000.png");  // to look at

  // Goal edits as the curve table makes them; each is solved and drawn before the next.
  std::vector<qint64> editGaps;
  for (Id curve : {5, 1500, 3000}) {
    Settings s = window_->session()->settings();
    s.curves[curve].intervals = 2.0 * x[static_cast<size_t>(curve - 1)];
    probe.start();
    ASSERT_TRUE(window_->applySettings(QString("curve %1 goal").arg(curve), s));
    EXPECT_EQ(waitForSolution(*window_).result.x.size(), 3012u);
    settle(300);
    editGaps.push_back(probe.stop());
  }
  std::cout << "longest wait of the event loop: open " << openGap << " ms, edits";
  for (qint64 g : editGaps) std::cout << " " << g;
  std::cout << " ms\n";
  // The load, the display triangles, the constraints and the solve run in the background; the
  // opening's turn (scene, tree, tables), each part of the first frame (ModelScene::Reveal) and
  // each edit's frame over the kept picture stay under 100 ms here (87-91 ms open, 32-44 ms
  // edits on this machine; 273 and 110 ms before). The bounds leave room for a CI machine
  // running other tests beside this one; the printed waits are what bench/results-live.md
  // follows.
  EXPECT_LT(openGap, 1000) << "the event loop stalled while opening";
  for (qint64 g : editGaps) EXPECT_LT(g, 500) << "the event loop stalled on an edit";
}

TEST_F(GuiTest, ASlowSolveOnAThousandHolePlateIsCancelledWhileTheViewKeepsPainting) {
  ASSERT_TRUE(window_->openModel("example:plate-holes-1000"));
  ASSERT_EQ(waitForSolution(*window_).result.x.size(), 3012u);
  settle(300);
  // Knapsack-like user rows over hole circles (as on plate-holes-16 in the editing tests), the
  // last two over curves of the first two as well: a solve of seconds, which the exact search
  // cannot prove quickly (the CLI with these rows: 15.6 s, unproved; the first two alone took
  // 1.1 s, then 0.4 s once the search's steps got cheaper, too short to cancel reliably).
  Settings s = window_->session()->settings();
  s.constraints = {
      "97 c13 + 89 c16 + 83 c19 + 79 c22 + 73 c25 + 71 c28 + 67 c31 + 61 c34 + 59 c37 + "
      "53 c40 = 100007",
      "91 c43 + 87 c46 + 85 c49 + 77 c52 + 43 c55 = 30001 + c58",
      "97 c13 + 101 c43 + 93 c67 + 89 c16 + 83 c46 + 79 c76 + 71 c19 + 67 c49 = 180021",
      "103 c22 + 95 c52 + 91 c91 + 81 c25 + 77 c55 + 69 c100 = 150009 + c103"};
  PaintCounter counter;
  window_->view()->installEventFilter(&counter);
  GapProbe probe;
  probe.start();
  ASSERT_TRUE(window_->applySettings("Knapsack rows", s));
  SolveIndicator* indicator = window_->solveIndicator();
  QElapsedTimer clock;
  clock.start();
  // Until Cancel shows and the view has drawn the intervals grey (stale) at least once.
  while ((!indicator->cancelButton()->isVisible() || counter.paints == 0 ||
          !window_->view()->scene()->intervalsStale()) &&
         clock.elapsed() < 10000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  ASSERT_TRUE(indicator->cancelButton()->isVisible()) << "no Cancel while solving";
  EXPECT_TRUE(window_->view()->scene()->intervalsStale());
  QTest::mouseClick(indicator->cancelButton(), Qt::LeftButton);
  const qint64 cancelledAt = clock.elapsed();
  const ModelSolution& solution = waitForSolution(*window_);
  EXPECT_LT(clock.elapsed() - cancelledAt, 1000) << "Cancel did not stop the solve at once";
  settle(300);
  const qint64 gap = probe.stop();
  window_->view()->removeEventFilter(&counter);
  std::cout << "slow solve cancelled after " << cancelledAt << " ms: " << counter.paints
            << " paints of the view, longest wait of the event loop " << gap << " ms\n";
  EXPECT_TRUE(solution.result.interrupted);
  EXPECT_EQ(solution.result.x.size(), 3012u);  // the best point so far, shown
  EXPECT_FALSE(window_->view()->scene()->intervalsStale());
  EXPECT_GE(counter.paints, 2) << "the view stopped painting";
  EXPECT_LT(gap, 1000) << "the event loop stalled while solving";
}

}  // namespace guitest
