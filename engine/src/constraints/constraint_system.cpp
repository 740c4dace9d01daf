// Collecting a model's rows: surfaces, user, volumes; then the reduction (constraint_system.h).

#include "iastudio/constraint_system.h"

#include <atomic>
#include <map>

namespace iastudio {

namespace {

SparseRow sparseRowOf(const ConstraintRow& row) {
  SparseRow out;
  out.id = row.id;
  for (const Term& t : row.terms) out.terms.push_back({t.curve, t.coefficient});
  out.rhs = row.rhs;
  out.text = row.text;
  return out;
}

/// Every equality row, then one "curve N fixed = K" row per hard count (ids after the rows), so
/// contradictory fixed counts are caught with the rows.
Reduction reduceSystem(const ConstraintSystem& system) {
  std::vector<SparseRow> equalities;
  for (const ConstraintRow& r : system.rows)
    if (r.sense == Sense::Equal) equalities.push_back(sparseRowOf(r));
  int nextId = static_cast<int>(system.rows.size()) + 1;
  for (const CurveGoal& g : system.curves) {
    if (g.firmness != Firmness::Hard) continue;
    equalities.push_back(
        {nextId++,
         {{g.curve, 1}},
         g.lo,
         displayName(EntityKind::Curve, g.curve) + " fixed = " + std::to_string(g.lo)});
  }
  return reduceEqualities(equalities);
}

/// The settings without what only sets curve goals and bounds: a surface left with nothing but
/// a size is dropped, so "size 2 on surface 4" and no entry at all compare equal.
Settings withoutGoalSettings(Settings s) {
  s.size.reset();
  s.closedCurveMinimum.reset();
  s.volumes.clear();
  s.curves.clear();
  for (auto it = s.surfaces.begin(); it != s.surfaces.end();) {
    it->second.size.reset();
    const SurfaceSettings& f = it->second;
    it = !f.scheme && !f.loopMin && f.vertexTypes.empty() ? s.surfaces.erase(it) : std::next(it);
  }
  return s;
}

}  // namespace

std::optional<ConstraintSystem> rebuildGoals(const ConstraintSystem& base,
                                             const Settings& baseSettings, const Model& model,
                                             const Settings& settings) {
  if (settingsToJson(withoutGoalSettings(baseSettings)) !=
      settingsToJson(withoutGoalSettings(settings)))
    return std::nullopt;
  validateSettings(model, settings);
  ById<CurveGoal> curves = curveGoals(model, settings);
  if (curves.size() != base.curves.size()) return std::nullopt;
  for (const CurveGoal& g : curves) {
    const CurveGoal& was = base.curves[g.curve];
    // A fixed count is a row of the reduction; goals and bounds are the solver's alone.
    const bool hard = g.firmness == Firmness::Hard;
    if (hard != (was.firmness == Firmness::Hard) || (hard && g.lo != was.lo)) return std::nullopt;
  }
  ConstraintSystem out = base;
  out.curves = std::move(curves);
  return out;
}

ConstraintSystem systemAfterEdit(const ConstraintSystem& base, const Settings& baseSettings,
                                 const Model& model, const Settings& settings) {
  std::optional<ConstraintSystem> quick = rebuildGoals(base, baseSettings, model, settings);
  return quick ? std::move(*quick) : buildConstraintSystem(model, settings);
}

ConstraintSystem buildConstraintSystem(const Model& model, const Settings& settings) {
  validateSettings(model, settings);
  ConstraintSystem system;
  static std::atomic<unsigned long long> builds{0};  // builds run on several threads
  system.structure = ++builds;
  system.curves = curveGoals(model, settings);
  std::map<Id, const SurfaceSettings*> surfaceSettings;
  for (const Surface& s : model.surfaces()) {
    const SurfaceSettings* ss = nullptr;
    if (auto it = settings.surfaces.find(s.id); it != settings.surfaces.end()) ss = &it->second;
    surfaceSettings[s.id] = ss;
    system.surfaces.push_back(analyzeSurface(model, s.id, ss));
  }
  std::vector<SweepSpec> specs;
  std::map<Id, Id> projectedTargets;  // target surface -> its volume
  for (const auto& [volume, request] : settings.sweeps) {
    SweepSpec spec = request;
    spec.volume = volume;
    try {
      spec = resolveSweep(model, spec, system.surfaces);
    } catch (const InputError& e) {
      if (!request.automatic) throw;
      system.unswept.push_back(e.what());
      continue;
    }
    for (Id t : spec.targets) projectedTargets[t] = volume;
    specs.push_back(spec);
  }
  for (const Surface& s : model.surfaces()) {
    SurfaceAnalysis& a = system.surfaces[s.id];
    const auto target = projectedTargets.find(s.id);
    if (target != projectedTargets.end())
      a.reason += "; target of " + displayName(EntityKind::Volume, target->second) +
                  ", meshed by the sweep: no scheme rows, its boundary even";
    auto rows = surfaceRows(
        model, a, surfaceSettings[s.id], static_cast<int>(system.rows.size()) + 1,
        target == projectedTargets.end() ? FaceMeshing::ByScheme : FaceMeshing::ByProjection);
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
  system.reduction = reduceSystem(system);
  return system;
}

}  // namespace iastudio
