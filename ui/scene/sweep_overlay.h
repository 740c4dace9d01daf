#pragma once
// What the view draws for a swept volume, from the engine's VolumeSweep: surfaces coloured by
// linking set (sources and targets in their own colours, labelled), super-vertices as large
// spheres, sub-vertices (loops) as small ones tied to them, and the found edge paths as thick
// tubes in their linking set's colour.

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
};

struct SweepOverlay {
  std::map<Id, Rgb> surfaceColors;  ///< every surface of the swept volumes
  std::vector<SweepMarker> superVertices;
  std::vector<SweepMarker> subVertices;
  std::vector<std::pair<Vec3, Vec3>> ties;  ///< sub-vertex -> its super-vertex
  std::vector<std::vector<Vec3>> paths;     ///< polylines along the paths' curves
  std::vector<Rgb> pathColors;
  std::vector<std::pair<std::string, Rgb>> legend;
};

/// The distinct colour of linking set `index` (1-based); cycles after 8.
[[nodiscard]] Rgb linkingSetColor(int index);
[[nodiscard]] Rgb sourceColor();
[[nodiscard]] Rgb targetColor();

[[nodiscard]] SweepOverlay makeSweepOverlay(const Model& model,
                                            const std::vector<VolumeSweep>& sweeps);

}  // namespace iastudio::ui
