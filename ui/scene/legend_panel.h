#pragma once
// The sweep legend drawn in the view and in every exported picture: a near-opaque panel at the
// top left with a colour swatch and a line of dark text per entry. Text in the entry's own colour
// on no backdrop did not read (light green on a green plate; legend over the model).

#include <vtkSmartPointer.h>

#include <string>
#include <utility>
#include <vector>

#include "scene_style.h"

class vtkProp;

namespace iastudio::ui {

/// Pixel layout of the panel: each line this high, text this large.
constexpr int kLegendLineHeight = 16;
constexpr int kLegendFontSize = 12;

/// The panel's extent in pixels right of and below the viewport's top-left corner (what labels
/// must leave free).
struct LegendExtent {
  double right = 0, bottom = 0;
};
[[nodiscard]] LegendExtent legendExtent(const std::vector<std::pair<std::string, Rgb>>& entries,
                                        double scale = 1.0);

/// The panel (one 2D actor for backdrop and swatches) and a text actor per entry, placed in
/// pixels from the viewport's top-left corner so they keep their size and place on a resize;
/// every size times `scale` (SceneStyle::pixelScale).
[[nodiscard]] std::vector<vtkSmartPointer<vtkProp>> legendPanel(
    const std::vector<std::pair<std::string, Rgb>>& entries, double scale = 1.0);

}  // namespace iastudio::ui
