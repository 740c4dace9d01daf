#include "iastudio/project.h"

#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/json_input.h"
#include "iastudio/error.h"
#include "iastudio/files.h"
#include "iastudio/merge.h"
#include "iastudio/model_io.h"

namespace iastudio {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {
constexpr const char* kFormat = "iastudio-project/1";
constexpr const char* kFormatPrefix = "iastudio-project/";
}  // namespace

std::string contentHash(const std::string& spec) {
  if (spec.rfind("example:", 0) == 0) return "example";
  std::ifstream in(spec, std::ios::binary);
  if (!in) throw InputError(spec + ": cannot read the model file");
  uLong crc = crc32(0L, Z_NULL, 0);
  size_t bytes = 0;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    const std::streamsize n = in.gcount();
    if (n <= 0) break;
    crc = crc32(crc, reinterpret_cast<const Bytef*>(buffer), static_cast<uInt>(n));
    bytes += static_cast<size_t>(n);
  }
  char text[64];
  std::snprintf(text, sizeof text, "crc32:%08lx:%zu", crc, bytes);
  return text;
}

namespace {

/// The "camera" block; every value finite, the camera not at its focal point, an up direction.
ProjectCamera parseCamera(const json& c, const std::string& path) {
  if (!c.is_object())
    throw InputError(path +
                     ": camera: expected {\"position\", \"focal_point\", \"view_up\", "
                     "\"view_angle\"}");
  auto vector = [&](const char* key) {
    const std::string where = path + ": camera." + key;
    if (!c.contains(key) || !c[key].is_array() || c[key].size() != 3)
      throw InputError(where + ": expected [x, y, z]");
    std::array<double, 3> v{};
    for (size_t i = 0; i < 3; ++i) {
      if (!c[key][i].is_number() || !std::isfinite(c[key][i].get<double>()))
        throw InputError(where + ": expected finite numbers");
      v[i] = c[key][i].get<double>();
    }
    return v;
  };
  ProjectCamera camera;
  camera.position = vector("position");
  camera.focalPoint = vector("focal_point");
  camera.viewUp = vector("view_up");
  if (camera.position == camera.focalPoint)
    throw InputError(path + ": camera: position and focal_point are the same point");
  if (camera.viewUp == std::array<double, 3>{0, 0, 0})
    throw InputError(path + ": camera.view_up: expected a direction, not 0, 0, 0");
  if (c.contains("view_angle")) {
    const json& a = c["view_angle"];
    if (!a.is_number() || !std::isfinite(a.get<double>()) || a.get<double>() <= 0 ||
        a.get<double>() >= 180)
      throw InputError(path + ": camera.view_angle: expected degrees between 0 and 180");
    camera.viewAngle = a.get<double>();
  }
  return camera;
}

}  // namespace

std::string projectToJson(const Project& p) {
  json doc;
  doc["format"] = kFormat;
  doc["model"] = {{"spec", p.modelSpec}, {"hash", p.modelHash}};
  if (p.merge) doc["model"]["merge"] = true;
  doc["settings"] = json::parse(settingsToJson(p.settings));
  if (!p.solution.empty()) doc["solution"] = p.solution;
  if (p.camera)
    doc["camera"] = {{"position", p.camera->position},
                     {"focal_point", p.camera->focalPoint},
                     {"view_up", p.camera->viewUp},
                     {"view_angle", p.camera->viewAngle}};
  return doc.dump(2) + "\n";
}

Project readProject(const std::string& path) {
  return parseProject(readFileMaybeGzipped(path, "project file"), path);
}

Project parseProject(const std::string& text, const std::string& path) {
  const json doc = parseJsonInput(text, path + ": not a project file (not valid JSON");
  if (!doc.is_object() || !doc.contains("format") || !doc["format"].is_string())
    throw InputError(path + ": not a project file (no \"format\")");
  const std::string format = doc["format"].get<std::string>();
  if (format != kFormat) {
    if (format.rfind(kFormatPrefix, 0) == 0)
      throw InputError(path + ": written by a newer IA Studio (" + format + "; this one reads " +
                       kFormat + ")");
    throw InputError(path + ": not a project file (format \"" + format + "\")");
  }
  if (!doc.contains("model") || !doc["model"].is_object() || !doc["model"].contains("spec") ||
      !doc["model"]["spec"].is_string() || !doc["model"].contains("hash") ||
      !doc["model"]["hash"].is_string())
    throw InputError(path + ": model: expected {\"spec\": ..., \"hash\": ...}");
  Project p;
  p.modelSpec = doc["model"]["spec"].get<std::string>();
  p.modelHash = doc["model"]["hash"].get<std::string>();
  if (doc["model"].contains("merge")) {
    if (!doc["model"]["merge"].is_boolean())
      throw InputError(path + ": model.merge: expected true or false");
    p.merge = doc["model"]["merge"].get<bool>();
  }
  if (doc.contains("settings"))
    p.settings = parseSettingsJson(doc["settings"].dump(), path + " (settings)");
  if (doc.contains("solution")) {
    const json& x = doc["solution"];
    if (!x.is_array()) throw InputError(path + ": solution: expected an array of interval counts");
    for (size_t i = 0; i < x.size(); ++i) {
      if (!x[i].is_number_integer() || x[i].get<long>() < 0)
        throw InputError(path + ": solution[" + std::to_string(i) +
                         "]: expected a whole number >= 0");
      p.solution.push_back(x[i].get<long>());
    }
  }
  if (doc.contains("camera")) p.camera = parseCamera(doc["camera"], path);
  return p;
}

Model loadProjectModel(const Project& p, const std::atomic<bool>* stop) {
  if (p.modelSpec.rfind("example:", 0) != 0) {
    if (!fs::exists(p.modelSpec))
      throw InputError(p.modelSpec + ": the project's model file is missing");
    const std::string now = contentHash(p.modelSpec);
    if (now != p.modelHash)
      throw InputError(p.modelSpec + ": changed since the project was saved (" + p.modelHash +
                       " then, " + now + " now); open the model itself to start again from it");
  }
  Model model = loadModel(p.modelSpec, stop);
  return p.merge ? imprintAndMerge(model).model : model;
}

}  // namespace iastudio
