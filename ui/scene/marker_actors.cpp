#include "marker_actors.h"

#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

namespace iastudio::ui {

vtkSmartPointer<vtkUnsignedCharArray> colorArray() {
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("colors");
  colors->SetNumberOfComponents(3);
  return colors;
}

vtkSmartPointer<vtkActor> pointColoredActor(vtkAlgorithm* source) {
  source->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(vtkPolyData::SafeDownCast(source->GetOutputDataObject(0)));
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->PickableOff();
  return actor;
}

/// One actor for all the markers: a unit sphere glyphed at each, scaled by its own radius.
vtkSmartPointer<vtkActor> markerSpheres(const std::vector<SweepMarker>& markers) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto colors = colorArray();
  auto radii = vtkSmartPointer<vtkFloatArray>::New();
  radii->SetName("radius");
  for (const SweepMarker& m : markers) {
    points->InsertNextPoint(m.position.x, m.position.y, m.position.z);
    const unsigned char rgb[3] = {static_cast<unsigned char>(m.color[0] * 200),
                                  static_cast<unsigned char>(m.color[1] * 200),
                                  static_cast<unsigned char>(m.color[2] * 200)};
    colors->InsertNextTypedTuple(rgb);
    radii->InsertNextValue(static_cast<float>(m.radius));
  }
  auto centers = vtkSmartPointer<vtkPolyData>::New();
  centers->SetPoints(points);
  centers->GetPointData()->AddArray(colors);
  centers->GetPointData()->SetScalars(radii);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1);
  // Coarser where there are many: 6,000 loop markers of 476 triangles each were 3 million
  // triangles, most of a frame on plate-holes-3000; each is a few pixels across there.
  const bool many = markers.size() > 200;
  sphere->SetThetaResolution(many ? 8 : 20);
  sphere->SetPhiResolution(many ? 6 : 14);
  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputData(centers);
  glyphs->SetSourceConnection(sphere->GetOutputPort());
  glyphs->SetScaleModeToScaleByScalar();
  glyphs->SetScaleFactor(1);
  glyphs->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "radius");
  glyphs->SetInputArrayToProcess(3, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "colors");
  glyphs->SetColorModeToColorByScalar();
  return pointColoredActor(glyphs);
}

}  // namespace iastudio::ui
