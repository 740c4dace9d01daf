#pragma once
// An interval-assignment problem as plain data, independent of geometry: integer variables with
// bounds and optional real goals, and rows over them (the ia-problem/1
// format, docs/problem-format.md; problem_json.h reads and writes it). The solver works on this and
// knows nothing of models; model_problem.h makes a model's constraint system into one.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "iastudio/ratio.h"
#include "iastudio/sense.h"

namespace iastudio {

struct ProblemVariable {
  std::optional<long> lo = 1;  ///< nullopt: unbounded
  std::optional<long> hi;
  std::optional<double> goal;  ///< > 0; nullopt: no goal (auxiliary variable)
  std::string name;            ///< "curve 12", or "x12" for files
};

struct ProblemRow {
  std::vector<std::pair<int, long>> terms;  ///< (0-based column, coefficient), columns ascending
  Sense sense = Sense::Equal;
  long rhs = 0;
  std::string name;  ///< the readable row, or "row 7" for files
};

struct Problem {
  std::string name;
  std::vector<ProblemVariable> variables;
  std::vector<ProblemRow> rows;
};

/// Whether a row holds at x (128-bit sums: no overflow).
[[nodiscard]] bool rowHolds(const ProblemRow& row, const std::vector<long>& x);

/// Independent check of a vector against every row and bound.
struct Violations {
  std::vector<int> rows;       ///< indices of rows that fail
  std::vector<int> variables;  ///< indices of variables out of bounds
  [[nodiscard]] bool none() const { return rows.empty() && variables.empty(); }
};
/// @throws InputError when x does not have one value per variable.
[[nodiscard]] Violations checkSolution(const Problem& problem, const std::vector<long>& x);

/// f_j = x/g above the goal, g/x below it (ratio.h), for variables with a goal, sorted in
/// decreasing order; +infinity where x <= 0.
[[nodiscard]] std::vector<double> ratioVector(const Problem& problem, const std::vector<long>& x);

}  // namespace iastudio
