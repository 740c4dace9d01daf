#pragma once
// The default OpenGL surface format VTK needs in a Qt widget. Call before QApplication.

namespace iastudio::ui {

/// 3.2 core, depth 24, stencil 8 and DeprecatedFunctions (without it wide lines silently draw
/// 1 px wide).
void useVtkSurfaceFormat();

}  // namespace iastudio::ui
