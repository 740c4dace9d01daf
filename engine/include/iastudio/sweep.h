#pragma once
// Sweep volume constraints: the paper's graph algorithm ("The Volume Interval Assignment
// Algorithm") and its "Future Areas of Research", done here.
//
// Model. A swept volume's linking surfaces are mapped or submapped with j running from source to
// target, so every curve of a linking surface either runs along the sweep (a j-curve: its
// interval count is the number of layers it spans) or across it (an i-curve: it stays in one
// layer). A valid assignment therefore has a layer index for every vertex such that each j-curve
// spans exactly its intervals, each i-curve joins vertices of one layer, and all vertices of a
// source or target group share one layer. The paper collapses each group into a super-vertex;
// then the layer index exists exactly when every cycle of the collapsed graph has weighted sum 0.
//
// The paper's words, and where each step lives (engine/src/sweep/):
//  - super-vertices: each group of source (or target) surfaces sharing curves is collapsed into
//    one super-vertex; the loops of its remaining boundary curves are its sub-vertices
//    (super_vertices.cpp). Linking sets: the linking surfaces connected through shared curves,
//    classified as outer shell, through hole, blind hole or boss/step (linking_sets.cpp).
//  - the sweep graph: the volume's vertices and the linking curves, with the super-vertices
//    collapsed (sweep_graph.cpp); each curve weighted +1/-1/0 (linking_orientation.cpp).
//
// Rows generated, in this order (exact reduction then keeps an independent subset):
//  1. paths (the paper, path_search.cpp and path_rows.cpp): from every sub-vertex of every source
//     super-vertex a breadth-first search, with the rest of its super-vertex blacked out, to the
//     first target super-vertex; and from every sub-vertex of every target back to the first
//     source super-vertex (so a linking set touching no multi-loop source, Figure 10, is found).
//     Paths joining the same two super-vertices have equal weighted sums; they are chained
//     (P1 = P2, P2 = P3, ...). A search that reaches no opposite super-vertex is a blind hole: it
//     runs to the hole's bottom (the last super-vertex it entered), and the path is flagged blind.
//  2. cycles (the paper's first "path initialisation" idea, cycle_rows.cpp): one row per
//     fundamental cycle of a spanning tree of the collapsed graph. These complete the paths
//     wherever the searches miss a coupling (many-to-many sweeps); when the paths suffice they
//     are all redundant and dropped.
//  3. blind holes and layer order (Figure 11, blind_holes.cpp): a source super-vertex S before a
//     target super-vertex T along the sweep whose projections along the sweep direction overlap
//     with positive area must stay at least one layer apart: level(T) - level(S) >= 1, written
//     with the tree paths. The paper's eq. 6 is "hole < outer"; with integers "<" is
//     "<= ... - 1". Rows that every positive assignment satisfies (a path running only along the
//     sweep) are not written. Where a source-side and a target-side blind hole cannot overlap in
//     plan (Figure 11A) no row joins them; where they can (11B coaxial, 11C partial) their depths
//     together leave at least one layer.
//
// Weights (+1 along the sweep, -1 against, 0 across) come from the linking surfaces' i-j labels
// after each linking surface's labels are turned so that +j runs along the sweep: at a curve
// shared with a source or target, the surface's side of the curve (geometry) says whether it is
// the surface's top (+i) or bottom (-i) edge; across curves shared by linking surfaces the
// orientation propagates (a j-curve keeps its weight, an i-curve is one surface's bottom and the
// other's top).

#include <string>
#include <vector>

#include "iastudio/by_id.h"
#include "iastudio/constraint.h"
#include "iastudio/surface_analysis.h"
#include "iastudio/sweep_spec.h"
#include "iastudio/topology.h"

namespace iastudio {

/// Planar surfaces of the volume facing against `direction` are sources, along it targets
/// (within 1e-6 of the direction).
[[nodiscard]] SweepSpec sweepByDirection(const Model& model, Id volume, Vec3 direction);
/// sweepByDirection for every volume of the model.
[[nodiscard]] std::vector<SweepSpec> sweepsByDirection(const Model& model, Vec3 direction);
/// A built-in example's intended sweeps (examples.h) as surface ids (no direction, so they can be
/// given as settings); empty for any other model.
[[nodiscard]] std::vector<SweepSpec> intendedSweeps(const Model& model);

/// A sweep direction for an extrusion-like volume: each planar surface's normal is tried (largest
/// total area of facing surfaces first) and the first that gives a valid sweep is taken.
/// @throws InputError saying why none fits.
[[nodiscard]] SweepSpec autoSweep(const Model& model, Id volume,
                                  const ById<SurfaceAnalysis>& surfaces);

/// A request (ids, a direction, or automatic) as sources and targets.
/// @throws InputError as autoSweep does.
[[nodiscard]] SweepSpec resolveSweep(const Model& model, const SweepSpec& request,
                                     const ById<SurfaceAnalysis>& surfaces);

enum class LinkingSetKind { OuterShell, ThroughHole, BlindHole, BossStep };
/// "outer shell", "through hole", "blind hole", "boss/step".
[[nodiscard]] std::string linkingSetKindName(LinkingSetKind kind);

/// A loop of a super-vertex's remaining (boundary) curves: where searches start.
struct SubVertex {
  std::vector<Id> curves;
  bool outer = false;  ///< the loop bounds the super-vertex's outside (else a hole)
  Vec3 position;       ///< a point on the loop (its first curve's midpoint)
};

/// A group of source (or target) surfaces sharing curves, collapsed into one graph vertex.
struct SuperVertex {
  int id = 0;  ///< 1-based within the volume
  bool source = true;
  std::vector<Id> surfaces;
  std::vector<SubVertex> subVertices;
  Vec3 position;  ///< area-weighted centroid (may lie off the surfaces)
};

struct LinkingSet {
  int id = 0;
  LinkingSetKind kind = LinkingSetKind::OuterShell;
  std::vector<Id> surfaces;
  std::vector<int> superVertices;  ///< those it touches
};

struct PathStep {
  Id curve = 0;
  int weight = 0;       ///< +1 along the sweep, -1 against, 0 across, in the walking direction
  Id from = 0, to = 0;  ///< vertices
};

struct SweepPath {
  int id = 0;
  int linkingSet = 0;  ///< the set the search entered first
  int fromSuperVertex = 0, fromSubVertex = 0, toSuperVertex = 0;  ///< sub-vertex: 1-based
  bool blind = false;
  std::vector<PathStep> steps;
};

struct VolumeSweep {
  SweepSpec spec;
  std::vector<SuperVertex> superVertices;  ///< id N at position N - 1
  std::vector<LinkingSet> linkingSets;     ///< id N at position N - 1
  std::vector<SweepPath> paths;
  std::vector<ConstraintRow> rows;  ///< volume rows, numbered from the firstId given
  /// Weight of every curve along its own direction (+1, -1, 0; 0 off the linking surfaces).
  ById<int> curveWeight;
  /// Layer level of each super-vertex relative to the first super-vertex of its component (same
  /// order as superVertices), as a linear form in the curves.
  std::vector<std::vector<Term>> levels;
  std::vector<std::string> notes;
};

/// Checks the designation (ids exist and belong to the volume, sources and targets disjoint and
/// not adjacent, every other surface mapped or submapped with its j direction from source to
/// target) and builds the graph, the paths and the volume rows.
/// @throws InputError naming the volume and the surface or curve at fault.
[[nodiscard]] VolumeSweep analyzeSweep(const Model& model, const ById<SurfaceAnalysis>& surfaces,
                                       const SweepSpec& spec, int firstRowId);

}  // namespace iastudio
