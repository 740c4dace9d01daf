#include "iastudio/solve_report.h"

#include <nlohmann/json.hpp>

namespace iastudio {

std::string solveReportJson(const SolveResult& r) {
  using json = nlohmann::ordered_json;
  json out;
  out["status"] = solveStatusName(r.status);
  out["seconds"] = r.seconds;
  out["max_f"] = r.ratios.empty() ? json(nullptr) : json(r.ratios.front());
  out["proved_lower_bound"] = r.provedLowerBound;
  out["interrupted"] = r.interrupted;
  const PresolveReport& p = r.presolve;
  out["presolve"] = {{"variables", p.variables},
                     {"rows", p.rows},
                     {"variables_after", p.classes},
                     {"rows_after", p.rowsLeft},
                     {"merged", p.merged},
                     {"fixed", p.fixed},
                     {"slacks", p.slacks},
                     {"rows_to_bounds", p.rowsToBounds},
                     {"duplicate_rows", p.duplicateRows},
                     {"satisfied_rows", p.satisfiedRows},
                     {"goalless_capped", p.capped}};
  json components = json::array();
  for (const ComponentReport& c : r.componentReports)
    components.push_back({{"name", c.name},
                          {"vars", c.variables},
                          {"rows", c.rows},
                          {"vars_after", c.classes},
                          {"rows_after", c.rowsLeft},
                          {"status", solveStatusName(c.status)},
                          {"seconds", c.seconds},
                          {"max_f", c.maxF},
                          {"proved_lower_bound", c.provedLowerBound},
                          {"method", c.method},
                          {"reused", c.reused}});
  out["components"] = components;
  return out.dump();
}

}  // namespace iastudio
