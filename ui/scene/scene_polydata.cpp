#include "scene_polydata.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>

#include <algorithm>
#include <vector>

namespace iastudio::ui {

namespace {

vtkSmartPointer<vtkIntArray> idArray() {
  auto ids = vtkSmartPointer<vtkIntArray>::New();
  ids->SetName(kEntityIdArray);
  return ids;
}

bool allHidden(const std::vector<Id>& volumes, const std::set<Id>& hidden) {
  return !volumes.empty() &&
         std::all_of(volumes.begin(), volumes.end(), [&](Id v) { return hidden.count(v) > 0; });
}

}  // namespace

std::vector<char> shownCurves(const Model& model, const std::set<Id>& hidden) {
  std::vector<char> shown(model.curves().size(), 1);
  if (hidden.empty()) return shown;
  for (const Curve& c : model.curves())
    shown[static_cast<size_t>(c.id - 1)] = !allHidden(curveVolumes(model, c), hidden);
  return shown;
}

vtkSmartPointer<vtkPolyData> buildSurfaces(const Model& model, const std::set<Id>& hidden) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  auto ids = idArray();
  for (const Surface& s : model.surfaces()) {
    if (allHidden(s.volumes, hidden)) continue;
    const vtkIdType base = points->GetNumberOfPoints();
    const TriangleMesh& mesh = model.displayMesh(s.id);
    for (const Vec3& p : mesh.points) points->InsertNextPoint(p.x, p.y, p.z);
    for (const auto& t : mesh.triangles) {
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

vtkSmartPointer<vtkPolyData> buildCurves(const Model& model, const std::vector<char>& shown) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto ids = idArray();
  // Every other point of a curved polyline on large models, as their surfaces are triangulated
  // at half the angular resolution there (display_mesh.cpp): software rendering pays per line
  // segment (plate-holes-3000's 9,012 curves: 330,024 points, 60 ms of a 250 ms frame on
  // llvmpipe). A circle keeps 26 segments, more than its faces' 21.
  const size_t step = model.surfaces().size() > kCoarseCurveSurfaces ? 2 : 1;
  std::vector<vtkIdType> cell;
  for (const Curve& c : model.curves()) {
    if (!shown[static_cast<size_t>(c.id - 1)]) continue;
    const std::vector<Vec3>& line = c.polyline;
    cell.clear();
    for (size_t i = 0; i < line.size(); ++i)
      if (i % step == 0 || i + 1 == line.size())
        cell.push_back(points->InsertNextPoint(line[i].x, line[i].y, line[i].z));
    lines->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
    ids->InsertNextValue(c.id);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetCellData()->AddArray(ids);
  return data;
}

vtkSmartPointer<vtkPolyData> buildVertices(const Model& model, const std::vector<char>& shown) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  auto ids = idArray();
  for (const Vertex& v : model.vertices()) {
    const std::vector<Id>& curves = model.curvesOfVertex(v.id);
    if (!curves.empty() && std::none_of(curves.begin(), curves.end(), [&](Id c) {
          return shown[static_cast<size_t>(c - 1)] != 0;
        }))
      continue;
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

}  // namespace iastudio::ui
