// Imprint and merge through OpenCASCADE's gluing (merge.h).

#include "iastudio/merge.h"

#include <BOPAlgo_MakeConnected.hxx>
#include <BRepGProp.hxx>
#include <BRep_Builder.hxx>
#include <GProp_GProps.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>

#include "geometry/geometry_kernel.h"
#include "geometry/geometry_module.h"
#include "iastudio/error.h"

namespace iastudio {

namespace {

double solidVolume(const TopoDS_Shape& solid) {
  GProp_GProps props;
  BRepGProp::VolumeProperties(solid, props);
  return std::abs(props.Mass());
}

/// The glued solid that replaces one input solid: itself when nothing touched it.
TopoDS_Shape imageOf(BOPAlgo_MakeConnected& glue, const TopoDS_Shape& solid, Id volume) {
  const TopTools_ListOfShape& images = glue.GetModified(solid);
  if (images.IsEmpty()) return solid;
  if (images.Extent() > 1)
    throw InputError(displayName(EntityKind::Volume, volume) +
                     " overlaps another volume: the merge would split it into " +
                     std::to_string(images.Extent()) +
                     " volumes; merge needs volumes that touch, not ones that share material");
  return images.First();
}

}  // namespace

namespace occt {

std::string contactText(const SurfaceContact& c) {
  std::ostringstream s;
  s << displayName(EntityKind::Surface, c.surface) << " of "
    << displayName(EntityKind::Volume, c.volume) << " overlaps "
    << displayName(EntityKind::Surface, c.otherSurface) << " of "
    << displayName(EntityKind::Volume, c.otherVolume) << " but is not merged";
  return s.str();
}

MergeResult imprintAndMerge(const Model& model) {
  const auto start = std::chrono::steady_clock::now();
  MergeResult result;
  const GeometryKernel* kernel = model.kernel();
  if (!kernel) throw GeometryError(model.source() + ": no geometry to merge");
  if (kernel->solids.size() < 2) {
    result.model = model;
    return result;
  }
  silenceKernelMessages();
  try {
    BOPAlgo_MakeConnected glue;
    TopTools_ListOfShape arguments;
    for (const TopoDS_Solid& solid : kernel->solids) arguments.Append(solid);
    glue.SetArguments(arguments);
    glue.SetRunParallel(false);  // one thread: the same result on every machine
    glue.Perform();
    if (glue.HasErrors()) {
      std::ostringstream why;
      glue.DumpErrors(why);
      throw GeometryError(model.source() + ": the kernel could not merge the volumes (" +
                          why.str() + ")");
    }
    // Input faces by surface id, to name the contacts in the input's ids.
    TopTools_IndexedMapOfShape inputFaces;
    for (const TopoDS_Face& face : kernel->faces) inputFaces.Add(face);
    // Which input surfaces every glued face came from.
    TopTools_IndexedMapOfShape gluedFaces;
    TopExp::MapShapes(glue.Shape(), TopAbs_FACE, gluedFaces);
    std::set<std::pair<Id, Id>> pairs;
    for (int f = 1; f <= gluedFaces.Extent(); ++f) {
      std::vector<Id> origins;
      for (const TopoDS_Shape& origin : glue.GetOrigins(gluedFaces(f)))
        if (const int id = inputFaces.FindIndex(origin); id != 0) origins.push_back(id);
      for (size_t i = 0; i < origins.size(); ++i)
        for (size_t k = i + 1; k < origins.size(); ++k) {
          const Surface& a = model.surface(std::min(origins[i], origins[k]));
          const Surface& b = model.surface(std::max(origins[i], origins[k]));
          if (a.id != b.id && a.volumes != b.volumes) pairs.insert({a.id, b.id});
        }
    }
    for (const auto& [a, b] : pairs)
      result.contacts.push_back({a, model.surface(a).volume, b, model.surface(b).volume});
    // The glued solids in the input's order, so that volume ids stay.
    BRep_Builder builder;
    TopoDS_Compound merged;
    builder.MakeCompound(merged);
    for (size_t v = 0; v < kernel->solids.size(); ++v) {
      const Id volume = static_cast<Id>(v) + 1;
      const TopoDS_Shape image = imageOf(glue, kernel->solids[v], volume);
      // Gluing only splits boundaries; a change of volume (beyond the integration error on
      // split spline faces, about 1e-5) means the solids interpenetrate.
      const double before = solidVolume(kernel->solids[v]), after = solidVolume(image);
      if (std::abs(before - after) > 1e-3 * std::max(before, 1e-300))
        throw InputError(displayName(EntityKind::Volume, volume) +
                         " overlaps another volume (its material changed in the merge from " +
                         std::to_string(before) + " to " + std::to_string(after) +
                         "); merge needs volumes that touch, not ones that share material");
      builder.Add(merged, image);
    }
    result.model = ModelBuilder::build(merged, model.source());
  } catch (const Standard_Failure& failure) {
    throw GeometryError(model.source() + ": the kernel failed while merging the volumes: " +
                        failure.GetMessageString());
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::vector<SurfaceContact> unmergedContacts(const Model& model) {
  if (model.volumes().size() < 2) return {};
  return occt::imprintAndMerge(model).contacts;
}

SharedEntities sharedEntities(const Model& model) {
  SharedEntities shared;
  for (const Surface& s : model.surfaces())
    if (s.volumes.size() > 1) shared.surfaces.push_back(s.id);
  for (const Curve& c : model.curves())
    if (curveVolumes(model, c).size() > 1) shared.curves.push_back(c.id);
  return shared;
}

}  // namespace occt

}  // namespace iastudio
