#include "iastudio/settings.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/json_input.h"
#include "iastudio/constraint.h"
#include "iastudio/curve_goals.h"
#include "iastudio/error.h"
#include "iastudio/files.h"

namespace iastudio {

using json = nlohmann::ordered_json;

std::string firmnessName(Firmness firmness) {
  switch (firmness) {
    case Firmness::Default:
      return "default";
    case Firmness::Soft:
      return "soft";
    case Firmness::Hard:
      return "hard";
  }
  return "?";
}

std::optional<Firmness> parseFirmness(const std::string& name) {
  for (Firmness f : {Firmness::Default, Firmness::Soft, Firmness::Hard})
    if (firmnessName(f) == name) return f;
  return std::nullopt;
}

double defaultSize(const Model& model) {
  const double d = model.boundingBox().diagonal();
  return d > 0 ? d / 25.0 : 1.0;
}

namespace {

/// Reads one document with field paths for messages ("surfaces.4.size").
class SettingsReader {
 public:
  explicit SettingsReader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& why) const {
    throw InputError(origin_ + ": " + field + ": " + why);
  }

  double number(const json& j, const std::string& field) const {
    if (!j.is_number()) fail(field, "expected a number, got " + j.dump());
    return j.get<double>();
  }
  long whole(const json& j, const std::string& field) const {
    const double v = number(j, field);
    if (!std::isfinite(v) || v != std::floor(v) || std::abs(v) > 1e9)
      fail(field, "expected a whole number, got " + j.dump());
    return static_cast<long>(v);
  }
  std::string text(const json& j, const std::string& field) const {
    if (!j.is_string()) fail(field, "expected a string, got " + j.dump());
    return j.get<std::string>();
  }
  Id id(const std::string& key, const std::string& field) const {
    size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(key, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != key.size() || value < 1) fail(field, "'" + key + "' is not an id (1, 2, ...)");
    return value;
  }
  void object(const json& j, const std::string& field) const {
    if (!j.is_object()) fail(field, "expected an object");
  }
  void known(const json& j, const std::string& field,
             std::initializer_list<const char*> keys) const {
    for (auto it = j.begin(); it != j.end(); ++it) {
      bool ok = false;
      for (const char* k : keys) ok = ok || it.key() == k;
      if (!ok) fail(field + "." + it.key(), "unknown field");
    }
  }

