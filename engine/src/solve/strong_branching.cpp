#include "solve/strong_branching.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>
#include "solve/solver_trace.h"

namespace iastudio {

namespace {

// Columns tried both ways per node (random parts' boxes: 4 and 16 decided the same boxes, 16 in
// 0.5-1.3x the time of 4).
constexpr size_t kCandidates = 8;
constexpr double kIntegral = 1e-6;

struct Node {
  std::vector<double> lo, hi;
};

class Search {
 public:
  Search(const IlpModel& m, const SearchLimits& limits)
      : m_(m), limits_(limits), relaxation_(m, limits) {}

  long nodes() const { return nodes_; }
  long relaxations() const { return relaxation_.solves(); }

  IlpResult run() {
    IlpResult result;
    std::vector<Node> open{{m_.lo, m_.hi}};
    while (!open.empty()) {
      ++nodes_;
      Node node = std::move(open.back());
      open.pop_back();
      const Step s = expand(node, open);
      if (s == Step::Point) {
        result.status = IlpStatus::Optimal;
        result.x = std::move(x_);
        return result;
      }
      if (s == Step::Stopped) {
        result.status =
            relaxation_.solves() == 0 && !limits_.stop() ? IlpStatus::Error : IlpStatus::TimeLimit;
        return result;
      }
    }
    result.status = IlpStatus::Infeasible;
    return result;
  }

 private:
  enum class Step { Point, Closed, Branched, Stopped };

  /// The fractional integer columns of `x`, most fractional first, at most kCandidates.
  std::vector<int> fractional(const std::vector<double>& x) const {
    std::vector<std::pair<double, int>> f;
    for (size_t j = 0; j < x.size(); ++j) {
      if (!m_.integer[j]) continue;
      const double part = x[j] - std::floor(x[j]);
      const double distance = std::min(part, 1 - part);
      if (distance > kIntegral) f.push_back({-distance, static_cast<int>(j)});
    }
    std::sort(f.begin(), f.end());
    std::vector<int> out;
    for (size_t k = 0; k < f.size() && k < kCandidates; ++k) out.push_back(f[k].second);
    return out;
  }
  size_t fractionalCount(const std::vector<double>& x) const {
    size_t count = 0;
    for (size_t j = 0; j < x.size(); ++j)
      if (m_.integer[j] && std::abs(x[j] - std::round(x[j])) > kIntegral) ++count;
    return count;
  }

  /// The relaxation within `node`'s bounds; kept in `x_` when solved.
  WarmRelaxation::Outcome relax(const Node& node) {
    return relaxation_.solve(node.lo, node.hi, x_);
  }

  /// Solves `node`'s relaxation, tightens it by its strong-branching probes until no probe
  /// closes a side, then pushes its two children (the more promising one on top).
  Step expand(Node& node, std::vector<Node>& open) {
    for (;;) {
      const WarmRelaxation::Outcome o = relax(node);
      if (o == WarmRelaxation::Outcome::Infeasible) return Step::Closed;
      if (o == WarmRelaxation::Outcome::Stopped) return Step::Stopped;
      const std::vector<double> at = x_;
      const std::vector<int> candidates = fractional(at);
      if (candidates.empty()) return Step::Point;
      bool tightened = false;
      int best = -1;
      bool bestDownFirst = true;
      size_t bestScore = 0;
      for (int j : candidates) {
        const size_t c = static_cast<size_t>(j);
        const double down = std::floor(at[c]), up = std::ceil(at[c]);
        // One side's relaxation: its fractional columns left, or -1 when it has no point.
        auto side = [&](double& bound, double value, long& left) {
          const double kept = bound;
          bound = value;
          const WarmRelaxation::Outcome s = relax(node);
          bound = kept;
          left = s == WarmRelaxation::Outcome::Solved ? static_cast<long>(fractionalCount(x_)) : -1;
          return s;
        };
        long downLeft = 0, upLeft = 0;
        if (side(node.hi[c], down, downLeft) == WarmRelaxation::Outcome::Stopped)
          return Step::Stopped;
        if (downLeft == 0) return Step::Point;
        if (side(node.lo[c], up, upLeft) == WarmRelaxation::Outcome::Stopped) return Step::Stopped;
        if (upLeft == 0) return Step::Point;
        const bool downOpen = downLeft > 0, upOpen = upLeft > 0;
        if (!downOpen && !upOpen) return Step::Closed;
        if (!downOpen || !upOpen) {  // the one side left is the node from now on
          (downOpen ? node.hi[c] : node.lo[c]) = downOpen ? down : up;
          tightened = true;
          break;
        }
        const size_t score = static_cast<size_t>((1 + downLeft) * (1 + upLeft));
        if (best < 0 || score < bestScore)
          best = j, bestScore = score, bestDownFirst = downLeft <= upLeft;
      }
      if (tightened) continue;
      const size_t c = static_cast<size_t>(best);
      Node down = node, up = std::move(node);
      down.hi[c] = std::floor(at[c]);
      up.lo[c] = std::ceil(at[c]);
      if (bestDownFirst) {
        open.push_back(std::move(up));
        open.push_back(std::move(down));
      } else {
        open.push_back(std::move(down));
        open.push_back(std::move(up));
      }
      return Step::Branched;
    }
  }

  const IlpModel& m_;
  const SearchLimits& limits_;
  WarmRelaxation relaxation_;
  std::vector<double> x_;
  long nodes_ = 0;
};

}  // namespace

IlpResult strongBranchingPoint(const IlpModel& model, const SearchLimits& limits) {
  const auto started = SolveClock::now();
  Search search(model, limits);
  const IlpResult r = search.run();
  if (solverTraceLevel() >= 3)
    std::fprintf(stderr,
                 "      strong branching: %zu columns, %zu rows: %s, %ld nodes, %ld relaxations, "
                 "%.4f s\n",
                 model.lo.size(), model.rows.size(),
                 r.status == IlpStatus::Optimal      ? "point"
                 : r.status == IlpStatus::Infeasible ? "none"
                                                     : "undecided",
                 search.nodes(), search.relaxations(),
                 std::chrono::duration<double>(SolveClock::now() - started).count());
  return r;
}

}  // namespace iastudio
