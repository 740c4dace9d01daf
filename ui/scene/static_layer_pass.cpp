#include "static_layer_pass.h"

#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkCamera.h>
#include <vtkCameraPass.h>
#include <vtkDataObject.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkLightsPass.h>
#include <vtkMapper.h>
#include <vtkObjectFactory.h>
#include <vtkOpaquePass.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkOverlayPass.h>
#include <vtkRenderPassCollection.h>
#include <vtkRenderState.h>
#include <vtkRenderer.h>
#include <vtkSequencePass.h>
#include <vtkTranslucentPass.h>
#include <vtkVolumetricPass.h>
#include <vtk_glew.h>

#include <algorithm>
#include <initializer_list>

namespace iastudio::ui {

vtkStandardNewMacro(StaticLayerPass);

namespace {

vtkSmartPointer<vtkSequencePass> sequence(std::initializer_list<vtkRenderPass*> passes) {
  auto s = vtkSmartPointer<vtkSequencePass>::New();
  vtkNew<vtkRenderPassCollection> c;
  for (vtkRenderPass* p : passes) c->AddItem(p);
  s->SetPasses(c);
  return s;
}

/// VTK's overlay step with the depth test off, as the renderer draws overlays without a pass:
/// with it on, a 2D actor's later cells and texts failed against its first (a legend drawn as
/// a blank panel).
class FlatOverlayPass : public vtkRenderPass {
 public:
  static FlatOverlayPass* New();
  vtkTypeMacro(FlatOverlayPass, vtkRenderPass);
  void Render(const vtkRenderState* s) override {
    vtkOpenGLState* gl =
        static_cast<vtkOpenGLRenderWindow*>(s->GetRenderer()->GetRenderWindow())->GetState();
    vtkOpenGLState::ScopedglEnableDisable keepDepthTest(gl, GL_DEPTH_TEST);
    gl->vtkglDisable(GL_DEPTH_TEST);
    overlay_->Render(s);
    NumberOfRenderedProps = overlay_->GetNumberOfRenderedProps();
  }
  void ReleaseGraphicsResources(vtkWindow* w) override { overlay_->ReleaseGraphicsResources(w); }

