// Property test of the sweep rows over 220 seeded random extrusions with random through and
// blind holes. For every model:
//  1. the rows accept the model's own layering (intervals = the integer heights), so they do not
//     over-constrain;
//  2. for random integer solutions of all rows (equalities solved exactly, free curves drawn at
//     random, inequalities and parities checked), an independent count finds one consistent layer
//     index for every vertex: vertical curves (by geometry, not by our labels) span their
//     intervals, other curves and every horizontal face stay in one layer. So every linking set
//     has the same number of layers between each source and target, and every blind hole ends
//     at least one layer short of what lies below (or above) it.

#include <gtest/gtest.h>

#include <map>
#include <numeric>
#include <optional>
#include <random>

#include "iastudio/constraint_system.h"
#include "support/layer_count.h"
#include "support/test_solids.h"

using namespace iastudio;

namespace {

/// Exact rational arithmetic, enough for these small systems.
struct Fraction {
  long n = 0, d = 1;
  Fraction(long num = 0, long den = 1) : n(num), d(den) {
    if (d < 0) n = -n, d = -d;
    const long g = std::gcd(std::abs(n), d);
    if (g > 1) n /= g, d /= g;
  }
  Fraction operator-(const Fraction& o) const { return {n * o.d - o.n * d, d * o.d}; }
  Fraction operator*(const Fraction& o) const { return {n * o.n, d * o.d}; }
  Fraction operator/(const Fraction& o) const { return {n * o.d, d * o.n}; }
  bool zero() const { return n == 0; }
};

/// Reduced row echelon form of the equality rows: pivot variable -> (coefficients, rhs).
struct Echelon {
  std::map<Id, std::pair<std::map<Id, Fraction>, Fraction>> rows;  // x_p = rhs - sum(c * x_other)
};

Echelon echelon(const std::vector<ConstraintRow>& rows) {
  std::vector<std::pair<std::map<Id, Fraction>, Fraction>> m;
  for (const ConstraintRow& r : rows) {
    if (r.sense != Sense::Equal) continue;
    std::map<Id, Fraction> coefficients;
    for (const Term& t : r.terms) coefficients[t.curve] = Fraction(t.coefficient);
    m.push_back({coefficients, Fraction(r.rhs)});
  }
  Echelon e;
  for (auto& [row, rhs] : m) {
    for (auto& [pivot, prow] : e.rows) {  // eliminate known pivots
      auto it = row.find(pivot);
      if (it == row.end() || it->second.zero()) continue;
      const Fraction f = it->second;
      row.erase(it);
      for (const auto& [c, v] : prow.first) {
        row[c] = row[c] - f * v;
        if (row[c].zero()) row.erase(c);
      }
      rhs = rhs - f * prow.second;
    }
    for (auto it = row.begin(); it != row.end();)
      it = it->second.zero() ? row.erase(it) : std::next(it);
    if (row.empty()) {
      EXPECT_TRUE(rhs.zero()) << "inconsistent equalities";
      continue;
    }
    const Id pivot = row.begin()->first;
    const Fraction p = row.begin()->second;
    row.erase(row.begin());
    for (auto& [c, v] : row) v = v / p;
    rhs = rhs / p;
    // Substitute the new pivot into the existing rows (full reduction).
    for (auto& [q, qrow] : e.rows) {
      auto it = qrow.first.find(pivot);
      if (it == qrow.first.end()) continue;
      const Fraction f = it->second;
      qrow.first.erase(it);
      for (const auto& [c, v] : row) {
        qrow.first[c] = qrow.first[c] - f * v;
        if (qrow.first[c].zero()) qrow.first.erase(c);
      }
      qrow.second = qrow.second - f * rhs;
    }
    e.rows[pivot] = {row, rhs};
  }
  return e;
}

/// A random integer solution of every row, or nullopt after many tries.
std::optional<std::vector<long>> randomSolution(const ConstraintSystem& s, size_t curves,
                                                std::mt19937& rng) {
  const Echelon e = echelon(s.rows);
  for (int attempt = 0; attempt < 400; ++attempt) {
    std::vector<long> x(curves, 0);
    for (size_t c = 1; c <= curves; ++c)
      if (!e.rows.count(static_cast<Id>(c)))
        x[c - 1] = std::uniform_int_distribution<long>(1, 7)(rng);
    bool ok = true;
    for (const auto& [pivot, row] : e.rows) {
      Fraction v = row.second;
      for (const auto& [c, coefficient] : row.first)
        v = v - coefficient * Fraction(x[static_cast<size_t>(c - 1)]);
      if (v.d != 1 || v.n < 1) {
        ok = false;
        break;
      }
      x[static_cast<size_t>(pivot - 1)] = v.n;
    }
    if (!ok) continue;
    for (const ConstraintRow& r : s.rows) ok = ok && r.satisfiedBy(x);
    if (ok) return x;
  }
  return std::nullopt;
}

/// Layer of the vertices lying at height z on the circle of a blind hole.
long holeLayer(const Model& m, const std::map<Id, long>& level, const test::BlindHole& b,
               double z) {
  for (const Vertex& v : m.vertices())
    if (std::abs(std::hypot(v.point.x - b.x, v.point.y - b.y) - b.radius) < 1e-6 &&
        std::abs(v.point.z - z) < 1e-6)
      return level.at(v.id);
  ADD_FAILURE() << "no vertex on the blind hole at z = " << z;
  return 0;
}

long layerAtHeight(const Model& m, const std::map<Id, long>& level, double z) {
  for (const Vertex& v : m.vertices())
    if (std::abs(v.point.z - z) < 1e-6 && std::hypot(v.point.x, v.point.y) > 2)
      return level.at(v.id);
  ADD_FAILURE() << "no outline vertex at z = " << z;
  return 0;
}

}  // namespace

