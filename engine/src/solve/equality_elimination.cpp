#include "solve/equality_elimination.h"

#include <algorithm>
#include <iterator>
#include <numeric>

#include "solve/sorted_terms.h"

namespace iastudio {

namespace {

// Coefficients past this stop the elimination (the rest stays as it is).
constexpr long kLargestCoefficient = 1L << 20;

struct Row {
  Terms terms;  // sorted by variable, no zero coefficient
  __int128 lo, hi;
  bool even;
  int residue;
};

bool open(__int128 b) { return b <= -kOpenRow || b >= kOpenRow; }

}  // namespace

Eliminated eliminateEqualities(const SearchProblem& p, bool keepOriginalRows,
                               size_t longestPivotRow) {
  Eliminated out;
  out.problem.vars = p.vars;
  out.originalVariables = p.vars.size();
  std::vector<Row> rows;
  rows.reserve(p.rows.size());
  for (const SearchRow& r : p.rows) {
    Row w{sortedTerms(r.terms), r.lo, r.hi, r.even, r.residue};
    if (w.even) {
      // sum - 2 k = residue, with the row's range on k.
      SearchVariable k;
      const __int128 res = w.residue;
      k.lo = open(w.lo) ? -kNoBound : static_cast<long>(-floorDiv(res - w.lo, 2));
      k.hi = open(w.hi) ? kNoBound : static_cast<long>(floorDiv(w.hi - res, 2));
      const int index = static_cast<int>(out.problem.vars.size());
      out.problem.vars.push_back(k);
      w.terms.push_back({index, -2});  // the largest variable so far: the terms stay sorted
      w.lo = w.hi = res;
      w.even = false;
      w.residue = 0;
    }
    rows.push_back(std::move(w));
  }
  std::vector<Row> original = keepOriginalRows ? rows : std::vector<Row>{};
  const size_t n = out.problem.vars.size();
  out.dependent.assign(n, 0);
  // The rows each variable is in: rowsOf may hold rows a variable has left since (checked
  // where read), uses counts exactly.
  std::vector<std::vector<int>> rowsOf(n);
  std::vector<size_t> uses(n, 0);
  for (const Row& row : rows)
    for (const auto& [k, a] : row.terms) ++uses[static_cast<size_t>(k)];
  for (size_t k = 0; k < n; ++k) rowsOf[k].reserve(uses[k]);  // one allocation each
  for (size_t r = 0; r < rows.size(); ++r)
    for (const auto& [k, a] : rows[r].terms)
      rowsOf[static_cast<size_t>(k)].push_back(static_cast<int>(r));
  // Equalities, shortest first: short rows make sparse pivots.
  std::vector<int> order;
  for (size_t r = 0; r < rows.size(); ++r)
    if (!rows[r].even && !open(rows[r].lo) && rows[r].lo == rows[r].hi)
      order.push_back(static_cast<int>(r));
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return rows[static_cast<size_t>(a)].terms.size() < rows[static_cast<size_t>(b)].terms.size();
  });
  bool growing = true;
  std::vector<char> settled(rows.size(), 0);
  Terms sum;  // scratch for row -= m pivotRow
  // Pivots on row r when it has a unit coefficient and is at most `longest` long; true when the
  // row needs nothing more (pivoted on, emptied or divided into a contradiction).
  auto pivotOn = [&](int r, size_t longest) {
    Row& pivotRow = rows[static_cast<size_t>(r)];
    if (pivotRow.terms.empty()) return true;
    // An equality's integer points are those of the row divided by its coefficients' gcd (none
    // when the gcd does not divide the right-hand side): a paved face's "2 a + 2 b - 2 k = 0",
    // after its curves are eliminated, becomes a + b - k = 0 with unit pivots.
    long g = 0;
    for (const auto& [k, a] : pivotRow.terms) g = std::gcd(g, a < 0 ? -a : a);
    if (g > 1) {
      if (pivotRow.lo % g != 0) {
        out.infeasible = true;
        return true;
      }
      for (auto& [k, a] : pivotRow.terms) a /= g;
      pivotRow.lo /= g, pivotRow.hi = pivotRow.lo;
    }
    if (pivotRow.terms.size() > longest) return false;
    int pivot = -1;
    size_t fewest = 0;
    for (const auto& [k, a] : pivotRow.terms) {
      if ((a != 1 && a != -1) || out.dependent[static_cast<size_t>(k)]) continue;
      if (pivot < 0 || uses[static_cast<size_t>(k)] < fewest)
        pivot = k, fewest = uses[static_cast<size_t>(k)];
    }
    if (pivot < 0) return false;
    const long s = coefficientOf(pivotRow.terms, pivot);
    const __int128 b = pivotRow.lo;
    out.dependent[static_cast<size_t>(pivot)] = 1;
    std::vector<int> others = std::move(rowsOf[static_cast<size_t>(pivot)]);
    std::sort(others.begin(), others.end());
    others.erase(std::unique(others.begin(), others.end()), others.end());
    for (int o : others) {
      if (o == r) continue;
      Row& row = rows[static_cast<size_t>(o)];
      const long c = coefficientOf(row.terms, pivot);
      if (c == 0) continue;  // a row the pivot has left
      // row -= c s pivotRow, merging the two sorted term lists
      const long m = c * s;
      sum.clear();
      auto i = row.terms.begin();
      for (const auto& [k, a] : pivotRow.terms) {
        for (; i != row.terms.end() && i->first < k; ++i) sum.push_back(*i);
        const bool shared = i != row.terms.end() && i->first == k;
        const long t = (shared ? i->second : 0) - m * a;
        if (shared) ++i;
        if (t > kLargestCoefficient || t < -kLargestCoefficient) growing = false;
        if (t != 0) sum.push_back({k, t});
        if (t == 0 && shared) {
          --uses[static_cast<size_t>(k)];
        } else if (t != 0 && !shared) {
          ++uses[static_cast<size_t>(k)];
          rowsOf[static_cast<size_t>(k)].push_back(o);
        }
      }
      sum.insert(sum.end(), i, row.terms.end());
      row.terms.swap(sum);
      const __int128 shift = static_cast<__int128>(m) * b;
      if (!open(row.lo)) row.lo -= shift;
      if (!open(row.hi)) row.hi -= shift;
      if (row.even) row.residue ^= static_cast<int>(shift & 1);
    }
    rowsOf[static_cast<size_t>(pivot)] = {r};
    uses[static_cast<size_t>(pivot)] = 1;
    return true;
  };
  // Short rows first; then, their fill settled, the rows left: those that grew long, and those
  // whose unit coefficients appeared only after a division by the gcd.
  for (const size_t longest : {std::min(kShortPivotRow, longestPivotRow), longestPivotRow})
    for (int r : order) {
      if (settled[static_cast<size_t>(r)] || !growing || out.infeasible) continue;
      settled[static_cast<size_t>(r)] = pivotOn(r, longest);
    }
  // The rows as they were stay too, as redundant copies: bound propagation reads bounds off a row
  // directly, and elimination can spread one row's direct bound over two unbounded variables
  // (a parity row's helper against another's), where propagation no longer finds it.
  if (keepOriginalRows)
    rows.insert(rows.end(), std::make_move_iterator(original.begin()),
                std::make_move_iterator(original.end()));
  out.problem.rows.reserve(rows.size());
  for (Row& w : rows) {
    if (w.terms.empty()) {  // what the elimination left of a row: it holds or it never can
      const bool holds =
          (open(w.lo) || w.lo <= 0) && (open(w.hi) || w.hi >= 0) && (!w.even || w.residue == 0);
      out.infeasible = out.infeasible || !holds;
      continue;
    }
    SearchRow r;
    r.terms = std::move(w.terms);
    r.lo = open(w.lo) ? -kOpenRow : static_cast<long>(w.lo);
    r.hi = open(w.hi) ? kOpenRow : static_cast<long>(w.hi);
    r.even = w.even, r.residue = w.residue;
    out.problem.rows.push_back(std::move(r));
  }
  return out;
}
std::vector<long> extendPoint(const SearchProblem& p, const std::vector<long>& x) {
  std::vector<long> out = x;
  for (const SearchRow& r : p.rows) {
    if (!r.even) continue;
    __int128 sum = 0;
    for (const auto& [k, a] : r.terms) sum += static_cast<__int128>(a) * x[static_cast<size_t>(k)];
    out.push_back(static_cast<long>(floorDiv(sum - r.residue, 2)));
  }
  return out;
}

}  // namespace iastudio
