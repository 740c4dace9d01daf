#include "model_scene.h"

#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkConeSource.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkIntArray.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProp.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>

#include "count_labels.h"
#include "label_layer.h"
#include "legend_panel.h"
#include "marker_actors.h"
#include "scene_polydata.h"
#include "static_layer_pass.h"

namespace iastudio::ui {

namespace {

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* data, bool scalars) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  if (scalars) {
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
  } else {
    mapper->ScalarVisibilityOff();
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

}  // namespace

ModelScene::ModelScene(std::shared_ptr<const Model> model, SceneStyle style)
    : style_(style), model_(std::move(model)) {
  const Model& m = *model_;
  // Lines lie exactly on the surfaces' boundaries: push the polygons back, never the lines.
  vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
  shownCurves_ = shownCurves(m, hidden_);
  surfaces_ = buildSurfaces(m, hidden_);
  curves_ = buildCurves(m, shownCurves_);
  vertices_ = buildVertices(m, shownCurves_);
  addColorArrays();
  if (m.volumes().size() > 1)  // one volume shares nothing: no per-curve work for a plate
    for (const Curve& c : m.curves())
      if (curveVolumes(m, c).size() > 1) sharedCurves_.insert(c.id);
  sheets_ = std::any_of(m.surfaces().begin(), m.surfaces().end(),
                        [](const Surface& s) { return s.volumes.empty(); });
  surfaceActor_ = actorFor(surfaces_, true);
  surfaceActor_->GetProperty()->SetAmbient(0.15);
  surfaceActor_->GetProperty()->SetDiffuse(0.85);
  surfaceActor_->GetProperty()->SetSpecular(0.1);
  applyCulling();
  curveActor_ = actorFor(curves_, true);
  curveActor_->GetProperty()->SetLineWidth(px(style_.curveWidth));
  curveActor_->GetProperty()->LightingOff();
  vertexActor_ = actorFor(vertices_, false);
  vertexActor_->GetProperty()->SetColor(style_.vertex.data());
  vertexActor_->GetProperty()->SetPointSize(px(style_.vertexSize));
  vertexActor_->GetProperty()->LightingOff();
  vertexActor_->PickableOff();
  // The highlighted curve is drawn again, wider, on top of the others.
  highlightCurve_ = vtkSmartPointer<vtkPolyData>::New();
  highlightActor_ = actorFor(highlightCurve_, false);
  highlightActor_->GetProperty()->SetColor(style_.highlight.data());
  highlightActor_->GetProperty()->SetLineWidth(px(style_.highlightCurveWidth));
  highlightActor_->GetProperty()->LightingOff();
  highlightActor_->PickableOff();
  picker_ = vtkSmartPointer<vtkCellPicker>::New();
  pass_ = vtkSmartPointer<StaticLayerPass>::New();
  picker_->SetTolerance(0.004);
  // Counts sit 2 % of the diagonal off their surfaces (count_labels.h); those on a curve between
  // two volumes sit on it.
  labels_->setDepthTolerance(0.01 * std::max(1e-9, surfaces_->GetLength()));
  recolor();
}

ModelScene::~ModelScene() = default;

void ModelScene::addColorArrays() {
  for (vtkPolyData* data : {surfaces_.Get(), curves_.Get()}) {
    auto colors = colorArray();
    colors->SetNumberOfTuples(data->GetNumberOfCells());
    data->GetCellData()->SetScalars(colors);
  }
}

void ModelScene::setHiddenVolumes(const std::set<Id>& volumes) {
  if (volumes == hidden_ || !model_) return;
  hidden_ = volumes;
  shownCurves_ = shownCurves(*model_, hidden_);
  surfaces_ = buildSurfaces(*model_, hidden_);
  curves_ = buildCurves(*model_, shownCurves_);
  vertices_ = buildVertices(*model_, shownCurves_);
  addColorArrays();
  vtkPolyDataMapper::SafeDownCast(surfaceActor_->GetMapper())->SetInputData(surfaces_);
  vtkPolyDataMapper::SafeDownCast(curveActor_->GetMapper())->SetInputData(curves_);
  vtkPolyDataMapper::SafeDownCast(vertexActor_->GetMapper())->SetInputData(vertices_);
  applyCulling();
  recolor();
  // Node marks and counts of the curves no longer drawn go with them.
  if (!intervals_.empty()) {
    const std::vector<long> intervals = intervals_;
    setIntervals(&intervals, intervalsStale_);
  }
}

void ModelScene::applyCulling() {
  surfaceActor_->GetProperty()->SetBackfaceCulling(surfaceDisplay_ == SurfaceDisplay::Shaded &&
                                                   hidden_.empty() && !sheets_);
}

void ModelScene::setSurfaceDisplay(SurfaceDisplay display) {
  surfaceDisplay_ = display;
  applyVisibility();
  surfaceActor_->GetProperty()->SetOpacity(
      display == SurfaceDisplay::Transparent ? style_.transparentOpacity : 1.0);
  applyCulling();
  // No depth peeling: with it on, VTK 9.1 on Mesa drew only the first of the 2D actors right
  // (the legend panel came out blank white, its swatches and text gone). Every see-through
  // surface has the same opacity, so blending them in any order looks alike.
}

vtkActor* ModelScene::surfaceActor() const { return surfaceActor_; }
vtkActor* ModelScene::curveActor() const { return curveActor_; }
StaticLayerPass* ModelScene::pass() const { return pass_; }

void ModelScene::setInteracting(bool on) {
  if (on == interacting_) return;
  interacting_ = on;
  applyVisibility();
}

void ModelScene::setLayerVisible(SceneLayer layer, bool on) {
  if (on)
    hiddenLayers_.erase(layer);
  else
    hiddenLayers_.insert(layer);
  applyVisibility();
}

void ModelScene::setReveal(Reveal reveal) {
  if (reveal == reveal_) return;
  reveal_ = reveal;
  applyVisibility();
}

void ModelScene::applyVisibility() {
  // While the camera moves on a large model, the markers, ties, node marks and labels are left
  // out; surfaces, curves, paths and the legend stay.
  const bool light = interacting_ && model_->curves().size() > kLightCurves;
  const bool whole = reveal_ == Reveal::Whole;
  const auto shownBy = [this](SceneLayer layer) {
    return reveal_ >= (layer == SceneLayer::SweepPaths ? Reveal::Paths : Reveal::Markers);
  };
  surfaceActor_->SetVisibility(surfaceDisplay_ != SurfaceDisplay::Wireframe &&
                               reveal_ != Reveal::Curves);
  vertexActor_->SetVisibility(!light);
  for (const auto& p : intervalProps_)
    p->SetVisibility(layerVisible(SceneLayer::Intervals) && !light && whole);
  for (const auto& [layer, p] : sweepProps_)
    p->SetVisibility(layerVisible(layer) && (layer != SceneLayer::SweepMarkers || !light) &&
                     shownBy(layer));
  labels_->setGroupVisible(LabelGroup::Counts,
                           layerVisible(SceneLayer::Intervals) && !light && whole);
  labels_->setGroupVisible(LabelGroup::SweepMarkers, layerVisible(SceneLayer::SweepMarkers) &&
                                                         !light &&
                                                         shownBy(SceneLayer::SweepMarkers));
  labels_->setGroupVisible(LabelGroup::SurfaceOverlay, whole);
  for (const auto& p : overlayProps_) p->SetVisibility(whole);
  if (ratioBar_) ratioBar_->SetVisibility(whole);
  labels_->reserve(ReservedFor::Legend,
                   layerVisible(SceneLayer::Legend) ? legendArea_ : std::nullopt);
}

void ModelScene::addTo(vtkRenderer* renderer) {
  renderer_ = renderer;
  renderer->SetBackground(style_.background.data());
  renderer->SetBackground2(style_.backgroundTop.data());
  renderer->GradientBackgroundOn();
  renderer->SetPass(pass_);
  renderer->AddActor(surfaceActor_);
  renderer->AddActor(curveActor_);
  renderer->AddActor(vertexActor_);
  renderer->AddActor(highlightActor_);
  renderer->AddViewProp(labels_->prop());
  if (ratioBar_) renderer->AddViewProp(ratioBar_);
}

void ModelScene::setSurfaceOverlay(const SurfaceOverlay* overlay) {
  if (renderer_)
    for (const auto& prop : overlayProps_) renderer_->RemoveViewProp(prop);
  overlayProps_.clear();
  labels_->set(LabelGroup::SurfaceOverlay, {});
  if (!overlay) return;
  std::vector<SceneLabel> texts;
  const double diagonal = std::max(1e-9, surfaces_->GetLength());

  // Vertex types: coloured spheres with the type's letter beside them.
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  auto colors = colorArray();
  for (const VertexGlyph& g : overlay->vertices) {
    const vtkIdType id = points->InsertNextPoint(g.position.x, g.position.y, g.position.z);
    verts->InsertNextCell(1, &id);
    colors->InsertNextTypedTuple(colorBytes(vertexTypeColor(g.type)).data());
    texts.push_back({{g.position + 0.03 * diagonal * g.normal},
                     vertexTypeLetter(g.type),
                     vertexTypeColor(g.type),
                     fontPx(15)});
  }
  auto glyphs = vtkSmartPointer<vtkPolyData>::New();
  glyphs->SetPoints(points);
  glyphs->SetVerts(verts);
  glyphs->GetPointData()->SetScalars(colors);
  auto glyphActor = actorFor(glyphs, false);
  glyphActor->GetMapper()->ScalarVisibilityOn();
  glyphActor->GetProperty()->SetPointSize(px(13));
  glyphActor->GetProperty()->RenderPointsAsSpheresOn();
  glyphActor->PickableOff();
  overlayProps_.push_back(glyphActor);

  // Curve uses: a cone along the walking direction, coloured and labelled with the i-j label.
  auto at = vtkSmartPointer<vtkPoints>::New();
  auto directions = vtkSmartPointer<vtkFloatArray>::New();
  directions->SetName("direction");
  directions->SetNumberOfComponents(3);
  auto useColors = colorArray();
  for (const UseMark& u : overlay->uses) {
    at->InsertNextPoint(u.position.x, u.position.y, u.position.z);
    directions->InsertNextTuple3(u.direction.x, u.direction.y, u.direction.z);
    const Rgb c = u.text.empty() ? style_.curve : labelColor(u.label);
    useColors->InsertNextTypedTuple(colorBytes(c).data());
    if (!u.text.empty())
      texts.push_back({{u.position + 0.035 * diagonal * u.normal}, u.text, c, fontPx(17)});
  }
  auto marks = vtkSmartPointer<vtkPolyData>::New();
  marks->SetPoints(at);
  marks->GetPointData()->SetVectors(directions);
  marks->GetPointData()->SetScalars(useColors);
  vtkNew<vtkConeSource> cone;
  cone->SetHeight(0.045 * diagonal);
  cone->SetRadius(0.014 * diagonal);
  cone->SetResolution(16);
  auto arrows = vtkSmartPointer<vtkGlyph3D>::New();
  arrows->SetInputData(marks);
  arrows->SetSourceConnection(cone->GetOutputPort());
  arrows->SetVectorModeToUseVector();
  arrows->OrientOn();
  arrows->SetScaleModeToDataScalingOff();
  arrows->SetColorModeToColorByScalar();
  overlayProps_.push_back(pointColoredActor(arrows));
  labels_->set(LabelGroup::SurfaceOverlay, std::move(texts));
  applyVisibility();
  if (renderer_)
    for (const auto& prop : overlayProps_) renderer_->AddViewProp(prop);
}

void ModelScene::setIntervals(const std::vector<long>* intervals, bool stale) {
  intervalsStale_ = stale;
  // Fresh counts in blue; stale ones in a grey that reads as "not this answer".
  const Rgb ink = stale ? Rgb{0.55, 0.56, 0.58} : Rgb{0.05, 0.25, 0.55};
  if (renderer_)
    for (const auto& prop : intervalProps_) renderer_->RemoveViewProp(prop);
  intervalProps_.clear();
  intervalLabels_ = 0;
  labels_->set(LabelGroup::Counts, {});
  intervals_.clear();
  if (!intervals || !model_ || intervals->size() != model_->curves().size()) return;
  intervals_ = *intervals;
  // Count anchors are made once per scene (a normal evaluation per surface of each curve), and
  // only where counts are shown: placing them cost each frame about 0.1 s per 9,000 curves on
  // software rendering with VTK's label placement (plate-holes-3000: an edit's frame 0.29 ->
  // 0.39 s; not measured again with the label layer that replaced it), so beyond
  // kLabelledCurves the counts are read in the curve table and the hover text instead.
  if (countAnchors_.empty() && model_->curves().size() <= kLabelledCurves)
    countAnchors_ = countAnchors(*model_, 0.02 * std::max(1e-9, surfaces_->GetLength()));
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  std::vector<SceneLabel> counts;
  for (const Curve& c : model_->curves()) {
    const long k = intervalOf(*intervals, c.id);
    if (k < 1 || c.polyline.size() < 2) continue;
    // A curve of hidden volumes only is not drawn: neither are its nodes and count.
    if (!shownCurves_[static_cast<size_t>(c.id - 1)]) continue;
    // The k + 1 nodes at equal arc length along the display polyline.
    std::vector<double> along{0};
    for (size_t i = 1; i < c.polyline.size(); ++i)
      along.push_back(along.back() + norm(c.polyline[i] - c.polyline[i - 1]));
    size_t segment = 1;
    for (long n = 0; n <= k && n <= 2000; ++n) {
      const double s = along.back() * static_cast<double>(n) / static_cast<double>(k);
      while (segment + 1 < along.size() && along[segment] < s) ++segment;
      const double span = along[segment] - along[segment - 1];
      const double u = span > 0 ? (s - along[segment - 1]) / span : 0;
      const Vec3 p = c.polyline[segment - 1] + u * (c.polyline[segment] - c.polyline[segment - 1]);
      const vtkIdType id = points->InsertNextPoint(p.x, p.y, p.z);
      verts->InsertNextCell(1, &id);
    }
    if (countAnchors_.empty()) continue;
    // Where counts crowd, the longer curve's shows.
    counts.push_back({countAnchors_[static_cast<size_t>(c.id - 1)], std::to_string(k), ink,
                      fontPx(13), c.length});
  }
  auto nodes = vtkSmartPointer<vtkPolyData>::New();
  nodes->SetPoints(points);
  nodes->SetVerts(verts);
  auto actor = actorFor(nodes, false);
  actor->GetProperty()->SetColor(ink[0], ink[1], ink[2]);
  actor->GetProperty()->SetPointSize(px(4));
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  intervalProps_.push_back(actor);
  intervalLabels_ = counts.size();
  labels_->set(LabelGroup::Counts, std::move(counts));
  applyVisibility();
  // The node marks change with every solve: drawn each frame over the kept picture.
  pass_->setLiveProps({intervalProps_.front().Get()});
  if (renderer_)
    for (const auto& prop : intervalProps_) renderer_->AddViewProp(prop);
}

void ModelScene::setCurveRatios(const std::vector<double>* ratios) {
  const bool on = ratios && model_ && ratios->size() == model_->curves().size();
  // Every solve sets them again, mostly to what they were: recolouring would redraw the
  // still picture (static_layer_pass.h) and upload every colour again.
  if (on == coloredByRatio() && (!on || *ratios == curveRatios_)) return;
  curveRatios_ = on ? *ratios : std::vector<double>{};
  if (renderer_ && ratioBar_) renderer_->RemoveViewProp(ratioBar_);
  ratioBar_ = nullptr;
  // Coloured curves are drawn wider so their colour reads against the surfaces.
  curveActor_->GetProperty()->SetLineWidth(px(on ? 2 * style_.curveWidth : style_.curveWidth));
  if (on) {
    auto table = vtkSmartPointer<vtkLookupTable>::New();
    const int steps = 64;
    table->SetNumberOfTableValues(steps);
    table->SetRange(1, kRatioScaleTop);
    for (int i = 0; i < steps; ++i) {
      const Rgb c = ratioColor(1 + (kRatioScaleTop - 1) * i / (steps - 1));
      table->SetTableValue(i, c[0], c[1], c[2], 1);
    }
    table->Build();
    auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
    bar->SetLookupTable(table);
    bar->SetTitle("f");
    bar->SetNumberOfLabels(3);
    bar->SetLabelFormat("%.1f");
    bar->SetOrientationToVertical();
    bar->GetPositionCoordinate()->SetValue(0.90, 0.08);
    bar->SetWidth(0.07);
    bar->SetHeight(0.40);
    bar->UnconstrainedFontSizeOn();  // the sizes below, not a share of the bar
    for (vtkTextProperty* text : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
      text->SetColor(0.1, 0.1, 0.1);
      text->SetFontSize(fontPx(14));
      text->ShadowOff();
      text->ItalicOff();
      text->BoldOff();
    }
    ratioBar_ = bar;
    applyVisibility();  // the bar waits for the last part of a first frame as the rest does
    if (renderer_) renderer_->AddViewProp(ratioBar_);
  }
  // The bar and its labels: the bar's box and a little room for the numbers beside it.
  labels_->reserve(
      ReservedFor::ColorBar,
      on ? std::optional<ReservedArea>({0.90, 0.08, 0.97, 0.48, -4, -10, 40, 24}) : std::nullopt);
  recolor();
}

void ModelScene::setEmphasizedCurves(const std::vector<Id>& curves) {
  if (curves == emphasized_) return;  // as setCurveRatios
  emphasized_ = curves;
  recolor();
}

void ModelScene::setSweepOverlay(const SweepOverlay* overlay) {
  if (renderer_)
    for (const auto& [layer, prop] : sweepProps_) renderer_->RemoveViewProp(prop);
  sweepProps_.clear();
  labels_->set(LabelGroup::SweepMarkers, {});
  legendArea_.reset();
  surfaceColors_.clear();
  if (overlay) surfaceColors_ = overlay->surfaceColors;
  recolor();
  if (!overlay) return;
  const double diagonal = std::max(1e-9, surfaces_->GetLength());
  auto add = [this](SceneLayer layer, vtkSmartPointer<vtkProp> prop) {
    sweepProps_.emplace_back(layer, std::move(prop));
  };
  if (!overlay->superVertices.empty())
    add(SceneLayer::SweepMarkers, markerSpheres(overlay->superVertices));
  if (!overlay->subVertices.empty())
    add(SceneLayer::SweepMarkers, markerSpheres(overlay->subVertices));
  std::vector<SceneLabel> names;
  for (const SweepMarker& m : overlay->superVertices)
    names.push_back({{m.labelAt}, m.label, {0.1, 0.1, 0.1}, fontPx(15)});
  labels_->set(LabelGroup::SweepMarkers, std::move(names));
  // Ties from each loop to its super-vertex, then the paths as tubes.
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& [a, b] : overlay->ties) {
    const vtkIdType ends[2] = {points->InsertNextPoint(a.x, a.y, a.z),
                               points->InsertNextPoint(b.x, b.y, b.z)};
    lines->InsertNextCell(2, ends);
  }
  auto ties = vtkSmartPointer<vtkPolyData>::New();
  ties->SetPoints(points);
  ties->SetLines(lines);
  auto tieActor = actorFor(ties, false);
  // Light and thin: a plate's hundreds of loops tie to one super-vertex.
  tieActor->GetProperty()->SetColor(0.2, 0.2, 0.2);
  const size_t tieCount = overlay->ties.size();
  tieActor->GetProperty()->SetOpacity(tieCount > 200 ? 0.12 : (tieCount > 24 ? 0.3 : 0.8));
  tieActor->GetProperty()->SetLineWidth(px(tieCount > 24 ? 1 : 2));
  tieActor->GetProperty()->LightingOff();
  tieActor->PickableOff();
  add(SceneLayer::SweepMarkers, tieActor);
  auto pathPoints = vtkSmartPointer<vtkPoints>::New();
  auto pathLines = vtkSmartPointer<vtkCellArray>::New();
  auto pathColors = colorArray();
  for (size_t p = 0; p < overlay->paths.size(); ++p) {
    pathLines->InsertNextCell(static_cast<int>(overlay->paths[p].size()));
    for (const Vec3& v : overlay->paths[p]) {
      pathLines->InsertCellPoint(pathPoints->InsertNextPoint(v.x, v.y, v.z));
      const Rgb& c = overlay->pathColors[p];
      pathColors->InsertNextTypedTuple(colorBytes(c, 230).data());
    }
  }
  auto pathData = vtkSmartPointer<vtkPolyData>::New();
  pathData->SetPoints(pathPoints);
  pathData->SetLines(pathLines);
  pathData->GetPointData()->SetScalars(pathColors);
  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputData(pathData);
  tubes->SetRadius(overlay->pathRadius > 0 ? overlay->pathRadius : 0.009 * diagonal);
  tubes->SetNumberOfSides(overlay->paths.size() > 200 ? 6 : 12);
  tubes->CappingOn();
  add(SceneLayer::SweepPaths, pointColoredActor(tubes));
  for (auto& prop : legendPanel(overlay->legend, style_.pixelScale)) add(SceneLayer::Legend, prop);
  if (!overlay->legend.empty()) {
    const LegendExtent e = legendExtent(overlay->legend, style_.pixelScale);
    legendArea_ = ReservedArea{0, 1, 0, 1, 0, -e.bottom, e.right, 0};
  }
  applyVisibility();
  if (renderer_)
    for (const auto& [layer, prop] : sweepProps_) renderer_->AddViewProp(prop);
}

