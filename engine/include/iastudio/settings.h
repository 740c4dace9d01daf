#pragma once
// What the user controls, as in Cubit: sizes (default, per volume, surface, curve), explicit
// interval counts with a firmness, bounds, loop and closed-curve minimums, schemes, vertex types
// and extra constraints between curve sums. One settings file (JSON) serves the CLI and the GUI.
//
// {
//   "format": "iastudio-settings/1",
//   "size": 0.5,                                     // default size (else bounding box / 25)
//   "closed_curve_min": 3,                           // fewest intervals on a full circle
//   "volumes":  {"1": {"size": 0.4}},
//   "surfaces": {"4": {"size": 0.3, "scheme": "pave", "loop_min": 4,
//                      "vertex_types": {"7": "corner"}}},
//   "curves":   {"3": {"intervals": 8, "firmness": "hard", "lo": 2, "hi": 20, "size": 0.2}},
//   "constraints": ["c2 + c3 >= c4 + c5 + 4"],
//   "sweeps":   {"1": {"sources": [3, 5], "targets": [9]}}   // or {"direction": [0, 0, -1]}
// }                                                          // or {"auto": true}

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "iastudio/scheme.h"
#include "iastudio/sweep_spec.h"
#include "iastudio/topology.h"
#include "iastudio/vertex_type.h"

namespace iastudio {

/// hard: the count is fixed; soft: the user's goal; default: the goal comes from the size.
enum class Firmness { Default, Soft, Hard };

[[nodiscard]] std::string firmnessName(Firmness firmness);
[[nodiscard]] std::optional<Firmness> parseFirmness(const std::string& name);

struct CurveSettings {
  std::optional<double> size;
  std::optional<double> intervals;  ///< explicit goal; soft unless firmness is hard
  std::optional<Firmness> firmness;
  std::optional<long> lo, hi;
};

struct SurfaceSettings {
  std::optional<double> size;
  std::optional<Scheme> scheme;
  std::optional<long> loopMin;           ///< every loop of the surface has at least this many
  std::map<Id, VertexType> vertexTypes;  ///< by vertex id; applies to every use of the vertex
};

struct VolumeSettings {
  std::optional<double> size;
};

/// The fewest intervals a closed curve (a full circle) gets unless the user sets its count or
/// lower bound: 1 is an edge from a node to itself, 2 two edges on one chord.
constexpr long kClosedCurveMinimum = 3;

struct Settings {
  std::optional<double> size;
  std::optional<long> closedCurveMinimum;  ///< none: kClosedCurveMinimum
  std::map<Id, SweepSpec> sweeps;          ///< by volume (each spec's volume is its key)
  std::map<Id, VolumeSettings> volumes;
  std::map<Id, SurfaceSettings> surfaces;
  std::map<Id, CurveSettings> curves;
  std::vector<std::string> constraints;  ///< user rows, e.g. "c2 + c3 >= c4 + c5 + 4"
};

/// Parses a settings document. @throws InputError naming `origin` and the field.
[[nodiscard]] Settings parseSettingsJson(const std::string& text, const std::string& origin);
/// Reads a settings file. @throws InputError (missing, unreadable, invalid).
[[nodiscard]] Settings readSettingsFile(const std::string& path);
[[nodiscard]] std::string settingsToJson(const Settings& settings);

/// Checks every setting against the model: ids exist, sizes are positive finite numbers, bounds
/// do not cross, fixed counts are whole and within bounds, user constraints parse and name
/// existing curves. @throws InputError naming the entity ("curve 7: lower bound 5 exceeds ...").
void validateSettings(const Model& model, const Settings& settings);

/// The size used when none is given: the bounding box diagonal / 25.
[[nodiscard]] double defaultSize(const Model& model);

}  // namespace iastudio
