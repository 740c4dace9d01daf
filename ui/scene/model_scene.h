#pragma once
// The VTK scene of a model: shaded surfaces, curves as lines, vertices as points, each cell
// tagged with its entity id so that picks map back to the model. The scene only draws what the
// engine computed; it never derives topology itself.

#include <vtkSmartPointer.h>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "iastudio/topology.h"
#include "label_layer.h"
#include "picked_entity.h"
#include "scene_style.h"
#include "surface_overlay.h"
#include "sweep_overlay.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkCellPicker;
class vtkProp;

namespace iastudio::ui {

class StaticLayerPass;

class ModelScene {
 public:
  /// Models of up to this many curves show each curve's interval count beside it.
  static constexpr size_t kLabelledCurves = 4000;
  /// The scene shares the (immutable) model: it stays valid while the scene lives, whatever
  /// the session does with its own.
  explicit ModelScene(std::shared_ptr<const Model> model, SceneStyle style = {});
  ~ModelScene();
  ModelScene(const ModelScene&) = delete;
  ModelScene& operator=(const ModelScene&) = delete;

  /// Adds every actor of the scene to the renderer (and sets its background and its pass: the
  /// still props are kept as a picture between frames, static_layer_pass.h).
  void addTo(vtkRenderer* renderer);
  /// The renderer's pass given by addTo (frames drawn from its picture, for tests and benches).
  [[nodiscard]] StaticLayerPass* pass() const;
  /// Highlights one surface or curve (nullopt clears the highlight).
  void setHighlight(std::optional<PickedEntity> entity);
  [[nodiscard]] std::optional<PickedEntity> highlight() const { return highlight_; }
  /// Draws a surface's vertex types and curve-use labels (nullptr removes them). Takes effect in
  /// the renderer given to addTo.
  void setSurfaceOverlay(const SurfaceOverlay* overlay);
  /// Number of overlay props now in the scene (glyphs, arrows; the letters and i-j labels are in
  /// labels()), for tests.
  [[nodiscard]] size_t overlayPropCount() const { return overlayProps_.size(); }
  /// Draws the swept volumes: surface colours, super- and sub-vertices, path tubes, legend
  /// (nullptr removes it and restores the plain colours).
  void setSweepOverlay(const SweepOverlay* overlay);
  [[nodiscard]] size_t sweepPropCount() const { return sweepProps_.size(); }
  /// Draws each curve's assigned intervals: node marks along it and (for models of up to
  /// kLabelledCurves curves) the count beside it (count_labels.h). nullptr removes them.
  /// intervals[c - 1] is curve c's. `stale` draws them grey: intervals that do not answer the
  /// current settings (the last good ones kept while the model is infeasible, or while a slow solve
  /// runs).
  void setIntervals(const std::vector<long>* intervals, bool stale = false);
  [[nodiscard]] size_t intervalPropCount() const { return intervalProps_.size(); }
  /// Curves with an interval count to show (which of them are drawn depends on the view).
  [[nodiscard]] size_t intervalLabelCount() const { return intervalLabels_; }
  [[nodiscard]] bool intervalsStale() const { return intervalsStale_ && !intervalProps_.empty(); }
  /// Volumes not drawn (their surfaces, and curves on no shown volume); empty shows all. For
  /// looking inside an assembly (a stud in its plates).
  void setHiddenVolumes(const std::set<Id>& volumes);
  [[nodiscard]] const std::set<Id>& hiddenVolumes() const { return hidden_; }
  /// The model drawn.
  [[nodiscard]] const Model* model() const { return model_.get(); }
  /// Colours each curve by its ratio f (ratios[c - 1], scene_style.h's ratioColor) with a colour
  /// bar; nullptr (or a size that is not one per curve) restores the plain colours.
  void setCurveRatios(const std::vector<double>* ratios);
  [[nodiscard]] bool coloredByRatio() const { return !curveRatios_.empty(); }
  /// Shaded, transparent or no surfaces (curves, vertices and overlays stay). Surfaces are not
  /// picked in wireframe: what is seen is what a click finds.
  void setSurfaceDisplay(SurfaceDisplay display);
  [[nodiscard]] SurfaceDisplay surfaceDisplay() const { return surfaceDisplay_; }
  /// While the camera moves: on a large model (more than kLightCurves curves) the markers,
  /// ties, node marks and labels are left out of the frame, so a drag stays fluid on software
  /// GL; surfaces, curves, paths and the legend stay. Overlays drawn meanwhile follow the same
  /// rule; off draws everything again.
  void setInteracting(bool on);
  [[nodiscard]] bool interacting() const { return interacting_; }
  static constexpr size_t kLightCurves = 2000;
  /// How much of the scene a frame draws while a large model's first frames are drawn in parts,
  /// each on its own turn of the GUI's event loop (VtkViewWidget): a whole first frame of
  /// plate-holes-1000 was 127 ms of buffers built on the GUI thread at once.
  enum class Reveal {
    Curves,    ///< curves and vertices
    Surfaces,  ///< and the surfaces
    Markers,   ///< and the sweeps' markers, ties and legend
    Paths,     ///< and their paths
    Whole,     ///< and the node marks and texts
  };
  void setReveal(Reveal reveal);
  [[nodiscard]] Reveal reveal() const { return reveal_; }
  /// Overlay layers the user can switch off (View > Show): the choice holds for overlays drawn
  /// later in this scene as well.
  void setLayerVisible(SceneLayer layer, bool on);
  [[nodiscard]] bool layerVisible(SceneLayer layer) const { return !hiddenLayers_.count(layer); }
  /// Curves drawn thick besides the highlighted entity (a selected constraint row's curves).
  void setEmphasizedCurves(const std::vector<Id>& curves);
  [[nodiscard]] const std::vector<Id>& emphasizedCurves() const { return emphasized_; }
  /// The curve or surface under display position (x, y) (VTK's pixel convention: origin bottom
  /// left); curves win over the surface behind them.
  [[nodiscard]] std::optional<PickedEntity> pick(vtkRenderer* renderer, double x, double y) const;
  /// Which kinds pick() may return.
  void setPickFilter(PickFilter filter) { pickFilter_ = filter; }
  [[nodiscard]] PickFilter pickFilter() const { return pickFilter_; }

