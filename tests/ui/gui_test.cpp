// The GUI under Xvfb: the hosted VTK view's framebuffer against a baseline, clicks that select
// surfaces and curves, tree/view/properties kept in sync, mouse rotation, and a bad file reported
// without losing the open model.

#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidgetItem>
#include <QUndoStack>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "constraints_panel.h"
#include "curve_panel.h"
#include "iastudio/examples.h"
#include "iastudio/model_io.h"
#include "iastudio/project.h"
#include "image_compare.h"
#include "main_window.h"
#include "message_panel.h"
#include "model_session.h"
#include "model_tree.h"
#include "properties_panel.h"
#include "solve_runner.h"
#include "surface_panel.h"
#include "vtk_surface_format.h"
#include "vtk_view_widget.h"

using namespace iastudio;
using namespace iastudio::ui;

namespace {

class GuiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>();
    window_->setErrorReporter([this](const QString& m) { errors_ << m; });
    window_->resize(1100, 700);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    ASSERT_TRUE(window_->openModel("example:cam-shaft"));
    QApplication::processEvents();
    window_->view()->grabFramebuffer();  // one frame, so the camera has its final aspect
  }

  /// Surface of the cam top: planar, facing +z, two loops, four curves outside.
  Id camTop() const {
    for (const Surface& s : window_->model()->surfaces())
      if (s.planar && s.planeNormal.z > 0.5 && s.loops.size() == 2 &&
          window_->model()->loop(s.loops[0]).uses.size() == 4)
        return s.id;
    return 0;
  }

  std::unique_ptr<MainWindow> window_;
  QStringList errors_;
};

}  // namespace

namespace {
QAction* menuAction(QMainWindow& window, const QString& text) {
  for (QAction* menu : window.menuBar()->actions())
    if (menu->menu())
      for (QAction* action : menu->menu()->actions())
        if (action->text().startsWith(text)) return action;
  return nullptr;
}
}  // namespace

TEST(GuiFramebuffer, CamShaftViewMatchesBaseline) {
  VtkViewWidget view;
  view.resize(400, 300);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  view.setModel(buildExample("cam-shaft"));
  const QImage image = view.grabFramebuffer();
  ASSERT_EQ(image.width(), 400);
  const std::string out = std::string(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-cam-shaft.png";
  ASSERT_TRUE(image.convertToFormat(QImage::Format_RGB888).save(QString::fromStdString(out)));
  const ImageComparison result =
      compareWithBaseline(out, std::string(IASTUDIO_BASELINE_DIR) + "/gui-cam-shaft.png", 0.15,
                          IASTUDIO_TEST_OUTPUT_DIR);
  EXPECT_TRUE(result.passed) << result.message;
  // The same widget with a highlighted surface must not match: the comparison can fail.
  view.setHighlight(PickedEntity{EntityKind::Curve, 9});  // drawn thick and orange
  const std::string changed = std::string(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-cam-shaft-changed.png";
  ASSERT_TRUE(view.grabFramebuffer()
                  .convertToFormat(QImage::Format_RGB888)
                  .save(QString::fromStdString(changed)));
  const ImageComparison differs =
      compareWithBaseline(changed, std::string(IASTUDIO_BASELINE_DIR) + "/gui-cam-shaft.png", 0.15,
                          IASTUDIO_TEST_OUTPUT_DIR);
  EXPECT_FALSE(differs.passed) << differs.message;
}

TEST_F(GuiTest, ClickOnASurfaceSelectsItEverywhere) {
  const Model& model = *window_->model();
  const Id top = camTop();
  ASSERT_NE(top, 0);
  // The point of the cam top farthest out on the nose is never hidden by the cylinder.
  const Surface& s = model.surface(top);
  Vec3 best{-1e9, 0, 0};
  for (const auto& t : s.display.triangles) {
    const Vec3 c =
        (1.0 / 3) * (s.display.points[t[0]] + s.display.points[t[1]] + s.display.points[t[2]]);
    if (c.x > best.x) best = c;
  }
  const QPoint at = window_->view()->projectToWidget(best + Vec3{-0.3, 0, 0});
  QTest::mouseClick(window_->view(), Qt::LeftButton, Qt::NoModifier, at);
  ASSERT_TRUE(window_->selection().has_value());
  EXPECT_EQ(window_->selection()->kind, EntityKind::Surface);
  EXPECT_EQ(window_->selection()->id, top);
  ASSERT_EQ(window_->tree()->selectedItems().size(), 1);
  EXPECT_EQ(window_->tree()->selectedItems().front()->text(0), QString("surface %1").arg(top));
  EXPECT_TRUE(window_->properties()->toHtml().contains(QString("surface %1").arg(top)));
  EXPECT_TRUE(window_->properties()->toPlainText().contains("inner loop"));
  ASSERT_TRUE(window_->view()->scene()->highlight().has_value());
  EXPECT_EQ(window_->view()->scene()->highlight()->id, top);

  // A click on the background clears the selection.
  QTest::mouseClick(window_->view(), Qt::LeftButton, Qt::NoModifier, QPoint(3, 3));
  EXPECT_FALSE(window_->selection().has_value());
  EXPECT_TRUE(window_->tree()->selectedItems().isEmpty());
}

TEST_F(GuiTest, ClickOnACurveSelectsTheCurve) {
  const Model& model = *window_->model();
  // The vertical flank line nearest the eye (the iso view looks from +x, -y, +z).
  Id nearest = 0;
  double score = -1e9;
  for (const Curve& c : model.curves()) {
    if (c.geometry != "line" || std::abs(c.startTangent.z) < 0.99) continue;
    const double d = c.midpoint.x - c.midpoint.y;
    if (d > score) score = d, nearest = c.id;
  }
  ASSERT_NE(nearest, 0);
  QTest::mouseClick(window_->view(), Qt::LeftButton, Qt::NoModifier,
                    window_->view()->projectToWidget(model.curve(nearest).midpoint));
  ASSERT_TRUE(window_->selection().has_value());
  EXPECT_EQ(window_->selection()->kind, EntityKind::Curve);
  EXPECT_EQ(window_->selection()->id, nearest);
  EXPECT_TRUE(window_->properties()->toPlainText().contains("length"));
}

TEST_F(GuiTest, SelectingInTheTreeHighlightsInTheView) {
  QTreeWidgetItem* volume = window_->tree()->topLevelItem(0);
  ASSERT_NE(volume, nullptr);
  QTreeWidgetItem* surface = volume->child(2);
  ASSERT_NE(surface, nullptr);
  window_->tree()->setCurrentItem(surface);
  ASSERT_TRUE(window_->selection().has_value());
  EXPECT_EQ(QString("surface %1").arg(window_->selection()->id), surface->text(0));
  EXPECT_EQ(window_->view()->scene()->highlight()->id, window_->selection()->id);
}

TEST_F(GuiTest, DraggingRotatesTheCamera) {
  const QImage before = window_->view()->grabFramebuffer();
  const QPoint c = window_->view()->rect().center();
  QTest::mousePress(window_->view(), Qt::LeftButton, Qt::NoModifier, c);
  for (int i = 1; i <= 10; ++i) {
    QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(8 * i, 0)),
                     window_->view()->mapToGlobal(QPointF(c + QPoint(8 * i, 0))), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_->view(), &move);
  }
  QTest::mouseRelease(window_->view(), Qt::LeftButton, Qt::NoModifier, c + QPoint(80, 0));
  EXPECT_FALSE(window_->selection().has_value()) << "a drag is not a click";
  EXPECT_NE(window_->view()->grabFramebuffer(), before);
}

