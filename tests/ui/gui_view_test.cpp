// The GUI's view under Xvfb: the hosted VTK view's framebuffer against a baseline, clicks that
// select surfaces and curves, tree/view/properties kept in sync, mouse rotation, and a bad file
// reported without losing the open model.
#include "gui_fixture.h"
#include "model_scene.h"

#include <vtkActor.h>
#include <vtkProperty.h>

#include <functional>

using namespace iastudio;
using namespace iastudio::ui;
using namespace guitest;

TEST(GuiFramebuffer, CamShaftViewMatchesBaseline) {
  VtkViewWidget view;
  view.resize(400, 300);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  view.setModel(std::make_shared<const Model>(buildExample("cam-shaft")));
  const QImage image = view.grabFramebuffer();
  ASSERT_EQ(image.width(), 400);
  const std::string out = std::string(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-cam-shaft.png";
  ASSERT_TRUE(image.convertToFormat(QImage::Format_RGB888).save(QString::fromStdString(out)));
  const ImageComparison result = compareWithBaseline(
      out, std::string(IASTUDIO_BASELINE_DIR) + "/gui-cam-shaft.png", 0.15, comparisonDir());
  EXPECT_TRUE(result.passed) << result.message;
  // The same widget with a highlighted surface must not match: the comparison can fail.
  view.setHighlight(PickedEntity{EntityKind::Curve, 9});  // drawn thick and orange
  const std::string changed = std::string(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-cam-shaft-changed.png";
  ASSERT_TRUE(view.grabFramebuffer()
                  .convertToFormat(QImage::Format_RGB888)
                  .save(QString::fromStdString(changed)));
  const ImageComparison differs = compareWithBaseline(
      changed, std::string(IASTUDIO_BASELINE_DIR) + "/gui-cam-shaft.png", 0.15, comparisonDir());
  EXPECT_FALSE(differs.passed) << differs.message;
}

TEST(GuiFramebuffer, ALargeModelIsDrawnInPartsAndAModelSetMeanwhileIsDrawnAsUsual) {
  VtkViewWidget view;
  view.resize(400, 300);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  PaintCounter counter;
  view.installEventFilter(&counter);
  const auto runUntil = [](const std::function<bool()>& done, qint64 ms = 10000) {
    QElapsedTimer clock;
    clock.start();
    while (!done() && clock.elapsed() < ms) QApplication::processEvents(QEventLoop::AllEvents, 5);
  };
  // plate-holes-700: 2,112 curves, past ModelScene::kLightCurves.
  auto large = std::make_shared<const Model>(buildExample("plate-holes-700"));
  view.setModel(large);
  EXPECT_EQ(view.scene()->reveal(), ModelScene::Reveal::Curves);
  runUntil([&] { return view.scene()->reveal() == ModelScene::Reveal::Whole; });
  EXPECT_EQ(view.scene()->reveal(), ModelScene::Reveal::Whole);
  EXPECT_GE(counter.paints, 5) << "one frame per part";
  // A model set before the last one's parts were drawn: its frames are drawn as usual.
  view.setModel(large);
  view.setModel(std::make_shared<const Model>(buildExample("cam-shaft")));
  EXPECT_EQ(view.scene()->reveal(), ModelScene::Reveal::Whole);
  runUntil([] { return false; }, 300);  // the first model's timers run out
  const int before = counter.paints;
  view.setHighlight(PickedEntity{EntityKind::Curve, 9});
  runUntil([&] { return counter.paints > before; });
  EXPECT_GT(counter.paints, before) << "a change after it was not drawn";
}

TEST_F(GuiTest, ClickOnASurfaceSelectsItEverywhere) {
  const Id top = camTop();
  ASSERT_NE(top, 0);
  const QPoint at = onCamTop();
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

namespace {
/// The vertical flank line of the cam shaft nearest the eye (the iso view looks from +x, -y, +z).
Id nearestFlankLine(const Model& model) {
  Id nearest = 0;
  double score = -1e9;
  for (const Curve& c : model.curves()) {
    if (c.geometry != "line" || std::abs(c.startTangent.z) < 0.99) continue;
    if (c.midpoint.x - c.midpoint.y > score) score = c.midpoint.x - c.midpoint.y, nearest = c.id;
  }
  return nearest;
}
}  // namespace

TEST_F(GuiTest, ClickOnACurveSelectsTheCurve) {
  const Model& model = *window_->model();
  const Id nearest = nearestFlankLine(model);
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

TEST_F(GuiTest, CurvesAreColouredByTheirRatioOnRequestAndTheExportShowsIt) {
  waitForSolution(*window_);
  EXPECT_FALSE(window_->view()->scene()->coloredByRatio());
  window_->colorByRatioAction()->trigger();
  EXPECT_TRUE(window_->view()->scene()->coloredByRatio());
  const std::string out = std::string(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-colored-by-f.png";
  ASSERT_TRUE(window_->exportImage(QString::fromStdString(out), 480, 360));
  const ImageComparison plain = compareWithBaseline(
      out, std::string(IASTUDIO_BASELINE_DIR) + "/cam-shaft-solved.png", 0.15, comparisonDir());
  EXPECT_FALSE(plain.passed) << "the export does not show the colours";
  // A new solution keeps the colouring; unchecking restores the plain colours.
  Settings s = window_->session()->settings();
  s.curves[3].intervals = 12;
  ASSERT_TRUE(window_->applySettings("goal", s));
  waitForSolution(*window_);
  EXPECT_TRUE(window_->view()->scene()->coloredByRatio());
  window_->colorByRatioAction()->trigger();
  EXPECT_FALSE(window_->view()->scene()->coloredByRatio());
}

TEST_F(GuiTest, SurfacesCanBeSeenThroughOrLeftOutAndTheChoiceOutlivesTheModel) {
  const Id top = camTop();
  const QPoint onTop = onCamTop();
  auto actor = [this] { return window_->view()->scene()->surfaceActor(); };
  QAction* transparent = menuAction(*window_, "&Transparent surfaces");
  QAction* wireframe = menuAction(*window_, "&Wireframe");
  QAction* shaded = menuAction(*window_, "&Shaded surfaces");
  ASSERT_TRUE(transparent && wireframe && shaded);
  EXPECT_TRUE(shaded->isChecked());
  EXPECT_EQ(transparent->shortcut(), QKeySequence("Ctrl+2"));

  transparent->trigger();
  EXPECT_LT(actor()->GetProperty()->GetOpacity(), 0.5);
  EXPECT_TRUE(actor()->GetVisibility());
  const std::optional<PickedEntity> seen = window_->view()->pickAt(onTop);
  ASSERT_TRUE(seen.has_value());
  EXPECT_EQ(seen->kind, EntityKind::Surface);
  EXPECT_EQ(seen->id, top);

  // Wireframe: no surface drawn, none picked; a new model keeps the choice.
  wireframe->trigger();
  EXPECT_FALSE(actor()->GetVisibility());
  EXPECT_FALSE(window_->view()->pickAt(onTop).has_value());
  EXPECT_TRUE(window_->openModel("example:l-block"));
  EXPECT_EQ(window_->view()->scene()->surfaceDisplay(), SurfaceDisplay::Wireframe);
  EXPECT_FALSE(actor()->GetVisibility());

  shaded->trigger();
  EXPECT_TRUE(actor()->GetVisibility());
  EXPECT_DOUBLE_EQ(actor()->GetProperty()->GetOpacity(), 1.0);
}

TEST_F(GuiTest, ThePickFilterAndTheLayersShownOutliveTheModelAndARestingPointerNamesIt) {
  const Model& model = *window_->model();
  // The flank line nearest the eye and the top cap.
  const Id line = nearestFlankLine(model);
  ASSERT_NE(line, 0);
  const QPoint onLine = window_->view()->projectToWidget(model.curve(line).midpoint);
  const QPoint onTop = onCamTop();
  // Curves only: the cap under the pointer is not found, the line is.
  menuAction(*window_, "Pick curves o&nly")->trigger();
  EXPECT_EQ(window_->view()->pickFilter(), PickFilter::CurvesOnly);
  QTest::mouseClick(window_->view(), Qt::LeftButton, Qt::NoModifier, onTop);
  EXPECT_FALSE(window_->selection().has_value());
  QTest::mouseClick(window_->view(), Qt::LeftButton, Qt::NoModifier, onLine);
  ASSERT_TRUE(window_->selection().has_value());
  EXPECT_EQ(window_->selection()->kind, EntityKind::Curve);
  // Surfaces only: at the line the flank surface behind it is found.
  menuAction(*window_, "Pick surfaces onl&y")->trigger();
  QTest::mouseClick(window_->view(), Qt::LeftButton, Qt::NoModifier, onLine);
  ASSERT_TRUE(window_->selection().has_value());
  EXPECT_EQ(window_->selection()->kind, EntityKind::Surface);
  // The filter outlives the model, as do the layers switched off in View > Show.
  QAction* markers = menuAction(*window_, "Sweep &markers");
  ASSERT_NE(markers, nullptr);
  markers->setChecked(false);
  EXPECT_FALSE(window_->view()->scene()->layerVisible(SceneLayer::SweepMarkers));
  ASSERT_TRUE(window_->openModel("example:l-block"));
  EXPECT_EQ(window_->view()->scene()->pickFilter(), PickFilter::SurfacesOnly);
  EXPECT_FALSE(window_->view()->scene()->layerVisible(SceneLayer::SweepMarkers));
  EXPECT_TRUE(window_->view()->scene()->layerVisible(SceneLayer::Intervals));
  markers->setChecked(true);
  EXPECT_TRUE(window_->view()->scene()->layerVisible(SceneLayer::SweepMarkers));
  menuAction(*window_, "Pick curves an&d surfaces")->trigger();
  ASSERT_TRUE(window_->openModel("example:cam-shaft"));
  // Hover: resting on the line names it; moving on clears the name until the pointer rests.
  QTest::mouseMove(window_->view(), onLine);
  QElapsedTimer clock;
  clock.start();
  while (window_->view()->hoverText().isEmpty() && clock.elapsed() < 3000)
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  EXPECT_EQ(window_->view()->hoverText(), QString("curve %1").arg(line));
  // On the background, once the pointer rests there too: no name.
  QTest::mouseMove(window_->view(), QPoint(3, 3));
  clock.restart();
  while (clock.elapsed() < 600) QApplication::processEvents(QEventLoop::AllEvents, 20);
  EXPECT_TRUE(window_->view()->hoverText().isEmpty()) << window_->view()->hoverText().toStdString();
}
