#pragma once
// A real mesher's verdict on an assignment: the Gmsh export (export.h) is meshed by Gmsh (-1 for
// the curves' counts, -2 for every face), and the meshes are read back and compared with our
// intervals. The comparison finds Gmsh's curves and faces by geometry alone (end vertices and
// mesh nodes lying on our curves; faces by their bounding curves), not by the export's own
// matching, so a wrong match in the export shows up as a disagreement.

#include <string>
#include <vector>

#include "iastudio/constraint_system.h"
#include "iastudio/model_solve.h"

namespace iastudio {

struct GmshCheckOptions {
  std::string gmsh = "gmsh";  ///< the executable (searched in PATH)
  double timeLimitSeconds = 300;
};

struct GmshCheckResult {
  int curves = 0;           ///< ours
  int curvesAgreeing = 0;   ///< found once in Gmsh and carrying exactly our intervals
  int faces = 0;            ///< ours
  int facesAllQuads = 0;    ///< found in Gmsh and meshed with quads only
  int structuredFaces = 0;  ///< mapped faces checked for (sum i) x (sum j) quads
  long quads = 0, triangles = 0, otherElements = 0;  ///< 2D elements of the whole mesh
  double seconds = 0;                                ///< Gmsh's run
  /// Every way the mesh differs from the assignment, each naming our entity ("surface 4: 3
  /// triangles among 40 quads: not all quads", "curve 12: 5 intervals in Gmsh, 6 assigned").
  std::vector<std::string> problems;
  /// Where Gmsh fell short though the assignment holds, reported apart from `problems`: faces
  /// left with triangles although their boundary is even, so an all-quad mesh of them exists
  /// (Blossom recombination of a coarse triangulation can strand corner triangles; such faces
  /// are meshed again with Gmsh's other triangulators and keep their best mesh), faces Gmsh made
  /// no elements on, curves whose count Gmsh's face meshing changed (their count is checked on
  /// Gmsh's 1D mesh), a crash while recombining (then meshed again recombining only the mapped
  /// faces).
  std::vector<std::string> gmshShortfalls;
  /// The assignment holds in the mesh: no problem (shortfalls aside).
  [[nodiscard]] bool passed() const { return problems.empty(); }
  /// Every face all quads as well.
  [[nodiscard]] bool allQuads() const { return passed() && gmshShortfalls.empty(); }
};

/// Exports `solution` for Gmsh into a temporary folder, meshes it there and compares.
/// @throws InputError when the solution has no intervals or the temporary folder cannot be made.
[[nodiscard]] GmshCheckResult checkWithGmsh(const Model& model, const ConstraintSystem& system,
                                            const ModelSolution& solution,
                                            const GmshCheckOptions& options = {});

/// One line: "354 of 354 curves agree; 160 of 160 faces all quads (12 structured); 5,210 quads,
/// 0 triangles; gmsh 7.8 s".
[[nodiscard]] std::string gmshCheckSummary(const GmshCheckResult& result);

}  // namespace iastudio
