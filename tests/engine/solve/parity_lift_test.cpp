// The parity lift (solve/parity_lift.h): the residue mod 2 it picks, and the coarse problem over
// y with x = r + 2y, checked against enumeration on random problems with parity rows.

#include "solve/parity_lift.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <random>

#include "solve/goal_ratios.h"
#include "support/search_enumeration.h"
#include "support/search_variables.h"

using namespace iastudio;

namespace {

ParityLift lift(const SearchProblem& p, const std::vector<long>& reference, double cap = INFINITY) {
  return liftParities(p, parityEquations(p), reference, cap);
}

/// Every point of the problem's finite domains that keeps its rows.
std::vector<std::vector<long>> allPoints(const SearchProblem& p) {
  std::vector<std::vector<long>> out;
  std::vector<long> x(p.vars.size());
  std::function<void(size_t)> walk = [&](size_t j) {
    if (j == x.size()) {
      if (satisfies(p, x)) out.push_back(x);
      return;
    }
    for (long v = p.vars[j].lo; v <= p.vars[j].hi; ++v) x[j] = v, walk(j + 1);
  };
  walk(0);
  return out;
}

}  // namespace

TEST(ParityLift, EqualitiesInReducedFormGiveTheResiduesTheirIntegerPointsHave) {
  // x0 + x1 = x2 + x3 and x0 + x2 = x1 + x3: both are x0 + x1 + x2 + x3 = 0 mod 2, which allows
  // x0 odd and x3 even; but over the integers they force x0 = x3 and x1 = x2.
  SearchProblem p;
  for (int i = 0; i < 4; ++i) p.vars.push_back(test::withGoal(3, 1, 9));
  p.rows.push_back({{{0, 1}, {1, 1}, {2, -1}, {3, -1}}, 0, 0, false, 0});
  p.rows.push_back({{{0, 1}, {1, -1}, {2, 1}, {3, -1}}, 0, 0, false, 0});
  for (const std::vector<long>& reference :
       {std::vector<long>{1, 2, 2, 2}, {2, 1, 2, 1}, {1, 1, 1, 2}, {2, 2, 2, 1}}) {
    const ParityLift l = lift(p, reference);
    ASSERT_FALSE(l.contradiction);
    ASSERT_FALSE(l.empty);
    EXPECT_EQ(l.residue[0], l.residue[3]);
    EXPECT_EQ(l.residue[1], l.residue[2]);
  }
}

TEST(ParityLift, SmallSumsPickTheResidueOfTheirOnlyPoints) {
  // x0 = x1 + x2 with x0 <= 3 and every x >= 1: all three even is allowed mod 2 but needs
  // x0 >= 4; the lift must leave room for x0 = 2 (1 + 1) or 3 (1 + 2).
  SearchProblem p;
  p.vars = {test::withGoal(2, 1, 3), test::withGoal(2, 1, 1000), test::withGoal(2, 1, 1000)};
  p.rows.push_back({{{0, 1}, {1, -1}, {2, -1}}, 0, 0, false, 0});
  const ParityLift l = lift(p, {2, 2, 2});
  ASSERT_FALSE(l.contradiction);
  ASSERT_FALSE(l.empty);
  EXPECT_FALSE(allPoints(l.coarse).empty());
}

TEST(ParityLift, ContradictoryParitiesAreAProof) {
  // A paved triangle of curves tied equal (x0 = x1 = x2): its sum 3 x0 is even only for x0
  // even, which x0 = 1 forbids; and two paved faces whose sums differ by one curve fixed at 1.
  SearchProblem p;
  p.vars = {test::withGoal(1, 1, 1), test::withGoal(2, 1, 9), test::withGoal(2, 1, 9)};
  p.rows.push_back({{{0, 1}, {1, -1}}, 0, 0, false, 0});
  p.rows.push_back({{{1, 1}, {2, -1}}, 0, 0, false, 0});
  SearchRow paved{{{0, 1}, {1, 1}, {2, 1}}, 4, kOpenRow, true, 0};
  p.rows.push_back(paved);
  EXPECT_TRUE(lift(p, {1, 1, 1}).contradiction);
}

TEST(ParityLift, CoarsePointsAreExactlyThePointsOfTheResidueOn400RandomProblems) {
  // For every lift that is neither a contradiction nor empty: y is a point of the coarse
  // problem exactly when r + 2y is a point of the problem; a contradiction only where the
  // problem has no point. Capped lifts too: their points are those under the cap.
  std::mt19937 rng(2412);
  auto uniform = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  int lifted = 0, contradictions = 0, empty = 0, points = 0;
  for (int trial = 0; trial < 400; ++trial) {
    SearchProblem p;
    const int n = uniform(2, 6);
    for (int j = 0; j < n; ++j) {
      const long lo = uniform(0, 2);
      p.vars.push_back(test::withGoal(uniform(1, 8) + 0.5 * uniform(0, 1), lo,
                                      lo + (uniform(0, 5) == 0 ? 0 : uniform(1, 7))));
    }
    const int rows = uniform(1, 4);
    for (int i = 0; i < rows; ++i)
      if (auto row = test::randomSearchRow(uniform, n, uniform(0, 2) == 0 ? 2 : 1, 0, 12))
        p.rows.push_back(*row);
    std::vector<long> reference(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) reference[static_cast<size_t>(j)] = uniform(0, 9);
    const double cap = uniform(0, 2) == 0 ? 1.0 + 0.5 * uniform(1, 4) : INFINITY;
    const ParityLift l = lift(p, reference, cap);
    // The problem's points under the cap.
    std::vector<std::vector<long>> under;
    for (const auto& x : allPoints(p)) {
      bool keeps = true;
      for (int j = 0; j < n; ++j)
        keeps = keeps && maxRatio(p.vars[static_cast<size_t>(j)], x[static_cast<size_t>(j)]) <= cap;
      if (keeps) under.push_back(x);
    }
    if (l.contradiction) {
      ++contradictions;
      EXPECT_TRUE(under.empty()) << "trial " << trial;
      continue;
    }
    if (l.empty) {
      ++empty;
      continue;
    }
    ++lifted;
    std::vector<std::vector<long>> ofResidue;
    for (const auto& x : under) {
      bool same = true;
      for (int j = 0; j < n; ++j)
        same = same && ((x[static_cast<size_t>(j)] & 1) == l.residue[static_cast<size_t>(j)]);
      if (same) ofResidue.push_back(x);
    }
    std::vector<std::vector<long>> fromCoarse;
    for (const auto& y : allPoints(l.coarse)) fromCoarse.push_back(liftedPoint(l, y));
    EXPECT_EQ(fromCoarse, ofResidue) << "trial " << trial;
    for (const auto& x : ofResidue) EXPECT_EQ(liftedPoint(l, coarsePoint(l, x)), x);
    points += static_cast<int>(fromCoarse.size());
  }
  std::cout << lifted << " lifted (" << points << " points), " << contradictions
            << " contradictions, " << empty << " empty\n";
  EXPECT_GT(lifted, 100);
  EXPECT_GT(contradictions, 5);
}
