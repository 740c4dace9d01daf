#pragma once
// Command-line options that change the settings, declared once for every subcommand that takes
// them (constraints, render, and later solve/export): --settings, --size, --scheme, --fix, --goal,
// --vertex-type, --constraint, --bounds, --loop-min, --entity-size, --sweep, --sweep-direction,
// --auto-sweep. Command-line values
// override the settings file.

#include <optional>
#include <string>
#include <vector>

#include "iastudio/settings.h"

namespace CLI {
class App;
}

namespace iastudio::cli {

/// The whole of `text` as a real number (std::stod's forms, "nan" and "inf" among them), or
/// nothing when any of it is left over or it is not a number at all.
[[nodiscard]] std::optional<double> wholeReal(const std::string& text);

class SettingsOptions {
 public:
  /// `sizeOption` names the default-size option (render uses --size for the image, so it
  /// passes "--interval-size").
  void addTo(CLI::App& command, const std::string& sizeOption = "--size");
  /// The settings file (if any) with the options applied; `volumes` is the model's volume count
  /// (--sweep-direction and --auto-sweep apply to every volume without a --sweep of its own).
  /// @throws InputError for a malformed option ("--fix curve:x=3: expected curve:N=K").
  [[nodiscard]] Settings resolve(size_t volumes, const Settings& base = {}) const;

 private:
  std::string file_;
  std::string size_;
  std::string closedCurveMin_;
  std::vector<std::string> schemes_, fixes_, goals_, vertexTypes_, constraints_, sweeps_, bounds_,
      loopMins_, sizes_;
  std::string sweepDirection_;
  bool autoSweep_ = false;
};

}  // namespace iastudio::cli