TEST_F(GuiTest, ABadFileIsReportedAndTheOpenModelStays) {
  EXPECT_FALSE(window_->openModel("/nonexistent/part.step"));
  ASSERT_EQ(errors_.size(), 1);
  EXPECT_EQ(errors_.front(), "/nonexistent/part.step: file does not exist");
  ASSERT_NE(window_->model(), nullptr);
  EXPECT_EQ(window_->model()->source(), "example:cam-shaft");
  EXPECT_FALSE(window_->openModel(QString(IASTUDIO_DATA_DIR) + "/truncated.step"));
  EXPECT_TRUE(errors_.back().contains("truncated STEP file"));
  EXPECT_EQ(window_->model()->surfaces().size(), 9u);
}

namespace {
/// The first mapped flank of the cam (a planar side face).
Id camFlank(const Model& model) {
  for (const Surface& s : model.surfaces())
    if (s.planar && std::abs(s.planeNormal.z) < 0.1) return s.id;
  return 0;
}
/// Picks an entry of a combo box as a user would (activated is what the panels listen to).
void choose(QComboBox* box, const QString& text) {
  const int index = box->findText(text);
  ASSERT_GE(index, 0) << text.toStdString();
  box->setCurrentIndex(index);
  emit box->activated(index);
}
}  // namespace

