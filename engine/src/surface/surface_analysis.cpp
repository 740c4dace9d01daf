#include "iastudio/surface_analysis.h"

#include <cmath>

#include "iastudio/error.h"
#include "surface/submap_soundness.h"

namespace iastudio {

namespace {

/// Unit direction in which a use leaves its start vertex.
Vec3 startDirection(const Model& model, const CurveUse& use) {
  const Curve& c = model.curve(use.curve);
  return use.sense > 0 ? c.startTangent : -c.endTangent;
}

std::string plural(int n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

}  // namespace

std::string loopName(const LoopLabels& l) {
  return (l.outer ? "outer loop " : "inner loop ") + std::to_string(l.loop);
}

std::optional<std::string> schemeRefusal(const SurfaceAnalysis& a, Scheme scheme) {
  const std::string who = displayName(EntityKind::Surface, a.surface) + ": ";
  switch (scheme) {
    case Scheme::Pave:
      return std::nullopt;
    case Scheme::Map:
      if (a.loops.size() != 1)
        return who + plural(static_cast<int>(a.loops.size()), "loop") +
               ", cannot map (map needs one loop)";
      if (a.reversals > 0 || a.ends > 0)
        return who + plural(a.reversals, "reversal") + " and " + plural(a.ends, "end") +
               ", cannot map (map needs four corners and sides only)";
      if (a.corners != 4) return who + plural(a.corners, "corner") + ", cannot map";
      return std::nullopt;
    case Scheme::Submap:
      for (const LoopLabels& l : a.loops) {
        const int want = l.outer ? 4 : -4;
        if (l.turns != want)
          return who + (l.outer ? "outer" : "inner") + " loop " + std::to_string(l.loop) +
                 " turns sum to " + std::to_string(90 * l.turns) + " degrees, not " +
                 std::to_string(90 * want) + ": cannot submap";
      }
      return std::nullopt;
    case Scheme::TriPrimitive:
      if (a.loops.size() != 1)
        return who + plural(static_cast<int>(a.loops.size()), "loop") +
               ", triprimitive needs one loop";
      if (a.corners != 3 || a.reversals > 0 || a.ends > 0)
        return who + plural(a.corners, "corner") +
               ", triprimitive needs three corners and sides only";
      return std::nullopt;
  }
  return std::nullopt;
}

SurfaceAnalysis analyzeSurface(const Model& model, Id surfaceId, const SurfaceSettings* settings) {
  const Surface& surface = model.surface(surfaceId);
  SurfaceAnalysis a;
  a.surface = surfaceId;
  Vec3 axisI{}, axisJ{};
  for (Id loopId : surface.loops) {
    const Loop& loop = model.loop(loopId);
    LoopLabels l;
    l.loop = loopId;
    l.outer = loop.outer;
    for (size_t k = 0; k < loop.uses.size(); ++k) {
      VertexType type = classifyInteriorAngle(loop.interiorAngles[k]);
      if (settings) {
        auto it = settings->vertexTypes.find(loop.vertices[k]);
        if (it != settings->vertexTypes.end()) type = it->second;
      }
      l.vertexTypes.push_back(type);
      l.turns += quarterTurns(type);
      a.corners += type == VertexType::Corner;
      a.ends += type == VertexType::End;
      a.reversals += type == VertexType::Reversal;
    }
    // First label: +i on the outer loop; on a hole of a planar surface, the direction closest
    // to the hole's first use.
    int first = 0;
    const Vec3 t = startDirection(model, loop.uses.front());
    if (loop.outer) {
      if (surface.planar) {
        axisI = normalized(t - dot(t, surface.planeNormal) * surface.planeNormal);
        axisJ = cross(surface.planeNormal, axisI);
      }
    } else if (surface.planar && norm(axisI) > 0) {
      const double scores[4] = {dot(t, axisI), dot(t, axisJ), -dot(t, axisI), -dot(t, axisJ)};
      for (int d = 1; d < 4; ++d)
        if (scores[d] > scores[first]) first = d;
    }
    Label label = static_cast<Label>(first);
    for (size_t k = 0; k < loop.uses.size(); ++k) {
      if (k > 0) label = rotated(label, quarterTurns(l.vertexTypes[k]));
      l.labels.push_back(label);
    }
    a.loops.push_back(l);
  }
  a.labelsValid = !a.loops.empty() && !schemeRefusal(a, Scheme::Submap);

  if (settings && settings->scheme) {
    if (auto refusal = schemeRefusal(a, *settings->scheme)) throw InputError(*refusal);
    a.scheme = *settings->scheme;
    a.userScheme = true;
    a.reason = "user: " + schemeName(a.scheme);
  } else if (!schemeRefusal(a, Scheme::Map)) {
    a.scheme = Scheme::Map;
    a.reason = "4 corners: map";
  } else {
    const std::optional<std::string> unsound =
        a.labelsValid ? submapCannotHold(model, a) : std::nullopt;
    if (a.labelsValid && !unsound) {
      a.scheme = Scheme::Submap;
      a.reason = "consistent i-j labels: submap";
    } else {
      // A refusal reads "surface N: why"; the reason drops the name.
      const std::string refusal = unsound ? "" : *schemeRefusal(a, Scheme::Submap);
      const std::string noSubmap = unsound ? "its submap rows cannot hold (" + *unsound + ")"
                                           : refusal.substr(refusal.find(": ") + 2);
      if (!schemeRefusal(a, Scheme::TriPrimitive)) {
        a.scheme = Scheme::TriPrimitive;
        a.reason = unsound ? noSubmap + "; 3 corners: triprimitive" : "3 corners: triprimitive";
      } else {
        a.scheme = Scheme::Pave;
        a.reason = noSubmap + "; pave";
      }
    }
  }
  return a;
}

}  // namespace iastudio
