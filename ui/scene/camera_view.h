#pragma once
// Named camera views, as in Cubit's "view iso/top/front/right".

#include <optional>
#include <string>

class vtkRenderer;

namespace iastudio {
struct BoundingBox;
}

namespace iastudio::ui {

enum class CameraView { Iso, Top, Front, Right };

/// "iso", "top", "front", "right" -> view; nullopt for anything else.
[[nodiscard]] std::optional<CameraView> parseCameraView(const std::string& name);

/// A camera as the user left it (position, focal point, up, vertical view angle in degrees).
struct CameraState {
  double position[3] = {0, 0, 1};
  double focalPoint[3] = {0, 0, 0};
  double viewUp[3] = {0, 1, 0};
  double viewAngle = 30;
};

[[nodiscard]] CameraState cameraStateOf(vtkRenderer* renderer);
void applyCameraState(vtkRenderer* renderer, const CameraState& state);

/// Points the renderer's camera at the box from the view's direction and fits it in the view.
void applyCameraView(vtkRenderer* renderer, CameraView view, const BoundingBox& box);

}  // namespace iastudio::ui