TEST_F(GuiTest, SelectedSurfaceShowsSchemeVertexTypesLabelsAndRows) {
  // Unswept, so the flank may take any scheme (swept, it must stay mapped: tested below).
  menuAction(*window_, "Clear sweeps")->trigger();
  const Id flank = camFlank(*window_->model());
  ASSERT_NE(flank, 0);
  window_->select(PickedEntity{EntityKind::Surface, flank});
  EXPECT_GT(window_->view()->scene()->overlayPropCount(), 4u);  // glyphs, arrows, labels
  SurfacePanel* panel = window_->surfacePanel();
  EXPECT_TRUE(panel->isVisible());
  EXPECT_EQ(panel->schemeBox()->currentText(), "automatic (map)");
  EXPECT_EQ(panel->vertexTable()->rowCount(), 4);
  EXPECT_EQ(panel->constraintTable()->rowCount(), 2);  // map: i row and j row
  EXPECT_TRUE(panel->constraintTable()->item(0, 1)->text().startsWith("map-"));

  // The user paves it: the engine recomputes, the table follows.
  choose(panel->schemeBox(), "pave");
  EXPECT_EQ(window_->session()->system().surfaces[flank - 1].scheme, Scheme::Pave);
  EXPECT_EQ(panel->constraintTable()->rowCount(), 2);
  EXPECT_EQ(panel->constraintTable()->item(0, 1)->text(), "pave-even");

  // A vertex typed as a side leaves three corners: the automatic choice becomes triprimitive.
  choose(panel->schemeBox(), "automatic (user)");
  auto* type = qobject_cast<QComboBox*>(panel->vertexTable()->cellWidget(0, 3));
  ASSERT_NE(type, nullptr);
  choose(type, "side");
  EXPECT_EQ(window_->session()->system().surfaces[flank - 1].scheme, Scheme::TriPrimitive);
  EXPECT_EQ(panel->constraintTable()->rowCount(), 5);  // even, minimum, three sides
  EXPECT_TRUE(window_->messages()->latest().isEmpty());
}

TEST_F(GuiTest, AnImpossibleSchemeIsRefusedAndNothingIsLost) {
  Id top = 0;
  for (const Surface& s : window_->model()->surfaces())
    if (s.planar && s.planeNormal.z > 0.5 && s.loops.size() == 2) top = s.id;
  window_->select(PickedEntity{EntityKind::Surface, top});
  const Settings before = window_->session()->settings();
  choose(window_->surfacePanel()->schemeBox(), "map");
  EXPECT_TRUE(
      window_->messages()->latest().contains(QString("surface %1: 2 loops, cannot map").arg(top)))
      << window_->messages()->latest().toStdString();
  EXPECT_EQ(settingsToJson(window_->session()->settings()), settingsToJson(before));
  EXPECT_EQ(window_->surfacePanel()->schemeBox()->currentIndex(), 0);  // back to automatic
  // The example opened with its sweep: a linking flank cannot be paved.
  const Id flank = camFlank(*window_->model());
  window_->select(PickedEntity{EntityKind::Surface, flank});
  EXPECT_EQ(window_->surfacePanel()->sweepRole()->text(),
            "linking surface of volume 1: linking set 1 (outer shell)");
  choose(window_->surfacePanel()->schemeBox(), "pave");
  EXPECT_TRUE(window_->messages()->latest().contains(
      QString("volume 1: linking surface %1 must be mapped or submapped").arg(flank)))
      << window_->messages()->latest().toStdString();
  EXPECT_EQ(window_->session()->system().surfaces[flank - 1].scheme, Scheme::Map);
}

TEST_F(GuiTest, CurvePanelEditsGoalFirmnessAndBounds) {
  window_->select(PickedEntity{EntityKind::Curve, 3});
  CurvePanel* panel = window_->curvePanel();
  ASSERT_TRUE(panel->isVisible());
  panel->intervalsBox()->setValue(8);
  emit panel->intervalsBox()->editingFinished();
  choose(panel->firmnessBox(), "hard");
  const CurveGoal& goal = window_->session()->system().curves[2];
  EXPECT_EQ(goal.firmness, Firmness::Hard);
  EXPECT_DOUBLE_EQ(goal.goal, 8);
  EXPECT_EQ(goal.lo, 8);
  EXPECT_TRUE(panel->goalLabel()->text().startsWith("8 (hard"));

  // Crossed bounds are refused with the curve named; the hard 8 stays.
  choose(panel->firmnessBox(), "default");
  panel->loBox()->setValue(5);
  panel->hiBox()->setValue(3);
  emit panel->hiBox()->editingFinished();
  EXPECT_EQ(window_->messages()->latest(), "curve 3: lower bound 5 exceeds upper bound 3");
  EXPECT_EQ(window_->session()->settings().curves.at(3).hi, std::nullopt);
}

