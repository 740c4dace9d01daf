#include "framebuffer_blit.h"

#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtk_glew.h>

namespace iastudio::ui {

void renderIntoFramebuffer(vtkOpenGLRenderWindow* window, unsigned int targetFramebuffer) {
  vtkOpenGLState* state = window->GetState();
  state->Reset();
  state->Push();
  window->Render();
  const int w = window->GetSize()[0], h = window->GetSize()[1];
  state->PushFramebufferBindings();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, targetFramebuffer);
  window->GetDisplayFramebuffer()->Bind(GL_READ_FRAMEBUFFER);
  window->GetDisplayFramebuffer()->ActivateReadBuffer(0);
  state->vtkglViewport(0, 0, w, h);
  state->vtkglScissor(0, 0, w, h);
  state->vtkglBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  state->vtkglClearColor(0, 0, 0, 1);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->PopFramebufferBindings();
  state->Pop();
}

}  // namespace iastudio::ui
