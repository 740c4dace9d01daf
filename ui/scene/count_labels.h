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

/// One unpickable 2D actor drawing every label in `ink` at `fontSize` pixels on a pale backdrop.
[[nodiscard]] vtkSmartPointer<vtkProp> countLabelActor(const CountLabels& labels, const Rgb& ink,
                                                       int fontSize);

}  // namespace iastudio::ui
