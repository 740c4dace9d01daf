#pragma once
// Private: bound propagation over a search problem (search_problem.h), with a trail so a search
// can try a choice and take it back. Each variable's domain is an interval with an optional
// parity; each row keeps the least and greatest value its sum can take (the part from unbounded
// domains counted apart), so a change costs one pass over the variable's rows.
//
// Propagating a row tightens each of its variables to what the others leave room for (bounds
// consistency) and, for a parity row with one odd-coefficient variable left open, fixes that
// variable's parity. It is a relaxation: an empty domain or an impossible row proves that no
// solution exists below the current choices; finishing without one proves nothing. A step limit
// per call keeps slowly converging bounds (x >= y + 1, y >= x on an infeasible system) from
// running on.

#include <cstddef>
#include <utility>
#include <vector>

#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

class Propagator {
 public:
  explicit Propagator(const SearchProblem& problem);

  [[nodiscard]] long lo(int v) const { return domains_[static_cast<size_t>(v)].lo; }
  [[nodiscard]] long hi(int v) const { return domains_[static_cast<size_t>(v)].hi; }
  [[nodiscard]] int parity(int v) const { return domains_[static_cast<size_t>(v)].parity; }
  [[nodiscard]] bool fixed(int v) const { return lo(v) == hi(v); }
  [[nodiscard]] size_t size() const { return domains_.size(); }

  /// Intersects a domain with [lo, hi] (and the parity, -1 none). False when it becomes empty;
  /// the rows it touches are queued for propagate().
  bool restrict(int v, long lo, long hi, int parity = -1);
  /// Runs the queued rows to a fixpoint. False on a contradiction. Stops early, true and
  /// stalled(), at the step limit or when bounds creep (one variable tightened again and again,
  /// which on integers means a cycle of rows pushing a bound to infinity: in practice a
  /// contradiction that propagation would only reach after unbounded work).
  bool propagate();
  /// Whether the last propagate() stopped before its fixpoint.
  [[nodiscard]] bool stalled() const { return stalled_; }
  /// The row whose propagation found the last contradiction (-1: a domain emptied directly).
  [[nodiscard]] int conflictRow() const { return conflictRow_; }
  /// Queues every row (the first propagation of a problem).
  void queueAll();
  /// From now on propagate() also stops short (stalled()) when `limits` says stop: a first
  /// propagation of a large system can take longer than a short time limit allows.
  void watch(const SearchLimits& limits) { limits_ = &limits; }
  void unwatch() { limits_ = nullptr; }

  /// A point to come back to, and the way back.
  [[nodiscard]] size_t mark() const { return trail_.size(); }
  void undo(size_t mark);

  /// The rows holding a variable, as (row, coefficient) pairs in row order.
  struct Occurrences {
    const std::pair<int, long>* first;
    const std::pair<int, long>* last;
    [[nodiscard]] const std::pair<int, long>* begin() const { return first; }
    [[nodiscard]] const std::pair<int, long>* end() const { return last; }
    [[nodiscard]] size_t size() const { return static_cast<size_t>(last - first); }
  };
  [[nodiscard]] Occurrences rowsOf(int v) const {
    const size_t k = static_cast<size_t>(v);
    return {occurrences_.data() + rowsStart_[k], occurrences_.data() + rowsStart_[k + 1]};
  }

  /// Steps done over the object's life (bound changes), for budgets.
  [[nodiscard]] size_t steps() const { return steps_; }

 private:
  struct Domain {
    long lo, hi;
    int parity;
  };
  struct RowState {
    __int128 minFinite = 0, maxFinite = 0;  ///< sums over terms with a finite contribution
    int minInfinite = 0, maxInfinite = 0;   ///< terms whose contribution is unbounded
    int openOdd = 0;                        ///< odd-coefficient terms of unknown parity
    int fixedOddParity = 0;  ///< parity of the odd-coefficient terms whose parity is known
    bool queued = false;
  };
  struct Entry {
    int var;
    Domain old;
  };

  void apply(int v, Domain next, bool record);
  /// A term's parity is known where its domain is one value or carries a parity (-1: not).
  static int knownParity(const Domain& d) {
    return d.lo == d.hi ? static_cast<int>(d.lo & 1L) : d.parity;
  }
  /// A term a x with x in `d` joins the row's sums.
  void account(int row, long a, const Domain& d);
  /// The same term's part moves from domain `from` to `to`.
  void reaccount(int row, long a, const Domain& from, const Domain& to);
  bool propagateRow(int row);

  const SearchProblem& p_;
  std::vector<Domain> domains_;
  std::vector<RowState> rows_;
  // Per variable, rowsOf(v): one array for all (a propagator is made for every dive, and a
  // vector per variable was most of its cost).
  std::vector<size_t> rowsStart_;
  std::vector<std::pair<int, long>> occurrences_;
  std::vector<Entry> trail_;
  std::vector<int> queue_;
  size_t steps_ = 0;
  size_t stepLimit_;
  const SearchLimits* limits_ = nullptr;
  bool stalled_ = false;
  bool creeping_ = false;
  int conflictRow_ = -1;
  std::vector<int> tightenings_;  ///< per variable, in the current propagate() call
  std::vector<int> touched_;      ///< variables counted in tightenings_
};

}  // namespace iastudio
