// A volume's sweep analysis: the designation checked, then the paper's steps in order (sweep.h).

#include <algorithm>

#include "iastudio/sweep.h"
#include "sweep/blind_holes.h"
#include "sweep/cycle_rows.h"
#include "sweep/linking_orientation.h"
#include "sweep/linking_sets.h"
#include "sweep/path_rows.h"
#include "sweep/path_search.h"
#include "sweep/super_vertices.h"
#include "sweep/sweep_graph.h"

namespace iastudio {

namespace {

/// The designation as sets, checked against the volume and the surfaces' schemes.
void checkDesignation(SweepContext& c) {
  const Model& m = c.model;
  const Volume& volume = m.volume(c.spec.volume);
  const std::set<Id> inVolume(volume.surfaces.begin(), volume.surfaces.end());
  if (c.spec.sources.empty()) c.fail("no source surface");
  if (c.spec.targets.empty()) c.fail("no target surface");
  for (const auto* ids : {&c.spec.sources, &c.spec.targets}) {
    for (Id s : *ids) {
      (void)m.surface(s);
      if (!inVolume.count(s))
        c.fail(displayName(EntityKind::Surface, s) + " is not on this volume");
    }
  }
  c.sources.insert(c.spec.sources.begin(), c.spec.sources.end());
  c.targets.insert(c.spec.targets.begin(), c.spec.targets.end());
  for (Id s : c.sources)
    if (c.targets.count(s))
      c.fail(displayName(EntityKind::Surface, s) + " is both a source and a target");
  for (Id s : volume.surfaces)
    if (!c.isSourceOrTarget(s)) c.linking.insert(s);
  for (Id s : c.sources)
    for (Id loopId : m.surface(s).loops)
      for (const CurveUse& u : m.loop(loopId).uses)
        for (Id other : m.curve(u.curve).surfaces)
          if (c.targets.count(other))
            c.fail("source " + displayName(EntityKind::Surface, s) + " and target " +
                   displayName(EntityKind::Surface, other) + " share " +
                   displayName(EntityKind::Curve, u.curve) + ": no layer between them");
  for (Id s : c.linking) {
    const SurfaceAnalysis& a = c.analyses[s];
    if ((a.scheme != Scheme::Map && a.scheme != Scheme::Submap) || !a.labelsValid)
      c.fail("linking " + displayName(EntityKind::Surface, s) +
             " must be mapped or submapped, but is " + schemeName(a.scheme) + " (" + a.reason +
             ")");
  }
}

/// The designated direction, else the area-weighted normals of sources (against) and targets.
Vec3 sweepDirection(const SweepContext& c) {
  Vec3 d;
  if (c.spec.direction) {
    d = normalized(*c.spec.direction);
  } else {
    Vec3 sum{};
    const Id v = c.spec.volume;
    for (Id s : c.sources)
      sum =
          sum - c.model.surface(s).area * outwardNormal(c.model, s, v, c.model.surface(s).centroid);
    for (Id t : c.targets)
      sum =
          sum + c.model.surface(t).area * outwardNormal(c.model, t, v, c.model.surface(t).centroid);
    d = normalized(sum);
  }
  if (norm(d) < 0.5) c.fail("cannot tell the sweep direction from its sources and targets");
  return d;
}

}  // namespace

VolumeSweep analyzeSweep(const Model& model, const ById<SurfaceAnalysis>& surfaces,
                         const SweepSpec& spec, int firstRowId) {
  SweepContext c{model, surfaces, spec, {},
                 {},    {},       {},   displayName(EntityKind::Volume, spec.volume)};
  checkDesignation(c);
  c.direction = sweepDirection(c);
  VolumeSweep result;
  result.spec = spec;
  if (!spec.choice.empty()) result.notes.push_back(spec.choice);
  result.curveWeight = linkingCurveWeights(c);
  const SuperVertices superVertices = collapseSourcesAndTargets(c);
  result.superVertices = superVertices.list;
  const LinkingSets linkingSets = findLinkingSets(c, superVertices);
  result.linkingSets = linkingSets.list;
  const SweepGraph graph = buildSweepGraph(c, superVertices, result.curveWeight);
  for (const SuperVertex& start : superVertices.list)
    for (size_t k = 0; k < start.subVertices.size(); ++k)
      if (auto path =
              searchPath(model, graph, superVertices, linkingSets, start, k, result.notes)) {
        path->id = static_cast<int>(result.paths.size()) + 1;
        result.paths.push_back(std::move(*path));
      }
  std::vector<ConstraintRow> rows = chainedPathRows(result.paths, result.linkingSets, spec.volume);
  const LayerLevels levels =
      spanningLevels(model, graph, superVertices, result.curveWeight, rows, spec.volume);
  for (const SuperVertex& s : superVertices.list) {
    const auto it = levels.ofNode.find(-s.id);
    result.levels.push_back(it == levels.ofNode.end() ? std::vector<Term>{} : termsOf(it->second));
  }
  for (ConstraintRow& r : layerOrderRows(c, superVertices, linkingSets, levels, result.notes))
    rows.push_back(std::move(r));
  for (ConstraintRow& r : rows) {
    if (r.terms.empty()) continue;
    r.id = firstRowId + static_cast<int>(result.rows.size());
    result.rows.push_back(std::move(r));
  }
  return result;
}

}  // namespace iastudio
