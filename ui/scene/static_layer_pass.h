#pragma once
// The renderer's pass that keeps what did not change since the last frame as a picture. A goal
// edit changes the node marks and the counts only, yet a frame drew every surface and curve
// again: on plate-holes-3000 three quarters of an edit's frame on software GL. This pass draws
// the opaque geometry of the still props (the surfaces, curves, markers) into a framebuffer of
// its own, colour and depth, and only again when something of theirs changed: the camera, the
// lights, the window's size, the background, a prop added or removed, an actor's, its mapper's
// or its input's modification time. Each frame copies that picture in and draws the live props
// over it (those the scene names: node marks; besides, every translucent prop and every 2D
// one), then every prop's overlay, in the order VTK's own passes draw: opaque, translucent,
// volumes, overlay. Where the copy cannot be made (a multisampled window, a stereo one, a
// hardware pick, a GL error on the copy) every prop is drawn the ordinary way.

#include <vtkRenderPass.h>
#include <vtkSmartPointer.h>

#include <set>
#include <utility>
#include <vector>

class vtkCameraPass;
class vtkLightsPass;
class vtkOpaquePass;
class vtkOpenGLFramebufferObject;
class vtkProp;
class vtkSequencePass;
class vtkTranslucentPass;
class vtkVolumetricPass;

namespace iastudio::ui {

class StaticLayerPass : public vtkRenderPass {
 public:
  static StaticLayerPass* New();
  vtkTypeMacro(StaticLayerPass, vtkRenderPass);

  void Render(const vtkRenderState* state) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  /// Props drawn every frame although they are opaque 3D actors (they change often). Only
  /// compared, never dereferenced: a prop gone from the renderer may stay in the set.
  void setLiveProps(std::set<const vtkProp*> props) { live_ = std::move(props); }
  /// Off: every frame is drawn the ordinary way (for comparing the two).
  void setEnabled(bool on) { enabled_ = on; }

  /// Frames drawn from the kept picture and frames that drew it again, for tests.
  [[nodiscard]] size_t framesFromPicture() const { return fromPicture_; }
  [[nodiscard]] size_t framesRedrawn() const { return redrawn_; }
  /// False once the copy failed on this window: every frame is then drawn the ordinary way.
  [[nodiscard]] bool pictureUsable() const { return !broken_; }

 protected:
  StaticLayerPass();
  ~StaticLayerPass() override;

 private:
  /// What the kept picture was drawn from: anything that differs means drawing it again.
  struct Signature {
    std::vector<std::pair<const vtkProp*, vtkMTimeType>> props;
    std::vector<double> view;  // camera and lights times, size, origin, background
    bool operator==(const Signature& o) const { return props == o.props && view == o.view; }
  };

  void renderOrdinary(const vtkRenderState* state);

  vtkSmartPointer<vtkCameraPass> ordinary_, pictureCamera_;
  vtkSmartPointer<vtkSequencePass> ordinarySteps_, pictureSteps_, liveSteps_;
  vtkSmartPointer<vtkLightsPass> lights_;
  vtkSmartPointer<vtkOpaquePass> opaque_;
  vtkSmartPointer<vtkTranslucentPass> translucent_;
  vtkSmartPointer<vtkVolumetricPass> volumes_;
  vtkSmartPointer<vtkRenderPass> overlay_;         // VTK's overlay step, depth test off
  vtkOpenGLFramebufferObject* picture_ = nullptr;  // owned; freed with the GL resources
  Signature drawn_;
  bool pictureValid_ = false;
  bool broken_ = false;
  bool enabled_ = true;
  std::set<const vtkProp*> live_;
  size_t fromPicture_ = 0, redrawn_ = 0;
};

}  // namespace iastudio::ui