TEST(SweepProperty, RandomExtrusionsWithHolesGetConsistentLayers) {
  constexpr unsigned kModels = 220;
  int solved = 0, blindHoles = 0, throughHoles = 0, coaxial = 0;
  std::mt19937 rng(20261212);
  for (unsigned seed = 1; seed <= kModels; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const test::RandomSweepSolid solid = test::randomSweepSolid(seed);
    const Model& m = solid.model;
    Settings settings;
    settings.sweeps[1].direction = Vec3{0, 0, -1};
    // Sources are paved, so the model's own layering below needs no particular counts across
    // the sweep (a hexagonal top could otherwise be mapped, tying its sides to each other).
    for (const Surface& f : m.surfaces())
      if (f.planar && f.planeNormal.z > 0.999) settings.surfaces[f.id].scheme = Scheme::Pave;
    const ConstraintSystem s = buildConstraintSystem(m, settings);
    ASSERT_TRUE(s.reduction.consistent());
    blindHoles += static_cast<int>(solid.blind.size());
    throughHoles += solid.throughHoles;
    for (size_t i = 0; i + 1 < solid.blind.size(); ++i)
      coaxial += solid.blind[i].fromTop && !solid.blind[i + 1].fromTop &&
                 solid.blind[i].y == solid.blind[i + 1].y;

    // 1. The model's own layering (heights are whole numbers) satisfies every row.
    std::vector<long> natural(m.curves().size(), 4);  // across the sweep: 4 (even, >= 4)
    for (const Curve& c : m.curves())
      if (std::abs(c.startTangent.z) > 0.999)
        natural[static_cast<size_t>(c.id - 1)] = std::lround(c.length);
    for (const ConstraintRow& r : s.rows) EXPECT_TRUE(r.satisfiedBy(natural)) << r.text;

    // 2. Random solutions of the rows layer consistently, blind holes short of the far side.
    for (int sample = 0; sample < 3; ++sample) {
      const auto x = randomSolution(s, m.curves().size(), rng);
      if (!x) break;
      ++solved;
      std::map<Id, long> level;
      const auto clash = test::layerClash(m, *x, level);
      ASSERT_FALSE(clash.has_value()) << *clash;
      const long top = layerAtHeight(m, level, solid.height), bottom = layerAtHeight(m, level, 0);
      EXPECT_GT(bottom, top);
      for (const test::BlindHole& b : solid.blind) {
        const long end = holeLayer(m, level, b, b.fromTop ? solid.height - b.depth : b.depth);
        const test::BlindHole* opposite = nullptr;
        for (const test::BlindHole& o : solid.blind)
          if (o.fromTop != b.fromTop && o.y == b.y) opposite = &o;
        if (b.fromTop) {
          const long below = opposite ? holeLayer(m, level, *opposite, opposite->depth) : bottom;
          EXPECT_LT(end, below) << "a hole from the top reaches what lies below it";
        } else {
          const long above =
              opposite ? holeLayer(m, level, *opposite, solid.height - opposite->depth) : top;
          EXPECT_GT(end, above) << "a hole from the bottom reaches what lies above it";
        }
      }
    }
  }
  // The generator covers the cases (recorded so a change to it cannot silently thin them out).
  EXPECT_GT(blindHoles, 150);
  EXPECT_GT(throughHoles, 150);
  EXPECT_GT(coaxial, 20);
  EXPECT_GT(solved, 400);
  std::cout << "models " << kModels << ", blind holes " << blindHoles << " (coaxial pairs "
            << coaxial << "), through holes " << throughHoles << ", random solutions checked "
            << solved << "\n";
}
