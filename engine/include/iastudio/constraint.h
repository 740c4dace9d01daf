#pragma once
// A linear constraint row on curve intervals, with where it came from and a readable form:
// "surface 4 (map, j): curve 3 + curve 7 = curve 9 + curve 12".

#include <string>
#include <vector>

#include "iastudio/topology.h"

namespace iastudio {

/// `Even`: the sum of the terms is an even number (the solver adds an integer helper k with
/// sum = 2k); its rhs is unused.
enum class RowSense { Equal, LessEqual, GreaterEqual, Even };

/// "=", "<=", ">=", "even".
[[nodiscard]] std::string senseName(RowSense sense);

struct Term {
  Id curve = 0;
  long coefficient = 0;
  friend bool operator==(const Term& a, const Term& b) {
    return a.curve == b.curve && a.coefficient == b.coefficient;
  }
};

/// Where a row came from.
struct Provenance {
  std::string kind;  ///< map-i, map-j, submap-i, submap-j, submap-overlap, pave-even, pave-min,
                     ///< tri-even, tri-min, tri-side, loop-min, user, ...
  EntityKind entityKind = EntityKind::Surface;
  Id entity = 0;      ///< the surface, volume or user-constraint number
  std::string label;  ///< the parenthesised part of the text: "map, j", "pave, even", ...
};

struct ConstraintRow {
  int id = 0;  ///< 1-based within its system
  Provenance origin;
  std::vector<Term> terms;  ///< sorted by curve, no zero coefficients, each curve once
  RowSense sense = RowSense::Equal;
  long rhs = 0;
  std::string text;  ///< readable form, set by formatRow

  /// Left side minus right side for an assignment (intervals indexed by curve id - 1).
  [[nodiscard]] long activity(const std::vector<long>& intervals) const;
  /// Whether an assignment satisfies the row.
  [[nodiscard]] bool satisfiedBy(const std::vector<long>& intervals) const;
};

/// Adds up coefficients per curve, drops zeros and sorts by curve id.
[[nodiscard]] std::vector<Term> normalizeTerms(std::vector<Term> terms);

/// The readable form: the origin, then positive terms on the left and negative ones moved to the
/// right: "surface 4 (map, j): curve 3 + curve 7 = curve 9 + curve 12".
[[nodiscard]] std::string formatRow(const ConstraintRow& row);
/// The origin's prefix alone: "surface 4 (map, j)" or "user constraint 2".
[[nodiscard]] std::string formatOrigin(const Provenance& origin);

/// Parses a user constraint such as "c2 + c3 >= c4 + c5 + 4" or "2*curve 7 = curve 9"
/// (curves as cN or curve N, whole coefficients, =, <= or >=).
/// @throws InputError quoting the text and naming the problem or the missing curve.
[[nodiscard]] ConstraintRow parseUserConstraint(const std::string& text, int number,
                                                const Model& model);

}  // namespace iastudio
