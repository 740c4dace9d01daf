#pragma once
// The topology model: volumes, shells, surfaces, loops of oriented curve uses, curves and vertices,
// with the geometric facts interval assignment needs (lengths, tangents, normals, angles).
//
// Ids are 1-based per kind and deterministic for a given file: volumes and surfaces follow the
// file's order; curves follow their first use walking the surfaces in id order (outer loop first,
// then inner loops, uses in loop order); vertices follow their first appearance as a curve's start
// then end in curve id order. Loops are numbered in surface order, outer loop first.
//
// Orientation: every loop is walked with the surface's material on its left when seen from outside
// the volume (against the outward normal), so outer loops run counter-clockwise around the outward
// normal and inner loops clockwise. A curve use has sense +1 when the loop walks the curve from its
// start to its end, -1 otherwise. A cylinder's seam curve appears twice in one loop, once each way.
// Degenerate edges (a cone apex, a sphere pole) are not curves; they are dropped with a note.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "iastudio/vec3.h"

namespace iastudio {

using Id = int;

enum class EntityKind { Volume, Shell, Surface, Loop, Curve, Vertex };

/// "volume", "surface", "curve", ...
[[nodiscard]] std::string kindName(EntityKind kind);
/// "curve 12": the name used in every message and view.
[[nodiscard]] std::string displayName(EntityKind kind, Id id);

/// One traversal of a curve by a loop.
struct CurveUse {
  Id curve = 0;
  int sense = 1;  ///< +1 start -> end, -1 end -> start
  friend bool operator==(const CurveUse& a, const CurveUse& b) {
    return a.curve == b.curve && a.sense == b.sense;
  }
};

struct Loop {
  Id id = 0;
  Id surface = 0;
  bool outer = true;
  std::vector<CurveUse> uses;  ///< in walking order
  /// vertices[i] is where uses[i] starts (and uses[i-1] ends).
  std::vector<Id> vertices;
  /// interiorAngles[i]: angle in radians inside the surface at vertices[i], between the end of
  /// uses[i-1] and the start of uses[i]; pi at a smooth joint, pi/2 at a square corner of the
  /// region, 3pi/2 at a re-entrant corner (every corner of a square hole seen from the surface).
  std::vector<double> interiorAngles;
};

struct Curve {
  Id id = 0;
  Id start = 0;  ///< vertex id; equals end for a closed curve (a full circle has one vertex)
  Id end = 0;
  bool closed = false;
  std::string geometry;  ///< "line", "circle", "ellipse", "bspline", ...
  double length = 0;
  Vec3 startPoint, endPoint;
  Vec3 midpoint;  ///< at half the arc length (for a full circle: opposite its vertex)
  Vec3 startTangent, endTangent;  ///< unit tangents along the curve's own direction
  std::vector<Vec3> polyline;     ///< display polyline from start to end
  BoundingBox box;                ///< exact (tight) bounding box, to find the curve in other tools
  std::vector<Id> surfaces;       ///< surfaces using this curve, ascending, each once
};

struct Vertex {
  Id id = 0;
  Vec3 point;
  std::vector<Id> curves;  ///< ascending, each once
};

/// Triangles for display, in model coordinates, wound counter-clockwise around the outward normal.
struct TriangleMesh {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
};

struct Surface {
  Id id = 0;
  Id volume = 0;  ///< the first volume whose boundary holds it (= volumes.front())
  /// Every volume whose boundary holds it, ascending: two for a surface merged between touching
  /// volumes (merge.h). Loops and normals are stored as seen from `volume`; from the second
  /// owner the surface faces the other way (outwardSense).
  std::vector<Id> volumes;
  std::vector<Id> loops;  ///< outer loop first
  std::string geometry;   ///< "plane", "cylinder", "cone", "sphere", "torus", "bspline", ...
  double area = 0;
  Vec3 centroid;
  bool planar = false;
  Vec3 planeNormal;  ///< outward unit normal, when planar
  BoundingBox box;   ///< exact (tight) bounding box
};

struct Shell {
  Id id = 0;
  Id volume = 0;
  bool outer = true;
  std::vector<Id> surfaces;
};

struct Volume {
  Id id = 0;
  std::vector<Id> shells;    ///< outer shell first
  std::vector<Id> surfaces;  ///< ascending
};

class GeometryKernel;  // opaque: the exact geometry, kept inside the engine

/// An imported or built solid model. Cheap to copy (the exact geometry is shared).
class Model {
 public:
  Model();
  ~Model();
  Model(const Model&);
  Model& operator=(const Model&);
  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;

