#include "solve/presolve.h"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <numeric>
#include <sstream>

#include "solve/goalless_bounds.h"
#include "solve/rows_by_key.h"
#include "solve/sorted_terms.h"

namespace iastudio {

namespace {

using Wide = __int128;
constexpr Wide kOpen = static_cast<Wide>(1) << 100;  // an open row side, in presolve's arithmetic
constexpr long kLargestOffset = 1L << 40;            // merges past this are left as rows

bool open(Wide b) { return b <= -kOpen || b >= kOpen; }
long gcdLong(long a, long b) { return std::gcd(a < 0 ? -a : a, b < 0 ? -b : b); }

struct ClassData {
  long lo = -kNoBound, hi = kNoBound;
  int parity = -1;
  int columns = 1;  // its columns are a list from its own (Presolver::nextColumn_)
  bool alive = true;
  [[nodiscard]] bool isFixed() const { return lo == hi; }
};

struct Link {
  int cls;
  int scale;
  long offset;
};

/// Adds a x_cls to the sorted terms, dropping a coefficient that becomes 0; true when x_cls
/// remains.
bool addTerm(Terms& terms, int cls, long a) {
  const auto it = lowerTerm(terms.begin(), terms.end(), cls);
  if (it == terms.end() || it->first != cls) {
    if (a != 0) terms.insert(it, {cls, a});
    return a != 0;
  }
  it->second += a;
  if (it->second != 0) return true;
  terms.erase(it);
  return false;
}

/// A set of rows as a sorted vector (most classes are in a handful of rows).
struct RowSet {
  std::vector<int> rows;
  void insert(int r) {
    const auto it = std::lower_bound(rows.begin(), rows.end(), r);
    if (it == rows.end() || *it != r) rows.insert(it, r);
  }
  void erase(int r) {
    const auto it = std::lower_bound(rows.begin(), rows.end(), r);
    if (it != rows.end() && *it == r) rows.erase(it);
  }
  [[nodiscard]] size_t size() const { return rows.size(); }
  void clear() { rows.clear(); }
  [[nodiscard]] auto begin() const { return rows.begin(); }
  [[nodiscard]] auto end() const { return rows.end(); }
};

struct WorkRow {
  Terms terms;  // (class, coefficient), sorted by class
  Wide lo = -kOpen, hi = kOpen;
  bool even = false;
  int residue = 0;
  bool alive = true;
  bool slackTaken = false;
};

class Presolver {
 public:
  Presolver(const Problem& p, const SearchLimits* limits)
      : p_(p), limits_(limits), byKey_(p.rows.size()) {}

  Presolved run() {
    const size_t n = p_.variables.size();
    out_.sizes.variables = n;
    out_.sizes.rows = p_.rows.size();
    out_.columns.resize(n);
    classes_.resize(n);
    links_.resize(n);
    rowsOf_.resize(n);
    uses_.assign(n, 0);
    nextColumn_.assign(n, -1);
    lastColumn_.resize(n);
    std::iota(lastColumn_.begin(), lastColumn_.end(), 0);
    nextOrigin_.assign(p_.rows.size(), -1);
    lastOrigin_.resize(p_.rows.size());
    std::iota(lastOrigin_.begin(), lastOrigin_.end(), 0);
    for (size_t j = 0; j < n; ++j) {
      const ProblemVariable& v = p_.variables[j];
      classes_[j].lo = v.lo ? std::max(*v.lo, -kNoBound) : -kNoBound;
      classes_[j].hi = v.hi ? std::min(*v.hi, kNoBound) : kNoBound;
      links_[j] = {static_cast<int>(j), 1, 0};
      if (classes_[j].lo > classes_[j].hi) return fail({});
    }
    for (size_t r = 0; r < p_.rows.size(); ++r) {
      if (late(r)) return stopped();  // the set-up: 40 ms on 155,000 rows
      const ProblemRow& row = p_.rows[r];
      WorkRow w;
      for (const auto& [j, a] : row.terms) ++uses_[static_cast<size_t>(j)];
      w.terms = sortedTerms(row.terms);
      switch (row.sense) {
        case Sense::Equal:
          w.lo = w.hi = row.rhs;
          break;
        case Sense::LessEqual:
          w.hi = row.rhs;
          break;
        case Sense::GreaterEqual:
          w.lo = row.rhs;
          break;
        case Sense::Even:
          w.lo = static_cast<Wide>(row.rhs) + 4;
          w.even = true;
          w.residue = static_cast<int>(((row.rhs % 2) + 2) % 2);
          break;
      }
      for (const auto& [cls, a] : w.terms)
        rowsOf_[static_cast<size_t>(cls)].insert(static_cast<int>(r));
      rows_.push_back(std::move(w));
      queue(static_cast<int>(r));
    }
    for (size_t examined = 1; !pending_.empty() && !out_.infeasible; ++examined) {
      if (late(examined)) return stopped();
      const int r = pending_.front();
      pending_.pop_front();
      queued_[static_cast<size_t>(r)] = 0;
      examine(r);
    }
    if (out_.infeasible) return std::move(out_);
    return finish();
  }

