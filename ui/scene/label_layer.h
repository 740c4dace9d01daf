#pragma once
// Every text the scene draws at a point of the model - source/target names, vertex-type letters,
// i-j labels, interval counts - placed together each frame as one 2D overlay, so that no text
// covers another. Marks (names, letters) are placed first and drawn wherever they are seen
// (names also where the model hides their place); counts fill the room left, each at the first
// of its places that the depth buffer shows and where it covers nothing, the higher priority
// first where they crowd. A mark whose place is taken moves by lines or half widths, nearest
// first; the legend and the colour bar are kept free, and every text keeps a gap of a few
// pixels. Drawn as separate 3D billboards, a count sat across "source" on bolted-plates;
// anchored at its curve's midpoint only, a curve whose middle was hidden showed no count though
// most of it was in view.

#include <vtkSmartPointer.h>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "iastudio/topology.h"
#include "scene_style.h"
#include "screen_occupancy.h"

class vtkActor2D;
class vtkProp;

namespace iastudio::ui {

/// The scene's sets of labels, each replaced as a whole by the overlay that owns it.
enum class LabelGroup {
  SurfaceOverlay,  ///< a selected surface's vertex-type letters and i-j labels (marks)
  SweepMarkers,    ///< source and target names (marks)
  Counts,          ///< each curve's interval count
};
constexpr size_t kLabelGroups = 3;

/// Whether a group's labels are marks: placed before counts and, where seen, never left out.
[[nodiscard]] constexpr bool isMarkGroup(LabelGroup g) { return g != LabelGroup::Counts; }
/// Whether a group's labels are left out where the model hides their place. Source and target
/// names are not: a target under a plate is named through it (it never showed before).
[[nodiscard]] constexpr bool isDepthTested(LabelGroup g) { return g != LabelGroup::SweepMarkers; }

struct SceneLabel {
  std::vector<Vec3> anchors;  ///< where it may go, best first (at least one)
  std::string text;
  Rgb ink{0.1, 0.1, 0.1};
  int fontSize = 13;    ///< pixels
  double priority = 0;  ///< within its group: where labels crowd, the higher is drawn
};

/// A part of the picture that other 2D props cover (the legend, the colour bar): a rectangle
/// in the viewport's normalized coordinates (0-1, origin bottom left) widened by pixels.
struct ReservedArea {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;      ///< normalized
  double dx0 = 0, dy0 = 0, dx1 = 0, dy1 = 0;  ///< pixels added to each
};

/// Which reserved area is which (each set or cleared by its owner).
enum class ReservedFor { Legend, ColorBar };
constexpr size_t kReservedAreas = 2;

class LabelLayer {
 public:
  LabelLayer();
  ~LabelLayer();
  LabelLayer(const LabelLayer&) = delete;
  LabelLayer& operator=(const LabelLayer&) = delete;

  /// The one unpickable 2D actor that draws the layer; add it to the renderer once.
  [[nodiscard]] vtkProp* prop() const;
  /// Replaces a group's labels (drawn from the next frame).
  void set(LabelGroup group, std::vector<SceneLabel> labels);
  void setGroupVisible(LabelGroup group, bool on);
  [[nodiscard]] size_t count(LabelGroup group) const;
  /// How far in front of what the depth buffer holds a count's place may lie and still count
  /// as seen (a distance in the model: a place lifted off its surface is in front of it).
  void setDepthTolerance(double world);
  /// Keeps every label off an area (nullopt: the area is free again).
  void reserve(ReservedFor what, std::optional<ReservedArea> area);

  /// What the last frame drew: which label of which group, at which of its anchors, covering
  /// which pixels (VTK's display coordinates: origin bottom left).
  struct Placed {
    LabelGroup group;
    size_t label;
    size_t anchor;
    ScreenRect rect;
  };
  [[nodiscard]] const std::vector<Placed>& lastPlaced() const;

 private:
  vtkSmartPointer<vtkActor2D> actor_;
};

}  // namespace iastudio::ui
