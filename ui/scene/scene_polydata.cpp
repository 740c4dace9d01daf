#include "scene_polydata.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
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
  // The arrays are sized first and filled in place, and each point's normal is the normalised
  // sum of its triangles' unit normals, as vtkPolyDataNormals makes them: inserting one by one
  // and that filter (its point links and fan walks over the whole model) were 57 ms of
  // plate-holes-1000's 172,012 triangles, on the GUI thread while a model opens. A surface's
  // points are its own, so its normals are smooth within it and its edges stay sharp; inside
  // one B-rep face there is no crease for the filter's feature angle to split.
  std::vector<const Surface*> drawn;
  size_t pointCount = 0, triangleCount = 0;
  for (const Surface& s : model.surfaces()) {
    if (allHidden(s.volumes, hidden)) continue;
    const TriangleMesh& mesh = model.displayMesh(s.id);
    drawn.push_back(&s);
    pointCount += mesh.points.size();
    triangleCount += mesh.triangles.size();
  }
  auto coordinates = vtkSmartPointer<vtkFloatArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(static_cast<vtkIdType>(pointCount));
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(pointCount));
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(triangleCount + 1));
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(3 * triangleCount));
  auto ids = idArray();
  ids->SetNumberOfValues(static_cast<vtkIdType>(triangleCount));
  float* xyz = coordinates->GetPointer(0);
  float* n = normals->GetPointer(0);
  vtkIdType* offset = offsets->GetPointer(0);
  vtkIdType* corner = connectivity->GetPointer(0);
  int* id = ids->GetPointer(0);
  std::vector<Vec3> sum;
  vtkIdType base = 0, triangle = 0;
  for (const Surface* s : drawn) {
    const TriangleMesh& mesh = model.displayMesh(s->id);
    for (size_t i = 0; i < mesh.points.size(); ++i) {
      float* p = xyz + 3 * (static_cast<size_t>(base) + i);
      p[0] = static_cast<float>(mesh.points[i].x);
      p[1] = static_cast<float>(mesh.points[i].y);
      p[2] = static_cast<float>(mesh.points[i].z);
    }
    // From the coordinates as drawn (single precision), as the filter computed them.
    const auto at = [&](int i) {
      const float* p = xyz + 3 * (static_cast<size_t>(base) + static_cast<size_t>(i));
      return Vec3{p[0], p[1], p[2]};
    };
    sum.assign(mesh.points.size(), Vec3{0, 0, 0});
    for (const std::array<int, 3>& t : mesh.triangles) {
      const Vec3 a = at(t[0]);
      const Vec3 normal = cross(at(t[1]) - a, at(t[2]) - a);
      const double length = norm(normal);
      for (int k = 0; k < 3; ++k) {
        if (length > 0)
          sum[static_cast<size_t>(t[k])] = sum[static_cast<size_t>(t[k])] + (1 / length) * normal;
        *corner++ = base + t[k];
      }
      offset[triangle] = 3 * triangle;
      id[triangle++] = s->id;
    }
    for (size_t i = 0; i < sum.size(); ++i) {
      const double length = norm(sum[i]);
      const Vec3 unit = length > 0 ? (1 / length) * sum[i] : sum[i];
      float* q = n + 3 * (static_cast<size_t>(base) + i);
      q[0] = static_cast<float>(unit.x);
      q[1] = static_cast<float>(unit.y);
      q[2] = static_cast<float>(unit.z);
    }
    base += static_cast<vtkIdType>(mesh.points.size());
  }
  offset[triangle] = 3 * triangle;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetPointData()->SetNormals(normals);
  data->GetCellData()->AddArray(ids);
  return data;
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
