// The renderer's pass that keeps the still props as a picture (ui/scene/static_layer_pass.h):
// a frame drawn from it is the frame VTK draws the ordinary way, pixel for pixel, and the
// picture is drawn again whenever anything it shows changes.

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <memory>

#include "camera_view.h"
#include "iastudio/constraint_system.h"
#include "iastudio/model_io.h"
#include "iastudio/model_solve.h"
#include "iastudio/sweep.h"
#include "model_scene.h"
#include "static_layer_pass.h"
#include "sweep_overlay.h"

namespace iastudio::ui {
namespace {

/// A solved model in an offscreen window (GLX under Xvfb, as every UI test), drawn as the
/// view draws it: its sweep overlay, its intervals, no multisampling.
struct SolvedView {
  std::shared_ptr<Model> model;
  std::vector<long> intervals;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  std::unique_ptr<ModelScene> scene;
  static constexpr int kWidth = 400, kHeight = 300;

  explicit SolvedView(const std::string& spec) : model(std::make_shared<Model>(loadModel(spec))) {
    Settings settings;
    for (const SweepSpec& s : intendedSweeps(*model)) settings.sweeps[s.volume] = s;
    const ConstraintSystem system = buildConstraintSystem(*model, settings);
    intervals = solveModel(*model, system, 60).result.x;
    window->SetOffScreenRendering(1);
    window->SetSize(kWidth, kHeight);
    window->SetMultiSamples(0);
    window->AddRenderer(renderer);
    scene = std::make_unique<ModelScene>(model);
    scene->addTo(renderer);
    const SweepOverlay overlay = makeSweepOverlay(*model, system.sweeps);
    scene->setSweepOverlay(&overlay);
    scene->setIntervals(&intervals);
    applyCameraView(renderer, CameraView::Iso, model->boundingBox());
  }
  std::vector<unsigned char> frame() {
    window->Render();
    vtkNew<vtkUnsignedCharArray> rgb;
    window->GetPixelData(0, 0, kWidth - 1, kHeight - 1, 1, rgb);
    const unsigned char* p = rgb->GetPointer(0);
    return {p, p + rgb->GetNumberOfValues()};
  }
  /// The same frame drawn the ordinary way (the pass off for it).
  std::vector<unsigned char> ordinaryFrame() {
    scene->pass()->setEnabled(false);
    std::vector<unsigned char> f = frame();
    scene->pass()->setEnabled(true);
    return f;
  }
};

size_t differingPixels(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
  EXPECT_EQ(a.size(), b.size());
  size_t n = 0;
  for (size_t i = 0; i + 2 < std::min(a.size(), b.size()); i += 3)
    n += a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2];
  return n;
}

TEST(StaticLayerPass, AnIntervalChangeIsDrawnOverTheKeptPictureAsTheOrdinaryFrameDrawsIt) {
  SolvedView view("example:through-hole-block");
  ASSERT_EQ(view.intervals.size(), view.model->curves().size());
  const std::vector<unsigned char> before = view.frame();
  StaticLayerPass& pass = *view.scene->pass();
  ASSERT_TRUE(pass.pictureUsable());
  EXPECT_EQ(pass.framesRedrawn(), 1u);
  EXPECT_EQ(pass.framesFromPicture(), 0u);

  // New counts: only the node marks and the count texts change; the picture is not drawn again.
  std::vector<long> more = view.intervals;
  for (long& k : more) k += 3;
  view.scene->setIntervals(&more);
  const std::vector<unsigned char> after = view.frame();
  EXPECT_EQ(pass.framesRedrawn(), 1u);
  EXPECT_EQ(pass.framesFromPicture(), 1u);
  EXPECT_GT(differingPixels(before, after), 100u) << "the new node marks and counts are drawn";
  EXPECT_EQ(differingPixels(after, view.ordinaryFrame()), 0u);
  // Stale intervals (grey) the same way.
  view.scene->setIntervals(&more, true);
  const std::vector<unsigned char> stale = view.frame();
  EXPECT_EQ(pass.framesFromPicture(), 2u);
  EXPECT_EQ(differingPixels(stale, view.ordinaryFrame()), 0u);
}

TEST(StaticLayerPass, TheKeptPictureIsDrawnAgainWhenTheViewOrAStillPropChanges) {
  SolvedView view("example:bolted-plates");
  StaticLayerPass& pass = *view.scene->pass();
  view.frame();
  size_t redrawn = pass.framesRedrawn();
  // Each change below must reach the picture: a frame of the kept one would show the old view.
  const auto expectRedrawnAndOrdinary = [&](const char* what) {
    const std::vector<unsigned char> f = view.frame();
    EXPECT_EQ(pass.framesRedrawn(), redrawn + 1) << what;
    redrawn = pass.framesRedrawn();
    EXPECT_EQ(differingPixels(f, view.ordinaryFrame()), 0u) << what;
  };
  view.renderer->GetActiveCamera()->Azimuth(25);
  expectRedrawnAndOrdinary("the camera turned");
  view.scene->setHighlight(PickedEntity{EntityKind::Curve, 3});
  expectRedrawnAndOrdinary("a curve highlighted");
  view.scene->setHighlight(PickedEntity{EntityKind::Surface, 2});
  expectRedrawnAndOrdinary("a surface highlighted");
  view.scene->setHiddenVolumes({1});
  expectRedrawnAndOrdinary("a volume hidden");
  view.scene->setLayerVisible(SceneLayer::SweepMarkers, false);
  expectRedrawnAndOrdinary("the markers switched off");
  view.window->SetSize(320, 240);
  view.window->Render();
  EXPECT_EQ(pass.framesRedrawn(), redrawn + 1) << "the window resized";
  view.window->SetSize(SolvedView::kWidth, SolvedView::kHeight);
  view.frame();
  redrawn = pass.framesRedrawn();
  // The same highlight again changes nothing: the picture stays.
  view.scene->setHighlight(PickedEntity{EntityKind::Surface, 2});
  view.frame();
  EXPECT_EQ(pass.framesRedrawn(), redrawn);
}

TEST(StaticLayerPass, SeeThroughSurfacesAreDrawnLiveOverThePictureOfTheOpaqueProps) {
  SolvedView view("example:through-hole-block");
  StaticLayerPass& pass = *view.scene->pass();
  view.scene->setSurfaceDisplay(SurfaceDisplay::Transparent);
  const std::vector<unsigned char> first = view.frame();
  EXPECT_EQ(differingPixels(first, view.ordinaryFrame()), 0u);
  std::vector<long> more = view.intervals;
  for (long& k : more) k += 2;
  const size_t fromPicture = pass.framesFromPicture();
  view.scene->setIntervals(&more);
  const std::vector<unsigned char> f = view.frame();
  EXPECT_EQ(pass.framesFromPicture(), fromPicture + 1);
  EXPECT_EQ(differingPixels(f, view.ordinaryFrame()), 0u);
}

}  // namespace
}  // namespace iastudio::ui
