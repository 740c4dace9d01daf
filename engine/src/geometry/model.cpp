#include <algorithm>

#include "iastudio/error.h"
#include "iastudio/topology.h"

namespace iastudio {

std::string kindName(EntityKind kind) {
  switch (kind) {
    case EntityKind::Volume:
      return "volume";
    case EntityKind::Shell:
      return "shell";
    case EntityKind::Surface:
      return "surface";
    case EntityKind::Loop:
      return "loop";
    case EntityKind::Curve:
      return "curve";
    case EntityKind::Vertex:
      return "vertex";
  }
  return "entity";
}

std::string displayName(EntityKind kind, Id id) {
  return kindName(kind) + " " + std::to_string(id);
}

namespace {
template <typename T>
const T& byId(const std::vector<T>& items, Id id, EntityKind kind) {
  if (id < 1 || id > static_cast<Id>(items.size())) {
    throw InputError(displayName(kind, id) + " does not exist (the model has " +
                     std::to_string(items.size()) + " " + kindName(kind) +
                     (items.size() == 1 ? "" : "s") + ")");
  }
  return items[static_cast<size_t>(id - 1)];
}
}  // namespace

Model::Model() = default;
Model::~Model() = default;
Model::Model(const Model&) = default;
Model& Model::operator=(const Model&) = default;
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;

const Volume& Model::volume(Id id) const { return byId(volumes_, id, EntityKind::Volume); }
const Shell& Model::shell(Id id) const { return byId(shells_, id, EntityKind::Shell); }
const Surface& Model::surface(Id id) const { return byId(surfaces_, id, EntityKind::Surface); }
const Loop& Model::loop(Id id) const { return byId(loops_, id, EntityKind::Loop); }
const Curve& Model::curve(Id id) const { return byId(curves_, id, EntityKind::Curve); }
const Vertex& Model::vertex(Id id) const { return byId(vertices_, id, EntityKind::Vertex); }

std::vector<std::vector<CurveUse>> Model::curveUsesBySurfaceLoop(Id surfaceId) const {
  std::vector<std::vector<CurveUse>> result;
  for (Id loopId : surface(surfaceId).loops) result.push_back(loop(loopId).uses);
  return result;
}

const std::vector<Id>& Model::surfacesOfCurve(Id curveId) const { return curve(curveId).surfaces; }

const std::vector<Id>& Model::curvesOfVertex(Id vertexId) const { return vertex(vertexId).curves; }

BoundingBox volumeBox(const Model& model, const Volume& volume) {
  BoundingBox box;
  for (Id s : volume.surfaces) {
    box.add(model.surface(s).box.min);
    box.add(model.surface(s).box.max);
  }
  return box;
}

std::vector<Id> surfaceCurves(const Model& model, const Surface& surface) {
  std::vector<Id> curves;
  for (Id loopId : surface.loops)
    for (const CurveUse& u : model.loop(loopId).uses) curves.push_back(u.curve);
  std::sort(curves.begin(), curves.end());
  curves.erase(std::unique(curves.begin(), curves.end()), curves.end());
  return curves;
}

int outwardSense(const Surface& surface, Id volume) { return volume == surface.volume ? 1 : -1; }

bool anyMergedSurface(const Model& model) {
  return std::any_of(model.surfaces().begin(), model.surfaces().end(),
                     [](const Surface& s) { return s.volumes.size() > 1; });
}

std::vector<Id> curveVolumes(const Model& model, const Curve& curve) {
  std::vector<Id> volumes;
  for (Id s : curve.surfaces)
    for (Id v : model.surface(s).volumes) volumes.push_back(v);
  std::sort(volumes.begin(), volumes.end());
  volumes.erase(std::unique(volumes.begin(), volumes.end()), volumes.end());
  return volumes;
}

bool periodicSurface(const Model& model, const Surface& surface) {
  for (Id loopId : surface.loops) {
    const auto& uses = model.loop(loopId).uses;
    for (size_t i = 0; i < uses.size(); ++i)
      for (size_t k = i + 1; k < uses.size(); ++k)
        if (uses[i].curve == uses[k].curve) return true;
  }
  return false;
}

}  // namespace iastudio
