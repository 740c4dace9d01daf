#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <stdexcept>

#include "headless_context.h"

namespace iastudio::ui {

RenderBackend parseRenderBackend(const std::string& name) {
  if (name == "osmesa") return RenderBackend::OSMesa;
  if (name == "egl") return RenderBackend::Egl;
  if (name == "glx") return RenderBackend::Glx;
  throw std::invalid_argument("unknown render backend '" + name + "' (use osmesa, egl or glx)");
}

std::string renderBackendName(RenderBackend backend) {
  switch (backend) {
    case RenderBackend::OSMesa:
      return "osmesa";
    case RenderBackend::Egl:
      return "egl";
    case RenderBackend::Glx:
      return "glx";
  }
  return "?";
}

namespace {

class EglContext : public HeadlessContext {
 public:
  EglContext() {
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) throw std::runtime_error("EGL: eglGetPlatformDisplayEXT missing");
    display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, nullptr, nullptr))
      throw std::runtime_error("EGL: no surfaceless Mesa display");
    if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error("EGL: OpenGL API unavailable");
    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    eglChooseConfig(display_, configAttributes, &config, 1, &count);
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                        3,
                                        EGL_CONTEXT_MINOR_VERSION,
                                        2,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
    context_ = eglCreateContext(display_, count > 0 ? config : EGLConfig{}, EGL_NO_CONTEXT,
                                contextAttributes);
    if (context_ == EGL_NO_CONTEXT) throw std::runtime_error("EGL: cannot create a GL 3.2 context");
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw std::runtime_error("EGL: cannot make the context current");
  }
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<HeadlessContext> createEglContext() { return std::make_unique<EglContext>(); }

}  // namespace iastudio::ui
