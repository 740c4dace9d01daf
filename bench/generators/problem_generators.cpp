#include "problem_generators.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <tuple>

namespace iastudio::bench {

Problem perturbGoals(const Problem& problem, uint32_t seed) {
  std::mt19937 rng(seed);
  std::lognormal_distribution<double> length(std::log(6.0), 1.0);
  Problem p = problem;
  p.name += "-perturbed-" + std::to_string(seed);
  for (ProblemVariable& v : p.variables)
    if (v.goal) v.goal = std::max(0.2, length(rng));
  return p;
}

namespace {

struct Rect {
  double x0, x1, y0, y1;
};

/// A guillotine partition of [0, w] x [0, h] into `count` rectangles, cuts on a 0.5 grid.
std::vector<Rect> guillotine(int count, double w, double h, std::mt19937& rng) {
  std::vector<Rect> rects{{0, w, 0, h}};
  std::uniform_real_distribution<double> where(0.3, 0.7);
  for (int guard = 0; static_cast<int>(rects.size()) < count && guard < 100 * count; ++guard) {
    // Cut the largest rectangle across its longer side.
    auto it = std::max_element(rects.begin(), rects.end(), [](const Rect& a, const Rect& b) {
      return (a.x1 - a.x0) * (a.y1 - a.y0) < (b.x1 - b.x0) * (b.y1 - b.y0);
    });
    const Rect r = *it;
    const bool alongX = r.x1 - r.x0 >= r.y1 - r.y0;
    const double lo = alongX ? r.x0 : r.y0, hi = alongX ? r.x1 : r.y1;
    const double cut = std::round((lo + where(rng) * (hi - lo)) * 2) / 2;
    if (cut <= lo || cut >= hi) break;
    rects.erase(it);
    if (alongX) {
      rects.push_back({r.x0, cut, r.y0, r.y1});
      rects.push_back({cut, r.x1, r.y0, r.y1});
    } else {
      rects.push_back({r.x0, r.x1, r.y0, cut});
      rects.push_back({r.x0, r.x1, cut, r.y1});
    }
  }
  return rects;
}

/// The curves of a set of rectangles drawn in one plane: grid lines between the rectangles'
/// coordinates, the segments on some rectangle's boundary, joined into curves between vertices
/// (points where boundaries turn or branch).
class PlaneCurves {
 public:
  PlaneCurves(const std::vector<Rect>& rects,
              const std::function<int(double, double, double, bool)>& newCurve)
      : rects_(rects) {
    std::set<double> xs, ys;
    for (const Rect& r : rects) xs.insert({r.x0, r.x1}), ys.insert({r.y0, r.y1});
    xs_.assign(xs.begin(), xs.end()), ys_.assign(ys.begin(), ys.end());
    const size_t nx = xs_.size(), ny = ys_.size();
    hMarked_.assign(ny, std::vector<char>(nx, 0));  // [j][i]: y = ys[j], x in [xs[i], xs[i+1]]
    vMarked_.assign(nx, std::vector<char>(ny, 0));  // [i][j]: x = xs[i], y in [ys[j], ys[j+1]]
    for (const Rect& r : rects) {
      const size_t i0 = ix(r.x0), i1 = ix(r.x1), j0 = iy(r.y0), j1 = iy(r.y1);
      for (size_t i = i0; i < i1; ++i) hMarked_[j0][i] = hMarked_[j1][i] = 1;
      for (size_t j = j0; j < j1; ++j) vMarked_[i0][j] = vMarked_[i1][j] = 1;
    }
    hCurve_.assign(ny, std::vector<int>(nx, -1));
    vCurve_.assign(nx, std::vector<int>(ny, -1));
    for (size_t j = 0; j < ny; ++j)
      for (size_t i = 0; i + 1 < nx; ++i) {
        if (!hMarked_[j][i] || hCurve_[j][i] >= 0) continue;
        size_t e = i;
        while (e + 1 < nx - 1 && hMarked_[j][e + 1] && !vertex(e + 1, j)) ++e;
        const int c = newCurve(xs_[e + 1] - xs_[i], ys_[j], xs_[i], true);
        for (size_t k = i; k <= e; ++k) hCurve_[j][k] = c;
        edges_.emplace_back(true, ys_[j], xs_[i], xs_[e + 1]);
      }
    for (size_t i = 0; i < nx; ++i)
      for (size_t j = 0; j + 1 < ny; ++j) {
        if (!vMarked_[i][j] || vCurve_[i][j] >= 0) continue;
        size_t e = j;
        while (e + 1 < ny - 1 && vMarked_[i][e + 1] && !vertex(i, e + 1)) ++e;
        const int c = newCurve(ys_[e + 1] - ys_[j], xs_[i], ys_[j], false);
        for (size_t k = j; k <= e; ++k) vCurve_[i][k] = c;
        edges_.emplace_back(false, xs_[i], ys_[j], ys_[e + 1]);
      }
  }

