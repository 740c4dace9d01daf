#include <nlohmann/json.hpp>
#include <sstream>

#include "iastudio/model_json.h"

namespace iastudio {

namespace {
nlohmann::ordered_json point(Vec3 p) { return nlohmann::ordered_json::array({p.x, p.y, p.z}); }
}  // namespace

std::string modelToJson(const Model& model, const std::vector<SweepSpec>& sweeps, int indent) {
  using json = nlohmann::ordered_json;
  json out;
  out["source"] = model.source();
  json volumes = json::array();
  for (const Volume& v : model.volumes())
    volumes.push_back({{"id", v.id}, {"shells", v.shells}, {"surfaces", v.surfaces}});
  out["volumes"] = volumes;
  json surfaces = json::array();
  for (const Surface& s : model.surfaces()) {
    json loops = json::array();
    for (Id loopId : s.loops) {
      json uses = json::array();
      for (const CurveUse& u : model.loop(loopId).uses)
        uses.push_back({{"curve", u.curve}, {"sense", u.sense}});
      loops.push_back(uses);
    }
    json entry = {{"id", s.id},
                  {"volume", s.volume},
                  {"volumes", s.volumes},
                  {"geometry", s.geometry},
                  {"loops", loops},
                  {"area", s.area},
                  {"centroid", point(s.centroid)}};
    if (s.planar) entry["normal"] = point(s.planeNormal);
    surfaces.push_back(entry);
  }
  out["surfaces"] = surfaces;
  json curves = json::array();
  for (const Curve& c : model.curves())
    curves.push_back({{"id", c.id},
                      {"geometry", c.geometry},
                      {"length", c.length},
                      {"start_vertex", c.start},
                      {"end_vertex", c.end},
                      {"start", point(c.startPoint)},
                      {"end", point(c.endPoint)},
                      {"midpoint", point(c.midpoint)},
                      {"surfaces", c.surfaces}});
  out["curves"] = curves;
  json vertices = json::array();
  for (const Vertex& v : model.vertices())
    vertices.push_back({{"id", v.id}, {"point", point(v.point)}, {"curves", v.curves}});
  out["vertices"] = vertices;
  out["bounding_box"] = {{"min", point(model.boundingBox().min)},
                         {"max", point(model.boundingBox().max)}};
  if (!sweeps.empty()) {
    json intended = json::array();
    for (const SweepSpec& d : sweeps)
      intended.push_back({{"volume", d.volume}, {"sources", d.sources}, {"targets", d.targets}});
    out["intended_sweep"] = intended;
  }
  out["notes"] = model.notes();
  return out.dump(indent);
}

std::string modelSummary(const Model& model, const std::vector<SweepSpec>& sweeps) {
  std::ostringstream s;
  s << model.source() << ": " << model.volumes().size() << " volumes, " << model.surfaces().size()
    << " surfaces, " << model.loops().size() << " loops, " << model.curves().size() << " curves, "
    << model.vertices().size() << " vertices\n";
  for (const Volume& v : model.volumes())
    s << "  " << displayName(EntityKind::Volume, v.id) << ": " << v.surfaces.size() << " surfaces, "
      << v.shells.size() << " shells\n";
  for (const Surface& f : model.surfaces()) {
    s << "  " << displayName(EntityKind::Surface, f.id) << " (" << f.geometry
      << (f.volumes.size() > 1 ? ", merged between volumes " : ", volume ");
    for (size_t i = 0; i < f.volumes.size(); ++i) s << (i ? " and " : "") << f.volumes[i];
    s << "): loops";
    for (Id loopId : f.loops) {
      s << " [";
      const Loop& loop = model.loop(loopId);
      for (size_t i = 0; i < loop.uses.size(); ++i)
        s << (i ? " " : "") << (loop.uses[i].sense > 0 ? "+" : "-") << loop.uses[i].curve;
      s << "]";
    }
    s << "\n";
  }
  auto names = [](const std::vector<Id>& ids) {
    std::string text;
    for (Id id : ids) text += (text.empty() ? "" : ", ") + std::to_string(id);
    return text.empty() ? std::string("none") : text;
  };
  for (const SweepSpec& d : sweeps)
    s << "  intended sweep of " << displayName(EntityKind::Volume, d.volume) << ": sources "
      << names(d.sources) << "; targets " << names(d.targets) << "\n";
  for (const std::string& note : model.notes()) s << "  note: " << note << "\n";
  return s.str();
}

}  // namespace iastudio
