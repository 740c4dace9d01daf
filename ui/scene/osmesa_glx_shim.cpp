// Compiled into executables that render with OSMesa, never into a library.
//
// VTK's GLEW (GLX build) fetches GL entry points with glXGetProcAddressARB. glvnd's version
// returns dispatch stubs that never see an OSMesa context, and the first call through them
// crashes. Defining the two lookup functions in the executable interposes them for every library:
// gl* names are answered by OSMesa, anything else by the real GLX library.

#include <GL/osmesa.h>
#include <dlfcn.h>

namespace {

using ProcAddress = void (*)();
using Lookup = ProcAddress (*)(const unsigned char*);

ProcAddress realGlxLookup(const unsigned char* name) {
  static Lookup real = [] {
    void* glx = dlopen("libGLX.so.0", RTLD_LAZY | RTLD_LOCAL);
    return glx ? reinterpret_cast<Lookup>(dlsym(glx, "glXGetProcAddressARB")) : nullptr;
  }();
  return real ? real(name) : nullptr;
}

ProcAddress lookup(const unsigned char* name) {
  const char* text = reinterpret_cast<const char*>(name);
  if (text[0] == 'g' && text[1] == 'l' && text[2] != 'X') {
    if (OSMESAproc proc = OSMesaGetProcAddress(text)) return reinterpret_cast<ProcAddress>(proc);
  }
  return realGlxLookup(name);
}

}  // namespace

extern "C" {
__attribute__((visibility("default"))) ProcAddress glXGetProcAddressARB(const unsigned char* name) {
  return lookup(name);
}
__attribute__((visibility("default"))) ProcAddress glXGetProcAddress(const unsigned char* name) {
  return lookup(name);
}
}
