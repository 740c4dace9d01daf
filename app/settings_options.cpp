#include "settings_options.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <regex>
#include <sstream>

#include "iastudio/error.h"

namespace iastudio::cli {

void SettingsOptions::addTo(CLI::App& command, const std::string& sizeOption) {
  command.add_option("--settings", file_, "settings file (JSON)");
  command.add_option(sizeOption, size_, "default interval size");
  command.add_option("--scheme", schemes_, "surface:N=map|submap|pave|triprimitive");
  command.add_option("--fix", fixes_, "curve:N=K fixes curve N at K intervals (hard)");
  command.add_option("--goal", goals_, "curve:N=G sets a soft goal of G intervals");
  command.add_option("--vertex-type", vertexTypes_, "surface:N:vertex:M=end|corner|side|reversal");
  command.add_option("--constraint", constraints_, "user row, e.g. \"c2 + c3 >= c4 + 4\"");
  command.add_option("--bounds", bounds_,
                     "curve:N=LO:HI bounds curve N (either side may be empty)");
  command.add_option("--loop-min", loopMins_,
                     "surface:N=M: every loop of surface N has >= M intervals");
  command.add_option("--closed-curve-min", closedCurveMin_,
                     "N: every closed curve (full circle) gets >= N intervals (default 3)");
  command.add_option("--entity-size", sizes_, "volume:N=S, surface:N=S or curve:N=S sets a size");
  command.add_option("--sweep", sweeps_,
                     "volume:N:source=A,B:target=C, volume:N:direction=X,Y,Z or volume:N:auto "
                     "sweeps volume N (repeatable; wins over --sweep-direction/--auto-sweep)");
  command.add_option("--sweep-direction", sweepDirection_,
                     "X,Y,Z sweeps every volume along this direction (planar surfaces facing "
                     "against it are sources, along it targets)");
  command.add_flag("--auto-sweep", autoSweep_, "find a sweep direction for every volume");
}

std::optional<double> wholeReal(const std::string& text) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size()) return std::nullopt;
  return v;
}

namespace {
/// An entity id or count from an option value: digits the regex already matched, but maybe too
/// many for an int.
int wholeNumber(const std::string& option, const std::string& value, const std::string& digits) {
  constexpr long kLargest = 1'000'000'000;
  long v = kLargest + 1;
  try {
    v = std::stol(digits);
  } catch (const std::exception&) {
  }
  if (v < -kLargest || v > kLargest)
    throw InputError(option + " " + value + ": " + digits + " is out of range (at most 1e9)");
  return static_cast<int>(v);
}
/// A real number from an option value (the regex matched its characters, not its form).
double realNumber(const std::string& option, const std::string& value, const std::string& text) {
  const std::optional<double> v = wholeReal(text);
  if (!v) throw InputError(option + " " + value + ": '" + text + "' is not a number");
  return *v;
}
std::smatch expect(const std::string& option, const std::string& value, const std::regex& form,
                   const std::string& shape) {
  std::smatch m;
  if (!std::regex_match(value, m, form))
    throw InputError(option + " " + value + ": expected " + shape);
  return m;
}
}  // namespace

