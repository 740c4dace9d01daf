// Every STEP/BREP solid on the machine (or the files given), as a user would bring it: its
// volumes and curves, whether the automatic sweep finds a sweep for every volume (else the
// first refusal), and the solve's status, time and largest ratio, with the sweep when there is
// one and on the surface schemes alone otherwise. A Markdown table.
// Usage: iastudio-bench-real-files [--time-limit S] [--output results.md] [--root DIR] [FILE...]

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/model_io.h"
#include "iastudio/model_solve.h"
#include "timing.h"

using namespace iastudio;
namespace fs = std::filesystem;

namespace {

bool modelFile(const fs::path& p) {
  std::string name = p.filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* ext : {".step", ".stp", ".brep", ".step.gz", ".stp.gz"})
    if (name.size() > std::string(ext).size() &&
        name.compare(name.size() - std::string(ext).size(), std::string::npos, ext) == 0)
      return true;
  return false;
}

/// The first line, and the second when the first only introduces a list ("no sweep direction
/// fits:" then the first direction's refusal).
std::string firstLine(const std::string& text) {
  const size_t end = text.find('\n');
  if (end == std::string::npos || text[end - 1] != ':') return text.substr(0, end);
  const size_t next = text.find('\n', end + 1);
  return text.substr(0, end) + " " + text.substr(end + 1, next - end - 1);
}

std::string cell(std::string text) {  // one Markdown cell
  std::replace(text.begin(), text.end(), '|', '/');
  return text.size() > 220 ? text.substr(0, 217) + "..." : text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Every STEP/BREP solid on the machine: sweepable, solve status and time"};
  double limit = 5;
  std::string output, root = "/usr/share";
  std::vector<std::string> files;
  app.add_option("--time-limit", limit, "solver time limit per model, seconds");
  app.add_option("--output", output, "write the Markdown table here");
  app.add_option("--root", root, "folder searched when no file is given");
  app.add_option("FILE", files, "model files");
  CLI11_PARSE(app, argc, argv);
  if (files.empty()) {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(
             root, fs::directory_options::skip_permission_denied, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec))
      if (!ec && it->is_regular_file(ec) && modelFile(it->path()))
        files.push_back(it->path().string());
    std::sort(files.begin(), files.end());
  }
  std::ostringstream table;
  table
      << "| file | volumes | curves | import s | automatic sweep | solved with | status | max f | "
         "solve s |\n| --- | ---: | ---: | ---: | --- | --- | --- | ---: | ---: |\n";
  int sweepable = 0, solved = 0, read = 0;
  for (const std::string& file : files) {
    const std::string shown = fs::path(file).lexically_relative(root).string();
    table << "| " << (shown.empty() || shown.rfind("..", 0) == 0 ? file : shown) << " | ";
    Model model;
    try {
      const double t = bench::seconds([&] { model = importModel(file); });
      ++read;
      table << model.volumes().size() << " | " << model.curves().size() << " | " << t << " | ";
    } catch (const std::exception& e) {
      table << "- | - | - | not read: " << cell(firstLine(e.what())) << " | - | - | - | - |\n";
      continue;
    }
    Settings settings;
    for (const Volume& v : model.volumes()) settings.sweeps[v.id].automatic = true;
    ConstraintSystem system;
    std::string how = "sweep";
    try {
      system = buildConstraintSystem(model, settings);
      ++sweepable;
      table << "yes | ";
    } catch (const InputError& e) {
      table << "no: " << cell(firstLine(e.what())) << " | ";
      how = "surface schemes";
      try {
        system = buildConstraintSystem(model, Settings{});
      } catch (const InputError& e2) {
        table << "- | refused: " << cell(firstLine(e2.what())) << " | - | - |\n";
        continue;
      }
    }
    const ModelSolution s = solveModel(model, system, limit);
    const SolveStatus st = s.result.status;
    solved += st == SolveStatus::Optimal || st == SolveStatus::Feasible;
    table << how << " | " << solveStatusName(st) << " | "
          << (s.result.x.empty()
                  ? std::string("-")
                  : std::to_string(s.result.ratios.empty() ? 1 : s.result.ratios.front()))
          << " | " << s.result.seconds << " |\n";
    std::cerr << file << ": " << solveStatusName(st) << "\n";
  }
  table << "\n"
        << files.size() << " files, " << read << " read, " << sweepable
        << " swept automatically (every volume), " << solved
        << " with a checked answer (optimal or feasible).\n";
  std::cout << table.str();
  if (!output.empty()) std::ofstream(output) << table.str();
}
