#include "sweep_overlay.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>

#include "polyline_point.h"

namespace iastudio::ui {

namespace {

/// The largest extent of the loop's curves (the diagonal of their polylines' box).
double loopExtent(const Model& model, const std::vector<Id>& curves) {
  BoundingBox box;
  for (Id c : curves)
    for (const Vec3& p : model.curve(c).polyline) box.add(p);
  return box.diagonal();
}

/// The point a quarter of the arc length along a loop's first curve (its given position when
/// the curve has no polyline).
Vec3 quarterAlong(const Model& model, const SubVertex& sub) {
  if (sub.curves.empty()) return sub.position;
  return pointAlong(model.curve(sub.curves.front()).polyline, 0.25, sub.position);
}

}  // namespace

Rgb linkingSetColor(int index) {
  // Blue, sky blue, indigo, purple, wine, teal, olive, sand, dark brown: none near sourceColor(),
  // targetColor(), SceneStyle::highlight or the plain surface grey-blue.
  static const Rgb palette[] = {{0.00, 0.45, 0.70}, {0.34, 0.71, 0.91}, {0.20, 0.13, 0.53},
                                {0.67, 0.27, 0.60}, {0.53, 0.13, 0.33}, {0.27, 0.67, 0.60},
                                {0.60, 0.60, 0.20}, {0.87, 0.80, 0.47}, {0.35, 0.25, 0.20}};
  constexpr int kPalette = static_cast<int>(std::size(palette));
  if (index >= 1 && index <= kPalette) return palette[index - 1];
  // Beyond the palette: the colours of a 16-level RGB lattice that keep clear of the source,
  // target, selection and plain surface colours, the background and the palette, visited with a
  // stride near the golden ratio of their number so that neighbouring sets differ; distinct for
  // the first few thousand sets (a plate with 3,000 holes has 3,001).
  static const std::vector<Rgb> lattice = [&] {
    const SceneStyle style;
    const Rgb avoid[] = {sourceColor(),    targetColor(),       style.highlight, style.surface,
                         style.background, style.backgroundTop, {1, 1, 1}};
    auto far = [](const Rgb& a, const Rgb& b, double d) {
      return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) > d;
    };
    std::vector<Rgb> out;
    for (int r = 0; r < 16; ++r)
      for (int g = 0; g < 16; ++g)
        for (int b = 0; b < 16; ++b) {
          const Rgb c{r / 15.0, g / 15.0, b / 15.0};
          bool keep = true;
          for (const Rgb& a : avoid) keep = keep && far(c, a, 0.25);
          for (const Rgb& p : palette) keep = keep && far(c, p, 0.05);
          if (keep) out.push_back(c);
        }
    return out;
  }();
  const size_t n = lattice.size();
  size_t stride = static_cast<size_t>(0.6180339887498949 * static_cast<double>(n));
  while (std::gcd(stride, n) != 1) ++stride;
  const size_t k = static_cast<size_t>(std::max(0, index - kPalette - 1));
  return lattice[(k * stride) % n];
}
Rgb sourceColor() { return {0.55, 0.85, 0.55}; }
Rgb targetColor() { return {0.90, 0.55, 0.55}; }

SweepOverlay makeSweepOverlay(const Model& model, const std::vector<VolumeSweep>& sweeps) {
  SweepOverlay o;
  const double diagonal = std::max(1e-9, model.boundingBox().diagonal());
  const double lift = 0.02 * diagonal;
  // Marker sizes: a share of the model's diagonal, or of the marked feature where that is less.
  const double superRadius = 0.028 * diagonal, subRadius = 0.013 * diagonal;
  double smallestSub = subRadius;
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
      // Each loop's extent, once: it sizes the loop's marker and, the largest, the group's.
      std::vector<double> extents;
      for (const SubVertex& sub : g.subVertices) extents.push_back(loopExtent(model, sub.curves));
      const double groupExtent =
          extents.empty() ? 0.0 : *std::max_element(extents.begin(), extents.end());
      const double groupLift = groupExtent > 0 ? std::min(lift, 0.2 * groupExtent) : lift;
      const Vec3 at = on + groupLift * normal;
      groupAt[g.id] = at;
      const Rgb c = g.source ? sourceColor() : targetColor();
      for (Id s : g.surfaces) o.surfaceColors[s] = c;
      const double radius =
          groupExtent > 0 ? std::min(superRadius, 0.1 * groupExtent) : superRadius;
      // The label off the surface along its normal: a target's sits on the far side of a plate
      // from a source's, not inside the solid.
      o.superVertices.push_back({at, c,
                                 volume + (g.source ? "source " : "target ") + std::to_string(g.id),
                                 radius, at + (2 * radius + 0.01 * diagonal) * normal});
      for (size_t i = 0; i < g.subVertices.size(); ++i) {
        const SubVertex& sub = g.subVertices[i];
        const double extent = extents[i];
        const double r = extent > 0 ? std::min(subRadius, 0.12 * extent) : subRadius;
        smallestSub = std::min(smallestSub, r);
        // A quarter of the way along the loop's first curve: its midpoint carries the curve's
        // interval count (count_labels.h), which a marker there hid.
        const Vec3 loopAt = quarterAlong(model, sub) + std::min(lift, r) * normal;
        o.subVertices.push_back({loopAt, c, "", r, loopAt});
        o.ties.push_back({loopAt, at});
      }
    }
    // A plate with 1000 holes must not list 1001 lines, nor an assembly of 18 volumes 36 (the
    // legend would run off the picture): at most 9 sets per volume (the fixed palette) and 14
    // lines in all; one set more is listed rather than counted ("+1 more" takes the same line).
    constexpr size_t kLegendLines = 14;
    const size_t legendSets = sweep.linkingSets.size() == 10 ? 10 : 9;
    size_t omittedHere = 0;
    for (const LinkingSet& l : sweep.linkingSets) {
      const Rgb c = linkingSetColor(setOffset + l.id);
      for (Id s : l.surfaces) o.surfaceColors[s] = c;
      if (static_cast<size_t>(l.id) <= legendSets && o.legend.size() < kLegendLines)
        o.legend.push_back(
            {volume + "linking set " + std::to_string(l.id) + ": " + linkingSetKindName(l.kind),
             c});
      else if (static_cast<size_t>(l.id) <= legendSets)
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
  // Paths as thin as the smallest loop marker allows: a tube wider than its hole hides it.
  o.pathRadius = std::min(0.009 * diagonal, 0.7 * smallestSub);
  o.legend.push_back({"source", sourceColor()});
  o.legend.push_back({"target", targetColor()});
  return o;
}

}  // namespace iastudio::ui