 private:
  /// Every 1,024th step of a loop, whether the deadline has passed.
  [[nodiscard]] bool late(size_t step) const {
    return limits_ && step % 1024 == 1023 && limits_->stop();
  }
  Presolved stopped() {
    out_.stopped = true;
    return std::move(out_);
  }
  Presolved fail(std::vector<int> rows) {
    out_.infeasible = true;
    out_.contradictionRows = std::move(rows);
    return std::move(out_);
  }
  void failRow(int r) {
    out_.infeasible = true;
    out_.contradictionRows = origins(r);
  }

  /// The problem rows merged into row r: a list from r itself, as each problem row is in one.
  [[nodiscard]] std::vector<int> origins(int r) const {
    std::vector<int> out;
    for (int o = r; o >= 0; o = nextOrigin_[static_cast<size_t>(o)]) out.push_back(o);
    return out;
  }

  void queue(int r) {
    if (queued_.size() <= static_cast<size_t>(r)) queued_.resize(rows_.size() + 1, 0);
    if (queued_[static_cast<size_t>(r)]) return;
    queued_[static_cast<size_t>(r)] = 1;
    pending_.push_back(r);
  }
  void queueRowsOf(int cls) {
    for (int r : rowsOf_[static_cast<size_t>(cls)]) queue(r);
  }

  void kill(int r) {
    WorkRow& w = rows_[static_cast<size_t>(r)];
    w.alive = false;
    for (const auto& [cls, a] : w.terms) rowsOf_[static_cast<size_t>(cls)].erase(r);
  }

  /// Intersects a class's domain; false (and infeasible) when it empties.
  bool restrictClass(int cls, long lo, long hi, int parity, int becauseRow) {
    ClassData& c = classes_[static_cast<size_t>(cls)];
    if (parity >= 0) {
      if (c.parity >= 0 && c.parity != parity) {
        failRow(becauseRow);
        return false;
      }
      c.parity = parity;
    }
    long newLo = std::max(c.lo, lo), newHi = std::min(c.hi, hi);
    if (c.parity >= 0) {
      if (!isUnbounded(newLo) && (newLo & 1L) != c.parity) ++newLo;
      if (!isUnbounded(newHi) && (newHi & 1L) != c.parity) --newHi;
    }
    if (newLo > newHi) {
      failRow(becauseRow);
      return false;
    }
    if (newLo != c.lo || newHi != c.hi || parity >= 0) {
      c.lo = newLo, c.hi = newHi;
      queueRowsOf(cls);
    }
    return true;
  }

  void substituteFixed(WorkRow& w, int r) {
    size_t kept = 0;
    for (const auto& [cls, a] : w.terms) {
      const ClassData& c = classes_[static_cast<size_t>(cls)];
      if (!c.isFixed()) {
        w.terms[kept++] = {cls, a};
        continue;
      }
      const Wide shift = static_cast<Wide>(a) * c.lo;
      if (!open(w.lo)) w.lo -= shift;
      if (!open(w.hi)) w.hi -= shift;
      if (w.even) w.residue ^= static_cast<int>(shift & 1);
      rowsOf_[static_cast<size_t>(cls)].erase(r);
    }
    w.terms.resize(kept);
  }

