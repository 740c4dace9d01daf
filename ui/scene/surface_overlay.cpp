#include "surface_overlay.h"

namespace iastudio::ui {

namespace {

/// Inward direction (into the surface) to the left of a walking direction.
Vec3 leftOf(Vec3 normal, Vec3 direction) { return normalized(cross(normal, direction)); }

Vec3 normalAt(const Model& model, Id surface, Vec3 p) {
  try {
    return model.surfaceNormalAt(surface, p);
  } catch (const std::exception&) {
    return {0, 0, 1};
  }
}

}  // namespace

SurfaceOverlay makeSurfaceOverlay(const Model& model, const SurfaceAnalysis& analysis) {
  SurfaceOverlay overlay;
  overlay.surface = analysis.surface;
  const double offset = 0.035 * model.boundingBox().diagonal();
  const bool labelled = analysis.scheme == Scheme::Map || analysis.scheme == Scheme::Submap;
  for (const LoopLabels& l : analysis.loops) {
    const Loop& loop = model.loop(l.loop);
    const size_t n = loop.uses.size();
    for (size_t k = 0; k < n; ++k) {
      const CurveUse& use = loop.uses[k];
      const Curve& c = model.curve(use.curve);
      // Use mark: the polyline point nearest the middle of the walk.
      std::vector<Vec3> line = c.polyline;
      if (use.sense < 0) line.assign(c.polyline.rbegin(), c.polyline.rend());
      Vec3 mid = c.midpoint,
           along = use.sense > 0 ? c.endPoint - c.startPoint : c.startPoint - c.endPoint;
      if (line.size() > 2) {
        const size_t i = line.size() / 2;
        along = line[i] - line[i - 1];
      }
      if (norm(along) == 0) along = use.sense > 0 ? c.startTangent : -c.startTangent;
      const Vec3 normal = normalAt(model, analysis.surface, mid);
      UseMark mark;
      mark.curve = use.curve;
      mark.direction = normalized(along);
      mark.normal = normal;
      mark.position = mid + offset * leftOf(normal, mark.direction) + 0.25 * offset * normal;
      mark.label = l.labels[k];
      mark.text = labelled ? labelName(l.labels[k]) : "";
      overlay.uses.push_back(mark);

      // Vertex glyph on the bisector of the two uses meeting at vertices[k].
      const CurveUse& in = loop.uses[(k + n - 1) % n];
      const Curve& cin = model.curve(in.curve);
      const Vec3 tin = in.sense > 0 ? cin.endTangent : -cin.startTangent;
      const Vec3 tout = use.sense > 0 ? c.startTangent : -c.endTangent;
      const Vec3 at = model.vertex(loop.vertices[k]).point;
      const Vec3 n2 = normalAt(model, analysis.surface, at);
      Vec3 inward = leftOf(n2, tin) + leftOf(n2, tout);
      if (norm(inward) < 1e-9) inward = leftOf(n2, tin);
      VertexGlyph glyph;
      glyph.vertex = loop.vertices[k];
      glyph.type = l.vertexTypes[k];
      glyph.normal = n2;
      glyph.position = at + offset * normalized(inward) + 0.25 * offset * n2;
      overlay.vertices.push_back(glyph);
    }
  }
  return overlay;
}

Rgb vertexTypeColor(VertexType type) {
  switch (type) {
    case VertexType::End:
      return {0.85, 0.10, 0.10};
    case VertexType::Corner:
      return {0.10, 0.60, 0.15};
    case VertexType::Side:
      return {0.45, 0.45, 0.45};
    case VertexType::Reversal:
      return {0.55, 0.15, 0.75};
  }
  return {0, 0, 0};
}

Rgb labelColor(Label label) {
  switch (label) {
    case Label::PlusI:
      return {0.85, 0.15, 0.10};
    case Label::MinusI:
      return {0.95, 0.55, 0.10};
    case Label::PlusJ:
      return {0.10, 0.30, 0.90};
    case Label::MinusJ:
      return {0.10, 0.70, 0.85};
  }
  return {0, 0, 0};
}

std::string vertexTypeLetter(VertexType type) {
  switch (type) {
    case VertexType::End:
      return "E";
    case VertexType::Corner:
      return "C";
    case VertexType::Side:
      return "S";
    case VertexType::Reversal:
      return "R";
  }
  return "?";
}

}  // namespace iastudio::ui
