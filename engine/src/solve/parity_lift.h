#pragma once
// Private: parity rows turned into a lattice coset, for a first point where dives thrash on them
// (a paved face ties curves of every direction into one long row; an assembly's thousands of
// them left parts of 17,800 variables with no point in 20 s, even with every bound dropped,
// where doubling any point of the equalities is one).
//
// The residue r = x mod 2 of every integer point x solves, over GF(2), each parity row (its
// odd-coefficient terms sum to its residue), each equality (to its right-hand side), and each
// variable whose domain is one value or whose parity is set. For the converse the equalities
// are taken in reduced row echelon form with unit pivots (equality_elimination.h, whose gcd
// division finds that x1 + x2 = x3 + x4 and x1 + x3 = x2 + x4 force x1 = x4, which their sum mod
// 2 misses): then any solution r is the residue of an integer point of the equalities, and the
// points x = r + 2y are those of a problem over y with no parity at all: each domain and row
// range halves (lo <= s + 2 sum(a y) <= hi with s = sum(a r)) and every parity holds by
// construction. So: solve the GF(2) system (sparse elimination, each free variable at the
// parity of a reference point), then search the coarse problem, where dives are as easy as on a
// parity-free one. A GF(2) system with no solution proves that no integer point exists (under a
// cap: none under it); a coarse problem with none says only that this residue has none.

#include <vector>

#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

/// One GF(2) equation: the sum of `vars` (sorted, distinct) is `rhs`.
struct ParityEquation {
  std::vector<int> vars;
  int rhs = 0;
};

/// The problem's parity rows and its equalities in reduced form (made once per problem: the
/// elimination does not depend on a cap), mod 2, over the problem's variables.
[[nodiscard]] std::vector<ParityEquation> parityEquations(const SearchProblem& problem);

struct ParityLift {
  /// Proved: no integer point (under the cap): the domains' bound propagation or the parities
  /// mod 2 contradict.
  bool contradiction = false;
  bool empty = false;        ///< some coarse domain or row is empty: no point with this r
  std::vector<int> residue;  ///< r, per variable
  SearchProblem coarse;      ///< over y with x = r + 2y: no parity rows or parities
};

/// The lift of `problem` (with `equations` from parityEquations) with every ratio capped at
/// `cap` (infinity: no cap), each variable the elimination leaves free at the parity of
/// `reference` (a value per variable, e.g. the goals' best values). Coarse goals are halved: a
/// goal g at column value c becomes g / 2 at c / 2 (rounded up), so a dive on the coarse
/// problem still heads for the goals. Each choice of a residue is propagated over
/// `propagated` where given: the problem in a stronger equivalent form whose first variables are
/// the problem's (its equalities eliminated: combined rows see conflicts the rows alone miss).
[[nodiscard]] ParityLift liftParities(const SearchProblem& problem,
                                      const std::vector<ParityEquation>& equations,
                                      const std::vector<long>& reference, double cap,
                                      const SearchProblem* propagated = nullptr,
                                      const SearchLimits* limits = nullptr);

/// x = r + 2y.
[[nodiscard]] std::vector<long> liftedPoint(const ParityLift& lift, const std::vector<long>& y);

/// The coarse point nearest x: y = (x - r) / 2, rounded down.
[[nodiscard]] std::vector<long> coarsePoint(const ParityLift& lift, const std::vector<long>& x);

}  // namespace iastudio