Settings SettingsOptions::resolve(size_t volumes, const Settings& base) const {
  const size_t volumes_ = volumes;
  Settings s = file_.empty() ? base : readSettingsFile(file_);
  if (!size_.empty()) {
    const std::optional<double> size = wholeReal(size_);
    if (!size) throw InputError("--size " + size_ + ": expected a number");
    s.size = *size;
  }
  if (!closedCurveMin_.empty()) {
    static const std::regex digits(R"(\d+)");
    s.closedCurveMinimum =
        wholeNumber("--closed-curve-min", closedCurveMin_,
                    expect("--closed-curve-min", closedCurveMin_, digits, "a whole number")[0]);
  }
  static const std::regex scheme(R"(surface:(\d+)=(\w+))");
  for (const std::string& v : schemes_) {
    const auto m = expect("--scheme", v, scheme, "surface:N=map|submap|pave|triprimitive");
    const auto parsed = parseScheme(m[2]);
    if (!parsed) throw InputError("--scheme " + v + ": unknown scheme '" + m[2].str() + "'");
    s.surfaces[wholeNumber("--scheme", v, m[1])].scheme = parsed;
  }
  static const std::regex count(R"(curve:(\d+)=([0-9.eE+-]+|nan))");
  for (const std::string& v : fixes_) {
    const auto m = expect("--fix", v, count, "curve:N=K");
    auto& c = s.curves[wholeNumber("--fix", v, m[1])];
    c.intervals = realNumber("--fix", v, m[2]);
    c.firmness = Firmness::Hard;
  }
  for (const std::string& v : goals_) {
    const auto m = expect("--goal", v, count, "curve:N=G");
    auto& c = s.curves[wholeNumber("--goal", v, m[1])];
    c.intervals = realNumber("--goal", v, m[2]);
    c.firmness = Firmness::Soft;
  }
  static const std::regex vertexType(R"(surface:(\d+):vertex:(\d+)=(\w+))");
  for (const std::string& v : vertexTypes_) {
    const auto m =
        expect("--vertex-type", v, vertexType, "surface:N:vertex:M=end|corner|side|reversal");
    const auto parsed = parseVertexType(m[3]);
    if (!parsed)
      throw InputError("--vertex-type " + v + ": unknown vertex type '" + m[3].str() + "'");
    s.surfaces[wholeNumber("--vertex-type", v, m[1])]
        .vertexTypes[wholeNumber("--vertex-type", v, m[2])] = *parsed;
  }
  s.constraints.insert(s.constraints.end(), constraints_.begin(), constraints_.end());
  static const std::regex bounds(R"(curve:(\d+)=(\d*):(\d*))");
  for (const std::string& v : bounds_) {
    const auto m = expect("--bounds", v, bounds, "curve:N=LO:HI");
    auto& c = s.curves[wholeNumber("--bounds", v, m[1])];
    if (m[2].length()) c.lo = wholeNumber("--bounds", v, m[2]);
    if (m[3].length()) c.hi = wholeNumber("--bounds", v, m[3]);
  }
  static const std::regex loopMin(R"(surface:(\d+)=(\d+))");
  for (const std::string& v : loopMins_) {
    const auto m = expect("--loop-min", v, loopMin, "surface:N=M");
    s.surfaces[wholeNumber("--loop-min", v, m[1])].loopMin = wholeNumber("--loop-min", v, m[2]);
  }
  static const std::regex size(R"((volume|surface|curve):(\d+)=([-+0-9.eE]+|nan))");
  for (const std::string& v : sizes_) {
    const auto m = expect("--entity-size", v, size, "volume:N=S, surface:N=S or curve:N=S");
    const int id = wholeNumber("--entity-size", v, m[2]);
    const double value = realNumber("--entity-size", v, m[3]);
    if (m[1] == "volume") s.volumes[id].size = value;
    if (m[1] == "surface") s.surfaces[id].size = value;
    if (m[1] == "curve") s.curves[id].size = value;
  }
  static const std::regex sweep(R"(volume:(\d+):source=([\d,]+):target=([\d,]+))");
  static const std::regex sweepAlong(R"(volume:(\d+):direction=(.*))");
  static const std::regex sweepAuto(R"(volume:(\d+):auto)");
  static const std::regex vector(R"(\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*)");
  // X,Y,Z in `d`: finite and not zero; messages name the option's whole value.
  auto direction = [](const std::string& option, const std::string& whole, const std::string& d) {
    std::smatch m;
    if (!std::regex_match(d, m, vector))
      throw InputError(option + " " + whole + ": expected X,Y,Z for the direction");
    const Vec3 v{realNumber(option, whole, m[1]), realNumber(option, whole, m[2]),
                 realNumber(option, whole, m[3])};
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) ||
        (v.x == 0 && v.y == 0 && v.z == 0))
      throw InputError(option + " " + whole + ": expected a finite, non-zero X,Y,Z");
    return v;
  };
  auto ids = [](const std::string& v, const std::string& text) {
    std::vector<Id> result;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');)
      if (!item.empty()) result.push_back(wholeNumber("--sweep", v, item));
    return result;
  };
  for (const std::string& v : sweeps_) {
    SweepSpec w;
    std::smatch m;
    if (std::regex_match(v, m, sweepAlong)) {
      w.volume = wholeNumber("--sweep", v, m[1]);
      const std::string d = m[2];
      w.direction = direction("--sweep", v, d);
    } else if (std::regex_match(v, m, sweepAuto)) {
      w.volume = wholeNumber("--sweep", v, m[1]);
      w.automatic = true;
    } else {
      m = expect("--sweep", v, sweep,
                 "volume:N:source=A,B:target=C, volume:N:direction=X,Y,Z or volume:N:auto");
      w.volume = wholeNumber("--sweep", v, m[1]);
      w.sources = ids(v, m[2]);
      w.targets = ids(v, m[3]);
    }
    s.sweeps[w.volume] = w;
  }
  if (!sweepDirection_.empty() || autoSweep_) {
    if (!sweepDirection_.empty() && autoSweep_)
      throw InputError("--sweep-direction and --auto-sweep exclude each other");
    SweepSpec w;
    if (autoSweep_) {
      w.automatic = true;
    } else {
      w.direction = direction("--sweep-direction", sweepDirection_, sweepDirection_);
    }
    for (Id volume = 1; volume <= static_cast<Id>(volumes_); ++volume) {
      w.volume = volume;
      if (!s.sweeps.count(volume)) s.sweeps[volume] = w;
    }
  }
  return s;
}

}  // namespace iastudio::cli