TEST_F(GuiTest, SweepShowsLinkingSetsPathsAndRowsAndARowHighlightsItsCurves) {
  QAction* sweep = menuAction(*window_, "Sweep along -z");
  ASSERT_NE(sweep, nullptr);
  sweep->trigger();
  const ConstraintSystem& system = window_->session()->system();
  ASSERT_EQ(system.sweeps.size(), 1u);
  EXPECT_EQ(system.sweeps[0].linkingSets.size(), 3u);
  EXPECT_GT(window_->view()->scene()->sweepPropCount(),
            5u);  // spheres, ties, tubes, labels, legend
  ConstraintsPanel* panel = window_->constraintsPanel();
  EXPECT_EQ(panel->table()->rowCount(), static_cast<int>(system.rows.size()));
  EXPECT_TRUE(panel->summary()->text().contains("independent"));
  // The Figure 7 row (the one volume row the reduction keeps): its three curves drawn thick.
  const ConstraintRow* kept = nullptr;
  for (const ConstraintRow& r : system.rows)
    if (r.origin.kind == "sweep-path" &&
        std::count(system.reduction.independent.begin(), system.reduction.independent.end(), r.id))
      kept = &r;
  ASSERT_NE(kept, nullptr);
  panel->selectRow(kept->id);
  std::vector<Id> curves;
  for (const Term& t : kept->terms) curves.push_back(t.curve);
  EXPECT_EQ(window_->view()->scene()->emphasizedCurves(), curves);
  EXPECT_EQ(curves.size(), 3u);
}

TEST_F(GuiTest, SourcesAndTargetsAreDesignatedByPicking) {
  ASSERT_TRUE(window_->openModel("example:through-hole-block"));
  window_->view()->grabFramebuffer();
  const Model& m = *window_->model();
  Id top = 0, bottom = 0, front = 0;
  for (const Surface& f : m.surfaces()) {
    if (f.planar && f.planeNormal.z > 0.5) top = f.id;
    if (f.planar && f.planeNormal.z < -0.5) bottom = f.id;
    if (f.planar && f.planeNormal.y < -0.5) front = f.id;
  }
  ASSERT_EQ(window_->session()->system().sweeps.size(), 1u);  // an example opens with its sweep
  menuAction(*window_, "Clear sweeps")->trigger();
  EXPECT_TRUE(window_->session()->system().sweeps.empty());
  window_->setDesignating(true);
  // Click the top near a corner, away from the hole: it becomes the draft's source.
  QTest::mouseClick(window_->view(), Qt::LeftButton, Qt::NoModifier,
                    window_->view()->projectToWidget({0.4, 0.4, 2}));
  ASSERT_EQ(window_->sweepDraft().at(1).sources, std::vector<Id>{top});
  EXPECT_TRUE(window_->session()->system().sweeps.empty());  // no target yet: nothing applied
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("pick a target"));
  // A target that shares a curve with the source is refused; the draft stays for the next pick.
  window_->toggleSweepRole(front, true);
  EXPECT_TRUE(window_->messages()->latest().contains("share curve"))
      << window_->messages()->latest().toStdString();
  EXPECT_TRUE(window_->session()->system().sweeps.empty());
  window_->toggleSweepRole(front, true);   // unpick it
  window_->toggleSweepRole(bottom, true);  // the bottom: accepted
  ASSERT_EQ(window_->session()->system().sweeps.size(), 1u);
  EXPECT_EQ(window_->session()->system().sweeps[0].spec.sources, std::vector<Id>{top});
  EXPECT_EQ(window_->session()->system().sweeps[0].spec.targets, std::vector<Id>{bottom});
  EXPECT_EQ(window_->session()->settings().sweeps.at(1).targets, std::vector<Id>{bottom});
}

TEST_F(GuiTest, SettingsFilesAreSharedWithTheCli) {
  // The CLI's settings file: a hard count, a loop minimum and a user row on the cam shaft.
  const std::string path = std::string(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-settings.json";
  {
    std::ofstream out(path);
    out << R"({"format": "iastudio-settings/1", "curves": {"1": {"intervals": 6, "firmness": "hard"}},
               "surfaces": {"5": {"loop_min": 30}}, "constraints": ["c2 >= c3 + 1"]})";
  }
  ASSERT_TRUE(window_->loadSettings(QString::fromStdString(path)));
  const ConstraintSystem& system = window_->session()->system();
  EXPECT_EQ(system.curves[0].firmness, Firmness::Hard);
  EXPECT_EQ(system.rows.back().text, "user constraint 1: curve 2 >= curve 3 + 1");
  // The file replaces the settings as a whole (as --settings does): it names no sweep.
  EXPECT_TRUE(window_->session()->settings().sweeps.empty());
  // Saved and read back: the same settings.
  const std::string saved = std::string(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-settings-saved.json";
  ASSERT_TRUE(window_->saveSettings(QString::fromStdString(saved)));
  EXPECT_EQ(settingsToJson(readSettingsFile(saved)),
            settingsToJson(window_->session()->settings()));
  // A bad file is reported and changes nothing.
  {
    std::ofstream out(path);
    out << R"({"curves": {"1": {"lo": 9, "hi": 2}}})";
  }
  EXPECT_FALSE(window_->loadSettings(QString::fromStdString(path)));
  EXPECT_EQ(window_->messages()->latest(), "curve 1: lower bound 9 exceeds upper bound 2");
  EXPECT_EQ(window_->session()->system().curves[0].firmness, Firmness::Hard);
  EXPECT_FALSE(window_->saveSettings("/nonexistent-dir/s.json"));
  EXPECT_TRUE(window_->messages()->latest().startsWith(
      "/nonexistent-dir/s.json: cannot write the settings"));
}

