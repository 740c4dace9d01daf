#include "solve/ilp.h"

#include <lpsolve/lp_lib.h>

#include <cmath>
#include <map>
#include <mutex>

namespace iastudio {

namespace {
// make_lp re-initialises lp_solve's global BLAS function pointers each time (it tries
// dlopen("libmyBLAS.so"), fails, and points them at its own routines again): components solved
// in parallel create their models one at a time. The pointers only ever get the same values, so
// solves already running are not disturbed.
std::mutex creation;

double finite(double v, lprec* lp) {
  if (std::isinf(v)) return v > 0 ? get_infinite(lp) : -get_infinite(lp);
  return v;
}

/// lp_solve asks this often during a solve; non-zero stops it.
int __WINAPI abortWhenDue(lprec*, void* handle) {
  return static_cast<const SearchLimits*>(handle)->stop() ? 1 : 0;
}

/// lp_solve's model of `m` (columns integer where `integers` and the model says so); null when
/// lp_solve cannot make one or a column's bounds cross (lp_solve does not report those,
/// docs/platform.md), with `crossed` set for the latter.
lprec* build(const IlpModel& m, bool integers, bool& crossed) {
  crossed = false;
  const int n = static_cast<int>(m.lo.size());
  lprec* lp = nullptr;
  {
    const std::lock_guard<std::mutex> lock(creation);
    lp = make_lp(0, n);
  }
  if (!lp) return nullptr;
  set_verbose(lp, NEUTRAL);
  set_add_rowmode(lp, TRUE);
  std::vector<double> values;
  std::vector<int> columns;
  std::map<int, double> merged;
  for (const IlpRow& row : m.rows) {
    values.clear();
    columns.clear();
    // lp_solve keeps one of two entries for the same column: a row naming a column twice
    // (x3 + x5 + x3) is summed first.
    merged.clear();
    for (const auto& [c, a] : row.terms) merged[c + 1] += a;
    for (const auto& [c, a] : merged)
      if (a != 0) values.push_back(a), columns.push_back(c);
    const int count = static_cast<int>(values.size());
    if (row.lo == row.hi) {
      add_constraintex(lp, count, values.data(), columns.data(), EQ, row.lo);
      continue;
    }
    if (!std::isinf(row.lo)) add_constraintex(lp, count, values.data(), columns.data(), GE, row.lo);
    if (!std::isinf(row.hi)) add_constraintex(lp, count, values.data(), columns.data(), LE, row.hi);
  }
  set_add_rowmode(lp, FALSE);
  for (int j = 0; j < n; ++j) {
    if (m.lo[static_cast<size_t>(j)] > m.hi[static_cast<size_t>(j)]) {
      delete_lp(lp);
      crossed = true;
      return nullptr;
    }
    set_bounds(lp, j + 1, finite(m.lo[static_cast<size_t>(j)], lp),
               finite(m.hi[static_cast<size_t>(j)], lp));
    if (integers && m.integer[static_cast<size_t>(j)]) set_int(lp, j + 1, TRUE);
  }
  values.clear();
  columns.clear();
  for (const auto& [c, a] : m.objective) values.push_back(a), columns.push_back(c + 1);
  set_obj_fnex(lp, static_cast<int>(values.size()), values.data(), columns.data());
  set_minim(lp);
  return lp;
}
}  // namespace

IlpResult solveIlp(const IlpModel& m, const SearchLimits& limits) {
  IlpResult result;
  const int n = static_cast<int>(m.lo.size());
  bool crossed = false;
  lprec* lp = build(m, true, crossed);
  if (crossed) result.status = IlpStatus::Infeasible;
  if (!lp) return result;
  put_abortfunc(lp, abortWhenDue, const_cast<SearchLimits*>(&limits));
  const int status = solve(lp);
  if (status == OPTIMAL || status == PRESOLVED) {
    result.status = IlpStatus::Optimal;
  } else if (status == INFEASIBLE) {
    result.status = IlpStatus::Infeasible;
  } else if (status == SUBOPTIMAL || status == TIMEOUT || status == USERABORT) {
    result.status = IlpStatus::TimeLimit;
  }
  if (result.status == IlpStatus::Optimal ||
      (result.status == IlpStatus::TimeLimit && status == SUBOPTIMAL)) {
    result.x.assign(static_cast<size_t>(n), 0);
    get_variables(lp, result.x.data());
    result.objective = get_objective(lp);
  }
  delete_lp(lp);
  return result;
}

struct WarmRelaxation::Model {
  lprec* lp = nullptr;
  SearchLimits limits;
  std::vector<double> lo, hi;  ///< the bounds lp_solve holds now
  ~Model() {
    if (lp) delete_lp(lp);
  }
};

WarmRelaxation::WarmRelaxation(const IlpModel& m, const SearchLimits& limits)
    : model_(std::make_unique<Model>()) {
  bool crossed = false;
  model_->lp = build(m, false, crossed);
  model_->limits = limits;
  model_->lo = m.lo, model_->hi = m.hi;
  if (model_->lp) put_abortfunc(model_->lp, abortWhenDue, &model_->limits);
}

WarmRelaxation::~WarmRelaxation() = default;

WarmRelaxation::Outcome WarmRelaxation::solve(const std::vector<double>& lo,
                                              const std::vector<double>& hi,
                                              std::vector<double>& x) {
  for (size_t j = 0; j < lo.size(); ++j)
    if (lo[j] > hi[j]) return Outcome::Infeasible;  // lp_solve would not say so
  lprec* lp = model_->lp;
  if (!lp || model_->limits.stop()) return Outcome::Stopped;
  // A bound that turns finite or infinite makes lp_solve's next warm solve unreliable (random
  // parts' boxes: 430 of 2,620 warm INFEASIBLE answers were points from a cold start, none once
  // such changes start cold): those solves start from its default basis.
  bool cold = false;
  for (size_t j = 0; j < lo.size(); ++j) {
    if (lo[j] == model_->lo[j] && hi[j] == model_->hi[j]) continue;
    cold = cold || (lo[j] != model_->lo[j] && (std::isinf(lo[j]) || std::isinf(model_->lo[j]))) ||
           (hi[j] != model_->hi[j] && (std::isinf(hi[j]) || std::isinf(model_->hi[j])));
    set_bounds(lp, static_cast<int>(j) + 1, finite(lo[j], lp), finite(hi[j], lp));
    model_->lo[j] = lo[j], model_->hi[j] = hi[j];
  }
  if (cold) default_basis(lp);
  ++solves_;
  int status = ::solve(lp);
  if (!cold && status != OPTIMAL && status != PRESOLVED && status != USERABORT &&
      status != TIMEOUT) {
    default_basis(lp);  // a warm INFEASIBLE is believed only from a cold start as well
    ++solves_;
    status = ::solve(lp);
  }
  if (status == INFEASIBLE) return Outcome::Infeasible;
  if (status != OPTIMAL && status != PRESOLVED) return Outcome::Stopped;
  x.assign(lo.size(), 0);
  get_variables(lp, x.data());
  return Outcome::Solved;
}

}  // namespace iastudio
