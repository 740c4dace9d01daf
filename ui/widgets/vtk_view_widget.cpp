#include "vtk_view_widget.h"

#include <QTimer>
#include <QToolTip>
#include <exception>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderer.h>

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>

#include "framebuffer_blit.h"
#include "model_scene.h"
#include "shader_warm_up.h"
#include "sweep_overlay.h"

namespace iastudio::ui {

struct VtkViewWidget::Vtk {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkNew<vtkCallbackCommand> makeCurrent, isCurrent, supportsGl, isDirect, renderRequest;
  vtkNew<vtkCallbackCommand> interactionStart, interactionEnd;
};

namespace {
double ratio(const QWidget* w) { return w->devicePixelRatioF(); }
// A timer, not a zero-delay one: Qt posts those as events, served before any timer, so the parts
// of a first frame would run back to back with no turn of the event loop between them.
constexpr int kRevealDelayMs = 1;
}  // namespace

VtkViewWidget::VtkViewWidget(QWidget* parent)
    : QOpenGLWidget(parent), vtk_(std::make_unique<Vtk>()) {
  // Tracking for the hover tooltip; the pick waits for the pointer to rest.
  setMouseTracking(true);
  hoverTimer_ = new QTimer(this);
  hoverTimer_->setSingleShot(true);
  hoverTimer_->setInterval(300);
  connect(hoverTimer_, &QTimer::timeout, this, &VtkViewWidget::showHover);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 150);
  Vtk& v = *vtk_;
  v.window->AddRenderer(v.renderer);
  v.window->SetReadyForRendering(false);
  v.window->SetMultiSamples(0);

  // VTK asks for its context through events; answer with Qt's context, not
  // QOpenGLWidget::makeCurrent() (that rebinds Qt's FBO behind VTK's framebuffer cache).
  v.makeCurrent->SetClientData(this);
  v.makeCurrent->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* widget = static_cast<VtkViewWidget*>(self);
    if (QOpenGLContext* c = widget->context()) c->makeCurrent(c->surface());
  });
  v.window->AddObserver(vtkCommand::WindowMakeCurrentEvent, v.makeCurrent);
  v.isCurrent->SetClientData(this);
  v.isCurrent->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
    auto* widget = static_cast<VtkViewWidget*>(self);
    *static_cast<bool*>(data) =
        widget->context() && QOpenGLContext::currentContext() == widget->context();
  });
  v.window->AddObserver(vtkCommand::WindowIsCurrentEvent, v.isCurrent);
  v.supportsGl->SetCallback(
      [](vtkObject*, unsigned long, void*, void* data) { *static_cast<int*>(data) = 1; });
  v.window->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, v.supportsGl);
  v.window->AddObserver(vtkCommand::WindowIsDirectEvent, v.supportsGl);

  // The interactor never renders by itself: its render requests become Qt repaints.
  v.interactor->SetRenderWindow(v.window);
  v.interactor->EnableRenderOff();
  v.interactor->SetInteractorStyle(v.style);
  v.renderRequest->SetClientData(this);
  v.renderRequest->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<VtkViewWidget*>(self)->update();
  });
  v.interactor->AddObserver(vtkCommand::RenderEvent, v.renderRequest);
  // A drag draws a lighter scene on large models (ModelScene::setInteracting), the full one on
  // release.
  v.interactionStart->SetClientData(this);
  v.interactionStart->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* widget = static_cast<VtkViewWidget*>(self);
    if (widget->scene_) widget->scene_->setInteracting(true);
  });
  v.interactionEnd->SetClientData(this);
  v.interactionEnd->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* widget = static_cast<VtkViewWidget*>(self);
    if (widget->scene_) widget->scene_->setInteracting(false);
    widget->update();
  });
  v.style->AddObserver(vtkCommand::StartInteractionEvent, v.interactionStart);
  v.style->AddObserver(vtkCommand::EndInteractionEvent, v.interactionEnd);
}

