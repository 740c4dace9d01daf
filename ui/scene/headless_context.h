#pragma once
// GL contexts for rendering without a window. Each backend lives in its own file; OSMesa in a
// separate library because its gl* symbols must win over the system's GL dispatch in the
// process that uses it (see osmesa_glx_shim.cpp).

#include <memory>
#include <string>

namespace iastudio::ui {

enum class RenderBackend { OSMesa, Egl, Glx };

/// "osmesa", "egl", "glx" -> backend; throws std::invalid_argument otherwise.
[[nodiscard]] RenderBackend parseRenderBackend(const std::string& name);
[[nodiscard]] std::string renderBackendName(RenderBackend backend);

/// A current GL 3.2 core context, released on destruction.
class HeadlessContext {
 public:
  virtual ~HeadlessContext() = default;
};

/// Mesa's surfaceless EGL platform: no X server needed. @throws std::runtime_error with the reason.
[[nodiscard]] std::unique_ptr<HeadlessContext> createEglContext();

/// Defined by the OSMesa library; only executables that link it may call it.
[[nodiscard]] std::unique_ptr<HeadlessContext> createOsMesaContext(int width, int height);

}  // namespace iastudio::ui
