#include "marker_actors.h"

#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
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

std::array<unsigned char, 3> colorBytes(const Rgb& c, double scale) {
  return {static_cast<unsigned char>(c[0] * scale), static_cast<unsigned char>(c[1] * scale),
          static_cast<unsigned char>(c[2] * scale)};
}

namespace {

vtkSmartPointer<vtkActor> unpickableActor(vtkMapper* mapper) {
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->PickableOff();
  return actor;
}

}  // namespace

vtkSmartPointer<vtkActor> pointColoredActor(vtkAlgorithm* source) {
  source->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(vtkPolyData::SafeDownCast(source->GetOutputDataObject(0)));
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToDirectScalars();
  return unpickableActor(mapper);
}

namespace {

/// Above this many markers each is drawn as a shaded disc facing the camera (one triangle, a
/// sphere impostor) instead of a 64-triangle sphere: on plate-holes-3000 the 6,000 loop spheres
/// were 384,000 triangles, more than the model's surfaces, and software rendering pays per
/// triangle. Below it, real spheres (few markers, each large on screen).
constexpr size_t kImpostorMarkers = 200;

/// The splat's fragment: a disc of the marker's radius, shaded as a sphere lit from the viewer.
constexpr const char* kSphereImpostor =
    "//VTK::Color::Impl\n"
    "float dist = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
    "if (dist > 1.0) { discard; }\n"
    "float shade = 0.35 + 0.65 * sqrt(1.0 - dist);\n"
    "ambientColor *= shade;\n"
    "diffuseColor *= shade;\n";

vtkSmartPointer<vtkActor> markerImpostors(vtkPolyData* centers) {
  auto mapper = vtkSmartPointer<vtkPointGaussianMapper>::New();
  mapper->SetInputData(centers);
  mapper->SetScaleArray("radius");
  mapper->SetScaleFactor(1);
  mapper->SetSplatShaderCode(kSphereImpostor);
  mapper->SetTriangleScale(1);  // the disc of radius 1 fills the triangle's incircle
  mapper->EmissiveOff();
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("colors");
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  return unpickableActor(mapper);
}

}  // namespace

/// One actor for all the markers, each scaled by its own radius.
vtkSmartPointer<vtkActor> markerSpheres(const std::vector<SweepMarker>& markers) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto colors = colorArray();
  auto radii = vtkSmartPointer<vtkFloatArray>::New();
  radii->SetName("radius");
  for (const SweepMarker& m : markers) {
    points->InsertNextPoint(m.position.x, m.position.y, m.position.z);
    colors->InsertNextTypedTuple(colorBytes(m.color, 200).data());
    radii->InsertNextValue(static_cast<float>(m.radius));
  }
  auto centers = vtkSmartPointer<vtkPolyData>::New();
  centers->SetPoints(points);
  centers->GetPointData()->AddArray(colors);
  if (markers.size() > kImpostorMarkers) {
    centers->GetPointData()->AddArray(radii);
    return markerImpostors(centers);
  }
  centers->GetPointData()->SetScalars(radii);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1);
  sphere->SetThetaResolution(20);
  sphere->SetPhiResolution(14);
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
