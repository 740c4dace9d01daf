// Submap self-overlap in i-j space (submap_overlap.h).

#include "iastudio/submap_overlap.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "iastudio/by_id.h"

namespace iastudio {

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
    const auto got =
        layOut(loop, l, [&](Id c) { return static_cast<double>(intervalOf(intervals, c)); });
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
        worst = ConstraintRow{};
        worst->origin = {RowKind::SubmapOverlap, EntityKind::Surface, a.surface,
                         schemeName(a.scheme) + ", non-overlap, " + loopName(l)};
        worst->terms = normalizeTerms(terms);
        worst->sense = Sense::GreaterEqual;
        worst->rhs = 1;
        worst->text = formatRow(*worst);
      }
    }
  }
  return worst;
}

}  // namespace iastudio
