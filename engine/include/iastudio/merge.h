#pragma once
// Imprint and merge: volumes that touch come to share the surfaces, curves and vertices where
// they touch, as Cubit's "imprint all; merge all" does before meshing an assembly. OpenCASCADE's
// own gluing (BOPAlgo_MakeConnected, on the General Fuse) does the work; nothing here matches
// faces by hand.
//
// Decisions:
// - Volumes keep their ids (the merged model lists them in the same order); surfaces, curves
//   and vertices are numbered again by the model's rules (topology.h), so a merge of the same
//   file gives the same ids every time.
// - A merged surface belongs to both volumes (Surface::volumes) and is one entity: one scheme,
//   its rows once, one variable per curve for every volume that uses it.
// - Volumes that overlap (share material, not only a boundary) are refused, naming them: the
//   merge would have to cut them into new volumes, which is a modelling decision for the user.

#include <string>
#include <vector>

#include "iastudio/topology.h"

namespace iastudio {

/// A surface of one volume that lies on a surface of another without being the same entity: a
/// contact a merge would turn into one shared surface.
struct SurfaceContact {
  Id surface = 0, volume = 0;
  Id otherSurface = 0, otherVolume = 0;
};

struct MergeResult {
  Model model;                           ///< the merged model (the input when nothing touched)
  std::vector<SurfaceContact> contacts;  ///< in the input's ids, ascending
  double seconds = 0;
};

/// "surface 12 of volume 3 overlaps surface 40 of volume 5 but is not merged"
[[nodiscard]] std::string contactText(const SurfaceContact& contact);

/// Imprints and merges every pair of touching volumes.
/// @throws InputError naming the volumes that overlap, or the surface shared by three volumes
///         (non-manifold); GeometryError when the kernel fails.
[[nodiscard]] MergeResult imprintAndMerge(const Model& model);

/// Surfaces of different volumes that touch but are not merged (empty for one volume and for a
/// merged model): the readiness check before meshing an assembly.
[[nodiscard]] std::vector<SurfaceContact> unmergedContacts(const Model& model);

/// What is shared between volumes: surfaces with two owners, curves on more than one volume.
struct SharedEntities {
  std::vector<Id> surfaces;
  std::vector<Id> curves;
};
[[nodiscard]] SharedEntities sharedEntities(const Model& model);

}  // namespace iastudio
