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
    const double c = dot(surface.planeNormal, d);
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
  struct Candidate {
    Vec3 direction;
    double area;
  };
  std::vector<Candidate> candidates;
  for (Id s : model.volume(volume).surfaces) {
    const Surface& f = model.surface(s);
    if (!f.planar) continue;
    const Vec3 d = -f.planeNormal;  // this surface would be a source
    bool known = false;
    for (const Candidate& c : candidates) known = known || norm(c.direction - d) < 1e-6;
    if (known) continue;
    double area = 0;
    for (Id t : model.volume(volume).surfaces)
      if (model.surface(t).planar && std::abs(dot(model.surface(t).planeNormal, d)) > 1 - 1e-6)
        area += model.surface(t).area;
    candidates.push_back({d, area});
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.area > b.area; });
  std::string tried;
  for (const Candidate& c : candidates) {
    const SweepSpec spec = sweepByDirection(model, volume, c.direction);
    try {
      (void)analyzeSweep(model, surfaces, spec, 1);
      return spec;
    } catch (const InputError& e) {
      std::ostringstream s;
      s << "\n  (" << c.direction.x + 0.0 << ", " << c.direction.y + 0.0 << ", "
        << c.direction.z + 0.0 << "): " << e.what();  // + 0.0: no "-0" in messages
      tried += s.str();
    }
  }
  throw InputError(
      displayName(EntityKind::Volume, volume) + ": no sweep direction fits" +
      (tried.empty() ? std::string(" (no planar surface to sweep from)") : ":" + tried));
}

}  // namespace iastudio
