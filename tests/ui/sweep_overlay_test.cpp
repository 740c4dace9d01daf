// The sweep overlay's markers, colours and legend (ui/scene): sizes by the feature marked,
// colours that a view never repeats and that stay clear of source, target and selection.

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPolyData.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <cmath>
#include <set>

#include "count_labels.h"
#include "iastudio/constraint_system.h"
#include "iastudio/model_io.h"
#include "iastudio/model_solve.h"
#include "iastudio/sweep.h"
#include "legend_panel.h"
#include "marker_actors.h"
#include "model_scene.h"
#include "offscreen_render.h"
#include "polyline_point.h"
#include "scene_style.h"
#include "sweep_overlay.h"

namespace iastudio::ui {
namespace {

double distance(const Rgb& a, const Rgb& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

SweepOverlay overlayOf(const Model& model) {
  Settings settings;
  for (const SweepSpec& s : intendedSweeps(model)) settings.sweeps[s.volume] = s;
  return makeSweepOverlay(model, buildConstraintSystem(model, settings).sweeps);
}

TEST(SweepOverlay, AHolesMarkerFitsTheHoleOnAPlateOfHundreds) {
  const Model model = loadModel("example:plate-holes-400");
  const SweepOverlay o = overlayOf(model);
  const double diagonal = model.boundingBox().diagonal();
  // Every hole is a loop of both caps (source and target): two loop markers per hole, plus the
  // outer boundary's.
  ASSERT_GE(o.subVertices.size(), 800u);
  size_t fitting = 0;
  for (const SweepMarker& m : o.subVertices) {
    EXPECT_GT(m.radius, 0);
    EXPECT_LE(m.radius, 0.013 * diagonal + 1e-12);
    // The holes of plate-holes-400 are about a hundredth of the plate's diagonal across.
    if (m.radius < 0.004 * diagonal) ++fitting;
  }
  EXPECT_GE(fitting, 800u) << "loop markers sized by the model, not by their hole";
  for (const SweepMarker& m : o.superVertices) EXPECT_LE(m.radius, 0.028 * diagonal + 1e-12);
  EXPECT_GT(o.pathRadius, 0);
  EXPECT_LE(o.pathRadius, 0.7 * 0.004 * diagonal);
}

TEST(SweepOverlay, LabelsSitOffTheirSurfaceOnTheSideAwayFromTheSolid) {
  const Model model = loadModel("example:through-hole-block");
  const SweepOverlay o = overlayOf(model);
  ASSERT_EQ(o.superVertices.size(), 2u);
  const BoundingBox box = model.boundingBox();
  for (const SweepMarker& m : o.superVertices) {
    // A source's label above the top cap, a target's below the bottom one: outside the solid.
    const bool outside = m.labelAt.z > box.max.z || m.labelAt.z < box.min.z;
    EXPECT_TRUE(outside) << m.label << " at z " << m.labelAt.z;
  }
}

TEST(CountLabels, EachCountSitsOutsideTheSolidBesideItsCurveAndClearOfTheLoopMarkers) {
  // A count at its curve's midpoint was dropped by the depth test wherever the sweep overlay
  // drew: a loop's marker sphere sat there, and a path tube runs along the curve itself.
  const Model model = loadModel("example:through-hole-block");
  const double diagonal = model.boundingBox().diagonal();
  const double lift = 0.02 * diagonal;
  const std::vector<std::vector<Vec3>> anchors = countAnchors(model, lift);
  ASSERT_EQ(anchors.size(), model.curves().size());
  for (const Curve& c : model.curves()) {
    const std::vector<Vec3>& places = anchors[static_cast<size_t>(c.id - 1)];
    // The midpoint first, then a quarter and three quarters along the curve.
    ASSERT_EQ(places.size(), 3u) << "curve " << c.id;
    const Vec3 on[3] = {c.midpoint, pointAlong(c.polyline, 0.25, c.midpoint),
                        pointAlong(c.polyline, 0.75, c.midpoint)};
    for (size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(norm(places[i] - on[i]), lift, 1e-9 * diagonal) << "curve " << c.id;
      // On the outer side of every surface at the curve (a rim's count above the cap and over
      // the hole, the hole's seam's in the hole), never in the material.
      for (Id s : model.surfacesOfCurve(c.id))
        EXPECT_GT(dot(places[i] - on[i], model.surfaceNormalAt(s, on[i])), 0)
            << "curve " << c.id << "'s count inside the solid at surface " << s;
    }
  }
  const SweepOverlay o = overlayOf(model);
  ASSERT_FALSE(o.subVertices.empty());
  for (const SweepMarker& m : o.subVertices)
    for (const std::vector<Vec3>& places : anchors)
      for (const Vec3& a : places)
        EXPECT_GT(norm(a - m.position), m.radius) << "a count inside a loop marker";
}

TEST(LinkingSetColors, NoTwoOfThreeThousandAlikeAndNoneNearSourceTargetOrSelection) {
  const SceneStyle style;
  std::set<std::array<int, 3>> seen;
  for (int i = 1; i <= 3000; ++i) {
    const Rgb c = linkingSetColor(i);
    for (double v : c) {
      EXPECT_GE(v, 0);
      EXPECT_LE(v, 1);
    }
    EXPECT_TRUE(seen.insert({static_cast<int>(c[0] * 255), static_cast<int>(c[1] * 255),
                             static_cast<int>(c[2] * 255)})
                    .second)
        << "linking set " << i << " repeats a colour";
    EXPECT_GT(distance(c, sourceColor()), 0.2) << "linking set " << i << " near source";
    EXPECT_GT(distance(c, targetColor()), 0.2) << "linking set " << i << " near target";
    EXPECT_GT(distance(c, style.highlight), 0.2) << "linking set " << i << " near selection";
  }
  // The fixed palette's neighbours are far apart: a view of a few sets reads at a glance.
  for (int i = 1; i < 9; ++i)
    EXPECT_GT(distance(linkingSetColor(i), linkingSetColor(i + 1)), 0.25) << i;
}

TEST(LegendPanel, OnePanelAndOneTextPerEntry) {
  EXPECT_TRUE(legendPanel({}).empty());
  const auto props = legendPanel({{"linking set 1: outer shell", linkingSetColor(1)},
                                  {"source", sourceColor()},
                                  {"target", targetColor()}});
  EXPECT_EQ(props.size(), 4u);
}

size_t visibleProps(vtkRenderer* renderer) {
  size_t n = 0;
  vtkPropCollection* props = renderer->GetViewProps();
  props->InitTraversal();
  while (vtkProp* p = props->GetNextProp()) n += p->GetVisibility() ? 1 : 0;
  return n;
}

TEST(ModelScene, ADragOnALargeModelLeavesOutMarkersAndNodeMarksAndLayersCanBeSwitchedOff) {
  for (const char* spec : {"example:plate-holes-700", "example:cam-shaft"}) {
    SCOPED_TRACE(spec);
    auto model = std::make_shared<Model>(loadModel(spec));
    Settings settings;
    for (const SweepSpec& s : intendedSweeps(*model)) settings.sweeps[s.volume] = s;
    const ConstraintSystem system = buildConstraintSystem(*model, settings);
    const ModelSolution solution = solveModel(*model, system, 60);
    ASSERT_EQ(solution.result.x.size(), model->curves().size());
    ModelScene scene(model);
    vtkNew<vtkRenderer> renderer;
    scene.addTo(renderer);
    const SweepOverlay overlay = makeSweepOverlay(*model, system.sweeps);
    scene.setSweepOverlay(&overlay);
    scene.setIntervals(&solution.result.x);
    const size_t all = visibleProps(renderer);
    EXPECT_EQ(scene.intervalLabelCount(), model->curves().size());  // both under 4,000 curves
    scene.setInteracting(true);
    const bool large = model->curves().size() > ModelScene::kLightCurves;
    if (large) {
      // Left out: vertices, node marks, spheres (two kinds), ties, the super-vertex labels.
      EXPECT_LE(visibleProps(renderer) + 5, all);
      EXPECT_GE(visibleProps(renderer), 3u);  // surfaces, curves, paths and the legend stay
    } else {
      EXPECT_EQ(visibleProps(renderer), all);
    }
    // A new solve while dragging is drawn as light as the rest; the release shows everything.
    const size_t light = visibleProps(renderer);
    scene.setIntervals(&solution.result.x);
    EXPECT_EQ(visibleProps(renderer), light);
    scene.setInteracting(false);
    EXPECT_EQ(visibleProps(renderer), all);
    // Layers switched off stay off through a drag and a new solve; on again, all is back.
    scene.setLayerVisible(SceneLayer::Intervals, false);
    scene.setLayerVisible(SceneLayer::SweepMarkers, false);
    const size_t without = visibleProps(renderer);
    EXPECT_LE(without + 4, all);  // node marks, spheres (two), ties
    scene.setInteracting(true);
    scene.setInteracting(false);
    scene.setIntervals(&solution.result.x);
    EXPECT_EQ(visibleProps(renderer), without);
    scene.setLayerVisible(SceneLayer::Legend, false);
    EXPECT_LT(visibleProps(renderer), without);
    for (SceneLayer l : {SceneLayer::Intervals, SceneLayer::SweepMarkers, SceneLayer::Legend})
      scene.setLayerVisible(l, true);
    EXPECT_EQ(visibleProps(renderer), all);
  }
}

TEST(MarkerActors, ManyMarkersAreOneTriangleImpostorsAndFewAreSpheresEachOfItsOwnSize) {
  std::vector<SweepMarker> markers;
  for (int i = 0; i < 10; ++i)
    markers.push_back({{double(i), 0, 0}, {0.2, 0.4, 0.6}, "", 0.1 * (i + 1), {}});
  vtkSmartPointer<vtkActor> few = markerSpheres(markers);
  EXPECT_EQ(vtkPointGaussianMapper::SafeDownCast(few->GetMapper()), nullptr);
  auto* spheres = vtkPolyData::SafeDownCast(few->GetMapper()->GetInput());
  ASSERT_NE(spheres, nullptr);
  EXPECT_GT(spheres->GetNumberOfCells(), 10 * 100);  // a smooth sphere each
  double bounds[6];
  spheres->GetBounds(bounds);
  EXPECT_NEAR(bounds[1], 9 + 1.0, 0.02);  // the last marker's radius 1.0 reaches x = 10
  EXPECT_NEAR(bounds[0], -0.1, 0.002);    // the first one's 0.1 reaches x = -0.1
  EXPECT_FALSE(few->GetPickable());

  while (markers.size() <= 200)
    markers.push_back({{double(markers.size()), 0, 0}, {0.2, 0.4, 0.6}, "", 0.5, {}});
  vtkSmartPointer<vtkActor> many = markerSpheres(markers);
  auto* impostors = vtkPointGaussianMapper::SafeDownCast(many->GetMapper());
  ASSERT_NE(impostors, nullptr);
  auto* centers = vtkPolyData::SafeDownCast(impostors->GetInput());
  ASSERT_NE(centers, nullptr);
  EXPECT_EQ(centers->GetNumberOfPoints(), static_cast<vtkIdType>(markers.size()));
  ASSERT_NE(impostors->GetScaleArray(), nullptr);
  EXPECT_STREQ(impostors->GetScaleArray(), "radius");
  EXPECT_FLOAT_EQ(impostors->GetTriangleScale(), 1.0f);
  EXPECT_FALSE(impostors->GetEmissive());
  EXPECT_FALSE(many->GetPickable());
}

TEST(ModelScene, BackFacesAreLeftOutOnlyWhereNoneCanBeSeen) {
  auto model = std::make_shared<Model>(loadModel("example:bolted-plates"));
  ModelScene scene(model);
  auto culled = [&] { return scene.surfaceActor()->GetProperty()->GetBackfaceCulling() != 0; };
  EXPECT_TRUE(culled());  // shaded closed solids
  scene.setSurfaceDisplay(SurfaceDisplay::Transparent);
  EXPECT_FALSE(culled());  // the far sides show through
  scene.setSurfaceDisplay(SurfaceDisplay::Shaded);
  EXPECT_TRUE(culled());
  // A volume hidden: the surfaces it shares with its neighbours are seen from its side.
  scene.setHiddenVolumes({model->volumes().back().id});
  EXPECT_FALSE(culled());
  scene.setHiddenVolumes({});
  EXPECT_TRUE(culled());
}

TEST(ModelScene, APictureLargerThanItsViewScalesItsTextLinesAndPoints) {
  EXPECT_DOUBLE_EQ(exportPixelScale(1920, 1440, 960, 720), 2.0);
  EXPECT_DOUBLE_EQ(exportPixelScale(3840, 1440, 960, 720), 2.0);  // the smaller ratio
  EXPECT_DOUBLE_EQ(exportPixelScale(480, 360, 960, 720), 1.0);    // never below the view's
  EXPECT_DOUBLE_EQ(exportPixelScale(1920, 1440, 0, 0), 1.0);      // no view: as drawn
  auto model = std::make_shared<Model>(loadModel("example:cam-shaft"));
  const SweepOverlay overlay = overlayOf(*model);
  auto fontsOf = [&](double scale) {
    SceneStyle style;
    style.pixelScale = scale;
    ModelScene scene(model, style);
    vtkNew<vtkRenderer> renderer;
    scene.addTo(renderer);
    scene.setSweepOverlay(&overlay);
    std::vector<int> fonts;
    vtkPropCollection* props = renderer->GetViewProps();
    props->InitTraversal();
    while (vtkProp* p = props->GetNextProp())
      if (auto* text = vtkTextActor::SafeDownCast(p))
        fonts.push_back(text->GetTextProperty()->GetFontSize());
    return std::make_pair(scene.curveActor()->GetProperty()->GetLineWidth(), fonts);
  };
  const auto [width1, fonts1] = fontsOf(1);
  const auto [width2, fonts2] = fontsOf(2);
  EXPECT_FLOAT_EQ(width2, 2 * width1);
  ASSERT_FALSE(fonts1.empty());  // the legend's lines
  ASSERT_EQ(fonts1.size(), fonts2.size());
  for (size_t i = 0; i < fonts1.size(); ++i) EXPECT_EQ(fonts2[i], 2 * fonts1[i]);
}

}  // namespace
}  // namespace iastudio::ui