  /// The curves along y = const from x0 to x1 (or x = const from y0 to y1), in order.
  [[nodiscard]] std::vector<int> along(bool horizontal, double at, double from, double to) const {
    std::vector<int> curves;
    if (horizontal) {
      const size_t j = iy(at);
      for (size_t i = ix(from); i < ix(to); ++i)
        if (curves.empty() || curves.back() != hCurve_[j][i]) curves.push_back(hCurve_[j][i]);
    } else {
      const size_t i = ix(at);
      for (size_t j = iy(from); j < iy(to); ++j)
        if (curves.empty() || curves.back() != vCurve_[i][j]) curves.push_back(vCurve_[i][j]);
    }
    return curves;
  }

  /// The points where boundaries turn or branch.
  [[nodiscard]] std::vector<std::pair<double, double>> vertices() const {
    std::vector<std::pair<double, double>> v;
    for (size_t i = 0; i < xs_.size(); ++i)
      for (size_t j = 0; j < ys_.size(); ++j)
        if (vertex(i, j)) v.push_back({xs_[i], ys_[j]});
    return v;
  }

  /// The curves' extents, in the order they were made: (horizontal, at, from, to).
  [[nodiscard]] const std::vector<std::tuple<bool, double, double, double>>& edges() const {
    return edges_;
  }

 private:
  size_t ix(double x) const {
    return static_cast<size_t>(std::lower_bound(xs_.begin(), xs_.end(), x - 1e-9) - xs_.begin());
  }
  size_t iy(double y) const {
    return static_cast<size_t>(std::lower_bound(ys_.begin(), ys_.end(), y - 1e-9) - ys_.begin());
  }
  bool vertex(size_t i, size_t j) const {
    const bool h = (i > 0 && hMarked_[j][i - 1]) || (i + 1 < xs_.size() && hMarked_[j][i]);
    const bool v = (j > 0 && vMarked_[i][j - 1]) || (j + 1 < ys_.size() && vMarked_[i][j]);
    return h && v;
  }

  std::vector<Rect> rects_;
  std::vector<double> xs_, ys_;
  std::vector<std::vector<char>> hMarked_, vMarked_;
  std::vector<std::vector<int>> hCurve_, vCurve_;
  std::vector<std::tuple<bool, double, double, double>> edges_;
};

class Assembly {
 public:
  explicit Assembly(const AssemblyShape& s) : s_(s), rng_(s.seed) {}