void ModelScene::setHighlight(std::optional<PickedEntity> entity) {
  const auto same = [](const std::optional<PickedEntity>& a, const std::optional<PickedEntity>& b) {
    return a.has_value() == b.has_value() && (!a || (a->kind == b->kind && a->id == b->id));
  };
  if (same(entity, highlight_)) return;
  highlight_ = entity;
  recolor();
}

void ModelScene::recolor() {
  // Several volumes: each its own tint, and curves merged between volumes in their own colour.
  const bool assembly = model_ && model_->volumes().size() > 1;
  auto paint = [&](vtkPolyData* data, EntityKind kind, const Rgb& normal, const Rgb& lit) {
    auto* ids = vtkIntArray::SafeDownCast(data->GetCellData()->GetArray(kEntityIdArray));
    auto* colors = vtkUnsignedCharArray::SafeDownCast(data->GetCellData()->GetScalars());
    // A surface's triangles are consecutive: its colour is looked up once, not per triangle
    // (plate-holes-1000's 172,012 in a map of 3,006 surface colours: 17 ms of a model's opening).
    Id last = 0;
    std::array<unsigned char, 3> bytes{};
    for (vtkIdType i = 0; i < data->GetNumberOfCells(); ++i) {
      const Id id = ids->GetValue(i);
      if (id != last || i == 0) {
        last = id;
        const bool on = highlight_ && highlight_->kind == kind && highlight_->id == id;
        Rgb base = normal;
        if (kind == EntityKind::Surface) {
          if (assembly) base = volumeTint(model_->surface(id).volume);
          if (auto it = surfaceColors_.find(id); it != surfaceColors_.end()) base = it->second;
        } else if (!curveRatios_.empty()) {
          base = ratioColor(curveRatios_[static_cast<size_t>(id - 1)]);
        } else if (sharedCurves_.count(id)) {
          base = style_.sharedCurve;
        }
        bytes = colorBytes(on ? lit : base);
      }
      colors->SetTypedTuple(i, bytes.data());
    }
    colors->Modified();
    data->Modified();
  };
  paint(surfaces_, EntityKind::Surface, style_.surface, style_.highlightSurface);
  paint(curves_, EntityKind::Curve, style_.curve, style_.highlight);

  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  std::vector<Id> thick = emphasized_;
  if (highlight_ && highlight_->kind == EntityKind::Curve) thick.push_back(highlight_->id);
  if (!thick.empty()) {
    auto* ids = vtkIntArray::SafeDownCast(curves_->GetCellData()->GetArray(kEntityIdArray));
    for (vtkIdType i = 0; i < curves_->GetNumberOfCells(); ++i) {
      if (std::find(thick.begin(), thick.end(), ids->GetValue(i)) == thick.end()) continue;
      vtkCell* cell = curves_->GetCell(i);
      lines->InsertNextCell(static_cast<int>(cell->GetNumberOfPoints()));
      for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k)
        lines->InsertCellPoint(points->InsertNextPoint(curves_->GetPoint(cell->GetPointId(k))));
    }
  }
  highlightCurve_->SetPoints(points);
  highlightCurve_->SetLines(lines);
  highlightCurve_->Modified();
}

