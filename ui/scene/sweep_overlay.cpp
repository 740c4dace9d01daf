#include "sweep_overlay.h"

#include <algorithm>

namespace iastudio::ui {

Rgb linkingSetColor(int index) {
  static const Rgb palette[] = {{0.95, 0.60, 0.10}, {0.20, 0.45, 0.95}, {0.70, 0.25, 0.80},
                                {0.10, 0.70, 0.70}, {0.85, 0.30, 0.45}, {0.55, 0.45, 0.20},
                                {0.40, 0.75, 0.25}, {0.95, 0.85, 0.20}};
  return palette[(index - 1) % 8];
}
Rgb sourceColor() { return {0.55, 0.85, 0.55}; }
Rgb targetColor() { return {0.90, 0.55, 0.55}; }

SweepOverlay makeSweepOverlay(const Model& model, const std::vector<VolumeSweep>& sweeps) {
  SweepOverlay o;
  const double lift = 0.02 * model.boundingBox().diagonal();
  int setOffset = 0;   // linking sets numbered across volumes for distinct colours
  size_t omitted = 0;  // linking sets left out of the legend once it is full
  for (const VolumeSweep& sweep : sweeps) {
    const std::string volume =
        sweeps.size() > 1 ? displayName(EntityKind::Volume, sweep.spec.volume) + " " : "";
    std::map<int, Vec3> groupAt;
    for (const SuperVertex& g : sweep.superVertices) {
      // On the group's surfaces: the display triangle nearest the centroid (the centroid of an
      // annulus lies in its hole).
      Vec3 on = g.position;
      Id onSurface = g.surfaces.front();
      double best = 1e300;
      for (Id s : g.surfaces) {
        const TriangleMesh& mesh = model.displayMesh(s);
        for (const auto& t : mesh.triangles) {
          const Vec3 c = (1.0 / 3) * (mesh.points[t[0]] + mesh.points[t[1]] + mesh.points[t[2]]);
          if (norm(c - g.position) < best) best = norm(c - g.position), on = c, onSurface = s;
        }
      }
      Vec3 normal{};
      try {
        normal = model.surfaceNormalAt(onSurface, on);
      } catch (const std::exception&) {
      }
      const Vec3 at = on + lift * normal;
      groupAt[g.id] = at;
      const Rgb c = g.source ? sourceColor() : targetColor();
      for (Id s : g.surfaces) o.surfaceColors[s] = c;
      o.superVertices.push_back(
          {at, c, volume + (g.source ? "source " : "target ") + std::to_string(g.id)});
      for (const SubVertex& sub : g.subVertices) {
        const Vec3 loopAt = sub.position + lift * normal;
        o.subVertices.push_back({loopAt, c, ""});
        o.ties.push_back({loopAt, at});
      }
    }
    // A plate with 1000 holes must not list 1001 lines, nor an assembly of 18 volumes 36 (the
    // legend would run off the picture): at most 8 sets per volume and 14 lines in all.
    constexpr size_t kLegendSets = 8;
    constexpr size_t kLegendLines = 14;
    size_t omittedHere = 0;
    for (const LinkingSet& l : sweep.linkingSets) {
      const Rgb c = linkingSetColor(setOffset + l.id);
      for (Id s : l.surfaces) o.surfaceColors[s] = c;
      if (static_cast<size_t>(l.id) <= kLegendSets && o.legend.size() < kLegendLines)
        o.legend.push_back(
            {volume + "linking set " + std::to_string(l.id) + ": " + linkingSetKindName(l.kind),
             c});
      else if (static_cast<size_t>(l.id) <= kLegendSets)
        ++omitted;
      else
        ++omittedHere;
    }
    if (omittedHere > 0)
      o.legend.push_back(
          {"(+" + std::to_string(omittedHere) + " more linking sets)", {0.3, 0.3, 0.3}});
    for (const SweepPath& p : sweep.paths) {
      std::vector<Vec3> line;
      for (const PathStep& step : p.steps) {
        const Curve& c = model.curve(step.curve);
        std::vector<Vec3> piece = c.polyline;
        if (step.from != c.start) std::reverse(piece.begin(), piece.end());
        if (!line.empty() && !piece.empty()) piece.erase(piece.begin());
        line.insert(line.end(), piece.begin(), piece.end());
      }
      if (line.size() < 2) continue;
      o.paths.push_back(line);
      o.pathColors.push_back(linkingSetColor(setOffset + std::max(1, p.linkingSet)));
    }
    setOffset += static_cast<int>(sweep.linkingSets.size());
  }
  if (omitted > 0)
    o.legend.push_back(
        {"(+" + std::to_string(omitted) + " more linking sets in other volumes)", {0.3, 0.3, 0.3}});
  o.legend.push_back({"source", sourceColor()});
  o.legend.push_back({"target", targetColor()});
  return o;
}

}  // namespace iastudio::ui
