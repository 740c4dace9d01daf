#pragma once
// A linear constraint row on curve intervals, with where it came from and a readable form:
// "surface 4 (map, j): curve 3 + curve 7 = curve 9 + curve 12".

#include <optional>
#include <string>
#include <vector>

#include "iastudio/sense.h"
#include "iastudio/topology.h"

namespace iastudio {

/// What made a row: a scheme (of a surface), the user, a fixed count, or a swept volume.
enum class RowKind {
  MapI,           ///< map, i direction: sum(+i) = sum(-i)              (paper eq. 3)
  MapJ,           ///< map, j direction: sum(+j) = sum(-j)              (paper eq. 4)
  SubmapI,        ///< submap, per loop, i direction                     (paper eq. 3)
  SubmapJ,        ///< submap, per loop, j direction                     (paper eq. 4)
  SubmapOverlap,  ///< submap non-overlap, added as violated (submap_overlap.cpp)
  PaveEven,       ///< paving: the boundary sum is even and at least 4
  TargetEven,     ///< a sweep target (meshed by projection): the boundary sum is even, >= 4
  TriEven,        ///< triprimitive: the boundary sum is even and at least 6
  TriSide,        ///< triprimitive: each side at most the other two minus 2
  LoopMin,        ///< the user's minimum per loop of a surface
  User,           ///< a user constraint ("c2 + c3 >= c4 + 4")
  Fixed,          ///< a hard interval count (only in the reduction)
  SweepPath,      ///< two edge paths between one source and one target are equal (the paper)
  SweepCycle,     ///< a cycle of the collapsed sweep graph sums to 0 (path initialisation)
  SweepOrder,     ///< a blind hole or layer order: at least one layer between two groups
};

/// "map-i", "map-j", "submap-i", "submap-j", "submap-overlap", "pave-even", "target-even",
/// "tri-even", "tri-side", "loop-min", "user", "fixed", "sweep-path", "sweep-cycle", "sweep-order".
[[nodiscard]] std::string rowKindName(RowKind kind);
[[nodiscard]] std::optional<RowKind> parseRowKind(const std::string& name);

struct Term {
  Id curve = 0;
  long coefficient = 0;
  friend bool operator==(const Term& a, const Term& b) {
    return a.curve == b.curve && a.coefficient == b.coefficient;
  }
};

/// Where a row came from.
struct Provenance {
  RowKind kind = RowKind::User;
  EntityKind entityKind = EntityKind::Surface;
  Id entity = 0;      ///< the surface, volume or curve; for a user constraint, its number
  std::string label;  ///< the parenthesised part of the text: "map, j", "pave, even", ...
};

struct ConstraintRow {
  int id = 0;  ///< 1-based within its system
  Provenance origin;
  std::vector<Term> terms;  ///< sorted by curve, no zero coefficients, each curve once
  Sense sense = Sense::Equal;
  long rhs = 0;
  std::string text;  ///< readable form, set by formatRow

  /// The sum of the terms for an assignment (intervals laid out by curve id, see by_id.h).
  [[nodiscard]] __int128 activity(const std::vector<long>& intervals) const;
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
