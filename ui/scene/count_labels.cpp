#include "count_labels.h"

#include <vtkActor2D.h>
#include <vtkDoubleArray.h>
#include <vtkLabelPlacementMapper.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointSetToLabelHierarchy.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTextProperty.h>

#include "iastudio/error.h"

namespace iastudio::ui {

std::vector<Vec3> countAnchors(const Model& model, double lift) {
  std::vector<Vec3> anchors;
  anchors.reserve(model.curves().size());
  for (const Curve& c : model.curves()) {
    const Vec3 at = c.midpoint;
    Vec3 out{0, 0, 0};
    for (Id s : model.surfacesOfCurve(c.id)) {
      try {
        out = out + model.surfaceNormalAt(s, at);
      } catch (const Error&) {
        // A surface the kernel cannot evaluate there adds nothing to the direction.
      }
    }
    // Between two volumes of an assembly the normals cancel: the count stays on the curve.
    anchors.push_back(norm(out) > 1e-6 ? at + lift * normalized(out) : at);
  }
  return anchors;
}

vtkSmartPointer<vtkProp> countLabelActor(const CountLabels& labels, const Rgb& ink, int fontSize) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto texts = vtkSmartPointer<vtkStringArray>::New();
  texts->SetName("text");
  auto priorities = vtkSmartPointer<vtkDoubleArray>::New();
  priorities->SetName("priority");
  for (size_t i = 0; i < labels.anchors.size(); ++i) {
    const Vec3& p = labels.anchors[i];
    points->InsertNextPoint(p.x, p.y, p.z);
    texts->InsertNextValue(labels.texts[i]);
    priorities->InsertNextValue(labels.priorities[i]);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->GetPointData()->AddArray(texts);
  data->GetPointData()->AddArray(priorities);
  vtkNew<vtkTextProperty> text;
  text->SetColor(ink.data());
  text->SetFontSize(fontSize);
  text->BoldOn();
  text->SetBackgroundColor(1, 1, 1);
  text->SetBackgroundOpacity(0.75);
  vtkNew<vtkPointSetToLabelHierarchy> hierarchy;
  hierarchy->SetInputData(data);
  hierarchy->SetLabelArrayName("text");
  hierarchy->SetPriorityArrayName("priority");
  hierarchy->SetTextProperty(text);
  auto mapper = vtkSmartPointer<vtkLabelPlacementMapper>::New();
  mapper->SetInputConnection(hierarchy->GetOutputPort());
  mapper->UseDepthBufferOn();
  mapper->PlaceAllLabelsOff();
  // The mapper's own backdrop shape is drawn over the text on VTK 9.1's OpenGL2: the text
  // property's backdrop instead.
  mapper->SetShapeToNone();
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  actor->PickableOff();
  return actor;
}

}  // namespace iastudio::ui
