// The rows of a surface's scheme (scheme_rows.h).

#include "iastudio/scheme_rows.h"

#include <algorithm>

namespace iastudio {

namespace {

ConstraintRow makeRow(std::vector<Term> terms, Sense sense, long rhs, Provenance origin) {
  ConstraintRow row;
  row.origin = std::move(origin);
  row.terms = normalizeTerms(std::move(terms));
  row.sense = sense;
  row.rhs = rhs;
  row.text = formatRow(row);
  return row;
}

/// A row without terms that holds (every coefficient cancelled, as a seam's j row does).
bool triviallyTrue(const ConstraintRow& row) {
  return row.terms.empty() && senseHolds(row.sense, 0, row.rhs);
}

}  // namespace

std::vector<ConstraintRow> surfaceRows(const Model& model, const SurfaceAnalysis& a,
                                       const SurfaceSettings* settings, int firstId,
                                       FaceMeshing meshing) {
  const bool schemeRows = meshing == FaceMeshing::ByScheme;
  std::vector<ConstraintRow> rows;
  const std::string scheme = schemeName(a.scheme);
  auto origin = [&](RowKind kind, const std::string& label) {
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
    const bool map = a.scheme == Scheme::Map;
    rows.push_back(makeRow(iTerms, Sense::Equal, 0,
                           origin(map ? RowKind::MapI : RowKind::SubmapI, scheme + ", i" + where)));
    rows.push_back(makeRow(jTerms, Sense::Equal, 0,
                           origin(map ? RowKind::MapJ : RowKind::SubmapJ, scheme + ", j" + where)));
  }
  if (schemeRows && a.scheme == Scheme::Pave)
    rows.push_back(makeRow(all, Sense::Even, 0, origin(RowKind::PaveEven, "pave, even")));
  if (!schemeRows)
    rows.push_back(makeRow(all, Sense::Even, 0, origin(RowKind::TargetEven, "target, even")));
  if (schemeRows && a.scheme == Scheme::TriPrimitive) {
    // Even and at least 6: sum - 2 is even and at least 4.
    rows.push_back(makeRow(all, Sense::Even, 2, origin(RowKind::TriEven, "triprimitive, even")));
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
      rows.push_back(
          makeRow(terms, Sense::LessEqual, -2,
                  origin(RowKind::TriSide, "triprimitive, side " + std::to_string(s + 1))));
    }
  }
  if (settings && settings->loopMin) {
    for (const LoopLabels& l : a.loops) {
      std::vector<Term> terms;
      for (const CurveUse& u : model.loop(l.loop).uses) terms.push_back({u.curve, 1});
      rows.push_back(makeRow(terms, Sense::GreaterEqual, *settings->loopMin,
                             origin(RowKind::LoopMin, "loop minimum, " + loopName(l))));
    }
  }
  rows.erase(std::remove_if(rows.begin(), rows.end(), triviallyTrue), rows.end());
  for (size_t i = 0; i < rows.size(); ++i) rows[i].id = firstId + static_cast<int>(i);
  return rows;
}

}  // namespace iastudio
