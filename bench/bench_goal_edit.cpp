// What a goal edit costs in the GUI, without the GUI: the constraint system rebuilt for the new
// settings (ModelSession does this) and the solve with the session's SolveCache, so only the
// component holding the edited curve is solved again. Medians over edits of different curves.
// Usage: iastudio-bench-goal-edit [--edits N] [--output results.md] MODEL...

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "iastudio/constraint_system.h"
#include "iastudio/examples.h"
#include "iastudio/model_io.h"
#include "iastudio/model_solve.h"
#include "iastudio/sweep.h"

#include "timing.h"

using namespace iastudio;
using bench::median;
using bench::seconds;

namespace {}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The cost of a goal edit: constraint rebuild and cached re-solve"};
  int edits = 21;
  std::string output;
  std::vector<std::string> models = {"example:cam-shaft", "example:plate-holes-1000",
                                     "example:plate-holes-3000"};
  app.add_option("--edits", edits, "goal edits per model (median)")->check(CLI::Range(1, 999));
  app.add_option("--output", output, "write the Markdown table here");
  app.add_option("MODEL", models, "models (files or example:NAME)");
  CLI11_PARSE(app, argc, argv);
  std::ostringstream table;
  table << "| model | curves | rows | first solve s | rebuild median s | re-solve median s | "
           "re-solve max s | components re-solved (median) | statuses |\n"
        << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
  for (const std::string& spec : models) {
    try {
      const Model model = loadModel(spec);
      Settings settings;
      for (const SweepSpec& s : intendedSweeps(model)) settings.sweeps[s.volume] = s;
      if (settings.sweeps.empty())
        for (const SweepSpec& s : sweepsByDirection(model, {0, 0, -1}))
          settings.sweeps[s.volume] = s;
      SolveCache cache;
      ConstraintSystem system = buildConstraintSystem(model, settings);
      const double first = seconds([&] { (void)solveModel(model, system, 60, &cache); });
      std::vector<double> rebuild, resolve, resolved;
      std::string statuses;
      const size_t curves = model.curves().size();
      for (int e = 0; e < edits; ++e) {
        // Curves spread over the model, each given a goal 30 % above its length's default.
        const Id curve = static_cast<Id>(1 + (static_cast<size_t>(e) * 7919) % curves);
        const CurveGoal& before = system.curves[curve];
        const Settings previous = settings;
        settings.curves[curve].intervals = std::max(1.0, before.goal * 1.3);
        // As ModelSession::edit: the goals made again when only they change.
        rebuild.push_back(
            seconds([&] { system = systemAfterEdit(system, previous, model, settings); }));
        ModelSolution s;
        resolve.push_back(seconds([&] { s = solveModel(model, system, 60, &cache); }));
        int fresh = 0;
        for (const ComponentReport& c : s.result.componentReports) fresh += !c.reused;
        resolved.push_back(fresh);
        const std::string status = solveStatusName(s.result.status);
        if (statuses.find(status) == std::string::npos)
          statuses += (statuses.empty() ? "" : ", ") + status;
      }
      table << "| " << spec << " | " << curves << " | " << system.rows.size() << " | " << first
            << " | " << median(rebuild) << " | " << median(resolve) << " | "
            << *std::max_element(resolve.begin(), resolve.end()) << " | " << median(resolved)
            << " | " << statuses << " |\n";
      std::cerr << spec << ": re-solve median " << median(resolve) << " s\n";
    } catch (const std::exception& e) {
      std::cerr << spec << ": " << e.what() << "\n";
      return 1;
    }
  }
  std::cout << table.str();
  if (!output.empty()) std::ofstream(output) << table.str();
  return 0;
}
