// Solves every ia-problem file of a folder (Cubit's problems) several times and writes a Markdown
// table: status, median seconds, max f, the sorted ratio vector against IIA's (from its own
// solutions), and violations counted by the independent check.
// Usage: iastudio-bench-cubit BENCHMARKS_DIR [--runs R] [--time-limit S] [--output results.md]

#include <zlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "iastudio/problem.h"
#include "iastudio/solver.h"

using namespace iastudio;
namespace fs = std::filesystem;

namespace {

std::optional<std::vector<long>> iiaSolution(const fs::path& file) {
  gzFile in = gzopen(file.c_str(), "rb");
  if (!in) return std::nullopt;
  std::string text;
  char buffer[1 << 14];
  for (int n; (n = gzread(in, buffer, sizeof buffer)) > 0;)
    text.append(buffer, static_cast<size_t>(n));
  gzclose(in);
  return nlohmann::json::parse(text).get<std::vector<long>>();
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
  std::ostringstream table;
  table << "| problem | vars | rows | status | median s | max f | sum f | vs IIA's vector | "
           "violations |\n"
        << "| --- | ---: | ---: | --- | ---: | ---: | ---: | --- | --- |\n";
  for (const fs::path& file : files) {
    const Problem p = readProblemFile(file.string());
    std::vector<double> times;
    SolveResult r;
    SolveOptions options;
    options.timeLimitSeconds = limit;
    for (int k = 0; k < runs; ++k) {
      r = solveProblem(p, options);
      times.push_back(r.seconds);
    }
    std::sort(times.begin(), times.end());
    const std::string name = file.stem().string();
    std::string versus = "-";
    if (const auto iia = iiaSolution(root / "iia-solutions" / (name + ".json.gz"));
        iia && !r.x.empty())
      versus = checkSolution(p, *iia).none() ? lexAgainst(r.ratios, ratioVector(p, *iia))
                                             : "IIA's point infeasible";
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
    table << "| " << name << " | " << p.variables.size() << " | " << p.rows.size() << " | "
          << solveStatusName(r.status) << " | " << times[times.size() / 2] << " | "
          << (r.ratios.empty() ? 0 : r.ratios.front()) << " | " << sum << " | " << versus << " | "
          << violations << " |\n";
    std::cerr << name << ": " << solveStatusName(r.status) << " " << times[times.size() / 2]
              << " s\n";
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
        << "independent check.\n\n"
        << table.str();
  }
  return 0;
}
