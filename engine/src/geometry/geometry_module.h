#pragma once
// Private: the OpenCASCADE half of the engine, a shared library loaded when first needed.
//
// Linking OpenCASCADE makes every process pay for its libraries before main: the dynamic loader
// binds about 67,000 relocations of theirs, 30-40 ms on this 2-core machine, where a small
// solve-problem run takes 2 ms. So the engine itself links none of it: the sources that use it
// (examples, import and export, display triangles, surface normals, merge) are built as
// libiastudio_geometry.so, and the engine's public functions for them (examples.h, model_io.h,
// merge.h, Model's display and normal queries) call through the table that library hands back,
// opened on the first such call. A solve of an ia-problem file never opens it; a model cannot
// exist without it, except one read from the engine's own JSON, which has no geometry.
//
// Programs that always make models (the GUI, the renderers) link it and OpenCASCADE at start
// (engine/CMakeLists.txt, iastudio_engine_with_geometry), and the first call finds it loaded: a
// library opened later has every library loaded at start searched before its own at each of
// OpenCASCADE's symbol lookups, which behind VTK's and Qt's libraries cost 30 ms more a start.

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "iastudio/examples.h"
#include "iastudio/files.h"
#include "iastudio/merge.h"
#include "iastudio/topology.h"

namespace iastudio {

/// The library's entry points, one per public function it implements.
struct GeometryModule {
  std::vector<ExampleInfo> (*listExamples)();
  Model (*buildExample)(const std::string& name);
  std::optional<Vec3> (*intendedSweepDirection)(const Model& model);
  Model (*importModel)(const std::string& path, const std::atomic<bool>* stop);
  Model (*loadModel)(const std::string& spec, const std::atomic<bool>* stop);
  void (*writeStep)(const Model& model, const PendingFile& file);
  void (*writeBrep)(const Model& model, const PendingFile& file);
  const TriangleMesh& (*displayMesh)(const Model& model, Id surface);
  void (*prepareDisplay)(const Model& model);
  const std::vector<std::string>& (*displayNotes)(const Model& model);
  Vec3 (*surfaceNormalAt)(const Model& model, Id surface, Vec3 p);
  std::string (*contactText)(const SurfaceContact& contact);
  MergeResult (*imprintAndMerge)(const Model& model);
  std::vector<SurfaceContact> (*unmergedContacts)(const Model& model);
  SharedEntities (*sharedEntities)(const Model& model);
};

/// The library's table, opened on the first call (next to the engine's own library, else on the
/// loader's search path). @throws Error naming the library and the loader's message.
const GeometryModule& geometryModule();

/// The seconds a STEP read may take (setImportTimeout), kept by the engine so that setting it
/// opens nothing.
double importTimeout();

/// The implementations, in the library (the engine's public names are its forwarding calls).
namespace occt {
std::vector<ExampleInfo> listExamples();
Model buildExample(const std::string& name);
std::optional<Vec3> intendedSweepDirection(const Model& model);
Model importModel(const std::string& path, const std::atomic<bool>* stop);
Model loadModel(const std::string& spec, const std::atomic<bool>* stop);
void writeStep(const Model& model, const PendingFile& file);
void writeBrep(const Model& model, const PendingFile& file);
const TriangleMesh& displayMesh(const Model& model, Id surface);
void prepareDisplay(const Model& model);
const std::vector<std::string>& displayNotes(const Model& model);
Vec3 surfaceNormalAt(const Model& model, Id surface, Vec3 p);
std::string contactText(const SurfaceContact& contact);
MergeResult imprintAndMerge(const Model& model);
std::vector<SurfaceContact> unmergedContacts(const Model& model);
SharedEntities sharedEntities(const Model& model);
}  // namespace occt

}  // namespace iastudio

/// The library's one exported entry: its table.
extern "C" const iastudio::GeometryModule* iastudio_geometry_module();
