#pragma once
// Private: how display triangles of planar faces are made and checked (display_mesh.cpp).

#include <IMeshTools_Parameters.hxx>
#include <TopoDS_Face.hxx>
#include <vector>

namespace iastudio {

/// What a face's display triangles must cover: its area, within its boundary's length times the
/// chordal deflection (each boundary segment's sag) and a little.
struct ExpectedArea {
  double area = 0;
  double tolerance = 0;
};

/// The area of the face's OpenCASCADE triangulation; -1 when it has none.
[[nodiscard]] double triangulatedArea(const TopoDS_Face& face);

/// Meshes planar faces without BRepMesh's model healer, whose check of the boundary polygons for
/// self-intersection was 1.6 s of the 4.3 s the two 3,000-hole faces of plate-holes-3000 took.
/// A face whose triangles then do not cover its expected area (a boundary that needed healing:
/// overlapping or missing triangles) is meshed again with the healer. Returns how many were.
size_t meshPlanarFaces(const std::vector<TopoDS_Face>& planar,
                       const std::vector<ExpectedArea>& expected,
                       const IMeshTools_Parameters& parameters);

}  // namespace iastudio
