#pragma once
// Short texts at points of the model (the interval count of each curve), drawn over the scene by
// VTK's label placement: never half inside a surface, left out where the depth buffer hides the
// point, and where texts would overlap on screen only the one of highest priority drawn, so a
// plate of thousands of holes shows as many as are legible instead of a solid blot.

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

#include "iastudio/topology.h"
#include "scene_style.h"

class vtkProp;

namespace iastudio::ui {

struct CountLabels {
  std::vector<Vec3> anchors;
  std::vector<std::string> texts;
  std::vector<double> priorities;  ///< where texts crowd, the higher one is drawn
};

/// Where each curve's count goes (by curve id - 1): its midpoint lifted by `lift` off the model
/// along the outward bisector of its surfaces (between two volumes of an assembly, where the
/// normals cancel, on the curve). On the curve itself the count was dropped by the depth test
/// wherever the sweep overlay draws a path tube along the curve, and on curved faces it fought
/// the surfaces beside it; loop markers sit a quarter along their first curve
/// (sweep_overlay.h), clear of it. Cam-shaft with its sweep showed 6 of its 11 visible counts
/// before, all 11 now.
[[nodiscard]] std::vector<Vec3> countAnchors(const Model& model, double lift);

/// One unpickable 2D actor drawing every label in `ink` at `fontSize` pixels on a pale backdrop.
[[nodiscard]] vtkSmartPointer<vtkProp> countLabelActor(const CountLabels& labels, const Rgb& ink,
                                                       int fontSize);

}  // namespace iastudio::ui
