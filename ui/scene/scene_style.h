#pragma once
// Colours and sizes of the model view, shared by the GUI and the offscreen renderer so that a
// report picture looks like the screen.

#include <algorithm>
#include <array>
#include <optional>
#include <string>

namespace iastudio::ui {

using Rgb = std::array<double, 3>;

/// How surfaces are drawn: shaded; see-through, so a hole's or a target's hidden faces and paths
/// show through the solid; or not at all (curves only, the wireframe a mesher checks counts on).
enum class SurfaceDisplay { Shaded, Transparent, Wireframe };

/// "shaded", "transparent", "wireframe".
[[nodiscard]] inline std::string surfaceDisplayName(SurfaceDisplay d) {
  return d == SurfaceDisplay::Shaded        ? "shaded"
         : d == SurfaceDisplay::Transparent ? "transparent"
                                            : "wireframe";
}
[[nodiscard]] inline std::optional<SurfaceDisplay> parseSurfaceDisplay(const std::string& name) {
  for (SurfaceDisplay d :
       {SurfaceDisplay::Shaded, SurfaceDisplay::Transparent, SurfaceDisplay::Wireframe})
    if (surfaceDisplayName(d) == name) return d;
  return std::nullopt;
}

/// The overlays a user can switch off one by one.
enum class SceneLayer {
  SweepMarkers,  ///< super- and sub-vertex spheres, their ties, source/target labels
  SweepPaths,    ///< the edge paths' tubes
  Legend,        ///< the linking-set legend
  Intervals,     ///< node marks and interval counts
};

struct SceneStyle {
  Rgb background{0.93, 0.94, 0.96};
  Rgb backgroundTop{0.78, 0.82, 0.88};
  Rgb surface{0.70, 0.76, 0.84};
  Rgb curve{0.08, 0.09, 0.12};
  Rgb vertex{0.55, 0.10, 0.10};
  Rgb sharedCurve{0.62, 0.05, 0.45};       ///< a curve merged between volumes (on more than one)
  Rgb highlight{1.00, 0.55, 0.05};         ///< a selected curve
  Rgb highlightSurface{1.00, 0.90, 0.55};  ///< a selected surface (pale: its labels stay legible)
  double curveWidth = 2.0;
  double highlightCurveWidth = 5.0;
  double vertexSize = 7.0;
  double transparentOpacity = 0.3;  ///< surfaces in SurfaceDisplay::Transparent
  /// Fonts, line widths and point sizes are multiplied by this: an exported picture larger than
  /// the view it comes from reads like the view, not like the same pixels on a bigger canvas.
  double pixelScale = 1.0;
};

/// The plain colour of volume `id` in a model of several (muted tints, distinct from the sweep
/// overlay's saturated linking-set colours); a single volume keeps SceneStyle::surface.
[[nodiscard]] inline Rgb volumeTint(int id) {
  static const Rgb tints[] = {{0.70, 0.76, 0.84}, {0.84, 0.78, 0.66}, {0.72, 0.83, 0.72},
                              {0.83, 0.72, 0.80}, {0.70, 0.82, 0.84}, {0.84, 0.74, 0.70},
                              {0.78, 0.78, 0.70}, {0.76, 0.72, 0.86}};
  return tints[(id - 1) % 8];
}

/// Where the ratio colour scale ends: f from this on is all red.
constexpr double kRatioScaleTop = 2.0;

/// The colour of a curve's ratio f (assigned against goal, ratio.h): green at its goal (f = 1),
/// yellow at 1.5, red from 2 on. One scale for every model, so pictures compare.
[[nodiscard]] inline Rgb ratioColor(double f) {
  const double t = std::clamp((f - 1) / (kRatioScaleTop - 1), 0.0, 1.0);
  const Rgb green{0.10, 0.62, 0.25}, yellow{0.95, 0.80, 0.10}, red{0.85, 0.10, 0.10};
  const Rgb& a = t < 0.5 ? green : yellow;
  const Rgb& b = t < 0.5 ? yellow : red;
  const double u = t < 0.5 ? 2 * t : 2 * t - 1;
  return {a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2])};
}

}  // namespace iastudio::ui