  /// Divides by the coefficients' gcd and signs the first coefficient positive; false when that
  /// proves the row impossible.
  bool canonical(WorkRow& w) {
    long g = 0;
    for (const auto& [cls, a] : w.terms) g = gcdLong(g, a);
    if (g > 1 && w.even && g % 2 == 0) {
      if (w.residue != 0) return false;  // an even sum is never odd
      w.even = false;
    }
    if (g > 1) {
      for (auto& [cls, a] : w.terms) a /= g;
      if (!open(w.lo)) w.lo = ceilDiv(w.lo, g);
      if (!open(w.hi)) w.hi = floorDiv(w.hi, g);
    }
    if (!w.terms.empty() && w.terms.begin()->second < 0) {
      for (auto& [cls, a] : w.terms) a = -a;
      const Wide lo = w.lo;
      w.lo = open(w.hi) ? -kOpen : -w.hi;
      w.hi = open(lo) ? kOpen : -lo;
    }
    if (w.even) {
      if (!open(w.lo) && static_cast<int>(w.lo & 1) != w.residue) ++w.lo;
      if (!open(w.hi) && static_cast<int>(w.hi & 1) != w.residue) --w.hi;
    }
    return open(w.lo) || open(w.hi) || w.lo <= w.hi;
  }

  std::pair<Wide, Wide> activity(const WorkRow& w) const {
    Wide lo = 0, hi = 0;
    for (const auto& [cls, a] : w.terms) {
      const ClassData& c = classes_[static_cast<size_t>(cls)];
      const long forLo = a > 0 ? c.lo : c.hi, forHi = a > 0 ? c.hi : c.lo;
      if (isUnbounded(forLo) || open(lo))
        lo = -kOpen;
      else
        lo += static_cast<Wide>(a) * forLo;
      if (isUnbounded(forHi) || open(hi))
        hi = kOpen;
      else
        hi += static_cast<Wide>(a) * forHi;
    }
    return {lo, hi};
  }

  void examine(int r) {
    WorkRow& w = rows_[static_cast<size_t>(r)];
    if (!w.alive) return;
    substituteFixed(w, r);
    if (!canonical(w)) return failRow(r);
    if (w.terms.empty()) {
      const bool holds =
          (open(w.lo) || w.lo <= 0) && (open(w.hi) || w.hi >= 0) && (!w.even || w.residue == 0);
      if (!holds) return failRow(r);
      kill(r);
      ++out_.sizes.satisfiedRows;
      return;
    }
    const auto [minAct, maxAct] = activity(w);
    if ((!open(w.lo) && !open(maxAct) && maxAct < w.lo) ||
        (!open(w.hi) && !open(minAct) && minAct > w.hi))
      return failRow(r);
    if (!w.even && (open(w.lo) || (!open(minAct) && minAct >= w.lo)) &&
        (open(w.hi) || (!open(maxAct) && maxAct <= w.hi))) {
      kill(r);
      ++out_.sizes.satisfiedRows;
      return;
    }
    if (w.terms.size() == 1) return singleton(r);
    if (w.terms.size() == 2 && !w.even && !open(w.lo) && w.lo == w.hi && merge(r)) return;
    if (eliminateSlack(r)) return;
    mergeDuplicate(r);
  }

  void singleton(int r) {
    WorkRow& w = rows_[static_cast<size_t>(r)];
    const auto [cls, a] = *w.terms.begin();  // canonical: a > 0, and a == 1 unless even
    Wide lo = w.lo, hi = w.hi;
    const long newLo = open(lo) ? -kNoBound : clampToBound(ceilDiv(lo, a));
    const long newHi = open(hi) ? kNoBound : clampToBound(floorDiv(hi, a));
    // An even row over one odd coefficient is that variable's parity.
    const int parity = w.even ? (a % 2 != 0 ? w.residue : -1) : -1;
    kill(r);
    ++out_.sizes.singletonRows;
    restrictClass(cls, newLo, newHi, parity, r);
  }

  /// x_a + x_b = c or x_a - x_b = c (after the gcd): one class.
  bool merge(int r) {
    WorkRow& w = rows_[static_cast<size_t>(r)];
    auto it = w.terms.begin();
    const auto [x, a] = *it++;
    const auto [y, b] = *it;
    if ((a != 1 && a != -1) || (b != 1 && b != -1)) return false;
    const Wide c = w.lo;
    // y = b (c - a x) = -ab x + bc
    int s = static_cast<int>(-a * b);
    Wide t = b * c;
    int from = y, into = x;
    if (classes_[static_cast<size_t>(y)].columns > classes_[static_cast<size_t>(x)].columns) {
      // x = s (y - t) = s y - s t: merge x into y instead.
      from = x, into = y;
      t = -s * t;
    }
    if (t > kLargestOffset || t < -kLargestOffset) return false;
    kill(r);
    ++out_.sizes.merged;
    mergeInto(from, into, s, static_cast<long>(t), r);
    return true;
  }