  /// Every text of the scene (names, letters, counts), placed together each frame.
  [[nodiscard]] const LabelLayer& labels() const { return *labels_; }

  [[nodiscard]] vtkActor* surfaceActor() const;
  [[nodiscard]] vtkActor* curveActor() const;

 private:
  void recolor();
  void addColorArrays();
  /// Each overlay prop shown when its layer is on and, while interacting on a large model, it
  /// is not one of the heavy ones.
  void applyVisibility();
  /// Back faces of closed solids are never seen in an opaque view, so they are not drawn (as
  /// OpenCASCADE's viewer does for solids; on plate-holes-3000 the surfaces drew in 0.11 s a
  /// frame instead of 0.18 s). Drawn while see-through, while a volume is hidden (a surface
  /// shared with it is then seen from its back) and when a surface bounds no volume.
  void applyCulling();
  /// A size in pixels (line width, point size) at this scene's SceneStyle::pixelScale.
  [[nodiscard]] float px(double size) const { return static_cast<float>(size * style_.pixelScale); }
  [[nodiscard]] int fontPx(int size) const {
    return static_cast<int>(size * style_.pixelScale + 0.5);
  }

  SceneStyle style_;
  vtkSmartPointer<vtkPolyData> surfaces_, curves_, vertices_;
  vtkSmartPointer<vtkActor> surfaceActor_, curveActor_, vertexActor_, highlightActor_;
  vtkSmartPointer<vtkPolyData> highlightCurve_;
  vtkSmartPointer<vtkCellPicker> picker_;
  vtkSmartPointer<StaticLayerPass> pass_;
  std::optional<PickedEntity> highlight_;
  vtkRenderer* renderer_ = nullptr;  // the renderer given to addTo (not owned)
  std::vector<vtkSmartPointer<vtkProp>> overlayProps_;
  /// The sweep overlay's props, each with the layer View > Show switches it with.
  std::vector<std::pair<SceneLayer, vtkSmartPointer<vtkProp>>> sweepProps_;
  std::vector<vtkSmartPointer<vtkProp>> intervalProps_;
  size_t intervalLabels_ = 0;
  std::vector<std::vector<Vec3>> countAnchors_;  // by curve id - 1 (count_labels.h); made once
  std::unique_ptr<LabelLayer> labels_ = std::make_unique<LabelLayer>();
  std::optional<ReservedArea> legendArea_;  // the sweep legend's, kept free of labels
  std::shared_ptr<const Model> model_;      // the model the scene was built from
  std::map<Id, Rgb> surfaceColors_;         // from the sweep overlay; style colour otherwise
  std::vector<Id> emphasized_;
  std::set<Id> hidden_;
  std::vector<char> shownCurves_;      // by curve id - 1: drawn (scene_polydata.h)
  bool sheets_ = false;                // a surface bounds no volume (its back can be seen)
  std::set<Id> sharedCurves_;          // curves on more than one volume (a merged assembly)
  std::vector<double> curveRatios_;    // by curve id - 1; empty: plain colours
  vtkSmartPointer<vtkProp> ratioBar_;  // the colour bar while coloured by ratio
  SurfaceDisplay surfaceDisplay_ = SurfaceDisplay::Shaded;
  bool interacting_ = false;
  Reveal reveal_ = Reveal::Whole;
  PickFilter pickFilter_ = PickFilter::CurvesAndSurfaces;
  bool intervalsStale_ = false;
  std::vector<long> intervals_;  // the intervals drawn (redrawn when volumes are hidden)
  std::set<SceneLayer> hiddenLayers_;
};

}  // namespace iastudio::ui
