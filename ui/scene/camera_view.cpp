#include "camera_view.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "iastudio/vec3.h"

namespace iastudio::ui {

std::optional<CameraView> parseCameraView(const std::string& name) {
  if (name == "iso") return CameraView::Iso;
  if (name == "top") return CameraView::Top;
  if (name == "front") return CameraView::Front;
  if (name == "right") return CameraView::Right;
  return std::nullopt;
}

void applyCameraView(vtkRenderer* renderer, CameraView view, const BoundingBox& box) {
  Vec3 direction{1, -1, 1};  // from the front-right-top, z up
  Vec3 up{0, 0, 1};
  switch (view) {
    case CameraView::Iso:
      break;
    case CameraView::Top:
      direction = {0, 0, 1}, up = {0, 1, 0};
      break;
    case CameraView::Front:
      direction = {0, -1, 0};
      break;
    case CameraView::Right:
      direction = {1, 0, 0};
      break;
  }
  const Vec3 c = box.empty() ? Vec3{} : box.center();
  const Vec3 eye = c + std::max(box.diagonal(), 1.0) * normalized(direction);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(c.x, c.y, c.z);
  camera->SetPosition(eye.x, eye.y, eye.z);
  camera->SetViewUp(up.x, up.y, up.z);
  // Fit the model's own box, not the visible props: overlays (labels, spheres) must not change the
  // framing, so the GUI, its image export and the CLI frame a model alike.
  if (box.empty()) {
    renderer->ResetCamera();
  } else {
    double bounds[6] = {box.min.x, box.max.x, box.min.y, box.max.y, box.min.z, box.max.z};
    renderer->ResetCamera(bounds);
  }
  renderer->ResetCameraClippingRange();
}

CameraState cameraStateOf(vtkRenderer* renderer) {
  CameraState s;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->GetPosition(s.position);
  camera->GetFocalPoint(s.focalPoint);
  camera->GetViewUp(s.viewUp);
  s.viewAngle = camera->GetViewAngle();
  return s;
}

void applyCameraState(vtkRenderer* renderer, const CameraState& s) {
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(s.position);
  camera->SetFocalPoint(s.focalPoint);
  camera->SetViewUp(s.viewUp);
  camera->SetViewAngle(s.viewAngle);
  renderer->ResetCameraClippingRange();
}

}  // namespace iastudio::ui
