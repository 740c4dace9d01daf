#include "headless_render_window.h"

#include <vtkCallbackCommand.h>
#include <vtkObjectFactory.h>
#include <vtk_glew.h>

namespace iastudio::ui {

vtkStandardNewMacro(HeadlessRenderWindow);

void HeadlessRenderWindow::OpenGLInitContext() {
  this->ContextCreationTime.Modified();
  if (this->Initialized) return;
  const GLenum result = glewInit();
  if (result != GLEW_OK && result != GLEW_ERROR_NO_GLX_DISPLAY) {
    vtkErrorMacro("GLEW could not be initialized: "
                  << reinterpret_cast<const char*>(glewGetErrorString(result)));
    return;
  }
  if (!GLEW_VERSION_3_2) {
    vtkErrorMacro("the headless GL context does not offer OpenGL 3.2");
    return;
  }
  this->GlewInitValid = true;
  this->Initialized = true;
  GLfloat range[2] = {1, 1};
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
  this->MaximumHardwareLineWidth = glGetError() == GL_NO_ERROR ? range[1] : 1.0f;
}

int HeadlessRenderWindow::GetColorBufferSizes(int* rgba) {
  const int total = vtkGenericOpenGLRenderWindow::GetColorBufferSizes(rgba);
  if (total > 0 || rgba == nullptr) return total;
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = 8;
  return 32;
}

void HeadlessRenderWindow::attachToCurrentContext(int width, int height) {
  auto alwaysCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  alwaysCurrent->SetCallback([](vtkObject*, unsigned long, void*, void* callData) {
    *static_cast<bool*>(callData) = true;
  });
  this->AddObserver(vtkCommand::WindowIsCurrentEvent, alwaysCurrent);
  auto yes = vtkSmartPointer<vtkCallbackCommand>::New();
  yes->SetCallback(
      [](vtkObject*, unsigned long, void*, void* callData) { *static_cast<int*>(callData) = 1; });
  this->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, yes);
  this->AddObserver(vtkCommand::WindowIsDirectEvent, yes);
  this->SetOwnContext(false);
  this->SetFrameBlitModeToNoBlit();
  this->SetSize(width, height);
  this->SetMapped(1);
  this->SetIsCurrent(true);
  this->SetReadyForRendering(true);
  this->InitializeFromCurrentContext();
}

}  // namespace iastudio::ui
