#pragma once
// What the view draws for a swept volume, from the engine's VolumeSweep: surfaces coloured by
// linking set (sources and targets in their own colours, labelled), super-vertices as large
// spheres, sub-vertices (loops) as small ones tied to them, and the found edge paths as thick
// tubes in their linking set's colour. Markers are sized by the feature they mark (a hole's
// marker fits the hole), never larger than a fixed share of the model, so a plate with a
// thousand small holes still shows its holes.

#include <map>
#include <string>
#include <vector>

#include "iastudio/sweep.h"
#include "scene_style.h"

namespace iastudio::ui {

struct SweepMarker {
  Vec3 position;
  Rgb color;
  std::string label;  ///< "source 1", "target 3" (super-vertices only)
  double radius = 0;  ///< of the sphere drawn, in model units
  Vec3 labelAt;       ///< just off the marker, away from its surface (super-vertices only)
};

struct SweepOverlay {
  std::map<Id, Rgb> surfaceColors;  ///< every surface of the swept volumes
  std::vector<SweepMarker> superVertices;
  std::vector<SweepMarker> subVertices;     ///< one per loop, a quarter along its first curve
  std::vector<std::pair<Vec3, Vec3>> ties;  ///< sub-vertex -> its super-vertex
  std::vector<std::vector<Vec3>> paths;     ///< polylines along the paths' curves
  std::vector<Rgb> pathColors;
  double pathRadius = 0;  ///< of the path tubes, in model units
  std::vector<std::pair<std::string, Rgb>> legend;
};

/// The colour of linking set `index` (1-based). The first nine are a colour-blind-safe set (after
/// Paul Tol's and Okabe and Ito's palettes) with nothing near the source green, the target red or
/// the selection orange; beyond them colours of an RGB lattice clear of those, so that no two of
/// the first 3,000 sets (a view of a plate with 3,000 holes) share a colour.
[[nodiscard]] Rgb linkingSetColor(int index);
[[nodiscard]] Rgb sourceColor();
[[nodiscard]] Rgb targetColor();

[[nodiscard]] SweepOverlay makeSweepOverlay(const Model& model,
                                            const std::vector<VolumeSweep>& sweeps);

}  // namespace iastudio::ui