VtkViewWidget::~VtkViewWidget() {
  disconnect(contextHook_);
  makeCurrent();
  releaseGraphics();
  doneCurrent();
}

void VtkViewWidget::releaseGraphics() {
  if (initialized_) vtk_->window->ReleaseGraphicsResources(vtk_->window);
  initialized_ = false;
  warmedUp_ = false;
}

void VtkViewWidget::initializeGL() {
  Vtk& v = *vtk_;
  contextHook_ = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    releaseGraphics();
    doneCurrent();
  });
  v.window->SetOwnContext(false);
  v.window->SetFrameBlitModeToNoBlit();
  v.window->SetReadyForRendering(true);
  v.window->SetSize(static_cast<int>(width() * ratio(this)),
                    static_cast<int>(height() * ratio(this)));
  v.window->OpenGLInitContext();
  v.window->SetMapped(1);
  v.window->SetIsCurrent(true);
  v.interactor->Initialize();
  initialized_ = true;
}

void VtkViewWidget::resizeGL(int w, int h) {
  const int pw = static_cast<int>(w * ratio(this)), ph = static_cast<int>(h * ratio(this));
  vtk_->window->SetSize(pw, ph);
  vtk_->interactor->UpdateSize(pw, ph);
  if (fitted_ && box_) applyCameraView(vtk_->renderer, *fitted_, *box_);
}

void VtkViewWidget::paintGL() {
  // The window's first frame compiles the shader programs of a whole scene (shader_warm_up.h):
  // at launch, not while the first model opens.
  if (!warmedUp_) {
    warmedUp_ = true;
    try {
      const ShaderWarmUp warmUp(vtk_->renderer);
      renderIntoFramebuffer(vtk_->window, defaultFramebufferObject());
    } catch (const std::exception&) {
      // Only a head start: without it the first model's frame compiles them.
    }
  }
  renderIntoFramebuffer(vtk_->window, defaultFramebufferObject());
  revealMore();
}

void VtkViewWidget::setModel(std::shared_ptr<const Model> model) {
  Vtk& v = *vtk_;
  v.renderer->RemoveAllViewProps();
  box_ = model->boundingBox();
  scene_ = std::make_unique<ModelScene>(std::move(model));
  // Whatever waited for the last model's parts is over: its timers find another scene.
  revealPending_ = false;
  overlayPending_ = false;
  pendingOverlay_.reset();
  scene_->addTo(v.renderer);
  scene_->setPickFilter(pickFilter_);
  for (SceneLayer layer : hiddenLayers_) scene_->setLayerVisible(layer, false);
  scene_->setSurfaceDisplay(surfaceDisplay_);
  fitted_ = CameraView::Iso;
  applyCameraView(v.renderer, CameraView::Iso, *box_);
  // A large model's first frame in parts, each on a turn of its own (ModelScene::Reveal); the
  // first part waits for the event loop to come round once after the opening's work.
  const bool large = drawnInParts();
  scene_->setReveal(large ? ModelScene::Reveal::Curves : ModelScene::Reveal::Whole);
  if (!large) {
    update();
    return;
  }
  revealPending_ = true;
  QTimer::singleShot(kRevealDelayMs, this, [this, scene = scene_.get()] {
    if (scene_.get() != scene) return;
    revealPending_ = false;
    update();
  });
}

void VtkViewWidget::requestFrame() {
  if (!revealPending_) update();
}

void VtkViewWidget::revealMore() {
  if (!scene_ || scene_->reveal() == ModelScene::Reveal::Whole || revealScheduled_) return;
  revealScheduled_ = true;
  QTimer::singleShot(kRevealDelayMs, this, [this, scene = scene_.get()] {
    revealScheduled_ = false;
    if (scene_.get() != scene) return;
    scene->setReveal(static_cast<ModelScene::Reveal>(static_cast<int>(scene->reveal()) + 1));
    if (scene->reveal() >= ModelScene::Reveal::Surfaces) applyPendingOverlay();
    update();
  });
}

