#pragma once
// `solve --report report.html`: one static page a meshing engineer can read or send without the
// tool: the status and largest ratio, the histogram of f (inline SVG, the GUI's Quality bins),
// the worst curves with what limits each (curve_limits.h), and every curve's goal and count.

#include <string>

#include "iastudio/constraint_system.h"
#include "iastudio/model_solve.h"

namespace iastudio {

/// How many of the worst curves get their limits listed.
constexpr size_t kReportWorstCurves = 20;

/// The page, self-contained (no scripts, no external files); every text from the model is
/// HTML-escaped.
[[nodiscard]] std::string solveReportHtml(const Model& model, const ConstraintSystem& system,
                                          const ModelSolution& solution);

}  // namespace iastudio