  Settings read(const json& doc) const {
    object(doc, "document");
    known(doc, "document",
          {"format", "size", "closed_curve_min", "volumes", "surfaces", "curves", "constraints",
           "sweeps"});
    if (doc.contains("format") && text(doc["format"], "format") != "iastudio-settings/1")
      fail("format", "expected \"iastudio-settings/1\", got " + doc["format"].dump());
    Settings s;
    if (doc.contains("size")) s.size = number(doc["size"], "size");
    if (doc.contains("closed_curve_min"))
      s.closedCurveMinimum = whole(doc["closed_curve_min"], "closed_curve_min");
    if (doc.contains("volumes")) {
      object(doc["volumes"], "volumes");
      for (auto it = doc["volumes"].begin(); it != doc["volumes"].end(); ++it) {
        const std::string f = "volumes." + it.key();
        object(*it, f);
        known(*it, f, {"size"});
        VolumeSettings v;
        if (it->contains("size")) v.size = number((*it)["size"], f + ".size");
        s.volumes[id(it.key(), f)] = v;
      }
    }
    if (doc.contains("surfaces")) {
      object(doc["surfaces"], "surfaces");
      for (auto it = doc["surfaces"].begin(); it != doc["surfaces"].end(); ++it) {
        const std::string f = "surfaces." + it.key();
        object(*it, f);
        known(*it, f, {"size", "scheme", "loop_min", "vertex_types"});
        SurfaceSettings v;
        if (it->contains("size")) v.size = number((*it)["size"], f + ".size");
        if (it->contains("scheme")) {
          const std::string name = text((*it)["scheme"], f + ".scheme");
          v.scheme = parseScheme(name);
          if (!v.scheme)
            fail(f + ".scheme", "unknown scheme '" + name + "' (map, submap, pave, triprimitive)");
        }
        if (it->contains("loop_min")) v.loopMin = whole((*it)["loop_min"], f + ".loop_min");
        if (it->contains("vertex_types")) {
          const json& types = (*it)["vertex_types"];
          object(types, f + ".vertex_types");
          for (auto t = types.begin(); t != types.end(); ++t) {
            const std::string tf = f + ".vertex_types." + t.key();
            const std::string name = text(*t, tf);
            const auto type = parseVertexType(name);
            if (!type) fail(tf, "unknown vertex type '" + name + "' (end, corner, side, reversal)");
            v.vertexTypes[id(t.key(), tf)] = *type;
          }
        }
        s.surfaces[id(it.key(), f)] = v;
      }
    }
    if (doc.contains("curves")) {
      object(doc["curves"], "curves");
      for (auto it = doc["curves"].begin(); it != doc["curves"].end(); ++it) {
        const std::string f = "curves." + it.key();
        object(*it, f);
        known(*it, f, {"size", "intervals", "firmness", "lo", "hi"});
        CurveSettings c;
        if (it->contains("size")) c.size = number((*it)["size"], f + ".size");
        if (it->contains("intervals")) c.intervals = number((*it)["intervals"], f + ".intervals");
        if (it->contains("firmness")) {
          const std::string name = text((*it)["firmness"], f + ".firmness");
          c.firmness = parseFirmness(name);
          if (!c.firmness)
            fail(f + ".firmness", "unknown firmness '" + name + "' (default, soft, hard)");
        }
        if (it->contains("lo")) c.lo = whole((*it)["lo"], f + ".lo");
        if (it->contains("hi")) c.hi = whole((*it)["hi"], f + ".hi");
        s.curves[id(it.key(), f)] = c;
      }
    }
    if (doc.contains("sweeps")) {
      object(doc["sweeps"], "sweeps");
      for (auto it = doc["sweeps"].begin(); it != doc["sweeps"].end(); ++it) {
        const std::string f = "sweeps." + it.key();
        object(*it, f);
        known(*it, f, {"sources", "targets", "direction", "auto"});
        SweepSpec sweep;
        for (const char* side : {"sources", "targets"}) {
          if (!it->contains(side)) continue;
          const json& ids = (*it)[side];
          if (!ids.is_array()) fail(f + "." + side, "expected an array of surface ids");
          for (size_t i = 0; i < ids.size(); ++i) {
            const long v = whole(ids[i], f + "." + side + "[" + std::to_string(i) + "]");
            if (v < 1) fail(f + "." + side + "[" + std::to_string(i) + "]", "not a surface id");
            (std::string(side) == "sources" ? sweep.sources : sweep.targets)
                .push_back(static_cast<Id>(v));
          }
        }
        if (it->contains("direction")) {
          const json& d = (*it)["direction"];
          if (!d.is_array() || d.size() != 3) fail(f + ".direction", "expected [x, y, z]");
          sweep.direction = Vec3{number(d[0], f + ".direction"), number(d[1], f + ".direction"),
                                 number(d[2], f + ".direction")};
        }
        if (it->contains("auto")) {
          if (!(*it)["auto"].is_boolean()) fail(f + ".auto", "expected true or false");
          sweep.automatic = (*it)["auto"].get<bool>();
        }
        sweep.volume = id(it.key(), f);
        s.sweeps[sweep.volume] = sweep;
      }
    }
    if (doc.contains("constraints")) {
      if (!doc["constraints"].is_array()) fail("constraints", "expected an array of strings");
      for (size_t i = 0; i < doc["constraints"].size(); ++i)
        s.constraints.push_back(
            text(doc["constraints"][i], "constraints[" + std::to_string(i) + "]"));
    }
    return s;
  }

 private:
  std::string origin_;
};

void checkSize(const std::string& who, const std::optional<double>& size) {
  if (!size) return;
  if (!std::isfinite(*size) || *size <= 0) {
    std::ostringstream s;
    s << who << ": size must be a positive number (got " << *size << ")";
    throw InputError(s.str());
  }
}

}  // namespace

Settings parseSettingsJson(const std::string& text, const std::string& origin) {
  return SettingsReader(origin).read(parseJsonInput(text, origin + ": not valid JSON"));
}

Settings readSettingsFile(const std::string& path) {
  return parseSettingsJson(readFileMaybeGzipped(path, "settings file"), path);
}

std::string settingsToJson(const Settings& s) {
  json doc;
  doc["format"] = "iastudio-settings/1";
  if (s.size) doc["size"] = *s.size;
  if (s.closedCurveMinimum) doc["closed_curve_min"] = *s.closedCurveMinimum;
  for (const auto& [id, v] : s.volumes)
    if (v.size) doc["volumes"][std::to_string(id)]["size"] = *v.size;
  for (const auto& [id, v] : s.surfaces) {
    json j = json::object();
    if (v.size) j["size"] = *v.size;
    if (v.scheme) j["scheme"] = schemeName(*v.scheme);
    if (v.loopMin) j["loop_min"] = *v.loopMin;
    for (const auto& [vertex, type] : v.vertexTypes)
      j["vertex_types"][std::to_string(vertex)] = vertexTypeName(type);
    doc["surfaces"][std::to_string(id)] = j;
  }
  for (const auto& [id, c] : s.curves) {
    json j = json::object();
    if (c.size) j["size"] = *c.size;
    if (c.intervals) j["intervals"] = *c.intervals;
    if (c.firmness) j["firmness"] = firmnessName(*c.firmness);
    if (c.lo) j["lo"] = *c.lo;
    if (c.hi) j["hi"] = *c.hi;
    doc["curves"][std::to_string(id)] = j;
  }
  if (!s.constraints.empty()) doc["constraints"] = s.constraints;
  for (const auto& [id, w] : s.sweeps) {
    json j = json::object();
    if (!w.sources.empty()) j["sources"] = w.sources;
    if (!w.targets.empty()) j["targets"] = w.targets;
    if (w.direction) j["direction"] = {w.direction->x, w.direction->y, w.direction->z};
    if (w.automatic) j["auto"] = true;
    doc["sweeps"][std::to_string(id)] = j;
  }
  return doc.dump(2);
}

