// The sweep graph and the volume rows; see sweep.h for the method and the decisions.

#include "iastudio/sweep.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "iastudio/error.h"
#include "sweep_orientation.h"
#include "sweep_projection.h"

namespace iastudio {

std::string linkingSetKindName(LinkingSetKind kind) {
  switch (kind) {
    case LinkingSetKind::OuterShell:
      return "outer shell";
    case LinkingSetKind::ThroughHole:
      return "through hole";
    case LinkingSetKind::BlindHole:
      return "blind hole";
    case LinkingSetKind::BossStep:
      return "boss/step";
  }
  return "?";
}

namespace {

std::string list(const std::vector<Id>& ids) {
  std::string s;
  for (Id id : ids) s += (s.empty() ? "" : ", ") + std::to_string(id);
  return s;
}

/// Simple union-find over small dense indices.
struct UnionFind {
  std::vector<size_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  size_t find(size_t x) { return parent[x] == x ? x : parent[x] = find(parent[x]); }
  void join(size_t a, size_t b) { parent[find(a)] = find(b); }
};

using Form = std::map<Id, long>;  // linear form in curve intervals

/// Surfaces of `members` connected through shared curves, each component sorted, components in
/// order of their smallest surface.
std::vector<std::vector<Id>> componentsBySharedCurves(const Model& m, const std::set<Id>& members) {
  const std::vector<Id> ids(members.begin(), members.end());
  std::map<Id, size_t> index;
  for (size_t i = 0; i < ids.size(); ++i) index[ids[i]] = i;
  UnionFind uf(ids.size());
  for (Id s : ids)
    for (Id loopId : m.surface(s).loops)
      for (const CurveUse& u : m.loop(loopId).uses)
        for (Id other : m.curve(u.curve).surfaces)
          if (other != s && index.count(other)) uf.join(index[s], index[other]);
  std::map<size_t, std::vector<Id>> components;
  for (Id s : ids) components[uf.find(index[s])].push_back(s);
  std::vector<std::vector<Id>> ordered;
  for (auto& [root, surfaces] : components) ordered.push_back(surfaces);
  std::sort(ordered.begin(), ordered.end());
  return ordered;
}

std::vector<Term> toTerms(const Form& f) {
  std::vector<Term> t;
  for (const auto& [c, v] : f)
    if (v != 0) t.push_back({c, v});
  return t;
}

class SweepBuilder {
 public:
  SweepBuilder(const Model& m, const std::vector<SurfaceAnalysis>& a, const SweepSpec& spec,
               int firstId)
      : m_(m), analyses_(a), firstId_(firstId) {
    result_.spec = spec;
    who_ = displayName(EntityKind::Volume, spec.volume);
  }

