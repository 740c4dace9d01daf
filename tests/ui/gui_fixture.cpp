#include "gui_fixture.h"

using namespace iastudio;
using namespace iastudio::ui;

namespace guitest {

void GuiTest::SetUp() {
  window_ = std::make_unique<MainWindow>();
  window_->setErrorReporter([this](const QString& m) { errors_ << m; });
  window_->resize(1100, 700);
  window_->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
  ASSERT_TRUE(window_->openModel("example:cam-shaft"));
  QApplication::processEvents();
  window_->view()->grabFramebuffer();  // one frame, so the camera has its final aspect
}

Id GuiTest::camTop() const {
  for (const Surface& s : window_->model()->surfaces())
    if (s.planar && s.planeNormal.z > 0.5 && s.loops.size() == 2 &&
        window_->model()->loop(s.loops[0]).uses.size() == 4)
      return s.id;
  return 0;
}

QPoint GuiTest::onCamTop() const {
  const TriangleMesh& s = window_->model()->displayMesh(camTop());
  Vec3 best{-1e9, 0, 0};
  for (const auto& t : s.triangles) {
    const Vec3 c = (1.0 / 3) * (s.points[t[0]] + s.points[t[1]] + s.points[t[2]]);
    if (c.x > best.x) best = c;
  }
  return window_->view()->projectToWidget(best + Vec3{-0.3, 0, 0});
}

namespace {
QAction* findIn(QMenu* menu, const QString& text) {
  for (QAction* action : menu->actions()) {
    if (action->text().startsWith(text)) return action;
    if (action->menu())
      if (QAction* inner = findIn(action->menu(), text)) return inner;
  }
  return nullptr;
}
}  // namespace

QAction* menuAction(QMainWindow& window, const QString& text) {
  for (QAction* menu : window.menuBar()->actions())
    if (menu->menu())
      if (QAction* action = findIn(menu->menu(), text)) return action;
  return nullptr;
}

Id camFlank(const Model& model) {
  for (const Surface& s : model.surfaces())
    if (s.planar && std::abs(s.planeNormal.z) < 0.1) return s.id;
  return 0;
}

void choose(QComboBox* box, const QString& text) {
  const int index = box->findText(text);
  ASSERT_GE(index, 0) << text.toStdString();
  box->setCurrentIndex(index);
  emit box->activated(index);
}

const ModelSolution& waitForSolution(MainWindow& window) {
  QElapsedTimer clock;
  clock.start();
  while ((!window.solution() || !window.solveRunner()->current()) && clock.elapsed() < 30000)
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  EXPECT_NE(window.solution(), nullptr);
  return *window.solution();
}

std::string comparisonDir() {
  const std::string dir = std::string(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-comparisons";
  std::filesystem::create_directories(dir);
  return dir;
}

std::string systemText(const ConstraintSystem& s) {
  std::string text;
  for (const ConstraintRow& r : s.rows) text += r.text + "\n";
  for (const CurveGoal& g : s.curves)
    text += std::to_string(g.curve) + " " + std::to_string(g.goal) + " " +
            firmnessName(g.firmness) + " " + std::to_string(g.lo) + " " +
            (g.hi ? std::to_string(*g.hi) : "inf") + "\n";
  return text;
}

}  // namespace guitest

int main(int argc, char** argv) {
  iastudio::ui::useVtkSurfaceFormat();  // before QApplication
  QApplication app(argc, argv);
  std::filesystem::create_directories(IASTUDIO_TEST_OUTPUT_DIR);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