void validateSettings(const Model& model, const Settings& s) {
  checkSize("default size", s.size);
  if (s.closedCurveMinimum && *s.closedCurveMinimum < 1)
    throw InputError("closed curve minimum must be at least 1 (got " +
                     std::to_string(*s.closedCurveMinimum) + ")");
  for (const auto& [id, v] : s.volumes) {
    (void)model.volume(id);
    checkSize(displayName(EntityKind::Volume, id), v.size);
  }
  for (const auto& [id, v] : s.surfaces) {
    const Surface& surface = model.surface(id);
    const std::string who = displayName(EntityKind::Surface, id);
    checkSize(who, v.size);
    if (v.loopMin && *v.loopMin < 1)
      throw InputError(who + ": loop minimum must be at least 1 (got " +
                       std::to_string(*v.loopMin) + ")");
    for (const auto& [vertex, type] : v.vertexTypes) {
      (void)type;
      bool onSurface = false;
      for (Id loopId : surface.loops)
        for (Id v2 : model.loop(loopId).vertices) onSurface = onSurface || v2 == vertex;
      if (!onSurface)
        throw InputError(who + ": vertex " + std::to_string(vertex) + " is not on this surface");
    }
  }
  for (const auto& [id, c] : s.curves) {
    (void)model.curve(id);
    const std::string who = displayName(EntityKind::Curve, id);
    checkSize(who, c.size);
    if (c.intervals && (!std::isfinite(*c.intervals) || *c.intervals <= 0)) {
      std::ostringstream m;
      m << who << ": intervals must be a positive number (got " << *c.intervals << ")";
      throw InputError(m.str());
    }
    if (c.lo && *c.lo < 1)
      throw InputError(who + ": lower bound must be at least 1 (got " + std::to_string(*c.lo) +
                       ")");
    if (c.lo && c.hi && *c.lo > *c.hi)
      throw InputError(who + ": lower bound " + std::to_string(*c.lo) + " exceeds upper bound " +
                       std::to_string(*c.hi));
    if (c.firmness == Firmness::Hard) {
      if (!c.intervals) throw InputError(who + ": hard firmness needs an interval count");
      if (*c.intervals != std::floor(*c.intervals)) {
        std::ostringstream m;
        m << who << ": a fixed interval count must be whole (got " << *c.intervals << ")";
        throw InputError(m.str());
      }
      // Checked before the conversion to long, which a count past 2^63 would overflow.
      if (*c.intervals > kLargestGoal) {
        std::ostringstream m;
        m << who << ": a fixed interval count of " << *c.intervals
          << " is beyond the largest supported, 2^40";
        throw InputError(m.str());
      }
      const long fixed = static_cast<long>(*c.intervals);
      if ((c.lo && fixed < *c.lo) || (c.hi && fixed > *c.hi))
        throw InputError(who + ": fixed at " + std::to_string(fixed) + ", outside its bounds [" +
                         (c.lo ? std::to_string(*c.lo) : "1") + ", " +
                         (c.hi ? std::to_string(*c.hi) : "inf") + "]");
    }
  }
  for (size_t i = 0; i < s.constraints.size(); ++i)
    (void)parseUserConstraint(s.constraints[i], static_cast<int>(i) + 1, model);
  for (const auto& [id, w] : s.sweeps) {
    (void)model.volume(id);
    const std::string who = displayName(EntityKind::Volume, id);
    const int modes =
        (!w.sources.empty() || !w.targets.empty()) + (w.direction.has_value()) + w.automatic;
    if (modes != 1)
      throw InputError(
          who + ": give a sweep as sources and targets, or a direction, or auto (one of them)");
    if (w.direction && !(std::isfinite(w.direction->x) && std::isfinite(w.direction->y) &&
                         std::isfinite(w.direction->z) && norm(*w.direction) > 0))
      throw InputError(who + ": sweep direction must be a finite non-zero vector");
    for (const auto* ids : {&w.sources, &w.targets})
      for (Id surface : *ids) (void)model.surface(surface);
  }
}

}  // namespace iastudio