  VolumeSweep build() {
    validate();
    estimateDirection();
    result_.curveWeight = linkingCurveWeights(m_, analyses_, sources_, targets_, linking_, who_);
    buildGroups();
    buildLinkingSets();
    buildGraph();
    searchPaths();
    pathRows();
    treeAndCycleRows();
    orderRows();
    return std::move(result_);
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { throw InputError(who_ + ": " + why); }

  // ---- designation -----------------------------------------------------------------------
  void validate() {
    const Volume& volume = m_.volume(result_.spec.volume);
    const std::set<Id> inVolume(volume.surfaces.begin(), volume.surfaces.end());
    if (result_.spec.sources.empty()) fail("no source surface");
    if (result_.spec.targets.empty()) fail("no target surface");
    for (const auto* ids : {&result_.spec.sources, &result_.spec.targets}) {
      for (Id s : *ids) {
        (void)m_.surface(s);
        if (!inVolume.count(s))
          fail(displayName(EntityKind::Surface, s) + " is not on this volume");
      }
    }
    sources_.insert(result_.spec.sources.begin(), result_.spec.sources.end());
    targets_.insert(result_.spec.targets.begin(), result_.spec.targets.end());
    for (Id s : sources_)
      if (targets_.count(s))
        fail(displayName(EntityKind::Surface, s) + " is both a source and a target");
    for (Id s : volume.surfaces)
      if (!sources_.count(s) && !targets_.count(s)) linking_.insert(s);
    for (Id s : sources_)
      for (Id loopId : m_.surface(s).loops)
        for (const CurveUse& u : m_.loop(loopId).uses)
          for (Id other : m_.curve(u.curve).surfaces)
            if (targets_.count(other))
              fail("source " + displayName(EntityKind::Surface, s) + " and target " +
                   displayName(EntityKind::Surface, other) + " share " +
                   displayName(EntityKind::Curve, u.curve) + ": no layer between them");
    for (Id s : linking_) {
      const SurfaceAnalysis& a = analyses_.at(static_cast<size_t>(s - 1));
      if ((a.scheme != Scheme::Map && a.scheme != Scheme::Submap) || !a.labelsValid)
        fail("linking " + displayName(EntityKind::Surface, s) +
             " must be mapped or submapped, but is " + schemeName(a.scheme) + " (" + a.reason +
             ")");
    }
  }

  Vec3 normalOf(Id surface, Vec3 at) const { return outwardNormal(m_, surface, at); }

  void estimateDirection() {
    if (result_.spec.direction) {
      dir_ = normalized(*result_.spec.direction);
    } else {
      Vec3 sum{};
      for (Id s : sources_) sum = sum - m_.surface(s).area * normalOf(s, m_.surface(s).centroid);
      for (Id t : targets_) sum = sum + m_.surface(t).area * normalOf(t, m_.surface(t).centroid);
      dir_ = normalized(sum);
    }
    if (norm(dir_) < 0.5) fail("cannot tell the sweep direction from its sources and targets");
  }

  // ---- groups (super-vertices) and their loops (sub-vertices) --------------------------------

  void buildGroups() {
    for (bool source : {true, false})
      for (const auto& surfaces : componentsBySharedCurves(m_, source ? sources_ : targets_))
        addGroup(source, surfaces);
  }

  void addGroup(bool source, const std::vector<Id>& surfaces) {
    SweepGroup g;
    g.id = static_cast<int>(result_.groups.size()) + 1;
    g.source = source;
    g.surfaces = surfaces;
    std::map<Id, int> uses;
    double area = 0;
    Vec3 weighted{};
    for (Id s : surfaces) {
      area += m_.surface(s).area;
      weighted = weighted + m_.surface(s).area * m_.surface(s).centroid;
      for (Id loopId : m_.surface(s).loops)
        for (const CurveUse& u : m_.loop(loopId).uses) ++uses[u.curve];
    }
    g.position = area > 0 ? (1.0 / area) * weighted : m_.surface(surfaces.front()).centroid;
    // Remaining curves: used once within the group; their connected components are the loops.
    std::vector<Id> remaining;
    for (const auto& [c, n] : uses)
      if (n == 1) remaining.push_back(c);
    UnionFind uf(m_.vertices().size() + 1);
    for (Id c : remaining)
      uf.join(static_cast<size_t>(m_.curve(c).start), static_cast<size_t>(m_.curve(c).end));
    std::map<size_t, std::vector<Id>> loops;
    for (Id c : remaining) loops[uf.find(static_cast<size_t>(m_.curve(c).start))].push_back(c);
    double biggest = -1;
    size_t outer = 0;
    for (auto& [root, curves] : loops) {
      BoundingBox box;
      for (Id c : curves)
        for (const Vec3& p : m_.curve(c).polyline) box.add(p - dot(p, dir_) * dir_);
      if (box.diagonal() > biggest) biggest = box.diagonal(), outer = g.loops.size();
      g.loops.push_back(curves);
      g.loopPositions.push_back(m_.curve(curves.front()).midpoint);
    }
    g.loopIsOuter.assign(g.loops.size(), false);
    if (!g.loops.empty()) g.loopIsOuter[outer] = true;
    for (Id s : surfaces)
      for (Id loopId : m_.surface(s).loops)
        for (const CurveUse& u : m_.loop(loopId).uses)
          for (Id v : {m_.curve(u.curve).start, m_.curve(u.curve).end}) groupOf_[v] = g.id;
    for (size_t k = 0; k < g.loops.size(); ++k)
      for (Id c : g.loops[k]) loopOfCurve_[c] = {g.id, static_cast<int>(k)};
    result_.groups.push_back(g);
  }

  // ---- linking sets ------------------------------------------------------------------------

  void buildLinkingSets() {
    for (const auto& surfaces : componentsBySharedCurves(m_, linking_)) {
      LinkingSet set;
      set.id = static_cast<int>(result_.linkingSets.size()) + 1;
      set.surfaces = surfaces;
      std::map<int, bool> attachedOuter;  // group -> attached through its outer loop
      for (Id s : surfaces) {
        linkingSetOf_[s] = set.id;
        for (Id loopId : m_.surface(s).loops)
          for (const CurveUse& u : m_.loop(loopId).uses)
            if (auto it = loopOfCurve_.find(u.curve); it != loopOfCurve_.end()) {
              const SweepGroup& g = result_.groups[static_cast<size_t>(it->second.first - 1)];
              attachedOuter[g.id] =
                  attachedOuter[g.id] || g.loopIsOuter[static_cast<size_t>(it->second.second)];
            }
      }
      for (const auto& [g, outer] : attachedOuter) set.groups.push_back(g);
      set.kind = classify(set, attachedOuter);
      result_.linkingSets.push_back(set);
    }
  }

  double along(const SweepGroup& g) const { return dot(g.position, dir_); }

  LinkingSetKind classify(const LinkingSet& set, const std::map<int, bool>& attachedOuter) {
    bool anySource = false, anyTarget = false, allOuter = true;
    for (const auto& [g, outer] : attachedOuter) {
      (result_.groups[static_cast<size_t>(g - 1)].source ? anySource : anyTarget) = true;
      allOuter = allOuter && outer;
    }
    if (attachedOuter.size() < 2)
      fail("linking surfaces " + list(set.surfaces) + " touch only one source or target group");
    if (anySource && anyTarget)
      return allOuter ? LinkingSetKind::OuterShell : LinkingSetKind::ThroughHole;
    // Two sources (or two targets): which end is the opening (inner loop) and which the end wall?
    double opening = 0, end = 0;
    int openings = 0, ends = 0;
    for (const auto& [g, outer] : attachedOuter) {
      if (outer)
        end += along(result_.groups[static_cast<size_t>(g - 1)]), ++ends;
      else
        opening += along(result_.groups[static_cast<size_t>(g - 1)]), ++openings;
    }
    if (!openings || !ends) return LinkingSetKind::BossStep;
    const bool endBelow = end / ends > opening / openings;
    return endBelow == anySource ? LinkingSetKind::BlindHole : LinkingSetKind::BossStep;
  }

  // ---- the graph ---------------------------------------------------------------------------

  struct Edge {
    Id curve;
    Id other;  // vertex at the far end
    int walk;  // weight walking towards `other`
  };

  void buildGraph() {
    adjacency_.assign(m_.vertices().size() + 1, {});
    for (Id s : linking_)
      for (Id loopId : m_.surface(s).loops)
        for (const CurveUse& u : m_.loop(loopId).uses) graphCurves_.insert(u.curve);
    for (auto it = graphCurves_.begin(); it != graphCurves_.end();) {
      const Curve& c = m_.curve(*it);
      const bool onGroup = std::any_of(c.surfaces.begin(), c.surfaces.end(), [&](Id g) {
        return sources_.count(g) || targets_.count(g);
      });
      if (onGroup) {
        it = graphCurves_.erase(it);
        continue;
      }
      const int w = result_.curveWeight[static_cast<size_t>(c.id)];
      if (w != 0 && node(c.start) == node(c.end))
        fail(displayName(EntityKind::Curve, c.id) +
             " runs along the sweep from a super-vertex back to itself");
      adjacency_[static_cast<size_t>(c.start)].push_back({c.id, c.end, w});
      adjacency_[static_cast<size_t>(c.end)].push_back({c.id, c.start, -w});
      ++it;
    }
  }

  /// Collapsed node of a vertex: -group for group vertices, the vertex id otherwise.
  long node(Id v) const {
    auto it = groupOf_.find(v);
    return it == groupOf_.end() ? v : -it->second;
  }

  std::vector<Id> groupVertices(int group) const {
    std::vector<Id> vs;
    for (const auto& [v, g] : groupOf_)
      if (g == group) vs.push_back(v);
    return vs;
  }

  // ---- the paper's searches ------------------------------------------------------------------

  void searchPaths() {
    for (const SweepGroup& g : result_.groups)
      for (size_t k = 0; k < g.loops.size(); ++k) search(g, k);
  }

  void search(const SweepGroup& start, size_t loopIndex) {
    struct Parent {
      Id vertex = 0;  // previous vertex (0: start)
      Id curve = 0;   // curve walked to get here (0: a jump inside a super-vertex)
      int walk = 0;
    };
    std::map<Id, Parent> parent;
    std::deque<Id> queue;
    std::set<Id> startLoop;
    for (Id c : start.loops[loopIndex])
      startLoop.insert(m_.curve(c).start), startLoop.insert(m_.curve(c).end);
    for (Id v : startLoop) parent[v] = {}, queue.push_back(v);
    int reached = 0, lastEntered = 0;
    Id end = 0;
    while (!queue.empty() && reached == 0) {
      const Id v = queue.front();
      queue.pop_front();
      for (const Edge& e : adjacency_[static_cast<size_t>(v)]) {
        if (parent.count(e.other)) continue;
        const auto g = groupOf_.find(e.other);
        if (g != groupOf_.end() && g->second == start.id) continue;  // blacked out
        parent[e.other] = {v, e.curve, e.walk};
        if (g == groupOf_.end()) {
          queue.push_back(e.other);
          continue;
        }
        const SweepGroup& entered = result_.groups[static_cast<size_t>(g->second - 1)];
        if (entered.source != start.source) {
          reached = entered.id;
          end = e.other;
          break;
        }
        // Same kind: collapse the super-vertex and search on from all of it.
        lastEntered = entered.id;
        end = e.other;
        queue.push_back(e.other);
        for (Id w : groupVertices(entered.id))
          if (!parent.count(w)) parent[w] = {e.other, 0, 0}, queue.push_back(w);
      }
    }
    SweepPath path;
    path.fromGroup = start.id;
    path.fromLoop = static_cast<int>(loopIndex) + 1;
    path.toGroup = reached ? reached : lastEntered;
    path.blind = reached == 0;
    if (path.toGroup == 0) {
      result_.notes.push_back("loop " + std::to_string(loopIndex + 1) + " of group " +
                              std::to_string(start.id) + " leads to no other source or target");
      return;
    }
    // A blind search ends where it entered the hole's bottom.
    if (path.blind) {
      for (const auto& [v, p] : parent)
        if (p.curve != 0 && groupOf_.count(v) && groupOf_.at(v) == lastEntered) end = v;
    }
    for (Id v = end; parent.at(v).vertex != 0 || parent.at(v).curve != 0; v = parent.at(v).vertex) {
      const Parent& p = parent.at(v);
      if (p.curve != 0) path.steps.push_back({p.curve, p.walk, p.vertex, v});
      if (p.vertex == 0) break;
    }
    std::reverse(path.steps.begin(), path.steps.end());
    if (path.steps.empty()) return;
    for (Id s : m_.curve(path.steps.front().curve).surfaces)
      if (linkingSetOf_.count(s)) path.linkingSet = linkingSetOf_.at(s);
    path.id = static_cast<int>(result_.paths.size()) + 1;
    result_.paths.push_back(path);
  }

  // ---- rows --------------------------------------------------------------------------------

  ConstraintRow row(const Form& f, RowSense sense, long rhs, const std::string& kind,
                    const std::string& label) {
    ConstraintRow r;
    r.origin = {kind, EntityKind::Volume, result_.spec.volume, label};
    r.terms = toTerms(f);
    r.sense = sense;
    r.rhs = rhs;
    r.text = formatRow(r);
    return r;
  }

  void add(ConstraintRow r) {
    if (r.terms.empty()) return;
    r.id = firstId_ + static_cast<int>(result_.rows.size());
    result_.rows.push_back(std::move(r));
  }

  static Form weightOf(const SweepPath& p, int sign) {
    Form f;
    for (const PathStep& s : p.steps)
      if (s.weight != 0) f[s.curve] += sign * s.weight;
    return f;
  }

  std::string setLabel(int set) const {
    return set ? linkingSetKindName(result_.linkingSets[static_cast<size_t>(set - 1)].kind)
               : "path";
  }

  void pathRows() {
    std::map<std::pair<int, int>, std::vector<std::pair<const SweepPath*, int>>> byPair;
    for (const SweepPath& p : result_.paths) {
      const int a = std::min(p.fromGroup, p.toGroup), b = std::max(p.fromGroup, p.toGroup);
      byPair[{a, b}].push_back({&p, p.fromGroup == a ? 1 : -1});
    }
    for (const auto& [pair, paths] : byPair) {
      for (size_t i = 1; i < paths.size(); ++i) {
        Form f = weightOf(*paths[i].first, paths[i].second);
        for (const auto& [c, v] : weightOf(*paths[i - 1].first, paths[i - 1].second)) f[c] -= v;
        const int setA = paths[i].first->linkingSet, setB = paths[i - 1].first->linkingSet;
        add(row(f, RowSense::Equal, 0, "sweep-path",
                setLabel(setA) + ", linking set " + std::to_string(setA) + " vs " +
                    std::to_string(setB)));
      }
    }
  }

  void treeAndCycleRows() {
    // Breadth-first spanning forest of the collapsed graph, roots at groups in id order.
    std::map<long, Form> level;
    std::set<Id> treeCurves;
    std::vector<long> roots;
    for (const SweepGroup& g : result_.groups) roots.push_back(-g.id);
    for (const Vertex& v : m_.vertices()) roots.push_back(v.id);
    for (long root : roots) {
      if (level.count(root)) continue;
      if (root > 0 &&
          (groupOf_.count(static_cast<Id>(root)) || adjacency_[static_cast<size_t>(root)].empty()))
        continue;
      level[root] = {};
      component_[root] = root;
      std::deque<long> queue{root};
      while (!queue.empty()) {
        const long n = queue.front();
        queue.pop_front();
        std::vector<Id> vertices =
            n < 0 ? groupVertices(static_cast<int>(-n)) : std::vector<Id>{static_cast<Id>(n)};
        for (Id v : vertices)
          for (const Edge& e : adjacency_[static_cast<size_t>(v)]) {
            const long to = node(e.other);
            if (level.count(to)) continue;
            Form f = level[n];
            if (e.walk != 0) f[e.curve] += e.walk;
            level[to] = f;
            component_[to] = root;
            treeCurves.insert(e.curve);
            queue.push_back(to);
          }
      }
    }
    for (Id c : graphCurves_) {
      if (treeCurves.count(c)) continue;
      const Curve& curve = m_.curve(c);
      Form f = level[node(curve.start)];
      f[c] += result_.curveWeight[static_cast<size_t>(c)];
      for (const auto& [k, v] : level[node(curve.end)]) f[k] -= v;
      add(row(f, RowSense::Equal, 0, "sweep-cycle",
              "cycle through " + displayName(EntityKind::Curve, c)));
    }
    for (const SweepGroup& g : result_.groups) result_.levels.push_back(toTerms(level[-g.id]));
    levels_ = std::move(level);
  }

  void orderRows() {
    std::set<int> blindEnds;  // groups that close a blind hole
    for (const LinkingSet& set : result_.linkingSets)
      if (set.kind == LinkingSetKind::BlindHole)
        for (int g : set.groups) blindEnds.insert(g);
    const double scale = m_.boundingBox().diagonal();
    struct Candidate {
      Form form;
      std::string label;
    };
    std::vector<Candidate> candidates;
    for (const SweepGroup& s : result_.groups) {
      if (!s.source) continue;
      for (const SweepGroup& t : result_.groups) {
        if (t.source) continue;
        if (component_[-s.id] != component_[-t.id]) {
          result_.notes.push_back("source group " + std::to_string(s.id) + " and target group " +
                                  std::to_string(t.id) + " are not connected by linking surfaces");
          continue;
        }
        if (along(s) >= along(t) - 1e-6 * scale) continue;  // not before it along the sweep
        Form f = levels_[-t.id];
        for (const auto& [c, v] : levels_[-s.id]) f[c] -= v;
        const auto terms = toTerms(f);
        const bool automatic =
            !terms.empty() && std::all_of(terms.begin(), terms.end(),
                                          [](const Term& x) { return x.coefficient > 0; });
        if (automatic) continue;  // before the costlier overlap test
        if (projectedOverlapArea(m_, s.surfaces, t.surfaces, dir_) <= 1e-6 * scale * scale)
          continue;
        const bool blind = blindEnds.count(s.id) || blindEnds.count(t.id);
        candidates.push_back({f, std::string(blind ? "blind hole" : "layer order") +
                                     ", source group " + std::to_string(s.id) +
                                     " above target group " + std::to_string(t.id)});
      }
    }
    // A row is implied by another whose form is smaller by non-negative terms (every interval is
    // at least 1): with coaxial holes the joint row implies each hole's own row (Figure 11C).
    auto implies = [](const Form& b, const Form& a) {  // b >= 1 implies a >= 1
      Form d = a;
      for (const auto& [c, v] : b) d[c] -= v;
      bool equal = true;
      for (const auto& [c, v] : d) {
        if (v < 0) return false;
        equal = equal && v == 0;
      }
      return !equal;
    };
    for (size_t i = 0; i < candidates.size(); ++i) {
      bool implied = false;
      for (size_t j = 0; j < candidates.size() && !implied; ++j)
        implied = (i != j && implies(candidates[j].form, candidates[i].form)) ||
                  (j < i && toTerms(candidates[j].form) == toTerms(candidates[i].form));
      if (!implied)
        add(row(candidates[i].form, RowSense::GreaterEqual, 1, "sweep-order", candidates[i].label));
    }
  }

  const Model& m_;
  const std::vector<SurfaceAnalysis>& analyses_;
  int firstId_;
  VolumeSweep result_;
  std::string who_;
  std::set<Id> sources_, targets_, linking_;
  Vec3 dir_;
  std::map<Id, int> groupOf_;                      // vertex -> group
  std::map<Id, std::pair<int, int>> loopOfCurve_;  // boundary curve -> (group, loop index)
  std::map<Id, int> linkingSetOf_;
  std::set<Id> graphCurves_;
  std::vector<std::vector<Edge>> adjacency_;
  std::map<long, Form> levels_;
  std::map<long, long> component_;
};

}  // namespace

VolumeSweep analyzeSweep(const Model& model, const std::vector<SurfaceAnalysis>& surfaces,
                         const SweepSpec& spec, int firstRowId) {
  return SweepBuilder(model, surfaces, spec, firstRowId).build();
}

}  // namespace iastudio
