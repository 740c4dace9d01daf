// Reading and writing ia-problem/1 documents (problem_json.h).

#include "iastudio/problem_json.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "common/json_input.h"
#include "iastudio/error.h"
#include "iastudio/files.h"

namespace iastudio {

using json = nlohmann::ordered_json;

namespace {

class ProblemReader {
 public:
  explicit ProblemReader(std::string origin) : origin_(std::move(origin)) {}
  [[noreturn]] void fail(const std::string& field, const std::string& why) const {
    throw InputError(origin_ + ": " + field + ": " + why);
  }
  std::optional<long> optionalWhole(const json& j, const std::string& field) const {
    if (j.is_null()) return std::nullopt;
    if (!j.is_number_integer()) fail(field, "expected an integer or null, got " + j.dump());
    return j.get<long>();
  }
  long whole(const json& j, const std::string& field) const {
    if (!j.is_number_integer()) fail(field, "expected an integer, got " + j.dump());
    return j.get<long>();
  }

  Problem read(const json& doc) const {
    if (!doc.is_object()) fail("document", "expected an object");
    if (!doc.contains("format") || doc["format"] != "ia-problem/1")
      fail("format", "expected \"ia-problem/1\", got " +
                         (doc.contains("format") ? doc["format"].dump() : "nothing"));
    Problem p;
    if (doc.contains("name") && doc["name"].is_string()) p.name = doc["name"].get<std::string>();
    if (!doc.contains("variables") || !doc["variables"].is_array())
      fail("variables", "expected an array");
    const json& vars = doc["variables"];
    for (size_t i = 0; i < vars.size(); ++i) {
      const std::string f = "variables[" + std::to_string(i) + "]";
      if (!vars[i].is_object()) fail(f, "expected an object");
      ProblemVariable v;
      v.name = "x" + std::to_string(i);
      if (vars[i].contains("name") && vars[i]["name"].is_string())
        v.name = vars[i]["name"].get<std::string>();
      v.lo =
          vars[i].contains("lo") ? optionalWhole(vars[i]["lo"], f + ".lo") : std::optional<long>(1);
      v.hi = vars[i].contains("hi") ? optionalWhole(vars[i]["hi"], f + ".hi") : std::nullopt;
      if (vars[i].contains("goal") && !vars[i]["goal"].is_null()) {
        if (!vars[i]["goal"].is_number())
          fail(f + ".goal", "expected a number or null, got " + vars[i]["goal"].dump());
        const double g = vars[i]["goal"].get<double>();
        if (!std::isfinite(g) || g <= 0)
          fail(f + ".goal", "must be a positive number, got " + vars[i]["goal"].dump());
        v.goal = g;
      }
      if (v.lo && v.hi && *v.lo > *v.hi)
        fail(f, "lower bound " + std::to_string(*v.lo) + " exceeds upper bound " +
                    std::to_string(*v.hi));
      p.variables.push_back(v);
    }
    if (!doc.contains("constraints") || !doc["constraints"].is_array())
      fail("constraints", "expected an array");
    const json& rows = doc["constraints"];
    for (size_t r = 0; r < rows.size(); ++r) {
      const std::string f = "constraints[" + std::to_string(r) + "]";
      if (!rows[r].is_object()) fail(f, "expected an object");
      ProblemRow row;
      row.name = "row " + std::to_string(r);
      if (rows[r].contains("name") && rows[r]["name"].is_string())
        row.name = rows[r]["name"].get<std::string>();
      const auto sense = rows[r].contains("sense") && rows[r]["sense"].is_string()
                             ? parseSense(rows[r]["sense"].get<std::string>())
                             : std::nullopt;
      if (!sense) fail(f + ".sense", "expected \"=\", \"<=\", \">=\" or \"even\"");
      row.sense = *sense;
      row.rhs = rows[r].contains("rhs") ? whole(rows[r]["rhs"], f + ".rhs") : 0;
      if (!rows[r].contains("terms") || !rows[r]["terms"].is_array())
        fail(f + ".terms", "expected an array");
      const json& terms = rows[r]["terms"];
      std::set<long> seen;
      for (size_t t = 0; t < terms.size(); ++t) {
        const std::string tf = f + ".terms[" + std::to_string(t) + "]";
        if (!terms[t].is_array() || terms[t].size() != 2)
          fail(tf, "expected [column, coefficient]");
        const long column = whole(terms[t][0], tf + "[0]");
        const long coefficient = whole(terms[t][1], tf + "[1]");
        if (column < 0 || column >= static_cast<long>(p.variables.size()))
          fail(tf, "column " + std::to_string(column) + " out of range (" +
                       std::to_string(p.variables.size()) + " variables)");
        if (!seen.insert(column).second)
          fail(tf, "column " + std::to_string(column) + " appears twice in the row");
        if (coefficient != 0) row.terms.push_back({static_cast<int>(column), coefficient});
      }
      // Any order is read; the rows keep their columns ascending.
      std::sort(row.terms.begin(), row.terms.end());
      p.rows.push_back(row);
    }
    return p;
  }

 private:
  std::string origin_;
};

}  // namespace

Problem parseProblemJson(const std::string& text, const std::string& origin) {
  return ProblemReader(origin).read(parseJsonInput(text, origin + ": not valid JSON"));
}

Problem readProblemFile(const std::string& path) {
  return parseProblemJson(readFileMaybeGzipped(path, "problem file"), path);
}

std::vector<long> readSolutionFile(const std::string& path) {
  const std::string text = readFileMaybeGzipped(path, "solution file");
  try {
    return parseJsonInput(text, path + ": not valid JSON").get<std::vector<long>>();
  } catch (const json::exception& e) {
    throw InputError(path + ": expected a JSON array of integers (" + e.what() + ")");
  }
}

std::string problemToJson(const Problem& p) {
  json doc;
  doc["format"] = "ia-problem/1";
  doc["name"] = p.name;
  // Names are written only where they say more than the reader's default ("x3", "row 5").
  json vars = json::array();
  for (size_t j = 0; j < p.variables.size(); ++j) {
    const ProblemVariable& v = p.variables[j];
    vars.push_back({{"lo", v.lo ? json(*v.lo) : json(nullptr)},
                    {"hi", v.hi ? json(*v.hi) : json(nullptr)},
                    {"goal", v.goal ? json(*v.goal) : json(nullptr)}});
    if (!v.name.empty() && v.name != "x" + std::to_string(j)) vars.back()["name"] = v.name;
  }
  doc["variables"] = vars;
  json rows = json::array();
  for (size_t i = 0; i < p.rows.size(); ++i) {
    const ProblemRow& r = p.rows[i];
    json terms = json::array();
    for (const auto& [c, a] : r.terms) terms.push_back({c, a});
    rows.push_back({{"sense", senseName(r.sense)}, {"terms", terms}, {"rhs", r.rhs}});
    if (!r.name.empty() && r.name != "row " + std::to_string(i)) rows.back()["name"] = r.name;
  }
  doc["constraints"] = rows;
  return doc.dump(1);
}

}  // namespace iastudio