namespace {
/// Waits until the newest requested solve has been delivered.
const ModelSolution& waitForSolution(MainWindow& window) {
  QElapsedTimer clock;
  clock.start();
  while ((window.solveRunner()->busy() || !window.solution() ||
          window.solution()->generation != window.solveRunner()->generation()) &&
         clock.elapsed() < 30000)
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  EXPECT_NE(window.solution(), nullptr);
  return *window.solution();
}

/// Everything the engine derived, as text: equal texts mean the same problem for the solver.
std::string systemText(const ConstraintSystem& s) {
  std::string text;
  for (const ConstraintRow& r : s.rows) text += r.text + "\n";
  for (const CurveGoal& g : s.curves)
    text += std::to_string(g.curve) + " " + std::to_string(g.goal) + " " +
            firmnessName(g.firmness) + " " + std::to_string(g.lo) + " " +
            (g.hi ? std::to_string(*g.hi) : "inf") + "\n";
  return text;
}
}  // namespace

TEST_F(GuiTest, FiveEditsUndoThreeRedoOneSaveAndReopen) {
  auto edit = [&](const QString& text, auto change) {
    Settings s = window_->session()->settings();
    change(s);
    ASSERT_TRUE(window_->applySettings(text, s)) << window_->messages()->latest().toStdString();
  };
  edit("Edit curve 3", [](Settings& s) { s.curves[3].intervals = 8; });
  edit("Edit curve 5", [](Settings& s) {
    s.curves[5] = {std::nullopt, 6.0, Firmness::Hard, std::nullopt, std::nullopt};
  });
  const Settings afterTwo = window_->session()->settings();
  edit("Set the scheme of surface 4 to pave",
       [](Settings& s) { s.surfaces[4].scheme = Scheme::Pave; });
  const Settings afterThree = window_->session()->settings();
  edit("Sweep along (0, 0, -1)", [](Settings& s) {
    s.sweeps.clear(), s.sweeps[1].direction = Vec3{0, 0, -1};
  });
  edit("Edit curve 7", [](Settings& s) { s.curves[7].lo = 3; });
  QUndoStack* stack = window_->session()->undoStack();
  EXPECT_EQ(stack->count(), 5);
  EXPECT_EQ(menuAction(*window_, "&Undo")->text(), "&Undo Edit curve 7");
  for (int i = 0; i < 3; ++i) menuAction(*window_, "&Undo")->trigger();
  EXPECT_EQ(settingsToJson(window_->session()->settings()), settingsToJson(afterTwo));
  menuAction(*window_, "&Redo")->trigger();
  EXPECT_EQ(settingsToJson(window_->session()->settings()), settingsToJson(afterThree));
  EXPECT_EQ(window_->session()->system().surfaces[3].scheme, Scheme::Pave);

  QTemporaryDir dir;
  const QString project = dir.filePath("cam.iaproj");
  const std::vector<long> solvedBeforeSaving = waitForSolution(*window_).result.x;
  ASSERT_TRUE(window_->saveProject(project));
  EXPECT_EQ(readProject(project.toStdString()).solution, solvedBeforeSaving);  // the last solution
  EXPECT_TRUE(stack->isClean());
  const std::string before = systemText(window_->session()->system());
  MainWindow reopened;
  reopened.setErrorReporter([](const QString& m) { ADD_FAILURE() << m.toStdString(); });
  ASSERT_TRUE(reopened.openProject(project));
  EXPECT_EQ(settingsToJson(reopened.session()->settings()), settingsToJson(afterThree));
  EXPECT_EQ(systemText(reopened.session()->system()), before);
  EXPECT_TRUE(reopened.session()->undoStack()->isClean());
  // ... and the same intervals.
  const std::vector<long> intervals = waitForSolution(*window_).result.x;
  ASSERT_FALSE(intervals.empty());
  EXPECT_EQ(waitForSolution(reopened).result.x, intervals);
}

