#pragma once
// An interval-assignment problem as plain data, independent of geometry: the `ia-problem/1`
// format of shared/benchmarks/FORMAT.md. Integer variables with bounds and optional real goals,
// and rows over them. The solver (a later module) works on this; models become problems through
// problemFromSystem.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "iastudio/constraint_system.h"

namespace iastudio {

/// `Even`: sum - rhs is an even number of at least 4 (sum = rhs + 2k, k >= 2).
enum class ProblemSense { Equal, LessEqual, GreaterEqual, Even };

struct ProblemVariable {
  std::optional<long> lo = 1;  ///< nullopt: unbounded
  std::optional<long> hi;
  std::optional<double> goal;  ///< > 0; nullopt: no goal (auxiliary variable)
  std::string name;            ///< "curve 12", or "x12" for files
};

struct ProblemRow {
  std::vector<std::pair<int, long>> terms;  ///< (0-based column, coefficient), columns ascending
  ProblemSense sense = ProblemSense::Equal;
  long rhs = 0;
  std::string name;  ///< the readable row, or "row 7" for files
};

struct Problem {
  std::string name;
  std::vector<ProblemVariable> variables;
  std::vector<ProblemRow> rows;
};

/// Parses an ia-problem/1 document. Unknown fields are ignored (as the format asks).
/// @throws InputError naming `origin`, the field and the index: bad JSON, wrong types, columns out
///         of range or repeated, NaN or non-positive goals, crossed bounds, unknown senses.
[[nodiscard]] Problem parseProblemJson(const std::string& text, const std::string& origin);
/// Reads a file (plain or gzipped). @throws InputError.
[[nodiscard]] Problem readProblemFile(const std::string& path);
[[nodiscard]] std::string problemToJson(const Problem& problem);
/// A solution vector: a JSON array with one integer per variable, plain or gzipped (the
/// iia-solutions files of shared/benchmarks). @throws InputError.
[[nodiscard]] std::vector<long> readSolutionFile(const std::string& path);

/// Independent check of a vector against every row and bound.
struct Violations {
  std::vector<int> rows;       ///< indices of rows that fail
  std::vector<int> variables;  ///< indices of variables out of bounds
  [[nodiscard]] bool none() const { return rows.empty() && variables.empty(); }
};
[[nodiscard]] Violations checkSolution(const Problem& problem, const std::vector<long>& x);

/// One variable's ratio (FORMAT.md): x/g at or above the goal, g/x below it, +infinity at x <= 0.
[[nodiscard]] double goalRatio(double goal, long x);
/// f_j = x/g above the goal, g/x below it (FORMAT.md), for variables with a goal, sorted in
/// decreasing order; +infinity where x <= 0.
[[nodiscard]] std::vector<double> ratioVector(const Problem& problem, const std::vector<long>& x);
/// -1 when a is lexicographically smaller (better) than b, 1 when larger, 0 when equal within a
/// relative tolerance.
[[nodiscard]] int compareRatioVectors(const std::vector<double>& a, const std::vector<double>& b,
                                      double tolerance = 1e-9);

/// The model's problem: one variable per curve (goal, bounds; a hard count fixes both bounds) and
/// one row per constraint row; a surface's "even" and "at least 4" rows become one Even row.
[[nodiscard]] Problem problemFromSystem(const Model& model, const ConstraintSystem& system);

}  // namespace iastudio
