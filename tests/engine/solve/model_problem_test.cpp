// The constraint system as the solver's plain problem (model_problem.h).

#include <gtest/gtest.h>

#include "iastudio/examples.h"
#include "iastudio/model_problem.h"

using namespace iastudio;

TEST(ModelProblem, OneVariablePerCurveAndOneRowPerConstraintRow) {
  const Model m = buildExample("through-hole-block");
  Settings settings;
  settings.sweeps[1].direction = Vec3{0, 0, -1};
  const ConstraintSystem system = buildConstraintSystem(m, settings);
  const Problem p = problemFromSystem(m, system);
  EXPECT_EQ(p.variables.size(), m.curves().size());
  // The paved source and the target each give one Even row (even and at least 4); the target
  // has no scheme rows.
  size_t evenRows = 0;
  for (const ProblemRow& r : p.rows) evenRows += r.sense == Sense::Even;
  EXPECT_EQ(evenRows, 2u);
  ASSERT_EQ(p.rows.size(), system.rows.size());
  for (const ConstraintRow& r : system.rows) {
    const ProblemRow& row = p.rows[static_cast<size_t>(r.id - 1)];
    EXPECT_EQ(row.name, r.text);
    ASSERT_EQ(row.terms.size(), r.terms.size());
    for (size_t t = 0; t < r.terms.size(); ++t)
      EXPECT_EQ(curveOfColumn(row.terms[t].first), r.terms[t].curve);
  }
  // Any assignment satisfies the model's rows exactly when it satisfies the problem's.
  std::vector<long> x(m.curves().size(), 4);
  bool modelOk = true;
  for (const ConstraintRow& r : system.rows) modelOk = modelOk && r.satisfiedBy(x);
  EXPECT_EQ(checkSolution(p, x).none(), modelOk);
  EXPECT_EQ(p.variables[0].name, "curve 1");
  EXPECT_DOUBLE_EQ(*p.variables[0].goal, system.curves[1].goal);
}