  /// Class `from` becomes scale * `into` + offset.
  void mergeInto(int from, int into, int scale, long offset, int becauseRow) {
    ClassData& f = classes_[static_cast<size_t>(from)];
    f.alive = false;
    for (int col = from; col >= 0; col = nextColumn_[static_cast<size_t>(col)]) {
      Link& l = links_[static_cast<size_t>(col)];
      l = {into, l.scale * scale, l.scale * offset + l.offset};
    }
    nextColumn_[static_cast<size_t>(lastColumn_[static_cast<size_t>(into)])] = from;
    lastColumn_[static_cast<size_t>(into)] = lastColumn_[static_cast<size_t>(from)];
    classes_[static_cast<size_t>(into)].columns += f.columns;
    f.columns = 0;
    const std::vector<int> rows = rowsOf_[static_cast<size_t>(from)].rows;
    for (int r : rows) {
      WorkRow& w = rows_[static_cast<size_t>(r)];
      const auto at = findTerm(w.terms.begin(), w.terms.end(), from);
      const long a = at->second;
      w.terms.erase(at);
      const Wide shift = static_cast<Wide>(a) * offset;
      if (!open(w.lo)) w.lo -= shift;
      if (!open(w.hi)) w.hi -= shift;
      if (w.even) w.residue ^= static_cast<int>(shift & 1);
      if (addTerm(w.terms, into, a * scale))
        rowsOf_[static_cast<size_t>(into)].insert(r);
      else
        rowsOf_[static_cast<size_t>(into)].erase(r);
      queue(r);
    }
    rowsOf_[static_cast<size_t>(from)].clear();
    // from in [lo, hi] and its parity, as constraints on `into`.
    long lo = -kNoBound, hi = kNoBound;
    if (!isUnbounded(f.lo)) (scale > 0 ? lo : hi) = scale * (f.lo - offset);
    if (!isUnbounded(f.hi)) (scale > 0 ? hi : lo) = scale * (f.hi - offset);
    const int parity = f.parity >= 0 ? static_cast<int>(((f.parity - offset) % 2 + 2) % 2) : -1;
    restrictClass(into, lo, hi, parity, becauseRow);
  }

  bool eliminateSlack(int r) {
    WorkRow& w = rows_[static_cast<size_t>(r)];
    if (w.even || w.slackTaken) return false;
    for (const auto& [cls, a] : w.terms) {
      const ClassData& c = classes_[static_cast<size_t>(cls)];
      if (c.columns != 1 || c.parity >= 0 || (a != 1 && a != -1 && a != 2 && a != -2)) continue;
      const int col = cls;  // a class of one column is that column's own
      const Link& l = links_[static_cast<size_t>(col)];
      if (l.scale != 1 || l.offset != 0 || p_.variables[static_cast<size_t>(col)].goal ||
          uses_[static_cast<size_t>(col)] != 1 || rowsOf_[static_cast<size_t>(cls)].size() != 1)
        continue;
      const bool parity = a == 2 || a == -2;
      if (parity && (open(w.lo) || w.lo != w.hi)) continue;
      // rest + a s in [lo, hi] with s in [c.lo, c.hi]: rest in [lo - max(a s), hi - min(a s)].
      const long sLo = c.lo, sHi = c.hi;
      const bool minOpen = a > 0 ? isUnbounded(sLo) : isUnbounded(sHi);
      const bool maxOpen = a > 0 ? isUnbounded(sHi) : isUnbounded(sLo);
      const Wide minAs = minOpen ? 0 : static_cast<Wide>(a) * (a > 0 ? sLo : sHi);
      const Wide maxAs = maxOpen ? 0 : static_cast<Wide>(a) * (a > 0 ? sHi : sLo);
      const Wide lo = w.lo, hi = w.hi;
      w.lo = open(lo) || maxOpen ? -kOpen : lo - maxAs;
      w.hi = open(hi) || minOpen ? kOpen : hi - minAs;
      if (parity) {
        w.even = true;
        w.residue = static_cast<int>(((lo % 2) + 2) % 2);
      }
      w.slackTaken = true;
      ColumnSource& source = out_.columns[static_cast<size_t>(col)];
      source.kind = ColumnSource::Kind::Slack;
      source.row = r;
      for (int origin = r; origin >= 0; origin = nextOrigin_[static_cast<size_t>(origin)])
        for (const auto& [j, coefficient] : p_.rows[static_cast<size_t>(origin)].terms)
          if (j == col) source.row = origin;
      classes_[static_cast<size_t>(cls)].alive = false;
      rowsOf_[static_cast<size_t>(cls)].clear();
      w.terms.erase(findTerm(w.terms.begin(), w.terms.end(), cls));
      ++out_.sizes.slacks;
      queue(r);
      return true;
    }
    return false;
  }

