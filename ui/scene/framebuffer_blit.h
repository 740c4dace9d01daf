#pragma once
// GL work for hosting VTK inside a toolkit's framebuffer, kept in its own translation unit:
// it needs GLEW, which must never meet Qt's GL headers.

class vtkOpenGLRenderWindow;

namespace iastudio::ui {

/// Renders the window with VTK's state cache reset first (the host changed GL state behind it),
/// then copies VTK's display framebuffer into `targetFramebuffer` and makes it opaque (VTK leaves
/// alpha at 0, which makes a widget look transparent).
void renderIntoFramebuffer(vtkOpenGLRenderWindow* window, unsigned int targetFramebuffer);

}  // namespace iastudio::ui