void VtkViewWidget::clearModel() {
  vtk_->renderer->RemoveAllViewProps();
  scene_.reset();
  box_.reset();
  revealPending_ = false;
  overlayPending_ = false;
  pendingOverlay_.reset();
  update();
}

void VtkViewWidget::setHighlight(std::optional<PickedEntity> entity) {
  if (!scene_) return;
  scene_->setHighlight(entity);
  requestFrame();
}

void VtkViewWidget::setSurfaceOverlay(const SurfaceOverlay* overlay) {
  if (!scene_) return;
  scene_->setSurfaceOverlay(overlay);
  requestFrame();
}

void VtkViewWidget::setSweepOverlay(const SweepOverlay* overlay) {
  if (!scene_) return;
  // On a large model sweeps are drawn in parts, as a first frame is: while the first frame is
  // drawn they wait for the surfaces' part (their colours and markers were 17 ms of the
  // opening's turn on plate-holes-1000); new sweeps later (a scheme or row edit) are made on a
  // turn of their own and shown from the surfaces' part on (made and drawn whole with the
  // edit, 139 ms).
  if (scene_->reveal() < ModelScene::Reveal::Surfaces || drawnInParts()) {
    pendingOverlay_ = overlay ? std::make_unique<SweepOverlay>(*overlay) : nullptr;
    overlayPending_ = true;
    if (scene_->reveal() >= ModelScene::Reveal::Surfaces)
      QTimer::singleShot(kRevealDelayMs, this, [this, scene = scene_.get()] {
        if (scene_.get() != scene || !overlayPending_) return;
        scene->setReveal(ModelScene::Reveal::Surfaces);
        applyPendingOverlay();
        update();
      });
    return;
  }
  scene_->setSweepOverlay(overlay);
  requestFrame();
}

void VtkViewWidget::applyPendingOverlay() {
  if (!overlayPending_ || !scene_) return;
  overlayPending_ = false;
  scene_->setSweepOverlay(pendingOverlay_.get());
  pendingOverlay_.reset();
}

bool VtkViewWidget::drawnInParts() const {
  return scene_ && scene_->model()->curves().size() > ModelScene::kLightCurves;
}

void VtkViewWidget::setIntervals(const std::vector<long>* intervals, bool stale) {
  if (!scene_) return;
  scene_->setIntervals(intervals, stale);
  requestFrame();
}

void VtkViewWidget::setEmphasizedCurves(const std::vector<Id>& curves) {
  if (!scene_) return;
  scene_->setEmphasizedCurves(curves);
  requestFrame();
}

void VtkViewWidget::setCurveRatios(const std::vector<double>* ratios) {
  if (!scene_) return;
  scene_->setCurveRatios(ratios);
  requestFrame();
}

void VtkViewWidget::setHiddenVolumes(const std::set<Id>& volumes) {
  if (!scene_) return;
  scene_->setHiddenVolumes(volumes);
  requestFrame();
}

void VtkViewWidget::setSurfaceDisplay(SurfaceDisplay display) {
  surfaceDisplay_ = display;
  if (!scene_) return;
  scene_->setSurfaceDisplay(display);
  requestFrame();
}

CameraState VtkViewWidget::cameraState() const { return cameraStateOf(vtk_->renderer); }

void VtkViewWidget::setCameraState(const CameraState& state) {
  applyCameraState(vtk_->renderer, state);
  fitted_.reset();  // no longer one of the standard views: a resize must not refit it
  requestFrame();
}

void VtkViewWidget::setCameraView(CameraView view) {
  if (!box_) return;
  fitted_ = view;
  applyCameraView(vtk_->renderer, view, *box_);
  requestFrame();
}

std::optional<PickedEntity> VtkViewWidget::pickAt(QPoint p) const {
  if (!scene_) return std::nullopt;
  const double r = ratio(this);
  return scene_->pick(vtk_->renderer, p.x() * r, (height() - p.y()) * r);
}