 private:
  FlatOverlayPass() = default;
  ~FlatOverlayPass() override = default;
  vtkNew<vtkOverlayPass> overlay_;
};
vtkStandardNewMacro(FlatOverlayPass);

vtkSmartPointer<vtkCameraPass> camera(vtkRenderPass* delegate) {
  auto c = vtkSmartPointer<vtkCameraPass>::New();
  c->SetDelegatePass(delegate);
  return c;
}

}  // namespace

StaticLayerPass::StaticLayerPass()
    : lights_(vtkSmartPointer<vtkLightsPass>::New()),
      opaque_(vtkSmartPointer<vtkOpaquePass>::New()),
      translucent_(vtkSmartPointer<vtkTranslucentPass>::New()),
      volumes_(vtkSmartPointer<vtkVolumetricPass>::New()),
      overlay_(vtkSmartPointer<FlatOverlayPass>::New()) {
  // The steps of VTK's vtkRenderStepsPass, the order its renderer draws in without a pass.
  ordinarySteps_ = sequence({lights_, opaque_, translucent_, volumes_, overlay_});
  ordinary_ = camera(ordinarySteps_);
  pictureSteps_ = sequence({opaque_});
  pictureCamera_ = camera(pictureSteps_);
  liveSteps_ = sequence({opaque_, translucent_, volumes_});
}

StaticLayerPass::~StaticLayerPass() {
  if (picture_) picture_->Delete();
}

void StaticLayerPass::ReleaseGraphicsResources(vtkWindow* window) {
  ordinary_->ReleaseGraphicsResources(window);
  if (picture_) {
    picture_->ReleaseGraphicsResources(window);
    picture_->Delete();
    picture_ = nullptr;
  }
  pictureValid_ = false;
}

void StaticLayerPass::renderOrdinary(const vtkRenderState* s) {
  ordinary_->Render(s);
  NumberOfRenderedProps = ordinary_->GetNumberOfRenderedProps();
}

void StaticLayerPass::Render(const vtkRenderState* s) {
  NumberOfRenderedProps = 0;
  vtkRenderer* ren = s->GetRenderer();
  auto* win = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  // A pick draws ids, not colours; a nested pass, a multisampled or stereo window has no
  // single-sampled target to copy into; without erasing, the last frame is meant to stay.
  vtkOpenGLFramebufferObject* target = win ? win->GetRenderFramebuffer() : nullptr;
  if (!win || !target || broken_ || !enabled_ || ren->GetSelector() || s->GetFrameBuffer() ||
      win->GetStereoRender() || target->GetMultiSamples() > 0 || !win->GetErase() ||
      !ren->GetErase()) {
    renderOrdinary(s);
    return;
  }
  int w = 0, h = 0, x = 0, y = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  if (w <= 0 || h <= 0) {  // a window with no area yet: nothing to keep
    renderOrdinary(s);
    return;
  }
  lights_->Render(s);

  // Still props: opaque 3D actors the scene does not name live. A mapper's input is brought up
  // to date first (as drawing it would) so that its modification time is the data's.
  std::vector<vtkProp*> still, live;
  Signature now;
  for (int i = 0; i < s->GetPropArrayCount(); ++i) {
    vtkProp* p = s->GetPropArray()[i];
    auto* actor = vtkActor::SafeDownCast(p);
    vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
    if (mapper && !live_.count(p)) {
      if (vtkAlgorithm* input = mapper->GetInputAlgorithm()) input->Update();
      if (actor->HasOpaqueGeometry() && !actor->HasTranslucentPolygonalGeometry()) {
        vtkMTimeType t = std::max(actor->GetMTime(), mapper->GetMTime());
        if (vtkDataObject* data = mapper->GetInputDataObject(0, 0))
          t = std::max(t, data->GetMTime());
        now.props.emplace_back(p, t);
        still.push_back(p);
        continue;
      }
    }
    live.push_back(p);
  }
  double lightTime = 0;
  vtkLightCollection* lights = ren->GetLights();
  lights->InitTraversal();
  while (vtkLight* l = lights->GetNextItem())
    lightTime = std::max(lightTime, static_cast<double>(l->GetMTime()));
  const double* bg = ren->GetBackground();
  const double* bg2 = ren->GetBackground2();
  now.view = {static_cast<double>(ren->GetActiveCamera()->GetMTime()),
              lightTime,
              static_cast<double>(w),
              static_cast<double>(h),
              static_cast<double>(x),
              static_cast<double>(y),
              bg[0],
              bg[1],
              bg[2],
              bg2[0],
              bg2[1],
              bg2[2],
              static_cast<double>(ren->GetGradientBackground()),
              static_cast<double>(ren->GetTexturedBackground()),
              static_cast<double>(ren->GetBackgroundAlpha())};

  vtkOpenGLState* gl = win->GetState();
  if (!picture_) {
    picture_ = vtkOpenGLFramebufferObject::New();
    picture_->SetContext(win);
  }
  if (!pictureValid_ || !(now == drawn_)) {
    gl->PushFramebufferBindings();
    // The same attachments as the window's own target, so that depth can be copied across.
    const bool made = picture_->GetFBOIndex()
                          ? (picture_->Resize(w, h), true)
                          : picture_->PopulateFramebuffer(w, h, true, 1, VTK_UNSIGNED_CHAR, true,
                                                          32, 0, win->GetStencilCapable() != 0);
    if (!made) {
      gl->PopFramebufferBindings();
      broken_ = true;
      renderOrdinary(s);
      return;
    }
    picture_->Bind();
    picture_->ActivateDrawBuffer(0);
    vtkRenderState ps(ren);
    ps.SetPropArrayAndCount(still.data(), static_cast<int>(still.size()));
    ps.SetFrameBuffer(picture_);
    pictureCamera_->Render(&ps);
    NumberOfRenderedProps += pictureCamera_->GetNumberOfRenderedProps();
    gl->PopFramebufferBindings();
    drawn_ = std::move(now);
    pictureValid_ = true;
    ++redrawn_;
  } else {
    ++fromPicture_;
  }

  vtkOpenGLState::ScopedglViewport keepViewport(gl);
  vtkOpenGLState::ScopedglScissor keepScissor(gl);
  vtkOpenGLState::ScopedglEnableDisable keepScissorTest(gl, GL_SCISSOR_TEST);
  gl->vtkglViewport(x, y, w, h);
  gl->vtkglEnable(GL_SCISSOR_TEST);
  gl->vtkglScissor(x, y, w, h);
  gl->vtkglDepthMask(GL_TRUE);
  gl->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  // Errors left by others are not the copy's (a bounded loop: without a context some drivers
  // report an error on every call).
  for (int i = 0; i < 32 && glGetError() != GL_NO_ERROR; ++i) {
  }
  gl->PushReadFramebufferBinding();
  picture_->Bind(GL_READ_FRAMEBUFFER);
  picture_->ActivateReadBuffer(0);
  gl->vtkglBlitFramebuffer(0, 0, w, h, x, y, x + w, y + h,
                           GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  const bool copied = glGetError() == GL_NO_ERROR;
  gl->PopReadFramebufferBinding();
  if (!copied) {
    // Depth formats that do not match (a window VTK did not set up): never again here.
    broken_ = true;
    renderOrdinary(s);
    return;
  }

  vtkRenderState ls(ren);
  ls.SetPropArrayAndCount(live.data(), static_cast<int>(live.size()));
  liveSteps_->Render(&ls);
  NumberOfRenderedProps += liveSteps_->GetNumberOfRenderedProps();
  overlay_->Render(s);
  NumberOfRenderedProps += overlay_->GetNumberOfRenderedProps();
}

}  // namespace iastudio::ui