  GeneratedProblem build() {
    const int layers = std::max(1, s_.layers);
    const double side =
        std::max(2.0, std::round(std::sqrt(static_cast<double>(s_.blocksPerLayer)) * 4));
    std::vector<std::vector<Rect>> plans;
    for (int k = 0; k < layers; ++k)
      plans.push_back(guillotine(s_.blocksPerLayer, side, side, rng_));
    std::uniform_real_distribution<double> thickness(1.0, 4.0);
    levelZ_.push_back(0);
    for (int k = 0; k < layers; ++k)
      levelZ_.push_back(levelZ_.back() + std::round(thickness(rng_) * 2) / 2);
    size_ = 0.5;
    plantedSize_ = std::uniform_real_distribution<double>(0.3, 0.5)(rng_);
    // Curves in each level's plane: the overlay of the partitions below and above it.
    for (int level = 0; level <= layers; ++level) {
      std::vector<Rect> drawn;
      if (level > 0) drawn.insert(drawn.end(), plans[level - 1].begin(), plans[level - 1].end());
      if (level < layers) drawn.insert(drawn.end(), plans[level].begin(), plans[level].end());
      planes_.emplace_back(drawn, [&](double length, double at, double from, bool horizontal) {
        const double a = potential(from, horizontal), b = potential(from + length, horizontal);
        (void)at;
        return curve(length, static_cast<long>(b - a));
      });
    }
    // Cap faces: the cells of each level's overlay.
    for (int level = 0; level <= layers; ++level) {
      std::vector<Rect> cells;
      if (level == 0 || level == layers) {
        cells = plans[level == 0 ? 0 : layers - 1];
      } else {
        for (const Rect& a : plans[level - 1])
          for (const Rect& b : plans[level]) {
            const Rect c{std::max(a.x0, b.x0), std::min(a.x1, b.x1), std::max(a.y0, b.y0),
                         std::min(a.y1, b.y1)};
            if (c.x1 - c.x0 > 1e-9 && c.y1 - c.y0 > 1e-9) cells.push_back(c);
          }
      }
      for (const Rect& c : cells) capCells_.push_back({level, c, {}});
    }
    // Side faces and the block edges along the sweep, per layer.
    for (int k = 0; k < layers; ++k) {
      std::map<std::pair<double, double>, int> edgeCurve;
      const PlaneCurves plan(plans[k], [](double, double, double, bool) { return 0; });
      const double dz = levelZ_[k + 1] - levelZ_[k];
      const long planted = static_cast<long>(zPotential(k + 1) - zPotential(k));
      for (const auto& v : plan.vertices()) edgeCurve[v] = curve(dz, planted);
      layerCurve_.push_back(edgeCurve.begin()->second);
      for (const auto& [horizontal, at, from, to] : plan.edges()) {
        const auto bottom = planes_[k].along(horizontal, at, from, to);
        const auto top = planes_[k + 1].along(horizontal, at, from, to);
        sumsEqual(bottom, top);
        const auto a = horizontal ? std::pair{from, at} : std::pair{at, from};
        const auto b = horizontal ? std::pair{to, at} : std::pair{at, to};
        sumsEqual({edgeCurve.at(a)}, {edgeCurve.at(b)});
      }
      holes(k, plans[k]);
    }
    caps();
    limits();
    GeneratedProblem out;
    out.problem = std::move(p_);
    out.problem.name = "assembly-" + std::to_string(s_.blocksPerLayer) + "x" +
                       std::to_string(layers) + "-" + std::to_string(s_.seed);
    out.planted = std::move(planted_);
    return out;
  }

 private:
  struct Cap {
    int level;
    Rect cell;
    std::vector<int> circles;
  };

  /// The planted point's grid: coordinates are on a 0.5 grid and its step is at most 0.5, so
  /// distinct coordinates get distinct potentials (every curve at least 1, every layer 2).
  double potential(double coordinate, bool /*horizontal*/) const {
    return std::round(coordinate / plantedSize_);
  }
  double zPotential(int level) const {
    return std::round(levelZ_[static_cast<size_t>(level)] / plantedSize_);
  }

  int curve(double length, long planted) {
    ProblemVariable v;
    v.lo = 1;
    // A curve's own size varies a little around the model's (surface and curve sizes).
    const double noise = std::exp(std::normal_distribution<double>(0, 0.15)(rng_));
    v.goal = std::max(0.5, length / size_ * noise);
    v.name = "x" + std::to_string(p_.variables.size());
    p_.variables.push_back(v);
    planted_.push_back(std::max(1L, planted));
    return static_cast<int>(p_.variables.size()) - 1;
  }

