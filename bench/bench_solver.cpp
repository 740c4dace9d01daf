// The solver against the anchor (Sandia's IIA), side by side on three sets, and a Markdown table:
//   cubit      Cubit's own problems (bench/problems/cubit);
//   perturbed  the same with goals from a seeded random length and size (problem_generators.h);
//   mixed      generated assemblies of swept, mapped and paved blocks (problem_generators.h),
//              with some curves fixed and bounded, and larger ones with none;
//   random     random sparse rows of every sense with a planted point (problem_generators.h).
// For each problem: our status, largest ratio, the sorted ratio vector against IIA's (first
// differing rank), violations by the independent check (ours and IIA's), median seconds of
// `--runs` runs each, and IIA's median over ours. IIA runs as its own program (--iia PATH, the
// anchor's driver built by its build.sh), on the problem written as a file, with
// --cover-columns (so a variable in no row is not dropped); its vector is read back and judged
// by the same check. Without --iia only our side is measured.
//
//   iastudio-bench-solver [--set all|cubit|perturbed|mixed|random] [--runs 3] [--time-limit 60]
//       [--iia PATH] [--only NAME] [--seeds K] [--write DIR] [--output results.md]

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "generators/problem_generators.h"
#include "iastudio/problem.h"
#include "iastudio/problem_json.h"
#include "iastudio/solver.h"

#include "timing.h"

using namespace iastudio;
using bench::median;
namespace fs = std::filesystem;