std::optional<PickedEntity> ModelScene::pick(vtkRenderer* renderer, double x, double y) const {
  // Curves first with a generous tolerance, so a click near an edge selects the edge.
  for (auto [actor, data, kind] :
       {std::tuple{curveActor_.Get(), curves_.Get(), EntityKind::Curve},
        std::tuple{surfaceActor_.Get(), surfaces_.Get(), EntityKind::Surface}}) {
    if (!actor->GetVisibility()) continue;  // wireframe: no surface to click on
    if ((kind == EntityKind::Curve && pickFilter_ == PickFilter::SurfacesOnly) ||
        (kind == EntityKind::Surface && pickFilter_ == PickFilter::CurvesOnly))
      continue;
    picker_->InitializePickList();
    picker_->AddPickList(actor);
    picker_->PickFromListOn();
    picker_->SetTolerance(kind == EntityKind::Curve ? 0.006 : 0.0005);
    if (!picker_->Pick(x, y, 0, renderer) || picker_->GetCellId() < 0) continue;
    auto* ids = vtkIntArray::SafeDownCast(data->GetCellData()->GetArray(kEntityIdArray));
    if (!ids || picker_->GetCellId() >= ids->GetNumberOfTuples()) continue;
    return PickedEntity{kind, ids->GetValue(picker_->GetCellId())};
  }
  return std::nullopt;
}

}  // namespace iastudio::ui
