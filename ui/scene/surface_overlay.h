#pragma once
// What the view draws over a selected surface: its vertex types as coloured glyphs with a
// letter, and its curve uses as arrows with their i-j label, all taken from the engine's
// SurfaceAnalysis (the view derives nothing itself).

#include <string>
#include <vector>

#include "iastudio/surface_analysis.h"
#include "iastudio/topology.h"
#include "scene_style.h"

namespace iastudio::ui {

struct VertexGlyph {
  Id vertex = 0;
  Vec3 position;  ///< just inside the surface, on the corner's bisector, lifted off it
  Vec3 normal;    ///< the surface's outward normal there
  VertexType type = VertexType::Side;
};

struct UseMark {
  Id curve = 0;
  Vec3 position;     ///< near the curve's middle, just inside the surface, lifted off it
  Vec3 normal;       ///< the surface's outward normal there
  Vec3 direction;    ///< the direction the loop walks the curve
  std::string text;  ///< "+i", "-j", ... or "" when the scheme has no labels
  Label label = Label::PlusI;
};

struct SurfaceOverlay {
  Id surface = 0;
  std::vector<VertexGlyph> vertices;
  std::vector<UseMark> uses;
};

[[nodiscard]] SurfaceOverlay makeSurfaceOverlay(const Model& model,
                                                const SurfaceAnalysis& analysis);

[[nodiscard]] Rgb vertexTypeColor(VertexType type);
[[nodiscard]] Rgb labelColor(Label label);
/// "E", "C", "S", "R".
[[nodiscard]] std::string vertexTypeLetter(VertexType type);

}  // namespace iastudio::ui
