#include "settings_options.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <regex>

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
}

namespace {
std::smatch expect(const std::string& option, const std::string& value, const std::regex& form,
                   const std::string& shape) {
  std::smatch m;
  if (!std::regex_match(value, m, form))
    throw InputError(option + " " + value + ": expected " + shape);
  return m;
}
}  // namespace

Settings SettingsOptions::resolve() const {
  Settings s = file_.empty() ? Settings{} : readSettingsFile(file_);
  if (!size_.empty()) {
    size_t used = 0;
    try {
      s.size = std::stod(size_, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != size_.size()) throw InputError("--size " + size_ + ": expected a number");
  }
  static const std::regex scheme(R"(surface:(\d+)=(\w+))");
  for (const std::string& v : schemes_) {
    const auto m = expect("--scheme", v, scheme, "surface:N=map|submap|pave|triprimitive");
    const auto parsed = parseScheme(m[2]);
    if (!parsed) throw InputError("--scheme " + v + ": unknown scheme '" + m[2].str() + "'");
    s.surfaces[std::stoi(m[1])].scheme = parsed;
  }
  static const std::regex count(R"(curve:(\d+)=([0-9.eE+-]+|nan))");
  for (const std::string& v : fixes_) {
    const auto m = expect("--fix", v, count, "curve:N=K");
    auto& c = s.curves[std::stoi(m[1])];
    c.intervals = std::stod(m[2]);
    c.firmness = Firmness::Hard;
  }
  for (const std::string& v : goals_) {
    const auto m = expect("--goal", v, count, "curve:N=G");
    auto& c = s.curves[std::stoi(m[1])];
    c.intervals = std::stod(m[2]);
    c.firmness = Firmness::Soft;
  }
  static const std::regex vertexType(R"(surface:(\d+):vertex:(\d+)=(\w+))");
  for (const std::string& v : vertexTypes_) {
    const auto m =
        expect("--vertex-type", v, vertexType, "surface:N:vertex:M=end|corner|side|reversal");
    const auto parsed = parseVertexType(m[3]);
    if (!parsed)
      throw InputError("--vertex-type " + v + ": unknown vertex type '" + m[3].str() + "'");
    s.surfaces[std::stoi(m[1])].vertexTypes[std::stoi(m[2])] = *parsed;
  }
  s.constraints.insert(s.constraints.end(), constraints_.begin(), constraints_.end());
  return s;
}

}  // namespace iastudio::cli
