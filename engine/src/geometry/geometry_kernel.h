#pragma once
// Private: the exact OpenCASCADE geometry behind a Model. Included only by engine sources.

#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Solid.hxx>
#include <mutex>
#include <string>
#include <vector>

#include "iastudio/topology.h"

namespace iastudio {

class GeometryKernel {
 public:
  TopoDS_Shape shape;
  std::vector<TopoDS_Solid> solids;  ///< index = volume id - 1
  std::vector<TopoDS_Face> faces;    ///< index = surface id - 1, oriented as in their volume
  std::vector<TopoDS_Edge> edges;    ///< index = curve id - 1, FORWARD
  double displayDeflection = 0;      ///< chordal deflection of the display triangles

  /// Display triangles, index = surface id - 1, made once on first use (Model::displayMesh).
  struct Display {
    std::once_flag made;
    std::vector<TriangleMesh> meshes;
    std::vector<std::string> notes;
  };
  mutable Display display;
};

/// Builds the topology model of a shape holding at least one solid.
class ModelBuilder {
 public:
  /// @throws GeometryError when the shape has no solid.
  static Model build(const TopoDS_Shape& shape, const std::string& source);
};

/// Removes OpenCASCADE's console printers once, so readers and writers stay quiet.
void silenceKernelMessages();

}  // namespace iastudio
