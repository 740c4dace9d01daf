#pragma once
// A render window over a GL context that someone else made current (EGL surfaceless or OSMesa).
//
// Debian's VTK 9.1 loads GL through GLEW's GLX build. Without an X display glewInit() returns
// GLEW_ERROR_NO_GLX_DISPLAY although every GL entry point loaded; VTK treats any error as fatal,
// so this window accepts that one. Such contexts have no default colour buffer, so it also
// reports 8-bit channels when the default framebuffer has none (vtkPropPicker needs them).

#include <vtkGenericOpenGLRenderWindow.h>

namespace iastudio::ui {

class HeadlessRenderWindow : public vtkGenericOpenGLRenderWindow {
 public:
  static HeadlessRenderWindow* New();
  vtkTypeMacro(HeadlessRenderWindow, vtkGenericOpenGLRenderWindow);

  void OpenGLInitContext() override;
  int GetColorBufferSizes(int* rgba) override;

  /// Binds the window to the current context: no blit to a default framebuffer, always current.
  void attachToCurrentContext(int width, int height);

 protected:
  HeadlessRenderWindow() = default;
  ~HeadlessRenderWindow() override = default;
};

}  // namespace iastudio::ui
