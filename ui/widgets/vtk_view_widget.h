#pragma once
// A VTK render window hosted in our own QOpenGLWidget (never VTK's Qt5-built widget module):
// mouse rotate/zoom/pan through VTK's trackball style, and clicks reported as picks.

#include <QOpenGLWidget>
#include <QPoint>
#include <memory>
#include <optional>
#include <set>

#include "camera_view.h"
#include "iastudio/topology.h"
#include "picked_entity.h"
#include "scene_style.h"

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;

class QTimer;

namespace iastudio::ui {

class ModelScene;  // VTK behind it: only vtk_view_widget.cpp sees its definition
struct SurfaceOverlay;
struct SweepOverlay;

class VtkViewWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkViewWidget(QWidget* parent = nullptr);
  ~VtkViewWidget() override;

  /// Shows a model (replacing the previous one) and fits it in the iso view.
  void setModel(std::shared_ptr<const Model> model);
  /// Removes the model from the view.
  void clearModel();
  /// Highlights a surface or curve; nullopt clears.
  void setHighlight(std::optional<PickedEntity> entity);
  void setCameraView(CameraView view);
  [[nodiscard]] CameraState cameraState() const;
  /// Puts the camera where `state` says (a reopened project's view); a resize keeps it.
  void setCameraState(const CameraState& state);
  /// Draws (or with nullptr removes) a surface's vertex types and curve-use labels.
  void setSurfaceOverlay(const SurfaceOverlay* overlay);
  /// Draws (or with nullptr removes) the swept volumes' linking sets, super-vertices and paths.
  void setSweepOverlay(const SweepOverlay* overlay);
  /// Each curve's intervals as node marks and counts (nullptr removes them).
  void setIntervals(const std::vector<long>* intervals, bool stale = false);
  /// Curves drawn thick (a selected constraint row's).
  void setEmphasizedCurves(const std::vector<Id>& curves);
  /// Curves coloured by their ratio f (ModelScene::setCurveRatios); nullptr: plain colours.
  void setCurveRatios(const std::vector<double>* ratios);
  /// Volumes not drawn (to look inside an assembly); empty shows all.
  void setHiddenVolumes(const std::set<Id>& volumes);
  /// Shaded, transparent or no surfaces; kept for the next model too.
  void setSurfaceDisplay(SurfaceDisplay display);
  /// The entity under a widget position (Qt's convention: origin top left, logical pixels).
  [[nodiscard]] std::optional<PickedEntity> pickAt(QPoint position) const;
  /// Which kinds a click or hover picks (kept across models).
  void setPickFilter(PickFilter filter);
  /// An overlay layer shown or not (kept across models).
  void setLayerVisible(SceneLayer layer, bool on);
  [[nodiscard]] PickFilter pickFilter() const { return pickFilter_; }
  /// What the pointer rests on ("curve 12"), shown as a tooltip after a short rest; empty when
  /// nothing.
  [[nodiscard]] const QString& hoverText() const { return hoverText_; }
  /// Widget position (logical pixels) where a model point is drawn; for tests and tooltips.
  [[nodiscard]] QPoint projectToWidget(Vec3 point) const;
  [[nodiscard]] const ModelScene* scene() const { return scene_.get(); }

 signals:
  /// The user clicked (pressed and released without dragging): on an entity or on nothing.
  void entityClicked(std::optional<iastudio::ui::PickedEntity> entity,
                     Qt::KeyboardModifiers modifiers);

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void forwardMouse(QMouseEvent* event, unsigned long vtkEvent);
  void showHover();
  void releaseGraphics();
  /// update(), unless a large model's first frame is waiting for its turn (setModel).
  void requestFrame();
  /// After a frame of a model drawn in parts: the next part on the next turn of the event loop.
  void revealMore();
  /// The sweeps that waited for the surfaces' part, given to the scene now (if any waited).
  void applyPendingOverlay();
  /// Whether this model's first frame and new sweeps are drawn in parts (large models).
  [[nodiscard]] bool drawnInParts() const;

  struct Vtk;
  std::unique_ptr<Vtk> vtk_;
  std::unique_ptr<ModelScene> scene_;
  SurfaceDisplay surfaceDisplay_ = SurfaceDisplay::Shaded;
  std::optional<BoundingBox> box_;
  /// The named view last applied, until the user moves the camera: a resize fits it again, so the
  /// framing does not depend on the widget's size when the model was opened.
  std::optional<CameraView> fitted_;
  QPoint pressPosition_;
  PickFilter pickFilter_ = PickFilter::CurvesAndSurfaces;
  std::set<SceneLayer> hiddenLayers_;
  QTimer* hoverTimer_ = nullptr;  // a pick once the pointer rests, not on every move
  QPoint hoverAt_;
  QString hoverText_;
  bool initialized_ = false;
  bool warmedUp_ = false;         // the shader programs compiled in this GL context (paintGL)
  bool revealPending_ = false;    // a new large model's first frame not yet due (setModel)
  bool revealScheduled_ = false;  // its next part is (revealMore)
  /// The sweeps set while the surfaces' part is not yet drawn, applied with it.
  bool overlayPending_ = false;
  std::unique_ptr<SweepOverlay> pendingOverlay_;
  QMetaObject::Connection contextHook_;
};

}  // namespace iastudio::ui