namespace {

struct Case {
  std::string set, name;
  Problem problem;
};

std::vector<Case> cases(const std::string& set, const fs::path& problems, int seeds,
                        const std::string& folder, const std::vector<int>& sizes) {
  std::vector<Case> out;
  if (set == "files") {
    // Every ia-problem/1 file of a folder (e.g. the real files' problems that
    // iastudio-bench-real-files --write-problems wrote).
    std::vector<fs::path> found;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".json" || e.path().extension() == ".gz")
        found.push_back(e.path());
    std::sort(found.begin(), found.end());
    for (const fs::path& f : found) {
      Problem p = readProblemFile(f.string());
      if (p.name.empty()) p.name = f.stem().string();
      out.push_back({"files", p.name, std::move(p)});
    }
    return out;
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(problems / "cubit")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<Problem> cubit;
  for (const fs::path& f : files) cubit.push_back(readProblemFile(f.string()));
  if (set == "all" || set == "cubit")
    for (const Problem& p : cubit) out.push_back({"cubit", p.name, p});
  if (set == "all" || set == "perturbed")
    for (const Problem& p : cubit) {
      bool hasGoal = false;
      for (const ProblemVariable& v : p.variables) hasGoal = hasGoal || v.goal;
      if (!hasGoal) continue;
      Problem q = bench::perturbGoals(p, 7);
      out.push_back({"perturbed", q.name, q});
    }
  if (set == "all" || set == "mixed") {
    // From a few dozen variables to about 50,000.
    const std::vector<std::pair<int, int>> shapes = {{3, 1},    {4, 2},   {8, 2},   {12, 3},
                                                     {30, 3},   {60, 4},  {120, 6}, {250, 8},
                                                     {500, 10}, {800, 16}};
    // Seeds 11-20 one a shape; with --seeds K, K a shape (the first as before, then seeds
    // from 2000 on).
    uint32_t seed = 11, more = 2000;
    for (const auto& [blocks, layers] : shapes) {
      for (int k = 0; k < seeds; ++k) {
        bench::AssemblyShape shape;
        shape.blocksPerLayer = blocks, shape.layers = layers, shape.seed = k == 0 ? seed : more++;
        bench::GeneratedProblem g = bench::assemblyProblem(shape);
        out.push_back({"mixed", g.problem.name, std::move(g.problem)});
      }
      ++seed;
    }
    // Named families of the same kind, seeds from `first` on, each shape changed by `change`.
    auto family = [&](const std::string& prefix, uint32_t first,
                      const std::vector<std::pair<int, int>>& sizes, auto change) {
      for (const auto& [blocks, layers] : sizes) {
        bench::AssemblyShape shape;
        shape.blocksPerLayer = blocks, shape.layers = layers, shape.seed = first++;
        change(shape);
        bench::GeneratedProblem g = bench::assemblyProblem(shape);
        g.problem.name = prefix + std::to_string(blocks) + "x" + std::to_string(layers) + "-" +
                         std::to_string(shape.seed);
        out.push_back({"mixed", g.problem.name, std::move(g.problem)});
      }
    };
    // No curve fixed or bounded (a model before the user pins anything): every row
    // homogeneous, so twice any point of the equalities keeps every paved face.
    family("assembly-free-", 61, {{60, 4}, {250, 8}, {500, 10}, {800, 16}},
           [](bench::AssemblyShape& s) { s.fixed = s.bounded = 0; });
    // Mapped caps only, pinned, with holes: the only parity rows are the holes' (a blind
    // hole's paved disc, a face a hole opens), so the relaxation's rounded point is nearly one
    // of the rows without their parities. 500x10 four times (its largest part, 13,000
    // classes, is the size where the dives near the relaxation sometimes find no point).
    family("assembly-mapped-", 71, {{120, 6}, {250, 8}, {500, 10}, {500, 10}, {500, 10}, {500, 10}},
           [](bench::AssemblyShape& s) { s.paved = 0; });
  }
  if (set == "all" || set == "random") {
    // Unit coefficients (IIA's kind) close together and anywhere, then general ones.
    // Seeds 31-42 one a shape; with --seeds K, K a shape (the first as before, then seeds from
    // 1000 on), for the spread of times over problems of one kind, not one draw.
    uint32_t seed = 31, more = 1000;
    for (const auto& [unit, local] : {std::pair{true, true}, {true, false}, {false, true}})
      for (int n : sizes) {
        for (int k = 0; k < seeds; ++k) {
          bench::RandomShape shape;
          shape.variables = n, shape.unitCoefficients = unit, shape.local = local;
          shape.seed = k == 0 ? seed : more++;
          bench::GeneratedProblem g = bench::randomProblem(shape);
          out.push_back({"random", g.problem.name, std::move(g.problem)});
        }
        ++seed;
      }
  }
  return out;
}

struct Side {
  std::string status;
  std::vector<long> x;
  std::vector<double> ratios;
  double median = 0;
  std::string violations = "-";
  std::string detail;
};

std::string violationsOf(const Problem& p, const std::vector<long>& x) {
  if (x.size() != p.variables.size()) return "-";
  const Violations v = checkSolution(p, x);
  return std::to_string(v.rows.size()) + " rows, " + std::to_string(v.variables.size()) + " bounds";
}

Side ours(const Problem& p, double limit, int runs) {
  Side s;
  std::vector<double> times;
  SolveResult r;
  for (int k = 0; k < runs; ++k) {
    SolveOptions o;
    o.timeLimitSeconds = limit;
    r = solveProblem(p, o);
    times.push_back(r.seconds);
  }
  s.status = solveStatusName(r.status);
  s.x = r.x;
  s.ratios = r.ratios;
  s.median = median(times);
  s.violations = r.x.empty()
                     ? (r.status == SolveStatus::Infeasible
                            ? "conflict of " + std::to_string(r.conflictRows.size()) + " rows"
                            : "-")
                     : violationsOf(p, r.x);
  std::ostringstream d;
  d << r.presolve.classes << " vars, " << r.presolve.rowsLeft << " rows after presolve; "
    << r.components << " parts";
  int proved = 0;
  for (const ComponentReport& c : r.componentReports) proved += c.status == SolveStatus::Optimal;
  if (r.status == SolveStatus::Feasible)
    d << ", " << proved << " proved; max f >= " << r.provedLowerBound;
  s.detail = d.str();
  return s;
}

Side iia(const Problem& p, const std::string& driver, const fs::path& file, int runs) {
  Side s;
  const fs::path solution = fs::temp_directory_path() / "iastudio-bench-iia-solution.json";
  std::vector<double> times;
  for (int k = 0; k < runs; ++k) {
    fs::remove(solution);
    const std::string command = "'" + driver + "' '" + file.string() +
                                "' --cover-columns --solution '" + solution.string() +
                                "' 2>/dev/null";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return s;
    char line[4096];
    while (fgets(line, sizeof line, pipe)) {
      const std::string text(line);
      if (text.rfind("solve_seconds: ", 0) == 0) times.push_back(std::stod(text.substr(15)));
      if (text.rfind("solved: ", 0) == 0) s.status = text.substr(8, text.size() - 9);
    }
    pclose(pipe);
  }
  s.median = median(times);
  if (fs::exists(solution)) {
    s.x = readSolutionFile(solution.string());
    s.x.resize(p.variables.size(), 0);
    s.ratios = ratioVector(p, s.x);
    s.violations = violationsOf(p, s.x);
  }
  s.status = "solved " + s.status;
  return s;
}

std::string lexAgainst(const std::vector<double>& a, const std::vector<double>& b) {
  const int c = compareRatioVectors(a, b);
  if (c == 0) return "equal";
  size_t rank = 0;
  while (rank < std::min(a.size(), b.size()) && compareRatioVectors({a[rank]}, {b[rank]}) == 0)
    ++rank;
  std::ostringstream s;
  s << std::setprecision(4) << (c < 0 ? "better" : "worse") << " (rank " << rank + 1 << ": "
    << (rank < a.size() ? a[rank] : 0) << " vs " << (rank < b.size() ? b[rank] : 0) << ")";
  return s.str();
}

std::string number(double v, int digits = 4) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The solver against IIA on Cubit's, perturbed and generated problems"};
  std::string set = "all", driver, only, write, output;
  int runs = 3, seeds = 1;
  double limit = 60;
  std::string problems = IASTUDIO_BENCH_PROBLEMS_DIR;
  std::string folder;
  std::vector<int> sizes{30, 100, 300, 1000};
  app.add_option("--set", set, "all, cubit, perturbed, mixed, random, or files (--files)")
      ->check(CLI::IsMember({"all", "cubit", "perturbed", "mixed", "random", "files"}));
  app.add_option("--files", folder, "the folder of ia-problem/1 files of --set files");
  app.add_option("--runs", runs, "runs per problem and solver (median)")->check(CLI::Range(1, 99));
  app.add_option("--time-limit", limit, "our time limit per solve, seconds")
      ->check(CLI::PositiveNumber);
  app.add_option("--iia", driver, "IIA's driver program (the anchor's build.sh makes it)");
  app.add_option("--seeds", seeds,
                 "problems per shape of the random set and of the mixed set's pinned assemblies")
      ->check(CLI::Range(1, 1000));
  app.add_option("--sizes", sizes, "variables of the random set's shapes (30 100 300 1000)")
      ->check(CLI::Range(2, 100000));
  app.add_option("--only", only, "only problems whose name contains this");
  app.add_option("--write", write, "also write each problem as an ia-problem/1 file here");
  app.add_option("--problems", problems, "the folder holding cubit/");
  app.add_option("--output", output, "write the Markdown table here");
  CLI11_PARSE(app, argc, argv);
  const fs::path scratch =
      write.empty() ? fs::temp_directory_path() / "iastudio-bench" : fs::path(write);
  fs::create_directories(scratch);
  std::ostringstream table;
  table << "| set | problem | vars | rows | our status | our max f | IIA max f | our vector vs "
           "IIA's | "
           "our violations | IIA violations | our median s | IIA median s | IIA / ours | after "
           "presolve |\n"
        << "| --- | --- | ---: | ---: | --- | ---: | ---: | --- | --- | --- | ---: | ---: | ---: | "
           "--- |\n";
  if (set == "files" && folder.empty()) {
    std::cerr << "--set files needs --files DIR\n";
    return 2;
  }
  for (const Case& c : cases(set, problems, seeds, folder, sizes)) {
    if (!only.empty() && c.name.find(only) == std::string::npos) continue;
    const fs::path file = scratch / (c.name + ".json");
    { std::ofstream(file) << problemToJson(c.problem); }
    const Side a = ours(c.problem, limit, runs);
    Side b;
    if (!driver.empty()) b = iia(c.problem, driver, file, runs);
    std::string versus = "-";
    if (!driver.empty() && !a.x.empty() && !b.x.empty()) {
      versus = checkSolution(c.problem, b.x).none()
                   ? lexAgainst(a.ratios, b.ratios)
                   : lexAgainst(a.ratios, b.ratios) + "; IIA's point breaks rows";
    }
    const std::string ratio =
        !driver.empty() && a.median > 0 ? number(b.median / a.median, 3) + "x" : "-";
    table << "| " << c.set << " | " << c.name << " | " << c.problem.variables.size() << " | "
          << c.problem.rows.size() << " | " << a.status << " | "
          << (a.ratios.empty() ? "-" : number(a.ratios.front())) << " | "
          << (b.ratios.empty() ? "-" : number(b.ratios.front())) << " | " << versus << " | "
          << a.violations << " | " << b.violations << " | " << number(a.median, 3) << " | "
          << (driver.empty() ? "-" : number(b.median, 3)) << " | " << ratio << " | " << a.detail
          << " |\n";
    std::cerr << c.set << " " << c.name << ": " << a.status << " " << a.median << " s, max f "
              << (a.ratios.empty() ? 0 : a.ratios.front()) << "; IIA " << b.median << " s, max f "
              << (b.ratios.empty() ? 0 : b.ratios.front()) << "; " << versus << "\n";
    if (write.empty()) fs::remove(file);
  }
  std::cout << table.str();
  if (!output.empty()) std::ofstream(output) << table.str();
  return 0;
}
