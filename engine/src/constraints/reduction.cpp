#include "iastudio/reduction.h"

#include <algorithm>
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <tuple>

#include "iastudio/error.h"

namespace iastudio {

namespace {

using Wide = __int128;

struct WideRow {
  std::vector<std::pair<int, Wide>> terms;  ///< sorted by variable, non-zero
  Wide rhs = 0;
  std::map<size_t, Wide> combination;  ///< original row index -> multiplier (when tracking)
};

Wide absWide(Wide v) { return v < 0 ? -v : v; }
Wide gcdWide(Wide a, Wide b) {
  a = absWide(a), b = absWide(b);
  while (b != 0) {
    const Wide t = a % b;
    a = b, b = t;
  }
  return a;
}

void normalize(WideRow& r, bool track) {
  Wide g = absWide(r.rhs);
  for (const auto& t : r.terms) g = gcdWide(g, t.second);
  if (track)
    for (const auto& c : r.combination) g = gcdWide(g, c.second);
  if (g > 1) {
    for (auto& t : r.terms) t.second /= g;
    r.rhs /= g;
    if (track)
      for (auto& c : r.combination) c.second /= g;
  }
  // Kept within 62 bits, so the next a * r - b * p stays far inside 128 bits.
  const Wide limit = Wide(1) << 62;
  bool tooLarge = absWide(r.rhs) > limit;
  for (const auto& t : r.terms) tooLarge = tooLarge || absWide(t.second) > limit;
  if (track)
    for (const auto& c : r.combination) tooLarge = tooLarge || absWide(c.second) > limit;
  if (tooLarge) throw Error("reduction: coefficients outgrew 64 bits");
}

/// r := a*r - b*p, with a = p's pivot coefficient and b = r's coefficient of the pivot.
void eliminate(WideRow& r, const WideRow& p, Wide a, Wide b, bool track) {
  std::vector<std::pair<int, Wide>> out;
  size_t i = 0, j = 0;
  while (i < r.terms.size() || j < p.terms.size()) {
    if (j == p.terms.size() || (i < r.terms.size() && r.terms[i].first < p.terms[j].first)) {
      out.push_back({r.terms[i].first, a * r.terms[i].second});
      ++i;
    } else if (i == r.terms.size() || p.terms[j].first < r.terms[i].first) {
      out.push_back({p.terms[j].first, -b * p.terms[j].second});
      ++j;
    } else {
      const Wide v = a * r.terms[i].second - b * p.terms[j].second;
      if (v != 0) out.push_back({r.terms[i].first, v});
      ++i, ++j;
    }
  }
  r.terms = std::move(out);
  r.rhs = a * r.rhs - b * p.rhs;
  if (track) {
    for (auto& c : r.combination) c.second *= a;
    for (const auto& [row, m] : p.combination) r.combination[row] -= b * m;
    for (auto it = r.combination.begin(); it != r.combination.end();)
      it = it->second == 0 ? r.combination.erase(it) : std::next(it);
  }
  normalize(r, track);
}

struct Outcome {
  std::vector<size_t> independent, redundant;
  std::optional<WideRow> conflict;
};

Wide coefficientOf(const WideRow& r, int variable) {
  const auto it = std::lower_bound(r.terms.begin(), r.terms.end(), variable,
                                   [](const auto& t, int v) { return t.first < v; });
  return it != r.terms.end() && it->first == variable ? it->second : 0;
}

/// Forward elimination with a sparse pivot per row: among a row's variables the one with a unit
/// coefficient, then in the fewest rows, then the smallest (the first variable every time fills
/// a plate with 3,000 holes to 0.8 s). A pivot row holds no variable of an earlier pivot, so a
/// new row is reduced against the pivots in the order they were made and each step brings in
/// only later pivots' variables.
Outcome run(const std::vector<SparseRow>& rows, bool track) {
  Outcome outcome;
  std::map<int, size_t> uses;  // variable -> rows holding it
  for (const SparseRow& row : rows)
    for (const auto& [v, a] : row.terms) ++uses[v];
  struct Pivot {
    int variable;
    WideRow row;
  };
  std::vector<Pivot> pivots;
  std::map<int, size_t> pivotOf;  // variable -> index in pivots
  std::vector<size_t> due;        // pivots to apply to the row, a min-heap by index
  std::vector<char> queued;
  for (size_t index = 0; index < rows.size(); ++index) {
    WideRow r;
    for (const auto& [v, a] : rows[index].terms) r.terms.push_back({v, a});
    r.rhs = rows[index].rhs;
    if (track) r.combination[index] = 1;
    queued.assign(pivots.size(), 0);
    due.clear();
    auto queuePivotsIn = [&](const WideRow& w) {
      for (const auto& [v, a] : w.terms)
        if (const auto it = pivotOf.find(v); it != pivotOf.end() && !queued[it->second]) {
          queued[it->second] = 1;
          due.push_back(it->second);
          std::push_heap(due.begin(), due.end(), std::greater<>());
        }
    };
    queuePivotsIn(r);
    while (!due.empty()) {
      std::pop_heap(due.begin(), due.end(), std::greater<>());
      const Pivot& p = pivots[due.back()];
      due.pop_back();
      const Wide b = coefficientOf(r, p.variable);
      if (b == 0) continue;
      eliminate(r, p.row, coefficientOf(p.row, p.variable), b, track);
      queuePivotsIn(p.row);
    }
    if (r.terms.empty()) {
      if (r.rhs == 0) {
        outcome.redundant.push_back(index);
        continue;
      }
      outcome.conflict = r;
      return outcome;
    }
    outcome.independent.push_back(index);
    auto rank = [&](const std::pair<int, Wide>& t) {
      return std::make_tuple(absWide(t.second) == 1 ? 0 : 1, uses[t.first], t.first);
    };
    const int best =
        std::min_element(r.terms.begin(), r.terms.end(), [&](const auto& a, const auto& b) {
          return rank(a) < rank(b);
        })->first;
    pivotOf[best] = pivots.size();
    pivots.push_back({best, std::move(r)});
  }
  return outcome;
}

}  // namespace

Reduction reduceEqualities(const std::vector<SparseRow>& rows) {
  Reduction result;
  result.equalityRows = static_cast<int>(rows.size());
  Outcome outcome = run(rows, false);
  if (outcome.conflict) outcome = run(rows, true);  // again, remembering combinations
  for (size_t i : outcome.independent) result.independent.push_back(rows[i].id);
  for (size_t i : outcome.redundant) result.redundant.push_back(rows[i].id);
  if (outcome.conflict) {
    // The combination reads 0 = rhs with rhs != 0.
    result.conflictValue = static_cast<long>(outcome.conflict->rhs);
    for (const auto& [index, m] : outcome.conflict->combination) {
      result.conflict.push_back(rows[index].id);
      result.conflictText += rows[index].text + "\n";
    }
  }
  return result;
}

}  // namespace iastudio
