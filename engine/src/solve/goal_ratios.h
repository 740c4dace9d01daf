#pragma once
// Private: a search variable's goals as one objective (ratio.h): its members' ratios at a value,
// the value within a domain whose sorted ratios are lexicographically smallest, and the values
// that keep every ratio under a cap. A member's ratio is unimodal in X (scale is +-1), so their
// maximum is quasi-convex: one valley, found by ternary search.

#include <utility>
#include <vector>

#include "solve/search_problem.h"

namespace iastudio {

/// Appends the members' ratios at value x (unsorted).
void appendRatios(const SearchVariable& v, long x, std::vector<double>& out);
/// The largest member ratio at x (1 for a variable without goals: it never limits anything).
[[nodiscard]] double maxRatio(const SearchVariable& v, long x);
/// -1 when the members' sorted ratios at a are lexicographically smaller than at b, 1 when
/// larger, 0 when equal (compareRatioVectors; no allocation for a single goal).
[[nodiscard]] int compareValues(const SearchVariable& v, long a, long b);
/// The members' ratios at x, decreasing.
[[nodiscard]] std::vector<double> sortedRatios(const SearchVariable& v, long x);

/// The best value in [lo, hi] of the given parity (-1 any): smallest sorted ratios, ties to the
/// value nearest the middle of the goals, then the smaller. A variable without goals takes the
/// value nearest 0. Requires a non-empty domain.
[[nodiscard]] long bestValue(const SearchVariable& v, long lo, long hi, int parity);

/// The values X with every member ratio at most `cap` (may be empty: lo > hi).
[[nodiscard]] std::pair<long, long> valuesUnderCap(const SearchVariable& v, double cap);

/// lo rounded up and hi down to `parity` (-1: unchanged).
[[nodiscard]] std::pair<long, long> withParity(long lo, long hi, int parity);

}  // namespace iastudio
