#include "surface/submap_soundness.h"

#include <algorithm>
#include <map>

#include "iastudio/scheme_rows.h"
#include "iastudio/solver.h"
#include "iastudio/submap_overlap.h"

namespace iastudio {

namespace {
constexpr int kRounds = 20;               // non-overlap rows added at most
constexpr double kSecondsPerRound = 0.2;  // a face's rows are small: milliseconds in practice
}  // namespace

std::optional<std::string> submapCannotHold(const Model& model, const SurfaceAnalysis& analysis) {
  SurfaceAnalysis submap = analysis;
  submap.scheme = Scheme::Submap;
  const std::vector<ConstraintRow> rows = surfaceRows(model, submap, nullptr, 1);
  Problem p;
  p.name = displayName(EntityKind::Surface, analysis.surface) + " as a submap";
  std::map<Id, int> column;
  double total = 0;
  for (const LoopLabels& l : analysis.loops)
    for (const CurveUse& u : model.loop(l.loop).uses) {
      if (column.count(u.curve)) continue;
      column[u.curve] = static_cast<int>(p.variables.size());
      ProblemVariable v;
      v.name = displayName(EntityKind::Curve, u.curve);
      p.variables.push_back(v);
      total += model.curve(u.curve).length;
    }
  // Goals in proportion to the lengths (about 4 intervals on an average curve), so the answers
  // look like the face and non-overlap rows are rarely needed.
  const double mean = total / static_cast<double>(std::max<size_t>(1, p.variables.size()));
  for (const auto& [curve, j] : column)
    p.variables[static_cast<size_t>(j)].goal =
        std::max(1.0, 4 * model.curve(curve).length / std::max(mean, 1e-12));
  auto add = [&](const ConstraintRow& r) {
    ProblemRow row;
    for (const Term& t : r.terms) row.terms.push_back({column.at(t.curve), t.coefficient});
    row.sense = r.sense;
    row.rhs = r.rhs;
    row.name = r.text;
    p.rows.push_back(std::move(row));
  };
  for (const ConstraintRow& r : rows) add(r);
  SolveOptions options;
  options.timeLimitSeconds = kSecondsPerRound;
  options.threads = 1;
  for (int round = 0; round <= kRounds; ++round) {
    const SolveResult r = solveProblem(p, options);
    if (r.status == SolveStatus::Infeasible) {
      std::string why;
      for (int k : r.conflictRows)
        why += (why.empty() ? "" : "; ") + p.rows[static_cast<size_t>(k)].name;
      return why.empty() ? r.explanation : why;
    }
    if (r.x.empty()) return std::nullopt;  // undecided
    std::vector<long> intervals(model.curves().size(), 1);
    for (const auto& [curve, j] : column)
      intervals[static_cast<size_t>(curve - 1)] = r.x[static_cast<size_t>(j)];
    const std::optional<ConstraintRow> overlap = findSubmapOverlap(model, submap, intervals);
    if (!overlap) return std::nullopt;
    add(*overlap);
  }
  return std::nullopt;
}

}  // namespace iastudio
