// A model's constraint system as a plain problem (model_problem.h).

#include "iastudio/model_problem.h"

namespace iastudio {

Problem problemFromSystem(const Model& model, const ConstraintSystem& system) {
  Problem p;
  p.name = model.source();
  for (const CurveGoal& g : system.curves) {
    ProblemVariable v;
    v.lo = g.lo;
    v.hi = g.hi;
    v.goal = g.goal;
    v.name = displayName(EntityKind::Curve, g.curve);
    p.variables.push_back(v);
  }
  for (const ConstraintRow& r : system.rows) {
    ProblemRow row;
    for (const Term& t : r.terms) row.terms.push_back({columnOf(t.curve), t.coefficient});
    row.sense = r.sense;
    row.rhs = r.rhs;
    row.name = r.text;
    p.rows.push_back(row);
  }
  return p;
}

}  // namespace iastudio
