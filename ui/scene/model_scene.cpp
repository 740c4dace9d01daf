#include "model_scene.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkIntArray.h>
#include <vtkMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

namespace iastudio::ui {

namespace {

constexpr const char* kEntityId = "entity_id";

vtkSmartPointer<vtkIntArray> idArray() {
  auto ids = vtkSmartPointer<vtkIntArray>::New();
  ids->SetName(kEntityId);
  return ids;
}

vtkSmartPointer<vtkUnsignedCharArray> colorArray() {
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("colors");
  colors->SetNumberOfComponents(3);
  return colors;
}

void setColor(vtkUnsignedCharArray* colors, vtkIdType i, const Rgb& c) {
  colors->SetTypedTuple(i, std::array<unsigned char, 3>{static_cast<unsigned char>(c[0] * 255),
                                                        static_cast<unsigned char>(c[1] * 255),
                                                        static_cast<unsigned char>(c[2] * 255)}
                               .data());
}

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

vtkSmartPointer<vtkPolyData> buildSurfaces(const Model& model) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  auto ids = idArray();
  for (const Surface& s : model.surfaces()) {
    const vtkIdType base = points->GetNumberOfPoints();
    for (const Vec3& p : s.display.points) points->InsertNextPoint(p.x, p.y, p.z);
    for (const auto& t : s.display.triangles) {
      const vtkIdType tri[3] = {base + t[0], base + t[1], base + t[2]};
      polys->InsertNextCell(3, tri);
      ids->InsertNextValue(s.id);
    }
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetCellData()->AddArray(ids);
  // Smooth normals within each surface; sharp CAD edges stay sharp (feature angle).
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(data);
  normals->SetFeatureAngle(35);
  normals->SplittingOn();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  normals->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(normals->GetOutput());
  return result;
}

vtkSmartPointer<vtkPolyData> buildCurves(const Model& model) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto ids = idArray();
  for (const Curve& c : model.curves()) {
    lines->InsertNextCell(static_cast<int>(c.polyline.size()));
    for (const Vec3& p : c.polyline) lines->InsertCellPoint(points->InsertNextPoint(p.x, p.y, p.z));
    ids->InsertNextValue(c.id);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetCellData()->AddArray(ids);
  return data;
}

vtkSmartPointer<vtkPolyData> buildVertices(const Model& model) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  auto ids = idArray();
  for (const Vertex& v : model.vertices()) {
    const vtkIdType p = points->InsertNextPoint(v.point.x, v.point.y, v.point.z);
    verts->InsertNextCell(1, &p);
    ids->InsertNextValue(v.id);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetVerts(verts);
  data->GetCellData()->AddArray(ids);
  return data;
}

}  // namespace

ModelScene::ModelScene(const Model& model, SceneStyle style) : style_(style) {
  // Lines lie exactly on the surfaces' boundaries: push the polygons back, never the lines.
  vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
  surfaces_ = buildSurfaces(model);
  curves_ = buildCurves(model);
  vertices_ = buildVertices(model);
  for (vtkPolyData* data : {surfaces_.Get(), curves_.Get()}) {
    auto colors = colorArray();
    colors->SetNumberOfTuples(data->GetNumberOfCells());
    data->GetCellData()->SetScalars(colors);
  }
  surfaceActor_ = actorFor(surfaces_, true);
  surfaceActor_->GetProperty()->SetAmbient(0.15);
  surfaceActor_->GetProperty()->SetDiffuse(0.85);
  surfaceActor_->GetProperty()->SetSpecular(0.1);
  curveActor_ = actorFor(curves_, true);
  curveActor_->GetProperty()->SetLineWidth(static_cast<float>(style_.curveWidth));
  curveActor_->GetProperty()->LightingOff();
  vertexActor_ = actorFor(vertices_, false);
  vertexActor_->GetProperty()->SetColor(style_.vertex.data());
  vertexActor_->GetProperty()->SetPointSize(static_cast<float>(style_.vertexSize));
  vertexActor_->GetProperty()->LightingOff();
  vertexActor_->PickableOff();
  // The highlighted curve is drawn again, wider, on top of the others.
  highlightCurve_ = vtkSmartPointer<vtkPolyData>::New();
  highlightActor_ = actorFor(highlightCurve_, false);
  highlightActor_->GetProperty()->SetColor(style_.highlight.data());
  highlightActor_->GetProperty()->SetLineWidth(static_cast<float>(style_.highlightCurveWidth));
  highlightActor_->GetProperty()->LightingOff();
  highlightActor_->PickableOff();
  picker_ = vtkSmartPointer<vtkCellPicker>::New();
  picker_->SetTolerance(0.004);
  recolor();
}

ModelScene::~ModelScene() = default;

vtkActor* ModelScene::surfaceActor() const { return surfaceActor_; }
vtkActor* ModelScene::curveActor() const { return curveActor_; }

void ModelScene::addTo(vtkRenderer* renderer) const {
  renderer->SetBackground(style_.background.data());
  renderer->SetBackground2(style_.backgroundTop.data());
  renderer->GradientBackgroundOn();
  renderer->AddActor(surfaceActor_);
  renderer->AddActor(curveActor_);
  renderer->AddActor(vertexActor_);
  renderer->AddActor(highlightActor_);
}

void ModelScene::setHighlight(std::optional<PickedEntity> entity) {
  highlight_ = entity;
  recolor();
}

void ModelScene::recolor() {
  auto paint = [this](vtkPolyData* data, EntityKind kind, const Rgb& normal) {
    auto* ids = vtkIntArray::SafeDownCast(data->GetCellData()->GetArray(kEntityId));
    auto* colors = vtkUnsignedCharArray::SafeDownCast(data->GetCellData()->GetScalars());
    for (vtkIdType i = 0; i < data->GetNumberOfCells(); ++i) {
      const bool lit = highlight_ && highlight_->kind == kind && highlight_->id == ids->GetValue(i);
      setColor(colors, i, lit ? style_.highlight : normal);
    }
    colors->Modified();
  };
  paint(surfaces_, EntityKind::Surface, style_.surface);
  paint(curves_, EntityKind::Curve, style_.curve);

  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  if (highlight_ && highlight_->kind == EntityKind::Curve) {
    auto* ids = vtkIntArray::SafeDownCast(curves_->GetCellData()->GetArray(kEntityId));
    for (vtkIdType i = 0; i < curves_->GetNumberOfCells(); ++i) {
      if (ids->GetValue(i) != highlight_->id) continue;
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
    picker_->InitializePickList();
    picker_->AddPickList(actor);
    picker_->PickFromListOn();
    picker_->SetTolerance(kind == EntityKind::Curve ? 0.006 : 0.0005);
    if (!picker_->Pick(x, y, 0, renderer) || picker_->GetCellId() < 0) continue;
    auto* ids = vtkIntArray::SafeDownCast(data->GetCellData()->GetArray(kEntityId));
    if (!ids || picker_->GetCellId() >= ids->GetNumberOfTuples()) continue;
    return PickedEntity{kind, ids->GetValue(picker_->GetCellId())};
  }
  return std::nullopt;
}

}  // namespace iastudio::ui
