// The label layer (ui/scene/label_layer.h): every text of the scene placed together each frame,
// marks first and always, counts where they are seen and cover nothing; and the screen
// occupancy it places them with.

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <memory>
#include <set>

#include "camera_view.h"
#include "iastudio/constraint_system.h"
#include "iastudio/model_io.h"
#include "iastudio/model_solve.h"
#include "iastudio/sweep.h"
#include "label_layer.h"
#include "model_scene.h"
#include "screen_occupancy.h"
#include "sweep_overlay.h"

namespace iastudio::ui {
namespace {

TEST(ScreenOccupancy, ARectangleFitsOnlyInThePictureAndClearOfThosePlaced) {
  ScreenOccupancy room(200, 100, 32);
  EXPECT_TRUE(room.tryPlace({10, 10, 50, 30}));
  EXPECT_FALSE(room.fits({40, 20, 80, 40}));    // overlaps the first
  EXPECT_TRUE(room.fits({50, 10, 90, 30}));     // touches it edge to edge
  EXPECT_FALSE(room.fits({180, 10, 220, 30}));  // runs off the right
  EXPECT_FALSE(room.fits({10, -5, 50, 15}));    // and off the bottom
  // Across several cells: found in each of them.
  EXPECT_TRUE(room.tryPlace({60, 40, 170, 90}));
  EXPECT_FALSE(room.fits({160, 85, 170, 95}));
  EXPECT_FALSE(room.fits({65, 45, 66, 46}));
  // Placed although it does not fit (a mark drawn all the same): it still covers.
  room.place({0, 0, 200, 100});
  EXPECT_FALSE(room.fits({190, 0, 199, 5}));
}

/// An offscreen window (GLX under Xvfb, as every UI test) of 400 x 300 with a square plate
/// across z = 0 facing the camera.
struct PlateView {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  PlateView() {
    window->SetOffScreenRendering(1);
    window->SetSize(400, 300);
    window->SetMultiSamples(0);  // as the view and the CLI: a depth buffer to read
    window->AddRenderer(renderer);
    vtkNew<vtkCubeSource> plate;
    plate->SetBounds(-1, 1, -1, 1, -0.2, 0.2);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(plate->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    renderer->GetActiveCamera()->SetPosition(0, 0, 6);
    renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
    renderer->ResetCameraClippingRange(-3, 3, -3, 3, -3, 3);
  }
};

TEST(LabelLayer, ACountGoesToItsFirstPlaceInViewAndWhereTextsCrowdTheHigherPriorityShows) {
  PlateView view;
  LabelLayer layer;
  layer.setDepthTolerance(0.05);
  view.renderer->AddViewProp(layer.prop());
  const Vec3 hidden{0, 0, -1}, seen{-0.5, 0.5, 0.5}, elsewhere{0.5, -0.5, 0.5};
  layer.set(LabelGroup::Counts, {{{hidden, seen}, "12", {0, 0, 0.5}, 13, 1.0},
                                 {{elsewhere}, "7", {0, 0, 0.5}, 13, 1.0},
                                 {{elsewhere}, "8", {0, 0, 0.5}, 13, 5.0},
                                 {{hidden}, "9", {0, 0, 0.5}, 13, 9.0}});
  view.window->Render();
  std::set<std::string> drawn;
  for (const LabelLayer::Placed& p : layer.lastPlaced()) {
    ASSERT_EQ(p.group, LabelGroup::Counts);
    drawn.insert(p.label == 0 ? "12" : p.label == 1 ? "7" : p.label == 2 ? "8" : "9");
    // The count whose first place is behind the plate is drawn at its second.
    if (p.label == 0) {
      EXPECT_EQ(p.anchor, 1u);
    }
  }
  // "9" is behind the plate; "7" and "8" crowd the same place and "8" weighs more.
  EXPECT_EQ(drawn, (std::set<std::string>{"12", "8"}));
}

TEST(LabelLayer, MarksAreDrawnFirstOverTheSurfacesAndNoCountCoversOne) {
  PlateView view;
  LabelLayer layer;
  view.renderer->AddViewProp(layer.prop());
  const Vec3 behind{0, 0, -1}, front{0.3, 0.3, 0.5};
  layer.set(LabelGroup::Counts, {{{front}, "1234", {0, 0, 0.5}, 13, 100.0}});
  layer.set(LabelGroup::SweepMarkers, {{{front}, "source 1", {0.1, 0.1, 0.1}, 15, 0.0},
                                       {{behind}, "target 1", {0.1, 0.1, 0.1}, 15, 0.0}});
  view.window->Render();
  const std::vector<LabelLayer::Placed>& placed = layer.lastPlaced();
  ASSERT_EQ(placed.size(), 2u);
  // The two names, though the target's place is behind the plate and the count weighs more.
  for (const LabelLayer::Placed& p : placed) EXPECT_EQ(p.group, LabelGroup::SweepMarkers);
  // Switched off, a group leaves its room to the others.
  layer.setGroupVisible(LabelGroup::SweepMarkers, false);
  view.window->Render();
  ASSERT_EQ(layer.lastPlaced().size(), 1u);
  EXPECT_EQ(layer.lastPlaced()[0].group, LabelGroup::Counts);
}

TEST(LabelLayer, OnAnAssemblyWithItsSweepAndCountsNoTwoTextsOverlapAndEveryNameShows) {
  // bolted-plates with its outer volumes hidden, as the render test bolted-plates-inside: a
  // count ("19") was drawn across "source" there when names were 3D billboards.
  auto model = std::make_shared<Model>(loadModel("example:bolted-plates"));
  Settings settings;
  for (const SweepSpec& s : intendedSweeps(*model)) settings.sweeps[s.volume] = s;
  const ConstraintSystem system = buildConstraintSystem(*model, settings);
  const ModelSolution solution = solveModel(*model, system, 60);
  ASSERT_EQ(solution.result.x.size(), model->curves().size());
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(480, 360);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  ModelScene scene(model);
  scene.addTo(renderer);
  scene.setHiddenVolumes({1, 4});
  const SweepOverlay overlay = makeSweepOverlay(*model, system.sweeps);
  scene.setSweepOverlay(&overlay);
  scene.setIntervals(&solution.result.x);
  // Curves of the hidden volumes only are not drawn, nor are their counts.
  size_t shown = 0;
  for (const Curve& c : model->curves()) {
    bool onShown = false;
    for (Id s : model->surfacesOfCurve(c.id))
      for (Id v : model->surface(s).volumes) onShown |= v != 1 && v != 4;
    shown += onShown ? 1 : 0;
  }
  ASSERT_LT(shown, model->curves().size());
  EXPECT_EQ(scene.intervalLabelCount(), shown);
  applyCameraView(renderer, CameraView::Iso, model->boundingBox());
  window->Render();
  const std::vector<LabelLayer::Placed>& placed = scene.labels().lastPlaced();
  size_t names = 0, counts = 0;
  for (const LabelLayer::Placed& p : placed)
    (p.group == LabelGroup::SweepMarkers ? names : counts) += 1;
  EXPECT_EQ(names, scene.labels().count(LabelGroup::SweepMarkers));
  EXPECT_GE(counts, 3u);  // 5 at this size: the rest are hidden or crowded out
  for (size_t i = 0; i < placed.size(); ++i)
    for (size_t j = i + 1; j < placed.size(); ++j)
      EXPECT_FALSE(placed[i].rect.overlaps(placed[j].rect))
          << "label " << placed[i].label << " of group " << static_cast<int>(placed[i].group)
          << " and label " << placed[j].label << " of group " << static_cast<int>(placed[j].group);
}

}  // namespace
}  // namespace iastudio::ui
