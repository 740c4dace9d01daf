// Designating a sweep by direction, or finding one (sweep.h).

#include <algorithm>
#include <cmath>
#include <sstream>

#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/sweep.h"

namespace iastudio {

SweepSpec sweepByDirection(const Model& model, Id volume, Vec3 direction) {
  const Vec3 d = normalized(direction);
  if (norm(d) == 0)
    throw InputError(displayName(EntityKind::Volume, volume) + ": sweep direction is zero");
  SweepSpec spec;
  spec.volume = volume;
  spec.direction = d;
  for (Id s : model.volume(volume).surfaces) {
    const Surface& surface = model.surface(s);
    if (!surface.planar) continue;
    const double c = outwardSense(surface, volume) * dot(surface.planeNormal, d);
    if (c < -1 + 1e-6) spec.sources.push_back(s);
    if (c > 1 - 1e-6) spec.targets.push_back(s);
  }
  return spec;
}

std::vector<SweepSpec> sweepsByDirection(const Model& model, Vec3 direction) {
  std::vector<SweepSpec> specs;
  for (const Volume& v : model.volumes()) specs.push_back(sweepByDirection(model, v.id, direction));
  return specs;
}

std::vector<SweepSpec> intendedSweeps(const Model& model) {
  const auto direction = intendedSweepDirection(model);
  if (!direction) return {};
  std::vector<SweepSpec> specs = sweepsByDirection(model, *direction);
  for (SweepSpec& s : specs) s.direction.reset();  // a designation by surface ids
  return specs;
}

SweepSpec resolveSweep(const Model& model, const SweepSpec& request,
                       const ById<SurfaceAnalysis>& surfaces) {
  if (request.automatic) return autoSweep(model, request.volume, surfaces);
  if (request.direction) return sweepByDirection(model, request.volume, *request.direction);
  SweepSpec spec = request;
  spec.automatic = false;
  return spec;
}

SweepSpec autoSweep(const Model& model, Id volume, const ById<SurfaceAnalysis>& surfaces) {
  // Candidates: against each planar surface's normal. Tried in the order a meshing engineer
  // would: the most planar area across the sweep (the caps), then, between a direction and its
  // opposite (same area), the fewest targets and the most sources: many-to-one, the way Cubit
  // sweeps (a boss or a blind hole from the top makes two sources onto one bottom; the other way
  // round would be one source onto two targets).
  struct Candidate {
    Vec3 direction;
    double area;
    SweepSpec spec;
  };
  std::vector<Candidate> candidates;
  for (Id s : model.volume(volume).surfaces) {
    const Surface& f = model.surface(s);
    if (!f.planar) continue;
    const Vec3 d = -outwardSense(f, volume) * f.planeNormal;  // this surface would be a source
    bool known = false;
    for (const Candidate& c : candidates) known = known || norm(c.direction - d) < 1e-6;
    if (known) continue;
    double area = 0;
    for (Id t : model.volume(volume).surfaces)
      if (model.surface(t).planar && std::abs(dot(model.surface(t).planeNormal, d)) > 1 - 1e-6)
        area += model.surface(t).area;
    candidates.push_back({d, area, sweepByDirection(model, volume, d)});
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) {
                     const double scale = std::max({a.area, b.area, 1e-300});
                     if (std::abs(a.area - b.area) > 1e-9 * scale) return a.area > b.area;
                     if (a.spec.targets.size() != b.spec.targets.size())
                       return a.spec.targets.size() < b.spec.targets.size();
                     return a.spec.sources.size() > b.spec.sources.size();
                   });
  auto name = [](Vec3 d) {
    std::ostringstream s;
    s << "(" << d.x + 0.0 << ", " << d.y + 0.0 << ", " << d.z + 0.0 << ")";  // + 0.0: no "-0"
    return s.str();
  };
  std::string tried;
  std::string refused;
  for (const Candidate& c : candidates) {
    SweepSpec spec = c.spec;
    try {
      (void)analyzeSweep(model, surfaces, spec, 1);
      std::ostringstream why;
      why << "sweep direction " << name(c.direction)
          << " found automatically: " << spec.sources.size()
          << (spec.sources.size() == 1 ? " source, " : " sources, ") << spec.targets.size()
          << (spec.targets.size() == 1 ? " target" : " targets")
          << "; chosen for the most planar area across the sweep, then the fewest targets and "
             "the most sources"
          << (refused.empty() ? "" : "; refused before it: " + refused);
      spec.choice = why.str();
      return spec;
    } catch (const InputError& e) {
      tried += "\n  " + name(c.direction) + ": " + e.what();
      refused += (refused.empty() ? "" : ", ") + name(c.direction);
    }
  }
  throw InputError(
      displayName(EntityKind::Volume, volume) + ": no sweep direction fits" +
      (tried.empty() ? std::string(" (no planar surface to sweep from)") : ":" + tried));
}

}  // namespace iastudio
