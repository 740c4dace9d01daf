#pragma once
// Hand-off to meshers: a Cubit journal and a Gmsh .geo that carry the assigned intervals.
// Entities are found in the other tool by geometry, never by assuming its ids equal ours.

#include <string>
#include <vector>

#include "iastudio/constraint_system.h"
#include "iastudio/model_solve.h"

namespace iastudio {

/// Gmsh: merges `geometryPath` (BREP or STEP, OpenCASCADE kernel) and finds every curve by
/// geometry: the Gmsh curves between our end vertices (within our curve's own volume where
/// several volumes touch), not already taken, nearest our box (Gmsh's boxes of B-splines and
/// tolerant edges are loose, so they are never required to equal ours); it gets `Transfinite
/// Curve = intervals + 1`. Every mapped surface (and every submapped one with four corners) is
/// found as the surface bounded by exactly those curves and made transfinite, except periodic
/// faces (a seam used twice), which Gmsh cannot make transfinite; on a face with side vertices
/// the export names our 4 corners. Every face is asked for quads: Blossom recombination, which
/// keeps the curves' counts. An Error names how many curves were not found.
[[nodiscard]] std::string gmshGeo(const Model& model, const ConstraintSystem& system,
                                  const std::vector<long>& intervals,
                                  const std::string& geometryPath);

/// Cubit: imports `stepPath`, then `curve N interval K` (+ firmness), surface schemes and sweep
/// designations. Cubit numbers entities of a STEP import in file order, as we do for faces; the
/// journal names our ids and, as a comment, each curve's midpoint to check them by.
[[nodiscard]] std::string cubitJournal(const Model& model, const ConstraintSystem& system,
                                       const std::vector<long>& intervals,
                                       const std::string& stepPath);

/// The solve --json document: status, seconds, per curve id, midpoint, length, goal, firmness
/// and intervals (null when there is no solution), every row with whether it holds, the
/// non-overlap rows the solve added, and the sweeps' linking sets, groups and paths.
[[nodiscard]] std::string solutionJson(const Model& model, const ConstraintSystem& system,
                                       const ModelSolution& solution);

/// Writes `format` ("cubit", "gmsh" or "json") to `output` atomically. Gmsh reads the model's
/// own shape as BREP written beside the output (output + ".brep": the same shape, so the same
/// ids, whatever the model came from). Cubit reads STEP: a plain STEP model's own (absolute)
/// path; for a built-in example, a BREP file or a gzipped STEP, a STEP written beside the output
/// (output + ".step"). @throws InputError naming the path that cannot be written; nothing is
/// then overwritten.
/// @throws InputError too when the solution has no intervals.
void exportIntervals(const Model& model, const ConstraintSystem& system,
                     const ModelSolution& solution, const std::string& format,
                     const std::string& output);

}  // namespace iastudio
