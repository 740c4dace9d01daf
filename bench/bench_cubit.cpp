// Solves every ia-problem file of a folder (Cubit's problems) several times and writes a Markdown
// table: status, median seconds, IIA's median seconds (ANCHOR-IIA.md) and the speed-up, max f,
// the sorted ratio vector against IIA's (from its own solutions), violations counted by the
// independent check, and the same problem by the general method alone (no parity join: the
// solver before it), for the before/after comparison.
// Usage: iastudio-bench-cubit BENCHMARKS_DIR [--runs R] [--time-limit S] [--output results.md]

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "iastudio/problem.h"
#include "iastudio/problem_json.h"
#include "iastudio/solver.h"

using namespace iastudio;
namespace fs = std::filesystem;

namespace {

std::optional<std::vector<long>> iiaSolution(const fs::path& file) {
  if (!fs::exists(file)) return std::nullopt;
  return readSolutionFile(file.string());
}

/// IIA's median solve seconds per problem, from the anchor's first table.
std::map<std::string, double> anchorSeconds(const fs::path& file) {
  std::ifstream in(file);
  std::map<std::string, double> seconds;
  int column = -1;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| ", 0) != 0) {
      if (column >= 0) break;  // the end of the first table
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');)
      cells.push_back(cell.substr(cell.find_first_not_of(' ')));
    if (column < 0) {
      for (size_t c = 0; c < cells.size(); ++c)
        if (cells[c].rfind("IIA median solve s", 0) == 0) column = static_cast<int>(c);
      continue;
    }
    try {
      seconds[cells[0].substr(0, cells[0].find(' '))] =
          std::stod(cells[static_cast<size_t>(column)]);
    } catch (const std::exception&) {  // the separator row
    }
  }
  return seconds;
}

struct Measured {
  SolveResult last;
  double median = 0;
};

Measured measure(const Problem& p, SolveOptions options, int runs) {
  Measured m;
  std::vector<double> times;
  for (int k = 0; k < runs; ++k) {
    m.last = solveProblem(p, options);
    times.push_back(m.last.seconds);
  }
  std::sort(times.begin(), times.end());
  m.median = times[times.size() / 2];
  return m;
}

std::string lexAgainst(const std::vector<double>& ours, const std::vector<double>& theirs) {
  const int c = compareRatioVectors(ours, theirs);
  if (c == 0) return "equal";
  size_t rank = 0;
  while (rank < std::min(ours.size(), theirs.size()) &&
         compareRatioVectors({ours[rank]}, {theirs[rank]}) == 0)
    ++rank;
  std::ostringstream s;
  s << (c < 0 ? "better" : "worse") << " (rank " << rank + 1 << ": "
    << (rank < ours.size() ? ours[rank] : 0) << " vs " << (rank < theirs.size() ? theirs[rank] : 0)
    << ")";
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr
        << "usage: iastudio-bench-cubit BENCHMARKS_DIR [--runs R] [--time-limit S] [--output F]\n";
    return 2;
  }
  const fs::path root = argv[1];
  int runs = 3;
  double limit = 60;
  std::string output;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--runs") runs = std::stoi(argv[i + 1]);
    if (a == "--time-limit") limit = std::stod(argv[i + 1]);
    if (a == "--output") output = argv[i + 1];
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(root / "cubit"))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  const std::map<std::string, double> iiaSeconds = anchorSeconds(root / "ANCHOR-IIA.md");
  std::ostringstream table;
  table << "| problem | vars | rows | status | median s | IIA median s | faster | max f | sum f | "
           "vs IIA's vector | violations | general method alone: status, median s, vs IIA |\n"
        << "| --- | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | --- | --- | --- |\n";
  for (const fs::path& file : files) {
    const Problem p = readProblemFile(file.string());
    SolveOptions options;
    options.timeLimitSeconds = limit;
    const Measured ours = measure(p, options, runs);
    options.parityJoin = false;
    const Measured general = measure(p, options, runs);
    const SolveResult& r = ours.last;
    const std::string name = file.stem().string();
    const auto iia = iiaSolution(root / "iia-solutions" / (name + ".json.gz"));
    auto versusIia = [&](const SolveResult& result) -> std::string {
      if (!iia || result.x.empty()) return "-";
      return checkSolution(p, *iia).none() ? lexAgainst(result.ratios, ratioVector(p, *iia))
                                           : "IIA's point infeasible";
    };
    double sum = 0;
    for (double f : r.ratios) sum += f;
    std::string violations = "-";
    if (!r.x.empty()) {
      const Violations v = checkSolution(p, r.x);
      violations = std::to_string(v.rows.size()) + " rows, " + std::to_string(v.variables.size()) +
                   " bounds";
    } else if (r.status == SolveStatus::Infeasible) {
      violations = "conflict: " + std::to_string(r.conflictRows.size()) + " rows, " +
                   std::to_string(r.conflictVariables.size()) + " bounds";
    }
    std::string iiaMedian = "-", faster = "-";
    if (const auto it = iiaSeconds.find(name); it != iiaSeconds.end()) {
      std::ostringstream a, b;
      a << it->second;
      b << std::setprecision(3) << it->second / ours.median << "x";
      iiaMedian = a.str(), faster = b.str();
    }
    table << "| " << name << " | " << p.variables.size() << " | " << p.rows.size() << " | "
          << solveStatusName(r.status) << " | " << ours.median << " | " << iiaMedian << " | "
          << faster << " | " << (r.ratios.empty() ? 0 : r.ratios.front()) << " | " << sum << " | "
          << versusIia(r) << " | " << violations << " | " << solveStatusName(general.last.status)
          << ", " << general.median << ", " << versusIia(general.last) << " |\n";
    std::cerr << name << ": " << solveStatusName(r.status) << " " << ours.median << " s (general "
              << solveStatusName(general.last.status) << " " << general.median << " s)\n";
  }
  std::cout << table.str();
  if (!output.empty()) {
    std::ofstream out(output);
    out << "# Cubit's interval-assignment problems\n\n`build/bench/iastudio-bench-cubit "
           "../shared/benchmarks --runs "
        << runs << " --time-limit " << limit
        << " --output bench/results-cubit.md` (Release, 2 threads). "
        << "Median of " << runs
        << " runs in one process. \"vs IIA's vector\" compares our sorted ratio vector "
        << "with the one of IIA's own solution (shared/benchmarks/iia-solutions); violations come "
           "from the "
        << "independent check. IIA's medians are the anchor's (shared/benchmarks/ANCHOR-IIA.md, "
           "same machine type); \"faster\" is IIA's median over ours. The last column solves "
           "the same problem without the parity join (SolveOptions::parityJoin = false), i.e. "
           "the solver before it.\n\n"
        << table.str();
  }
  return 0;
}
