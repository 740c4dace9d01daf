#pragma once
// Colours and sizes of the model view, shared by the GUI and the offscreen renderer so that a
// report picture looks like the screen.

#include <array>

namespace iastudio::ui {

using Rgb = std::array<double, 3>;

struct SceneStyle {
  Rgb background{0.93, 0.94, 0.96};
  Rgb backgroundTop{0.78, 0.82, 0.88};
  Rgb surface{0.70, 0.76, 0.84};
  Rgb curve{0.08, 0.09, 0.12};
  Rgb vertex{0.55, 0.10, 0.10};
  Rgb highlight{1.00, 0.55, 0.05};         ///< a selected curve
  Rgb highlightSurface{1.00, 0.90, 0.55};  ///< a selected surface (pale: its labels stay legible)
  double curveWidth = 2.0;
  double highlightCurveWidth = 5.0;
  double vertexSize = 7.0;
};

}  // namespace iastudio::ui
