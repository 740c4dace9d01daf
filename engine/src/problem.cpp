#include "iastudio/problem.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "iastudio/error.h"

namespace iastudio {

using json = nlohmann::ordered_json;

namespace {

std::string senseText(ProblemSense s) {
  switch (s) {
    case ProblemSense::Equal:
      return "=";
    case ProblemSense::LessEqual:
      return "<=";
    case ProblemSense::GreaterEqual:
      return ">=";
    case ProblemSense::Even:
      return "even";
  }
  return "?";
}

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
      const std::string sense = rows[r].contains("sense") && rows[r]["sense"].is_string()
                                    ? rows[r]["sense"].get<std::string>()
                                    : std::string("?");
      if (sense == "=")
        row.sense = ProblemSense::Equal;
      else if (sense == "<=")
        row.sense = ProblemSense::LessEqual;
      else if (sense == ">=")
        row.sense = ProblemSense::GreaterEqual;
      else if (sense == "even")
        row.sense = ProblemSense::Even;
      else
        fail(f + ".sense", "expected \"=\", \"<=\", \">=\" or \"even\"");
      row.rhs = rows[r].contains("rhs") ? whole(rows[r]["rhs"], f + ".rhs") : 0;
      if (!rows[r].contains("terms") || !rows[r]["terms"].is_array())
        fail(f + ".terms", "expected an array");
      const json& terms = rows[r]["terms"];
      for (size_t t = 0; t < terms.size(); ++t) {
        const std::string tf = f + ".terms[" + std::to_string(t) + "]";
        if (!terms[t].is_array() || terms[t].size() != 2)
          fail(tf, "expected [column, coefficient]");
        const long column = whole(terms[t][0], tf + "[0]");
        const long coefficient = whole(terms[t][1], tf + "[1]");
        if (column < 0 || column >= static_cast<long>(p.variables.size()))
          fail(tf, "column " + std::to_string(column) + " out of range (" +
                       std::to_string(p.variables.size()) + " variables)");
        if (!row.terms.empty() && column <= row.terms.back().first)
          fail(tf, "columns must increase, each at most once");
        if (coefficient != 0) row.terms.push_back({static_cast<int>(column), coefficient});
      }
      p.rows.push_back(row);
    }
    return p;
  }

 private:
  std::string origin_;
};

bool holds(const ProblemRow& row, const std::vector<long>& x) {
  long s = 0;
  for (const auto& [c, a] : row.terms) s += a * x[static_cast<size_t>(c)];
  switch (row.sense) {
    case ProblemSense::Equal:
      return s == row.rhs;
    case ProblemSense::LessEqual:
      return s <= row.rhs;
    case ProblemSense::GreaterEqual:
      return s >= row.rhs;
    case ProblemSense::Even:
      return (s - row.rhs) % 2 == 0 && s - row.rhs >= 4;
  }
  return false;
}

}  // namespace

Problem parseProblemJson(const std::string& text, const std::string& origin) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(origin + ": not valid JSON (" + e.what() + ")");
  }
  return ProblemReader(origin).read(doc);
}

namespace {
/// The whole file, inflated when it is gzipped (zlib passes plain files through).
std::string readPlainOrGzipped(const std::string& path, const std::string& what) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file) throw InputError(path + ": cannot open the " + what);
  std::string content;
  char buffer[1 << 16];
  int n = 0;
  while ((n = gzread(file, buffer, sizeof buffer)) > 0)
    content.append(buffer, static_cast<size_t>(n));
  const bool bad = n < 0;
  gzclose(file);
  if (bad) throw InputError(path + ": corrupt gzip data");
  return content;
}
}  // namespace

Problem readProblemFile(const std::string& path) {
  return parseProblemJson(readPlainOrGzipped(path, "problem file"), path);
}

std::vector<long> readSolutionFile(const std::string& path) {
  const std::string text = readPlainOrGzipped(path, "solution file");
  try {
    return json::parse(text).get<std::vector<long>>();
  } catch (const json::exception& e) {
    throw InputError(path + ": expected a JSON array of integers (" + e.what() + ")");
  }
}

std::string problemToJson(const Problem& p) {
  json doc;
  doc["format"] = "ia-problem/1";
  doc["name"] = p.name;
  json vars = json::array();
  for (const ProblemVariable& v : p.variables)
    vars.push_back({{"lo", v.lo ? json(*v.lo) : json(nullptr)},
                    {"hi", v.hi ? json(*v.hi) : json(nullptr)},
                    {"goal", v.goal ? json(*v.goal) : json(nullptr)}});
  doc["variables"] = vars;
  json rows = json::array();
  for (const ProblemRow& r : p.rows) {
    json terms = json::array();
    for (const auto& [c, a] : r.terms) terms.push_back({c, a});
    rows.push_back({{"sense", senseText(r.sense)}, {"terms", terms}, {"rhs", r.rhs}});
  }
  doc["constraints"] = rows;
  return doc.dump(1);
}

