// The engine's side of the geometry library (geometry_module.h): opening it on first use, and
// the public functions it implements, each a call through its table.

#include "geometry/geometry_module.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>

#include "iastudio/error.h"
#include "iastudio/model_io.h"

namespace iastudio {

namespace {

constexpr const char* kLibrary = "libiastudio_geometry.so";

std::atomic<double> gImportTimeout{kDefaultImportTimeout};

/// The library beside the engine's own code (the build tree keeps them in one folder), else
/// wherever the loader finds it.
const GeometryModule* openModule(std::string& error) {
  Dl_info self{};
  std::vector<std::string> candidates;
  if (dladdr(reinterpret_cast<void*>(&openModule), &self) != 0 && self.dli_fname)
    candidates.push_back((std::filesystem::path(self.dli_fname).parent_path() / kLibrary).string());
  candidates.push_back(kLibrary);
  for (const std::string& name : candidates) {
    // Never closed: models keep pointers into it (their geometry's destructors).
    void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!handle) {
      const char* why = dlerror();
      error += std::string(error.empty() ? "" : "; ") + (why ? why : name);
      continue;
    }
    using Entry = const GeometryModule* (*)();
    if (auto entry = reinterpret_cast<Entry>(dlsym(handle, "iastudio_geometry_module")))
      return entry();
    error += "; " + name + " has no iastudio_geometry_module";
  }
  return nullptr;
}

}  // namespace

const GeometryModule& geometryModule() {
  static std::once_flag once;
  static const GeometryModule* module = nullptr;
  static std::string error;
  std::call_once(once, [] { module = openModule(error); });
  if (!module) throw Error("the geometry kernel library could not be loaded: " + error);
  return *module;
}

double importTimeout() { return gImportTimeout.load(); }
void setImportTimeout(double seconds) { gImportTimeout.store(seconds); }

std::vector<ExampleInfo> listExamples() { return geometryModule().listExamples(); }
Model buildExample(const std::string& name) { return geometryModule().buildExample(name); }
std::optional<Vec3> intendedSweepDirection(const Model& model) {
  return geometryModule().intendedSweepDirection(model);
}

Model importModel(const std::string& path, const std::atomic<bool>* stop) {
  return geometryModule().importModel(path, stop);
}
Model loadModel(const std::string& spec, const std::atomic<bool>* stop) {
  return geometryModule().loadModel(spec, stop);
}
void writeStep(const Model& model, const PendingFile& file) {
  geometryModule().writeStep(model, file);
}
void writeBrep(const Model& model, const PendingFile& file) {
  geometryModule().writeBrep(model, file);
}

namespace {
/// A write to a path goes through a PendingFile, so that a failed write keeps the old file.
void writeCommitted(const Model& model, const std::string& path,
                    void (*write)(const Model&, const PendingFile&)) {
  PendingFile file(path);
  write(model, file);
  file.commit();
}
}  // namespace

void writeStep(const Model& model, const std::string& path) {
  writeCommitted(model, path, geometryModule().writeStep);
}
void writeBrep(const Model& model, const std::string& path) {
  writeCommitted(model, path, geometryModule().writeBrep);
}

const TriangleMesh& Model::displayMesh(Id surface) const {
  return geometryModule().displayMesh(*this, surface);
}
void Model::prepareDisplay() const { geometryModule().prepareDisplay(*this); }
const std::vector<std::string>& Model::displayNotes() const {
  return geometryModule().displayNotes(*this);
}
Vec3 Model::surfaceNormalAt(Id surface, Vec3 p) const {
  return geometryModule().surfaceNormalAt(*this, surface, p);
}

std::string contactText(const SurfaceContact& contact) {
  return geometryModule().contactText(contact);
}
MergeResult imprintAndMerge(const Model& model) { return geometryModule().imprintAndMerge(model); }
std::vector<SurfaceContact> unmergedContacts(const Model& model) {
  return geometryModule().unmergedContacts(model);
}
SharedEntities sharedEntities(const Model& model) { return geometryModule().sharedEntities(model); }

}  // namespace iastudio