TEST_F(GuiTest, BadProjectsAndUnwritablePathsAreReportedAndNothingIsLost) {
  QTemporaryDir dir;
  const QString corrupt = dir.filePath("corrupt.iaproj");
  {
    QFile f(corrupt);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("{\"format\": \"iastudio-project/1\", \"model\": ");
  }
  EXPECT_FALSE(window_->openProject(corrupt));
  EXPECT_TRUE(errors_.back().contains("not a project file")) << errors_.back().toStdString();
  const QString newer = dir.filePath("newer.iaproj");
  {
    QFile f(newer);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(
        R"({"format": "iastudio-project/9", "model": {"spec": "example:l-block", "hash": "example"}})");
  }
  EXPECT_FALSE(window_->openProject(newer));
  EXPECT_TRUE(errors_.back().contains("written by a newer IA Studio"))
      << errors_.back().toStdString();
  // The model file changed since the project was saved: reported, not applied.
  const QString step = dir.filePath("part.step");
  writeStep(buildExample("l-block"), step.toStdString());
  ASSERT_TRUE(window_->openModel(step));
  const QString project = dir.filePath("part.iaproj");
  ASSERT_TRUE(window_->saveProject(project));
  writeStep(buildExample("through-hole-block"), step.toStdString());
  MainWindow other;
  QStringList otherErrors;
  other.setErrorReporter([&](const QString& m) { otherErrors << m; });
  EXPECT_FALSE(other.openProject(project));
  ASSERT_EQ(otherErrors.size(), 1);
  EXPECT_TRUE(otherErrors.front().contains("changed since the project was saved"))
      << otherErrors.front().toStdString();
  // An unwritable path: reported, the open project and its file stay as they were.
  const QByteArray saved = [&] {
    QFile f(project);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    return f.readAll();
  }();
  EXPECT_FALSE(window_->saveProject("/nonexistent-dir/x.iaproj"));
  EXPECT_TRUE(window_->messages()->latest().startsWith("/nonexistent-dir/x.iaproj: cannot write"));
  EXPECT_EQ(window_->projectPath(), project);
  QFile f(project);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_EQ(f.readAll(), saved);
}

TEST_F(GuiTest, IntervalsFollowEditsLiveAndAnInfeasibleEditIsExplained) {
  const ModelSolution& first = waitForSolution(*window_);
  ASSERT_EQ(first.result.status, SolveStatus::Optimal);
  EXPECT_GT(window_->view()->scene()->intervalPropCount(), 10u);  // node marks and counts
  for (const ConstraintRow& r : window_->session()->system().rows)
    EXPECT_TRUE(r.satisfiedBy(first.result.x)) << r.text;
  const long before = first.result.x[2];
  // Three quick edits: only the newest is answered.
  int answers = 0;
  QObject::connect(window_->solveRunner(), &SolveRunner::solved, [&] { ++answers; });
  for (double goal : {2.0 * before, 3.0 * before, 4.0 * before}) {
    Settings s = window_->session()->settings();
    s.curves[3].intervals = goal;
    ASSERT_TRUE(window_->applySettings("Edit curve 3", s));
  }
  const ModelSolution& edited = waitForSolution(*window_);
  EXPECT_EQ(answers, 1);
  EXPECT_GT(edited.result.x[2], before);  // pulled towards its new goal (its rows hold others back)
  // Incremental: the edited curve's part is solved again, the untouched parts are reused.
  EXPECT_GT(edited.result.components, 1);
  EXPECT_EQ(edited.result.componentsReused, edited.result.components - 1);
  std::cout << "re-solve after a goal edit: " << edited.result.componentsReused << " of "
            << edited.result.components << " parts reused\n";
  window_->select(PickedEntity{EntityKind::Curve, 3});
  EXPECT_EQ(window_->curvePanel()->intervalsLabel()->text(),
            QString("%1 intervals").arg(edited.result.x[2]));
  EXPECT_TRUE(window_->statusBar()->currentMessage().startsWith("solved in"))
      << window_->statusBar()->currentMessage().toStdString();
  // Bounds that the rows cannot meet: no intervals, the reason, the curves drawn thick.
  Settings s = window_->session()->settings();
  s.curves[3] = {};
  s.curves[3].hi = 1;
  s.curves[1].lo = 50;
  ASSERT_TRUE(window_->applySettings("Bound curves 1 and 3", s));
  const ModelSolution& none = waitForSolution(*window_);
  EXPECT_EQ(none.result.status, SolveStatus::Infeasible);
  EXPECT_TRUE(window_->messages()->latest().contains("no intervals: infeasible"))
      << window_->messages()->latest().toStdString();
  EXPECT_TRUE(window_->messages()->latest().contains("curve 3 bounds [1, 1]"))
      << window_->messages()->latest().toStdString();
  EXPECT_FALSE(window_->view()->scene()->emphasizedCurves().empty());
  EXPECT_EQ(window_->view()->scene()->intervalPropCount(), 0u);
}

