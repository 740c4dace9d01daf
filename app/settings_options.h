#pragma once
// Command-line options that change the settings, declared once for every subcommand that takes
// them (constraints, and later solve/export): --settings, --size, --scheme, --fix, --goal,
// --vertex-type, --constraint. Command-line values override the settings file.

#include <string>
#include <vector>

#include "iastudio/settings.h"

namespace CLI {
class App;
}

namespace iastudio::cli {

class SettingsOptions {
 public:
  /// `sizeOption` names the default-size option (render uses --size for the image, so it
  /// passes "--interval-size").
  void addTo(CLI::App& command, const std::string& sizeOption = "--size");
  /// The settings file (if any) with the options applied.
  /// @throws InputError for a malformed option ("--fix curve:x=3: expected curve:N=K").
  [[nodiscard]] Settings resolve() const;

 private:
  std::string file_;
  std::string size_;
  std::vector<std::string> schemes_, fixes_, goals_, vertexTypes_, constraints_;
};

}  // namespace iastudio::cli