  void mergeDuplicate(int r) {
    WorkRow& w = rows_[static_cast<size_t>(r)];
    // A hash of the row's terms and parity: rows of one key differ only in their range, or,
    // rarely, collide, which the comparison below tells (a missed duplicate costs nothing but
    // a row). No string a row: 155,000 of them were a tenth of presolve's time to free.
    uint64_t key = 0x9e3779b97f4a7c15ULL *
                   (1 + 2 * static_cast<uint64_t>(w.even) + static_cast<uint64_t>(w.residue));
    for (const auto& [cls, a] : w.terms)
      key = (key ^
             (static_cast<uint64_t>(static_cast<uint32_t>(cls)) << 32 ^ static_cast<uint64_t>(a))) *
            0xff51afd7ed558ccdULL;
    bool inserted = false;
    int& keeper = byKey_.find(key, r, inserted);
    if (inserted || keeper == r) return;
    WorkRow& other = rows_[static_cast<size_t>(keeper)];
    if (!other.alive || other.terms != w.terms || other.even != w.even ||
        other.residue != w.residue) {
      keeper = r;  // the older row changed since: this one takes the key
      return;
    }
    other.lo = std::max(other.lo, w.lo);
    other.hi = std::min(other.hi, w.hi);
    const int into = keeper;
    nextOrigin_[static_cast<size_t>(lastOrigin_[static_cast<size_t>(into)])] = r;
    lastOrigin_[static_cast<size_t>(into)] = lastOrigin_[static_cast<size_t>(r)];
    kill(r);
    ++out_.sizes.duplicateRows;
    queue(into);
  }

  Presolved finish() {
    std::vector<int> varOf(classes_.size(), -1);
    // Its loops look at the clock too: on 100,000 classes they take 30-60 ms, and a presolve
    // that ends past the deadline leaves its parts no time anyway.
    for (size_t k = 0; k < classes_.size(); ++k) {
      if (late(k)) return stopped();
      const ClassData& c = classes_[k];
      if (!c.alive || c.isFixed()) continue;
      varOf[k] = static_cast<int>(out_.problem.vars.size());
      SearchVariable v;
      v.lo = c.lo, v.hi = c.hi, v.parity = c.parity;
      std::vector<int> columns;
      columns.reserve(static_cast<size_t>(c.columns));
      for (int col = static_cast<int>(k); col >= 0; col = nextColumn_[static_cast<size_t>(col)]) {
        columns.push_back(col);
        if (const auto& g = p_.variables[static_cast<size_t>(col)].goal)
          v.goals.push_back({*g, links_[static_cast<size_t>(col)].scale,
                             links_[static_cast<size_t>(col)].offset});
      }
      out_.problem.vars.push_back(std::move(v));
      out_.varColumns.push_back(std::move(columns));
    }
    for (size_t r = 0; r < rows_.size(); ++r) {
      if (late(r)) return stopped();
      const WorkRow& w = rows_[r];
      if (!w.alive) continue;
      SearchRow row;
      for (const auto& [cls, a] : w.terms)
        row.terms.push_back({varOf[static_cast<size_t>(cls)], a});
      row.lo = open(w.lo) ? -kOpenRow : static_cast<long>(std::max<Wide>(w.lo, -kOpenRow + 1));
      row.hi = open(w.hi) ? kOpenRow : static_cast<long>(std::min<Wide>(w.hi, kOpenRow - 1));
      row.even = w.even, row.residue = w.residue;
      out_.problem.rows.push_back(std::move(row));
      out_.rowOrigins.push_back(origins(static_cast<int>(r)));
    }
    for (size_t j = 0; j < links_.size(); ++j) {
      if (late(j)) return stopped();
      ColumnSource& s = out_.columns[j];
      if (s.kind == ColumnSource::Kind::Slack) continue;
      const Link& l = links_[j];
      const ClassData& c = classes_[static_cast<size_t>(l.cls)];
      if (c.isFixed()) {
        s.kind = ColumnSource::Kind::Fixed;
        s.value = l.scale * c.lo + l.offset;
        ++out_.sizes.fixed;
      } else {
        s.kind = ColumnSource::Kind::Class;
        s.var = varOf[static_cast<size_t>(l.cls)];
        s.scale = l.scale, s.offset = l.offset;
      }
    }
    out_.sizes.capped = capGoallessColumns(out_.problem);
    out_.sizes.classes = out_.problem.vars.size();
    out_.sizes.rowsLeft = out_.problem.rows.size();
    return std::move(out_);
  }

