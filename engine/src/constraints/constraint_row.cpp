#include "iastudio/constraint.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>

#include "iastudio/by_id.h"
#include "iastudio/error.h"

namespace iastudio {

namespace {
struct KindName {
  RowKind kind;
  const char* name;
};
constexpr KindName kKindNames[] = {
    {RowKind::MapI, "map-i"},
    {RowKind::MapJ, "map-j"},
    {RowKind::SubmapI, "submap-i"},
    {RowKind::SubmapJ, "submap-j"},
    {RowKind::SubmapOverlap, "submap-overlap"},
    {RowKind::PaveEven, "pave-even"},
    {RowKind::TargetEven, "target-even"},
    {RowKind::TriEven, "tri-even"},
    {RowKind::TriSide, "tri-side"},
    {RowKind::LoopMin, "loop-min"},
    {RowKind::User, "user"},
    {RowKind::Fixed, "fixed"},
    {RowKind::SweepPath, "sweep-path"},
    {RowKind::SweepCycle, "sweep-cycle"},
    {RowKind::SweepOrder, "sweep-order"},
};
}  // namespace

std::string rowKindName(RowKind kind) {
  for (const KindName& k : kKindNames)
    if (k.kind == kind) return k.name;
  return "?";
}

std::optional<RowKind> parseRowKind(const std::string& name) {
  for (const KindName& k : kKindNames)
    if (name == k.name) return k.kind;
  return std::nullopt;
}

__int128 ConstraintRow::activity(const std::vector<long>& intervals) const {
  __int128 sum = 0;
  for (const Term& t : terms)
    sum += static_cast<__int128>(t.coefficient) * intervalOf(intervals, t.curve);
  return sum;
}

bool ConstraintRow::satisfiedBy(const std::vector<long>& intervals) const {
  return senseHolds(sense, activity(intervals), rhs);
}

std::vector<Term> normalizeTerms(std::vector<Term> terms) {
  std::map<Id, long> sum;
  for (const Term& t : terms) sum[t.curve] += t.coefficient;
  std::vector<Term> result;
  for (const auto& [curve, c] : sum)
    if (c != 0) result.push_back({curve, c});
  return result;
}

std::string formatOrigin(const Provenance& origin) {
  if (origin.kind == RowKind::User) return "user constraint " + std::to_string(origin.entity);
  std::string text = displayName(origin.entityKind, origin.entity);
  if (!origin.label.empty()) text += " (" + origin.label + ")";
  return text;
}

namespace {
std::string side(const std::vector<Term>& terms, long constant, bool positive) {
  std::string text;
  for (const Term& t : terms) {
    if ((t.coefficient > 0) != positive) continue;
    const long c = positive ? t.coefficient : -t.coefficient;
    if (!text.empty()) text += " + ";
    if (c != 1) text += std::to_string(c) + " ";
    text += "curve " + std::to_string(t.curve);
  }
  if (constant != 0) text += (text.empty() ? "" : " + ") + std::to_string(constant);
  return text.empty() ? "0" : text;
}
}  // namespace

std::string formatRow(const ConstraintRow& row) {
  const std::string prefix = formatOrigin(row.origin) + ": ";
  if (row.sense == Sense::Even)
    return prefix + side(row.terms, 0, true) + " is even and at least " +
           std::to_string(row.rhs + 4);
  // Constants go to the side that keeps them positive.
  const std::string left = side(row.terms, row.rhs < 0 ? -row.rhs : 0, true);
  const std::string right = side(row.terms, row.rhs > 0 ? row.rhs : 0, false);
  return prefix + left + " " + senseName(row.sense) + " " + right;
}

}  // namespace iastudio