  [[nodiscard]] const std::vector<Volume>& volumes() const { return volumes_; }
  [[nodiscard]] const std::vector<Shell>& shells() const { return shells_; }
  [[nodiscard]] const std::vector<Surface>& surfaces() const { return surfaces_; }
  [[nodiscard]] const std::vector<Loop>& loops() const { return loops_; }
  [[nodiscard]] const std::vector<Curve>& curves() const { return curves_; }
  [[nodiscard]] const std::vector<Vertex>& vertices() const { return vertices_; }

  /// Entity by id. @throws InputError naming the entity when the id does not exist.
  [[nodiscard]] const Volume& volume(Id id) const;
  [[nodiscard]] const Shell& shell(Id id) const;
  [[nodiscard]] const Surface& surface(Id id) const;
  [[nodiscard]] const Loop& loop(Id id) const;
  [[nodiscard]] const Curve& curve(Id id) const;
  [[nodiscard]] const Vertex& vertex(Id id) const;

  /// The loops of a surface, outer first, each as its ordered curve uses.
  [[nodiscard]] std::vector<std::vector<CurveUse>> curveUsesBySurfaceLoop(Id surface) const;
  /// Surfaces using a curve (ascending).
  [[nodiscard]] const std::vector<Id>& surfacesOfCurve(Id curve) const;
  /// Curves ending at a vertex (ascending).
  [[nodiscard]] const std::vector<Id>& curvesOfVertex(Id vertex) const;
  /// Outward unit normal of a surface at the point of the surface closest to p.
  /// @throws InputError for an unknown surface; GeometryError when the kernel cannot evaluate it.
  [[nodiscard]] Vec3 surfaceNormalAt(Id surface, Vec3 p) const;

  /// Display triangles of a surface. Only views and renders need them, so they are made on first
  /// use (for every surface at once, in parallel) and shared by every copy of the model; a
  /// command that never draws never pays for them. The first call writes triangulations into
  /// the exact geometry: make it (or prepareDisplay) before other threads use this model.
  /// @throws InputError for an unknown surface.
  [[nodiscard]] const TriangleMesh& displayMesh(Id surface) const;
  /// Makes the display triangles now (see displayMesh).
  void prepareDisplay() const;
  /// Surfaces the display triangulation failed on, one sentence each (makes the triangles).
  [[nodiscard]] const std::vector<std::string>& displayNotes() const;

  [[nodiscard]] const BoundingBox& boundingBox() const { return box_; }
  /// Where the model came from: a file path or "example:NAME".
  [[nodiscard]] const std::string& source() const { return source_; }
  /// Things the import dropped or repaired, one sentence each ("surface 3: degenerate edge ...").
  [[nodiscard]] const std::vector<std::string>& notes() const { return notes_; }

  /// The exact geometry; only engine sources can use it.
  [[nodiscard]] const GeometryKernel* kernel() const { return kernel_.get(); }

 private:
  friend class ModelBuilder;

  std::vector<Volume> volumes_;
  std::vector<Shell> shells_;
  std::vector<Surface> surfaces_;
  std::vector<Loop> loops_;
  std::vector<Curve> curves_;
  std::vector<Vertex> vertices_;
  BoundingBox box_;
  std::string source_;
  std::vector<std::string> notes_;
  std::shared_ptr<const GeometryKernel> kernel_;
};

/// The tight box of a volume: the union of its surfaces' boxes.
[[nodiscard]] BoundingBox volumeBox(const Model& model, const Volume& volume);
/// The curves bounding a surface, every loop's, ascending, each once.
[[nodiscard]] std::vector<Id> surfaceCurves(const Model& model, const Surface& surface);
/// +1 when the surface's stored loops and normals face out of `volume` (its first owner), -1 for
/// the second owner of a merged surface (the same face seen from the other side).
[[nodiscard]] int outwardSense(const Surface& surface, Id volume);
/// Whether any surface is merged between two volumes (merge.h).
[[nodiscard]] bool anyMergedSurface(const Model& model);
/// The volumes whose boundaries hold a curve, ascending, each once.
[[nodiscard]] std::vector<Id> curveVolumes(const Model& model, const Curve& curve);
/// Whether a loop of the surface walks a curve twice (a seam: a cylinder's side, a sphere).
[[nodiscard]] bool periodicSurface(const Model& model, const Surface& surface);

}  // namespace iastudio