  void addRow(std::map<int, long> terms, Sense sense, long rhs) {
    ProblemRow r;
    for (const auto& [j, a] : terms)
      if (a != 0) r.terms.push_back({j, a});
    if (r.terms.empty()) return;
    r.sense = sense, r.rhs = rhs;
    r.name = "row " + std::to_string(p_.rows.size());
    p_.rows.push_back(std::move(r));
  }
  void sumsEqual(const std::vector<int>& left, const std::vector<int>& right) {
    std::map<int, long> t;
    for (int j : left) t[j] += 1;
    for (int j : right) t[j] -= 1;
    addRow(t, Sense::Equal, 0);
  }

  Cap* capContaining(int level, double x, double y) {
    for (Cap& c : capCells_)
      if (c.level == level && c.cell.x0 < x && x < c.cell.x1 && c.cell.y0 < y && y < c.cell.y1)
        return &c;
    return nullptr;
  }

  void holes(int k, const std::vector<Rect>& plan) {
    std::uniform_real_distribution<double> chance(0, 1);
    for (const Rect& b : plan) {
      if (chance(rng_) >= s_.holes) continue;
      const double cx = 0.5 * (b.x0 + b.x1), cy = 0.5 * (b.y0 + b.y1);
      const double r = 0.2 * std::min(b.x1 - b.x0, b.y1 - b.y0);
      const long around = 2 * std::max(2L, std::lround(2 * M_PI * r / plantedSize_ / 2));
      const long layer = planted_[static_cast<size_t>(layerCurve_[static_cast<size_t>(k)])];
      Cap* below = capContaining(k, cx, cy);
      Cap* above = capContaining(k + 1, cx, cy);
      if (!below || !above || !below->circles.empty() || !above->circles.empty()) continue;
      const double dz = levelZ_[k + 1] - levelZ_[k];
      const int kind = std::uniform_int_distribution<int>(0, 3)(rng_);
      if (kind <= 1) {  // through the layer
        const int lower = curve(2 * M_PI * r, around), upper = curve(2 * M_PI * r, around);
        below->circles.push_back(lower), above->circles.push_back(upper);
        sumsEqual({lower}, {upper});
        const int seam = curve(dz, layer);
        sumsEqual({seam}, {layerCurve_[static_cast<size_t>(k)]});
      } else {  // blind, from the top (kind 2) or the bottom (kind 3)
        const int opening = curve(2 * M_PI * r, around), bottom = curve(2 * M_PI * r, around);
        (kind == 2 ? above : below)->circles.push_back(opening);
        sumsEqual({opening}, {bottom});
        addRow({{bottom, 1}}, Sense::Even, 0);  // the bottom disc is paved
        const long depth = std::clamp(layer / 2, 1L, layer - 1);
        const int seam = curve(0.5 * dz, depth);
        // At least one layer between the hole's bottom and the far side.
        addRow({{layerCurve_[static_cast<size_t>(k)], 1}, {seam, -1}}, Sense::GreaterEqual, 1);
      }
    }
  }

  void caps() {
    std::uniform_real_distribution<double> chance(0, 1);
    for (const Cap& c : capCells_) {
      const PlaneCurves& plane = planes_[static_cast<size_t>(c.level)];
      const Rect& r = c.cell;
      const auto south = plane.along(true, r.y0, r.x0, r.x1),
                 north = plane.along(true, r.y1, r.x0, r.x1);
      const auto west = plane.along(false, r.x0, r.y0, r.y1),
                 east = plane.along(false, r.x1, r.y0, r.y1);
      if (!c.circles.empty() || chance(rng_) < s_.paved) {
        std::map<int, long> t;
        for (const auto* side : {&south, &north, &west, &east})
          for (int j : *side) t[j] += 1;
        for (int j : c.circles) t[j] += 1;
        addRow(t, Sense::Even, 0);
      } else {
        sumsEqual(south, north);
        sumsEqual(west, east);
      }
    }
  }

  void limits() {
    std::uniform_real_distribution<double> chance(0, 1);
    for (size_t j = 0; j < p_.variables.size(); ++j) {
      const double u = chance(rng_);
      if (u < s_.fixed) {
        p_.variables[j].lo = p_.variables[j].hi = planted_[j];
      } else if (u < s_.fixed + s_.bounded) {
        p_.variables[j].hi = planted_[j] + std::uniform_int_distribution<long>(0, 3)(rng_);
      }
    }
  }

