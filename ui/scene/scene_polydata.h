#pragma once
// The model's surfaces, curves and vertices as VTK polydata, each cell tagged with its entity id
// (kEntityIdArray) so that picks map back to the model; what hidden volumes own is left out.

#include <vtkSmartPointer.h>

#include <set>
#include <vector>

#include "iastudio/topology.h"

class vtkPolyData;

namespace iastudio::ui {

/// The cell array holding each cell's entity id.
constexpr const char* kEntityIdArray = "entity_id";

/// Per curve (by id - 1): whether it is drawn, that is lies on a volume not in `hidden` (or on
/// none). Made once per change of the hidden set; the curves, their vertices, node marks and
/// counts all follow it.
[[nodiscard]] std::vector<char> shownCurves(const Model& model, const std::set<Id>& hidden);

/// Display triangles of the surfaces on a shown volume, with normals smooth within a surface.
[[nodiscard]] vtkSmartPointer<vtkPolyData> buildSurfaces(const Model& model,
                                                         const std::set<Id>& hidden);
/// Models of more than this many surfaces draw every other point of a curve's polyline.
constexpr size_t kCoarseCurveSurfaces = 1000;
/// The shown curves' polylines.
[[nodiscard]] vtkSmartPointer<vtkPolyData> buildCurves(const Model& model,
                                                       const std::vector<char>& shown);
/// The vertices of the shown curves (and those on no curve).
[[nodiscard]] vtkSmartPointer<vtkPolyData> buildVertices(const Model& model,
                                                         const std::vector<char>& shown);

}  // namespace iastudio::ui