Violations checkSolution(const Problem& p, const std::vector<long>& x) {
  Violations v;
  if (x.size() != p.variables.size())
    throw InputError("solution has " + std::to_string(x.size()) + " values for " +
                     std::to_string(p.variables.size()) + " variables");
  for (size_t r = 0; r < p.rows.size(); ++r)
    if (!holds(p.rows[r], x)) v.rows.push_back(static_cast<int>(r));
  for (size_t j = 0; j < p.variables.size(); ++j) {
    const ProblemVariable& var = p.variables[j];
    if ((var.lo && x[j] < *var.lo) || (var.hi && x[j] > *var.hi))
      v.variables.push_back(static_cast<int>(j));
  }
  return v;
}

double goalRatio(double g, long x) {
  const double v = static_cast<double>(x);
  return x <= 0 ? std::numeric_limits<double>::infinity() : (v >= g ? v / g : g / v);
}

std::vector<double> ratioVector(const Problem& p, const std::vector<long>& x) {
  std::vector<double> f;
  for (size_t j = 0; j < p.variables.size(); ++j)
    if (p.variables[j].goal) f.push_back(goalRatio(*p.variables[j].goal, x[j]));
  std::sort(f.begin(), f.end(), std::greater<>());
  return f;
}

int compareRatioVectors(const std::vector<double>& a, const std::vector<double>& b,
                        double tolerance) {
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i] == b[i]) continue;
    const double scale = std::max({1.0, std::abs(a[i]), std::abs(b[i])});
    if (std::isinf(a[i]) || std::isinf(b[i]) || std::abs(a[i] - b[i]) > tolerance * scale)
      return a[i] < b[i] ? -1 : 1;
  }
  return a.size() == b.size() ? 0 : (a.size() < b.size() ? -1 : 1);
}

Problem problemFromSystem(const Model& model, const ConstraintSystem& system) {
  Problem p;
  p.name = model.source();
  for (const CurveGoal& g : system.curves) {
    ProblemVariable v;
    v.lo = g.lo;
    v.hi = g.hi;
    v.goal = g.goal;
    v.name = displayName(EntityKind::Curve, g.curve);
    p.variables.push_back(v);
  }
  // A surface's parity row and its minimum row ("sum >= 4", or 6 for a triprimitive) are one
  // Even row over the minimum row's terms (its full sum has the parity row's parity).
  std::vector<bool> absorbed(system.rows.size(), false);
  std::vector<std::optional<size_t>> minimumOf(system.rows.size());
  for (size_t i = 0; i < system.rows.size(); ++i) {
    const ConstraintRow& e = system.rows[i];
    if (e.sense != RowSense::Even) continue;
    const std::string want = e.origin.kind == "tri-even" ? "tri-min" : "pave-min";
    for (size_t k = 0; k < system.rows.size(); ++k)
      if (system.rows[k].origin.kind == want && system.rows[k].origin.entity == e.origin.entity) {
        minimumOf[i] = k;
        absorbed[k] = true;
      }
    if (!minimumOf[i])
      throw Error(e.text + ": a parity row without its minimum has no ia-problem/1 form");
  }
  for (size_t i = 0; i < system.rows.size(); ++i) {
    if (absorbed[i]) continue;
    const ConstraintRow& r = minimumOf[i] ? system.rows[*minimumOf[i]] : system.rows[i];
    ProblemRow row;
    for (const Term& t : r.terms) row.terms.push_back({t.curve - 1, t.coefficient});
    row.rhs = r.rhs;
    row.name = system.rows[i].text;
    switch (system.rows[i].sense) {
      case RowSense::Equal:
        row.sense = ProblemSense::Equal;
        break;
      case RowSense::LessEqual:
        row.sense = ProblemSense::LessEqual;
        break;
      case RowSense::GreaterEqual:
        row.sense = ProblemSense::GreaterEqual;
        break;
      case RowSense::Even:
        row.sense = ProblemSense::Even;
        row.rhs = r.rhs - 4;  // sum - rhs even and >= 4
        break;
    }
    p.rows.push_back(row);
  }
  return p;
}

}  // namespace iastudio
