#pragma once
// Project files (.iaproj): which model, its content hash, and every user setting. JSON,
// versioned ("iastudio-project/1"), saved atomically so a crash never leaves half a file.
//
// {"format": "iastudio-project/1", "model": {"spec": "/abs/part.step", "hash":
// "crc32:1a2b3c4d:20480", "merge": true},   (merge optional, false when absent)
//  "settings": {...the settings document...}, "solution": [8, 26, ...]}   (solution optional)
// An example model's spec is "example:NAME" and its hash "example" (built in, nothing to compare).

#include <array>
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "iastudio/files.h"
#include "iastudio/settings.h"
#include "iastudio/topology.h"

namespace iastudio {

/// The view's camera when the project was saved; the GUI puts it back when the project opens.
struct ProjectCamera {
  std::array<double, 3> position{0, 0, 1}, focalPoint{0, 0, 0}, viewUp{0, 1, 0};
  double viewAngle = 30;  ///< degrees, in (0, 180)
};

struct Project {
  std::string modelSpec;  ///< a file path (absolute) or "example:NAME"
  std::string modelHash;  ///< contentHash(modelSpec) when saved
  bool merge = false;     ///< the model is imprinted and merged after loading (merge.h)
  Settings settings;
  std::vector<long> solution;  ///< the last intervals per curve (curve id - 1), when solved
  std::optional<ProjectCamera> camera;
};

/// "crc32:<hex>:<bytes>" of a model file (zlib's CRC-32 of its bytes), "example" for a built-in
/// example. @throws InputError when the file cannot be read.
[[nodiscard]] std::string contentHash(const std::string& modelSpec);

/// @throws InputError naming the file: missing, not JSON, not a project, written by a newer
///         version, or with an invalid settings document.
[[nodiscard]] Project readProject(const std::string& path);
/// The same for a project document's text; `origin` names it in messages.
[[nodiscard]] Project parseProject(const std::string& text, const std::string& origin);
[[nodiscard]] std::string projectToJson(const Project& project);

/// Writes the project atomically (files.h). @throws InputError naming the path.
inline void writeProject(const Project& project, const std::string& path) {
  writeFileAtomically(path, projectToJson(project));
}

/// Loads the project's model. @throws InputError when the model file is missing or changed
/// since the project was saved ("part.step changed since the project was saved ..."); Cancelled
/// when `stop` is set while the model is read (loadModel).
[[nodiscard]] Model loadProjectModel(const Project& project,
                                     const std::atomic<bool>* stop = nullptr);

}  // namespace iastudio