TEST_F(GuiTest, LoopMinimumsAndUserConstraintsAreUndoableEdits) {
  QUndoStack* stack = window_->session()->undoStack();
  const Id top = camTop();
  ASSERT_NE(top, 0);
  window_->select(PickedEntity{EntityKind::Surface, top});
  QSpinBox* loopMin = window_->surfacePanel()->loopMinimumBox();
  EXPECT_EQ(loopMin->value(), 0);
  loopMin->setValue(30);
  emit loopMin->editingFinished();
  EXPECT_EQ(window_->session()->settings().surfaces.at(top).loopMin, 30);
  EXPECT_EQ(stack->undoText(), QString("Set the loop minimum of surface %1 to 30").arg(top));
  int loopRows = 0;
  for (const ConstraintRow& r : window_->session()->system().rows)
    loopRows += r.origin.kind == "loop-min" && r.origin.entity == top;
  EXPECT_EQ(loopRows, 2);  // the cam outline and the bore
  const std::vector<long> x = waitForSolution(*window_).result.x;
  for (Id loop : window_->model()->surface(top).loops) {
    long sum = 0;
    for (const CurveUse& u : window_->model()->loop(loop).uses)
      sum += x[static_cast<size_t>(u.curve - 1)];
    EXPECT_GE(sum, 30) << "loop " << loop;
  }

  // A user row: typed, added, solved with; a bad one is refused and its text kept for fixing.
  ConstraintsPanel* panel = window_->constraintsPanel();
  panel->newConstraint()->setText("c2 >= c3 + 3");
  panel->addButton()->click();
  EXPECT_EQ(window_->session()->settings().constraints, std::vector<std::string>{"c2 >= c3 + 3"});
  EXPECT_EQ(stack->undoText(), "Add user constraint 'c2 >= c3 + 3'");
  EXPECT_TRUE(panel->newConstraint()->text().isEmpty());
  const std::vector<long> y = waitForSolution(*window_).result.x;
  EXPECT_GE(y[1], y[2] + 3);
  panel->newConstraint()->setText("c2 + c99 = 4");
  panel->addButton()->click();
  EXPECT_TRUE(window_->messages()->latest().contains("curve 99 does not exist"))
      << window_->messages()->latest().toStdString();
  EXPECT_EQ(window_->session()->settings().constraints.size(), 1u);
  EXPECT_EQ(panel->newConstraint()->text(), "c2 + c99 = 4");

  // Removing needs a user row selected.
  QTableWidget* table = panel->table();
  int userRow = -1;
  for (int i = 0; i < table->rowCount(); ++i)
    if (table->item(i, 1)->text() == "user") userRow = i;
  ASSERT_GE(userRow, 0);
  table->selectRow(userRow == 0 ? 1 : 0);
  EXPECT_FALSE(panel->removeButton()->isEnabled());
  table->selectRow(userRow);
  ASSERT_TRUE(panel->removeButton()->isEnabled());
  panel->removeButton()->click();
  EXPECT_TRUE(window_->session()->settings().constraints.empty());
  EXPECT_EQ(stack->undoText(), "Remove user constraint 1 'c2 >= c3 + 3'");

  stack->undo();  // the row is back
  EXPECT_EQ(window_->session()->settings().constraints.size(), 1u);
  stack->undo();
  stack->undo();  // and the loop minimum gone
  EXPECT_TRUE(window_->session()->settings().constraints.empty());
  EXPECT_FALSE(window_->session()->settings().surfaces.count(top) &&
               window_->session()->settings().surfaces.at(top).loopMin);
  window_->select(PickedEntity{EntityKind::Surface, top});
  EXPECT_EQ(window_->surfacePanel()->loopMinimumBox()->value(), 0);
}