  AssemblyShape s_;
  std::mt19937 rng_;
  Problem p_;
  std::vector<long> planted_;
  std::vector<double> levelZ_;
  double size_ = 0.5, plantedSize_ = 0.5;
  std::vector<PlaneCurves> planes_;
  std::vector<Cap> capCells_;
  std::vector<int> layerCurve_;
};

}  // namespace

GeneratedProblem assemblyProblem(const AssemblyShape& shape) { return Assembly(shape).build(); }

GeneratedProblem randomProblem(const RandomShape& shape) {
  std::mt19937 rng(shape.seed);
  auto uniform = [&](long a, long b) { return std::uniform_int_distribution<long>(a, b)(rng); };
  std::uniform_real_distribution<double> chance(0, 1);
  std::normal_distribution<double> noise(0, 0.5);
  const int n = std::max(2, shape.variables);
  GeneratedProblem out;
  Problem& p = out.problem;
  p.name = std::string("random-") + (shape.unitCoefficients ? "unit-" : "general-") +
           (shape.local ? "local-" : "anywhere-") + std::to_string(n) + "-" +
           std::to_string(shape.seed);
  for (int j = 0; j < n; ++j) {
    const long planted = uniform(1, 30);
    out.planted.push_back(planted);
    ProblemVariable v;
    v.lo = 1;
    if (chance(rng) < 0.9)
      v.goal = std::max(0.5, static_cast<double>(planted) * std::exp(noise(rng)));
    const double u = chance(rng);
    if (u < 0.03)
      v.lo = v.hi = planted;
    else if (u < 0.10)
      v.hi = planted + uniform(0, 3);
    else if (u < 0.13)
      v.lo = std::max(1L, planted - uniform(0, 2));
    v.name = "x" + std::to_string(j);
    p.variables.push_back(v);
  }
  const std::vector<long> general = {1, 1, 1, -1, -1, 2, -2, 3};
  const int rows = static_cast<int>(0.6 * n);
  for (int r = 0; r < rows; ++r) {
    std::set<int> columns;
    const long start = uniform(0, n - 1);
    for (long k = uniform(2, 6); k > 0; --k)
      columns.insert(static_cast<int>(shape.local ? std::clamp(start + uniform(-8, 8), 0L, n - 1L)
                                                  : uniform(0, n - 1)));
    if (columns.size() < 2) continue;
    const long pick = uniform(0, 10);
    const Sense sense = pick < 5   ? Sense::Equal
                        : pick < 7 ? Sense::LessEqual
                        : pick < 9 ? Sense::GreaterEqual
                                   : Sense::Even;
    ProblemRow row;
    long sum = 0;
    for (int j : columns) {
      const long a = sense == Sense::Even || shape.unitCoefficients
                         ? (sense == Sense::Even || uniform(0, 1) ? 1 : -1)
                         : general[static_cast<size_t>(uniform(0, 7))];
      row.terms.push_back({j, a});
      sum += a * out.planted[static_cast<size_t>(j)];
    }
    row.sense = sense;
    if (sense == Sense::Even) {
      row.rhs = sum % 2;  // sum - rhs even, and at least 4 when the planted sum is
      if (sum - row.rhs < 4) continue;
    } else {
      row.rhs = sense == Sense::Equal       ? sum
                : sense == Sense::LessEqual ? sum + uniform(0, 3)
                                            : sum - uniform(0, 3);
    }
    row.name = "row " + std::to_string(p.rows.size());
    p.rows.push_back(std::move(row));
  }
  return out;
}

Problem assemblyProblem(int blocksPerLayer, int layers, uint32_t seed) {
  AssemblyShape shape;
  shape.blocksPerLayer = blocksPerLayer, shape.layers = layers, shape.seed = seed;
  return assemblyProblem(shape).problem;
}

}  // namespace iastudio::bench
