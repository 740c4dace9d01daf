// Times the sweep constraints of plate-holes-N: building the model (OpenCASCADE), then the
// constraint system (surface analysis, sweep graph, searches, rows, exact reduction).
// Usage: iastudio-bench-sweep [--runs R] [--output results.md] N...

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "iastudio/constraint_system.h"
#include "iastudio/examples.h"

#include "timing.h"

using namespace iastudio;
using bench::median;
using bench::seconds;

namespace {}  // namespace

int main(int argc, char** argv) {
  int runs = 5;
  std::string output;
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) {
      runs = std::stoi(argv[++i]);
    } else if (a == "--output" && i + 1 < argc) {
      output = argv[++i];
    } else {
      sizes.push_back(std::stoi(a));
    }
  }
  if (sizes.empty()) sizes = {10, 100, 1000};
  std::ostringstream table;
  table << "| N | curves | rows | volume rows kept | model build (s) | constraints + reduction (s) "
           "|\n"
        << "| --- | --- | --- | --- | --- | --- |\n";
  for (int n : sizes) {
    std::vector<double> build, constrain;
    size_t curves = 0, rows = 0, kept = 0;
    for (int r = 0; r < runs; ++r) {
      Model model;
      build.push_back(seconds([&] { model = buildExample("plate-holes-" + std::to_string(n)); }));
      Settings settings;
      settings.sweeps[1].direction = Vec3{0, 0, -1};
      ConstraintSystem system;
      constrain.push_back(seconds([&] { system = buildConstraintSystem(model, settings); }));
      curves = model.curves().size();
      rows = system.rows.size();
      kept = 0;
      for (int id : system.reduction.independent)
        if (system.rows[static_cast<size_t>(id - 1)].origin.entityKind == EntityKind::Volume)
          ++kept;
    }
    table << "| " << n << " | " << curves << " | " << rows << " | " << kept << " | "
          << median(build) << " | " << median(constrain) << " |\n";
    std::cerr << "N = " << n << ": model " << median(build) << " s, constraints "
              << median(constrain) << " s (median of " << runs << ")\n";
  }
  std::cout << table.str();
  if (!output.empty()) {
    std::ofstream out(output);
    out << "# Sweep constraints benchmark\n\n"
        << "`build/bench/iastudio-bench-sweep --runs " << runs
        << " --output bench/results-sweep.md";
    for (int n : sizes) out << " " << n;
    out << "` (Release, one core of the 2-core CI machine type). Medians of " << runs
        << " runs. \"constraints + reduction\" is `buildConstraintSystem` with the sweep along -z: "
           "surface analysis, sweep graph, searches from every loop, path/cycle/order rows and "
           "exact reduction of all equalities; the model build (OpenCASCADE prism, tessellation) "
           "is timed apart.\n\n"
        << table.str();
  }
  return 0;
}