  const Problem& p_;
  const SearchLimits* limits_;
  Presolved out_;
  std::vector<ClassData> classes_;
  std::vector<Link> links_;
  std::vector<RowSet> rowsOf_;
  std::vector<int> uses_;
  std::vector<WorkRow> rows_;
  std::deque<int> pending_;
  std::vector<char> queued_;
  std::vector<int> nextColumn_, lastColumn_;  // each class's columns, a list from its own
  std::vector<int> nextOrigin_, lastOrigin_;  // each row's problem rows, a list from its own
  RowsByKey byKey_;
};

}  // namespace

Presolved presolve(const Problem& problem, const SearchLimits* limits) {
  return Presolver(problem, limits).run();
}

std::vector<long> columnValues(const Problem& p, const Presolved& pre,
                               const std::vector<long>& classValues) {
  std::vector<long> x(p.variables.size(), 0);
  for (size_t j = 0; j < x.size(); ++j) {
    const ColumnSource& s = pre.columns[j];
    if (s.kind == ColumnSource::Kind::Fixed) x[j] = s.value;
    if (s.kind == ColumnSource::Kind::Class)
      x[j] = s.scale * classValues[static_cast<size_t>(s.var)] + s.offset;
  }
  // Slacks from their rows: the value that keeps the row, within the slack's bounds, nearest 0.
  for (size_t j = 0; j < x.size(); ++j) {
    const ColumnSource& s = pre.columns[j];
    if (s.kind != ColumnSource::Kind::Slack) continue;
    const ProblemRow& row = p.rows[static_cast<size_t>(s.row)];
    Wide rest = 0;
    long a = 0;
    for (const auto& [col, coefficient] : row.terms)
      col == static_cast<int>(j)
          ? a = coefficient
          : rest += static_cast<Wide>(coefficient) * x[static_cast<size_t>(col)];
    const ProblemVariable& v = p.variables[j];
    Wide lo = v.lo ? *v.lo : -kOpen, hi = v.hi ? *v.hi : kOpen;
    // An even row only gives up a slack once its parity is settled by the other terms (all of
    // its coefficients even), so what is left of it is the bound sum - rhs >= 4.
    const Wide bound = static_cast<Wide>(row.rhs) + (row.sense == Sense::Even ? 4 : 0);
    const Wide room = bound - rest;  // a s (sense) room
    const bool upper = row.sense == Sense::Equal || row.sense == Sense::LessEqual;
    const bool lower =
        row.sense == Sense::Equal || row.sense == Sense::GreaterEqual || row.sense == Sense::Even;
    if (a > 0) {
      if (upper) hi = std::min(hi, floorDiv(room, a));
      if (lower) lo = std::max(lo, ceilDiv(room, a));
    } else {
      if (upper) lo = std::max(lo, ceilDiv(room, a));
      if (lower) hi = std::min(hi, floorDiv(room, a));
    }
    x[j] = static_cast<long>(std::clamp<Wide>(0, lo, std::max(lo, hi)));
  }
  return x;
}

std::string describe(const PresolveSizes& s) {
  std::ostringstream out;
  out << s.variables << " variables, " << s.rows << " rows -> " << s.classes << " variables, "
      << s.rowsLeft << " rows (" << s.merged << " merged, " << s.fixed << " fixed, " << s.slacks
      << " slacks, " << s.singletonRows << " rows to bounds, " << s.duplicateRows
      << " duplicate and " << s.satisfiedRows << " satisfied rows dropped, " << s.capped
      << " goal-less capped)";
  return out.str();
}

}  // namespace iastudio