TEST_F(GuiTest, ExportedImagesShowWhatTheViewShows) {
  waitForSolution(*window_);
  // The opened example with its sweep, iso camera: the same picture as the CLI's render test
  // (a view wider than tall frames the model independently of its exact size, as the CLI does).
  window_->resize(1700, 800);
  QApplication::processEvents();
  ASSERT_GT(window_->view()->width(), window_->view()->height());
  window_->view()->grabFramebuffer();
  const std::string out = std::string(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-export-cam-shaft-sweep.png";
  ASSERT_TRUE(window_->exportImage(QString::fromStdString(out), 480, 360))
      << window_->messages()->latest().toStdString();
  QImage image(QString::fromStdString(out));
  EXPECT_EQ(image.size(), QSize(480, 360));
  const ImageComparison same =
      compareWithBaseline(out, std::string(IASTUDIO_BASELINE_DIR) + "/cam-shaft-solved.png", 0.15,
                          IASTUDIO_TEST_OUTPUT_DIR);
  EXPECT_TRUE(same.passed) << same.message;
  // A selected surface (glyphs, labels) and a constraint row (thick curves) show in the export too.
  window_->select(PickedEntity{EntityKind::Surface, camFlank(*window_->model())});
  const std::string selected = std::string(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-export-selected.png";
  ASSERT_TRUE(window_->exportImage(QString::fromStdString(selected), 480, 360));
  const ImageComparison differs =
      compareWithBaseline(selected, std::string(IASTUDIO_BASELINE_DIR) + "/cam-shaft-solved.png",
                          0.15, IASTUDIO_TEST_OUTPUT_DIR);
  EXPECT_FALSE(differs.passed) << differs.message;
  EXPECT_FALSE(window_->exportImage("/nonexistent-dir/x.png", 100, 100));
  EXPECT_TRUE(window_->messages()->latest().contains("cannot export the image"))
      << window_->messages()->latest().toStdString();
}

TEST_F(GuiTest, IntervalsAreExportedForCubitGmshAndJson) {
  const std::vector<long> x = waitForSolution(*window_).result.x;
  QTemporaryDir dir;
  ASSERT_TRUE(window_->exportIntervalsTo(dir.filePath("cam.geo")));
  ASSERT_TRUE(window_->exportIntervalsTo(dir.filePath("cam.jou")));
  ASSERT_TRUE(window_->exportIntervalsTo(dir.filePath("cam.json")));
  auto text = [&](const QString& name) {
    QFile f(dir.filePath(name));
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    return QString::fromUtf8(f.readAll());
  };
  EXPECT_TRUE(text("cam.geo").contains(QString("Transfinite Curve{ia(ia_i)} = %1;").arg(x[0] + 1)));
  EXPECT_TRUE(text("cam.jou").contains(QString("curve 1 interval %1\n").arg(x[0])));
  EXPECT_TRUE(
      text("cam.jou").contains("volume 1 scheme sweep source surface 5 9 target surface 4"));
  // The solve --json document: status, every curve's intervals, every row satisfied.
  const QJsonObject json = QJsonDocument::fromJson(text("cam.json").toUtf8()).object();
  EXPECT_EQ(json["status"].toString(), "optimal");
  const QJsonArray curves = json["curves"].toArray();
  ASSERT_EQ(curves.size(), static_cast<int>(x.size()));
  for (int i = 0; i < curves.size(); ++i)
    EXPECT_EQ(curves[i].toObject()["intervals"].toInt(), x[static_cast<size_t>(i)]) << i;
  for (const QJsonValue row : json["constraints"].toArray())
    EXPECT_TRUE(row.toObject()["satisfied"].toBool())
        << row.toObject()["text"].toString().toStdString();
  EXPECT_TRUE(QFile::exists(dir.filePath("cam.geo.step")));  // the example's geometry for Gmsh
  EXPECT_FALSE(window_->exportIntervalsTo("/nonexistent-dir/cam.geo"));
  EXPECT_TRUE(window_->messages()->latest().contains("cannot write"))
      << window_->messages()->latest().toStdString();
}

TEST(GuiRecovery, EditsOfAKilledProcessAreOfferedBackAndRestored) {
  QTemporaryDir dir;
  qputenv("IASTUDIO_AUTOSAVE_DIR", dir.path().toUtf8());
  qputenv("IASTUDIO_AUTOSAVE_MS", "100");
  QProcess helper;
  helper.start(IASTUDIO_CRASH_HELPER, {});
  ASSERT_TRUE(helper.waitForFinished(60000));
  EXPECT_EQ(helper.exitStatus(), QProcess::CrashExit);  // killed, not closed
  const QString autosave = QString::fromUtf8(helper.readAllStandardOutput()).trimmed();
  ASSERT_TRUE(QFile::exists(autosave)) << autosave.toStdString();

  MainWindow window;
  QString asked;
  window.setRecoveryChooser([&](const QString& question) {
    asked = question;
    return true;
  });
  ASSERT_TRUE(window.openModel("example:l-block"));
  EXPECT_TRUE(asked.contains("Unsaved edits of example:l-block")) << asked.toStdString();
  EXPECT_EQ(window.session()->settings().curves.at(1).intervals, 9.0);
  EXPECT_EQ(window.session()->settings().surfaces.at(8).loopMin, 14);
  // The restore is itself an edit: undo goes back to the model as opened.
  EXPECT_EQ(window.session()->undoStack()->undoText(), "Restore autosaved edits");
  window.session()->undoStack()->undo();
  EXPECT_FALSE(window.session()->settings().curves.count(1));
  // Closing without saving (discard) removes the autosave: nothing is offered next time.
  window.setCloseChooser([](const QString&) { return static_cast<int>(QMessageBox::Discard); });
  EXPECT_TRUE(window.close());
  EXPECT_FALSE(QFile::exists(autosave));
  qunsetenv("IASTUDIO_AUTOSAVE_DIR");
  qunsetenv("IASTUDIO_AUTOSAVE_MS");
}

int main(int argc, char** argv) {
  iastudio::ui::useVtkSurfaceFormat();  // before QApplication
  QApplication app(argc, argv);
  std::filesystem::create_directories(IASTUDIO_TEST_OUTPUT_DIR);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
