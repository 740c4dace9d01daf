#include "iastudio/constraint_system.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "iastudio/error.h"

namespace iastudio {

namespace {

ConstraintRow makeRow(std::vector<Term> terms, RowSense sense, long rhs, Provenance origin) {
  ConstraintRow row;
  row.origin = std::move(origin);
  row.terms = normalizeTerms(std::move(terms));
  if (sense == RowSense::Even) {
    std::vector<Term> odd;
    for (const Term& t : row.terms)
      if (t.coefficient % 2 != 0) odd.push_back({t.curve, 1});
    row.terms = odd;
  }
  row.sense = sense;
  row.rhs = rhs;
  row.text = formatRow(row);
  return row;
}

/// A row that holds for every positive assignment (no terms, or only an Even row of nothing).
bool triviallyTrue(const ConstraintRow& row) {
  if (!row.terms.empty()) return false;
  switch (row.sense) {
    case RowSense::Equal:
      return row.rhs == 0;
    case RowSense::LessEqual:
      return 0 <= row.rhs;
    case RowSense::GreaterEqual:
      return 0 >= row.rhs;
    case RowSense::Even:
      return true;
  }
  return false;
}

std::string loopName(const LoopLabels& l) {
  return (l.outer ? "outer loop " : "inner loop ") + std::to_string(l.loop);
}

}  // namespace

std::vector<CurveGoal> curveGoals(const Model& model, const Settings& settings) {
  const double fallback = settings.size.value_or(defaultSize(model));
  std::vector<CurveGoal> goals;
  for (const Curve& c : model.curves()) {
    CurveGoal g;
    g.curve = c.id;
    const CurveSettings* cs = nullptr;
    if (auto it = settings.curves.find(c.id); it != settings.curves.end()) cs = &it->second;
    // 0 means "not set yet" (every valid size is positive).
    double size = cs && cs->size ? *cs->size : 0.0;
    auto takeSmallest = [&size](const std::optional<double>& candidate) {
      if (candidate && (size == 0 || *candidate < size)) size = *candidate;
    };
    if (size == 0)
      for (Id s : c.surfaces)
        if (auto it = settings.surfaces.find(s); it != settings.surfaces.end())
          takeSmallest(it->second.size);
    if (size == 0)
      for (Id s : c.surfaces)
        if (auto it = settings.volumes.find(model.surface(s).volume); it != settings.volumes.end())
          takeSmallest(it->second.size);
    g.size = size > 0 ? size : fallback;
    g.goal = std::max(1.0, c.length / g.size);
    if (cs && cs->intervals) {
      g.goal = *cs->intervals;
      g.size = 0;
      g.firmness = cs->firmness.value_or(Firmness::Soft);
    } else if (cs && cs->firmness) {
      g.firmness = *cs->firmness;
    }
    if (cs && cs->lo) g.lo = *cs->lo;
    if (cs && cs->hi) g.hi = *cs->hi;
    if (g.firmness == Firmness::Hard) {
      g.lo = static_cast<long>(g.goal);
      g.hi = g.lo;
    }
    goals.push_back(g);
  }
  return goals;
}

std::vector<ConstraintRow> surfaceRows(const Model& model, const SurfaceAnalysis& a,
                                       const SurfaceSettings* settings, int firstId,
                                       bool schemeRows) {
  std::vector<ConstraintRow> rows;
  const std::string scheme = schemeName(a.scheme);
  auto origin = [&](const std::string& kind, const std::string& label) {
    return Provenance{kind, EntityKind::Surface, a.surface, label};
  };
  const bool several = a.loops.size() > 1;
  std::vector<Term> all;
  for (const LoopLabels& l : a.loops) {
    const Loop& loop = model.loop(l.loop);
    for (const CurveUse& u : loop.uses) all.push_back({u.curve, 1});
    if (!schemeRows || (a.scheme != Scheme::Map && a.scheme != Scheme::Submap)) continue;
    std::vector<Term> iTerms, jTerms;
    for (size_t k = 0; k < loop.uses.size(); ++k) {
      const long sign = isPlus(l.labels[k]) ? 1 : -1;
      (isI(l.labels[k]) ? iTerms : jTerms).push_back({loop.uses[k].curve, sign});
    }
    const std::string where = several ? ", " + loopName(l) : "";
    rows.push_back(
        makeRow(iTerms, RowSense::Equal, 0, origin(scheme + "-i", scheme + ", i" + where)));
    rows.push_back(
        makeRow(jTerms, RowSense::Equal, 0, origin(scheme + "-j", scheme + ", j" + where)));
  }
  if (schemeRows && a.scheme == Scheme::Pave) {
    rows.push_back(makeRow(all, RowSense::Even, 0, origin("pave-even", "pave, even")));
    rows.push_back(makeRow(all, RowSense::GreaterEqual, 4, origin("pave-min", "pave, minimum")));
  }
  if (schemeRows && a.scheme == Scheme::TriPrimitive) {
    rows.push_back(makeRow(all, RowSense::Even, 0, origin("tri-even", "triprimitive, even")));
    rows.push_back(
        makeRow(all, RowSense::GreaterEqual, 6, origin("tri-min", "triprimitive, minimum")));
    // The three sides run between the three Corner vertices.
    const LoopLabels& l = a.loops.front();
    const Loop& loop = model.loop(l.loop);
    std::vector<size_t> corners;
    for (size_t k = 0; k < l.vertexTypes.size(); ++k)
      if (l.vertexTypes[k] == VertexType::Corner) corners.push_back(k);
    std::vector<std::vector<Term>> sides(3);
    const size_t n = loop.uses.size();
    for (int s = 0; s < 3; ++s)
      for (size_t k = corners[static_cast<size_t>(s)];
           k != corners[static_cast<size_t>((s + 1) % 3)]; k = (k + 1) % n)
        sides[static_cast<size_t>(s)].push_back({loop.uses[k].curve, 1});
    for (int s = 0; s < 3; ++s) {
      std::vector<Term> terms = sides[static_cast<size_t>(s)];
      for (int o = 1; o <= 2; ++o)
        for (const Term& t : sides[static_cast<size_t>((s + o) % 3)])
          terms.push_back({t.curve, -1});
      rows.push_back(makeRow(terms, RowSense::LessEqual, -2,
                             origin("tri-side", "triprimitive, side " + std::to_string(s + 1))));
    }
  }
  if (settings && settings->loopMin) {
    for (const LoopLabels& l : a.loops) {
      std::vector<Term> terms;
      for (const CurveUse& u : model.loop(l.loop).uses) terms.push_back({u.curve, 1});
      rows.push_back(makeRow(terms, RowSense::GreaterEqual, *settings->loopMin,
                             origin("loop-min", "loop minimum, " + loopName(l))));
    }
  }
  rows.erase(std::remove_if(rows.begin(), rows.end(), triviallyTrue), rows.end());
  for (size_t i = 0; i < rows.size(); ++i) rows[i].id = firstId + static_cast<int>(i);
  return rows;
}

ConstraintSystem buildConstraintSystem(const Model& model, const Settings& settings) {
  validateSettings(model, settings);
  ConstraintSystem system;
  system.curves = curveGoals(model, settings);
  std::vector<const SurfaceSettings*> surfaceSettings;
  for (const Surface& s : model.surfaces()) {
    const SurfaceSettings* ss = nullptr;
    if (auto it = settings.surfaces.find(s.id); it != settings.surfaces.end()) ss = &it->second;
    surfaceSettings.push_back(ss);
    system.surfaces.push_back(analyzeSurface(model, s.id, ss));
  }
  std::vector<SweepSpec> specs;
  std::map<Id, Id> projectedTargets;  // target surface -> its volume
  for (const auto& [volume, w] : settings.sweeps) {
    SweepSpec spec;
    if (w.automatic)
      spec = autoSweep(model, volume, system.surfaces);
    else if (w.direction)
      spec = sweepByDirection(model, volume, *w.direction);
    else
      spec = {volume, w.sources, w.targets, std::nullopt};
    for (Id t : spec.targets) projectedTargets[t] = volume;
    specs.push_back(spec);
  }
  for (const Surface& s : model.surfaces()) {
    SurfaceAnalysis& a = system.surfaces[static_cast<size_t>(s.id - 1)];
    const auto target = projectedTargets.find(s.id);
    if (target != projectedTargets.end())
      a.reason += "; target of " + displayName(EntityKind::Volume, target->second) +
                  ", meshed by projection: no scheme rows";
    auto rows =
        surfaceRows(model, a, surfaceSettings[static_cast<size_t>(s.id - 1)],
                    static_cast<int>(system.rows.size()) + 1, target == projectedTargets.end());
    system.rows.insert(system.rows.end(), rows.begin(), rows.end());
  }
  for (size_t i = 0; i < settings.constraints.size(); ++i) {
    ConstraintRow row =
        parseUserConstraint(settings.constraints[i], static_cast<int>(i) + 1, model);
    row.id = static_cast<int>(system.rows.size()) + 1;
    system.rows.push_back(row);
  }
  for (const SweepSpec& spec : specs) {
    VolumeSweep sweep =
        analyzeSweep(model, system.surfaces, spec, static_cast<int>(system.rows.size()) + 1);
    system.rows.insert(system.rows.end(), sweep.rows.begin(), sweep.rows.end());
    system.sweeps.push_back(std::move(sweep));
  }
  // Fixed curves join the elimination, so contradictory fixed counts are caught with the rows.
  std::vector<ConstraintRow> fixed;
  for (const CurveGoal& g : system.curves) {
    if (g.firmness != Firmness::Hard) continue;
    ConstraintRow r;
    r.id = static_cast<int>(system.rows.size() + fixed.size()) + 1;
    r.origin = {"fixed", EntityKind::Curve, g.curve, "fixed"};
    r.terms = {{g.curve, 1}};
    r.rhs = g.lo;
    r.text = displayName(EntityKind::Curve, g.curve) + " fixed = " + std::to_string(g.lo);
    fixed.push_back(r);
  }
  system.reduction = reduceEqualities(system.rows, fixed);
  return system;
}

// ---- submap non-overlap ----------------------------------------------------------------------

namespace {

struct Placed {
  double i0, j0, i1, j1;  ///< start and end in i-j space
};

std::vector<Placed> layOut(const Loop& loop, const LoopLabels& l,
                           const std::function<double(Id)>& lengthOf) {
  std::vector<Placed> placed;
  double i = 0, j = 0;
  for (size_t k = 0; k < loop.uses.size(); ++k) {
    const double d = lengthOf(loop.uses[k].curve);
    Placed p{i, j, i, j};
    switch (l.labels[k]) {
      case Label::PlusI:
        p.i1 += d;
        break;
      case Label::MinusI:
        p.i1 -= d;
        break;
      case Label::PlusJ:
        p.j1 += d;
        break;
      case Label::MinusJ:
        p.j1 -= d;
        break;
    }
    i = p.i1, j = p.j1;
    placed.push_back(p);
  }
  return placed;
}

/// Length of the overlap of [a0,a1] and [b0,b1] (unordered ends).
double spanOverlap(double a0, double a1, double b0, double b1) {
  return std::min(std::max(a0, a1), std::max(b0, b1)) -
         std::max(std::min(a0, a1), std::min(b0, b1));
}

}  // namespace

std::optional<ConstraintRow> findSubmapOverlap(const Model& model, const SurfaceAnalysis& a,
                                               const std::vector<long>& intervals) {
  if (a.scheme != Scheme::Submap && a.scheme != Scheme::Map) return std::nullopt;
  if (!a.labelsValid) return std::nullopt;
  std::optional<ConstraintRow> worst;
  double worstAmount = 0;
  for (const LoopLabels& l : a.loops) {
    const Loop& loop = model.loop(l.loop);
    const auto ref = layOut(loop, l, [&](Id c) { return model.curve(c).length; });
    const auto got = layOut(loop, l, [&](Id c) {
      return static_cast<double>(intervals.at(static_cast<size_t>(c - 1)));
    });
    const double tol = 1e-6 * std::max(1.0, model.boundingBox().diagonal());
    const size_t n = loop.uses.size();
    for (size_t x = 0; x < n; ++x) {
      for (size_t y = x + 2; y < n; ++y) {
        if (isI(l.labels[x]) != isI(l.labels[y])) continue;
        const bool horizontal = isI(l.labels[x]);  // constant j
        auto across = [&](const Placed& p) { return horizontal ? p.j0 : p.i0; };
        auto along0 = [&](const Placed& p) { return horizontal ? p.i0 : p.j0; };
        auto along1 = [&](const Placed& p) { return horizontal ? p.i1 : p.j1; };
        const double refGap = across(ref[y]) - across(ref[x]);
        if (std::abs(refGap) < tol) continue;  // collinear in the model: no facing pair
        if (spanOverlap(along0(ref[x]), along1(ref[x]), along0(ref[y]), along1(ref[y])) <= tol)
          continue;
        if (spanOverlap(along0(got[x]), along1(got[x]), along0(got[y]), along1(got[y])) <= 0)
          continue;
        const double s = refGap > 0 ? 1 : -1;
        const double gap = s * (across(got[y]) - across(got[x]));
        if (gap >= 1) continue;
        // across(y) - across(x) = signed intervals of the perpendicular uses between them.
        std::vector<Term> terms;
        for (size_t k = x + 1; k < y; ++k) {
          if (isI(l.labels[k]) == horizontal) continue;
          terms.push_back(
              {loop.uses[k].curve, static_cast<long>(s) * (isPlus(l.labels[k]) ? 1 : -1)});
        }
        const double amount = 1 - gap;
        if (worst && amount <= worstAmount) continue;
        worstAmount = amount;
        worst = makeRow(terms, RowSense::GreaterEqual, 1,
                        {"submap-overlap", EntityKind::Surface, a.surface,
                         schemeName(a.scheme) + ", non-overlap, " + loopName(l)});
      }
    }
  }
  return worst;
}

}  // namespace iastudio