QPoint VtkViewWidget::projectToWidget(Vec3 point) const {
  vtkNew<vtkCoordinate> coordinate;
  coordinate->SetCoordinateSystemToWorld();
  coordinate->SetValue(point.x, point.y, point.z);
  const double* display = coordinate->GetComputedDoubleDisplayValue(vtk_->renderer);
  const double r = ratio(this);
  return {static_cast<int>(std::lround(display[0] / r)),
          static_cast<int>(std::lround(height() - display[1] / r))};
}

void VtkViewWidget::forwardMouse(QMouseEvent* event, unsigned long vtkEvent) {
  const double r = ratio(this);
  const QPointF p = event->position();
  vtk_->interactor->SetEventInformationFlipY(static_cast<int>(p.x() * r),
                                             static_cast<int>(p.y() * r),
                                             (event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                             (event->modifiers() & Qt::ShiftModifier) ? 1 : 0);
  vtk_->interactor->InvokeEvent(vtkEvent, event);
}

void VtkViewWidget::mousePressEvent(QMouseEvent* event) {
  pressPosition_ = event->position().toPoint();
  fitted_.reset();  // the user takes the camera
  switch (event->button()) {
    case Qt::LeftButton:
      forwardMouse(event, vtkCommand::LeftButtonPressEvent);
      break;
    case Qt::MiddleButton:
      forwardMouse(event, vtkCommand::MiddleButtonPressEvent);
      break;
    case Qt::RightButton:
      forwardMouse(event, vtkCommand::RightButtonPressEvent);
      break;
    default:
      break;
  }
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton:
      forwardMouse(event, vtkCommand::LeftButtonReleaseEvent);
      break;
    case Qt::MiddleButton:
      forwardMouse(event, vtkCommand::MiddleButtonReleaseEvent);
      break;
    case Qt::RightButton:
      forwardMouse(event, vtkCommand::RightButtonReleaseEvent);
      break;
    default:
      break;
  }
  // A click, not a drag: select what is under the cursor.
  if (event->button() == Qt::LeftButton &&
      (event->position().toPoint() - pressPosition_).manhattanLength() <= 3)
    emit entityClicked(pickAt(event->position().toPoint()), event->modifiers());
}

void VtkViewWidget::mouseMoveEvent(QMouseEvent* event) {
  forwardMouse(event, vtkCommand::MouseMoveEvent);
  // Hover: the entity under a resting pointer, named in a tooltip; never while dragging.
  hoverText_.clear();
  QToolTip::hideText();
  if (event->buttons() == Qt::NoButton && scene_) {
    hoverAt_ = event->position().toPoint();
    hoverTimer_->start();
  } else {
    hoverTimer_->stop();
  }
}

void VtkViewWidget::showHover() {
  const std::optional<PickedEntity> entity = pickAt(hoverAt_);
  hoverText_ = entity ? QString::fromStdString(displayName(entity->kind, entity->id)) : QString();
  if (!hoverText_.isEmpty()) QToolTip::showText(mapToGlobal(hoverAt_), hoverText_, this);
}

void VtkViewWidget::setLayerVisible(SceneLayer layer, bool on) {
  if (on)
    hiddenLayers_.erase(layer);
  else
    hiddenLayers_.insert(layer);
  if (scene_) scene_->setLayerVisible(layer, on);
  requestFrame();
}

void VtkViewWidget::setPickFilter(PickFilter filter) {
  pickFilter_ = filter;
  if (scene_) scene_->setPickFilter(filter);
}

void VtkViewWidget::wheelEvent(QWheelEvent* event) {
  fitted_.reset();
  const double r = ratio(this);
  const QPointF p = event->position();
  vtk_->interactor->SetEventInformationFlipY(static_cast<int>(p.x() * r),
                                             static_cast<int>(p.y() * r));
  vtk_->interactor->InvokeEvent(event->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent
                                                            : vtkCommand::MouseWheelBackwardEvent,
                                event);
}

}  // namespace iastudio::ui
